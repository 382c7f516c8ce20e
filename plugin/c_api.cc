// The C ABI of libswarmnav_mujoco.so over MujocoHost.
#include "plugin/swarmnav_mujoco.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugin/mujoco_host.h"
#ifdef SWARMNAV_WITH_TORCH
#include "plugin/policy_factory.h"
#endif

struct swarmnav_handle {
  std::unique_ptr<swarmnav::MujocoHost> host;
  std::string error;
  std::vector<char> collided;  // per agent, since attach or the last reset
  std::vector<swarmnav::ContactRecord> contacts;
  std::string metrics;         // swarmnav_metrics_json's buffer

  bool valid(int i) const { return host && i >= 0 && i < host->brain().size(); }
  void NoteContacts() {
    host->Contacts(contacts);
    for (const swarmnav::ContactRecord& c : contacts)
      if (c.agent >= 0 && c.agent < static_cast<int>(collided.size())) collided[c.agent] = 1;
  }
};

extern "C" {

swarmnav_handle* swarmnav_attach(mjModel* m, mjData* d, const char* options, char* error, int error_size) {
  auto fail = [&](const std::string& msg) -> swarmnav_handle* {
    if (error && error_size > 0) {
      std::strncpy(error, msg.c_str(), error_size - 1);
      error[error_size - 1] = '\0';
    }
    return nullptr;
  };
  if (!m || !d) return fail("swarmnav_attach: null model or data");
  try {
    auto h = std::make_unique<swarmnav_handle>();
    swarmnav::HostOptions opt;
    opt.options = options ? options : "";
#ifdef SWARMNAV_WITH_TORCH
    opt.planner_factory = swarmnav::MakePolicyOrDefaultPlanner;  // swarmnav / rl-rvo load the scene's policy
#endif
    h->host = swarmnav::MujocoHost::Attach(m, d, opt);
    h->collided.assign(h->host->brain().size(), 0);
    if (error && error_size > 0) error[0] = '\0';
    return h.release();
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

int swarmnav_step(swarmnav_handle* h) {
  if (!h) return -1;
  try {
    h->host->Step();
    h->NoteContacts();
    return 0;
  } catch (const std::exception& e) {
    h->error = e.what();
    return -1;
  }
}

void swarmnav_reset(swarmnav_handle* h, unsigned long long seed) {
  if (!h) return;
  h->host->Reset(seed);
  std::fill(h->collided.begin(), h->collided.end(), 0);
}

const char* swarmnav_error(const swarmnav_handle* h) { return h ? h->error.c_str() : "null handle"; }

int swarmnav_agents(const swarmnav_handle* h) { return h ? h->host->brain().size() : 0; }

int swarmnav_at_goal(const swarmnav_handle* h, int i) {
  if (!h || i < 0 || i >= h->host->brain().size()) return 0;
  return h->host->brain().agent(i).at_goal() ? 1 : 0;
}

const char* swarmnav_agent_name(const swarmnav_handle* h, int i) {
  return h && h->valid(i) ? h->host->config().agents[i].name.c_str() : nullptr;
}

int swarmnav_agent_pose(const swarmnav_handle* h, int i, double out[3]) {
  if (!h || !h->valid(i) || !out) return -1;
  const swarmnav::Pose2 p = h->host->TruePose(i);
  out[0] = p.position.x;
  out[1] = p.position.y;
  out[2] = p.heading;
  return 0;
}

int swarmnav_agent_velocity(const swarmnav_handle* h, int i, double out[2]) {
  if (!h || !h->valid(i) || !out) return -1;
  const swarmnav::Vec2 v = h->host->TrueVelocity(i);
  out[0] = v.x;
  out[1] = v.y;
  return 0;
}

int swarmnav_agent_goal(const swarmnav_handle* h, int i, double out[2]) {
  if (!h || !h->valid(i) || !out) return -1;
  const swarmnav::Vec2 g = h->host->config().agents[i].goal;
  out[0] = g.x;
  out[1] = g.y;
  return 0;
}

int swarmnav_collided(const swarmnav_handle* h, int i) { return h && h->valid(i) && h->collided[i] ? 1 : 0; }

const char* swarmnav_metrics_json(swarmnav_handle* h) {
  if (!h || !h->host) return "{}";
  nlohmann::json j;
  j["schema"] = "swarmnav.capi.metrics";
  j["schema_version"] = 1;
  j["time"] = h->host->time();
  j["control_steps"] = h->host->control_steps();
  int arrived = 0, collided = 0;
  nlohmann::json agents = nlohmann::json::array();
  for (int i = 0; i < h->host->brain().size(); ++i) {
    const swarmnav::Pose2 p = h->host->TruePose(i);
    const swarmnav::Vec2 v = h->host->TrueVelocity(i), g = h->host->config().agents[i].goal;
    const bool at_goal = h->host->brain().agent(i).at_goal();
    arrived += at_goal;
    collided += h->collided[i] != 0;
    agents.push_back({{"name", h->host->config().agents[i].name}, {"x", p.position.x}, {"y", p.position.y},
                      {"heading", p.heading}, {"vx", v.x}, {"vy", v.y}, {"goal", {g.x, g.y}},
                      {"at_goal", at_goal}, {"collided", h->collided[i] != 0}});
  }
  j["arrived"] = arrived;
  j["collided"] = collided;
  j["agents"] = std::move(agents);
  h->metrics = j.dump();
  return h->metrics.c_str();
}

void swarmnav_detach(swarmnav_handle* h) { delete h; }

}  // extern "C"
