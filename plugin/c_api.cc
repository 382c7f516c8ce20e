// libswarmnav_mujoco.so: registers the engine plugin when loaded; the C ABI of swarmnav_mujoco.h over it.
#include "plugin/swarmnav_mujoco.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugin/engine_plugin.h"
#include "plugin/mujoco_host.h"
#ifdef SWARMNAV_WITH_TORCH
#include "plugin/policy_factory.h"
#endif

namespace swarmnav {
namespace {
// The planners of the library's hosts: the learned policy too when built with it. (A function, not a
// std::function object: the load-time registration may run before the library's C++ statics exist.)
std::unique_ptr<Planner> LibraryPlanners(const PluginConfig& config) {
#ifdef SWARMNAV_WITH_TORCH
  return MakePolicyOrDefaultPlanner(config);
#else
  return MakeDefaultPlanner(config);
#endif
}
}  // namespace
}  // namespace swarmnav

// Loading the library registers the engine plugin (mj_loadPluginLibrary runs this).
mjPLUGIN_LIB_INIT(swarmnav) { swarmnav::RegisterEnginePlugin(swarmnav::LibraryPlanners); }

struct swarmnav_handle {
  const mjModel* m = nullptr;
  mjData* d = nullptr;
  std::string error;
  std::string metrics;  // swarmnav_metrics_json's buffer

  // The instance's host now (ConfigureEngineHost may have replaced it since the handle was made).
  const swarmnav::MujocoHost* host() const { return swarmnav::EnginePluginHost(m, d); }
  bool valid(int i) const { return host() && i >= 0 && i < host()->brain().size(); }
};

extern "C" {

swarmnav_handle* swarmnav_attach(const mjModel* m, mjData* d, const char* options, char* error, int error_size) {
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
    h->m = m;
    h->d = d;
    if (options && *options) {
      swarmnav::HostOptions opt;
      opt.source = "swarmnav_attach";
      opt.options = options;
      opt.planner_factory = swarmnav::LibraryPlanners;
      swarmnav::ConfigureEngineHost(m, d, opt);
    } else if (!h->host()) {
      return fail(std::string("swarmnav_attach: the model has no ") + swarmnav::kEnginePluginName +
                  " plugin instance (is libswarmnav_mujoco.so loaded before the scene, and does the scene declare it?)");
    }
    if (error && error_size > 0) error[0] = '\0';
    return h.release();
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

void swarmnav_reset(swarmnav_handle* h, unsigned long long seed) {
  if (!h || !h->host()) return;
  swarmnav::ResetEngineRun(h->m, h->d, seed);
}

const char* swarmnav_error(const swarmnav_handle* h) { return h ? h->error.c_str() : "null handle"; }

int swarmnav_agents(const swarmnav_handle* h) { return h && h->host() ? h->host()->brain().size() : 0; }

int swarmnav_at_goal(const swarmnav_handle* h, int i) {
  if (!h || !h->valid(i)) return 0;
  return h->host()->brain().agent(i).at_goal() ? 1 : 0;
}

const char* swarmnav_agent_name(const swarmnav_handle* h, int i) {
  return h && h->valid(i) ? h->host()->config().agents[i].name.c_str() : nullptr;
}

int swarmnav_agent_pose(const swarmnav_handle* h, int i, double out[3]) {
  if (!h || !h->valid(i) || !out) return -1;
  const swarmnav::Pose2 p = h->host()->TruePose(i);
  out[0] = p.position.x;
  out[1] = p.position.y;
  out[2] = p.heading;
  return 0;
}

int swarmnav_agent_velocity(const swarmnav_handle* h, int i, double out[2]) {
  if (!h || !h->valid(i) || !out) return -1;
  const swarmnav::Vec2 v = h->host()->TrueVelocity(i);
  out[0] = v.x;
  out[1] = v.y;
  return 0;
}

int swarmnav_agent_goal(const swarmnav_handle* h, int i, double out[2]) {
  if (!h || !h->valid(i) || !out) return -1;
  const swarmnav::Vec2 g = h->host()->config().agents[i].goal;
  out[0] = g.x;
  out[1] = g.y;
  return 0;
}

int swarmnav_collided(const swarmnav_handle* h, int i) { return h && h->valid(i) && h->host()->collided()[i] ? 1 : 0; }

const char* swarmnav_metrics_json(swarmnav_handle* h) {
  const swarmnav::MujocoHost* host = h ? h->host() : nullptr;  // looked up once
  if (!host) return "{}";
  nlohmann::json j;
  j["schema"] = "swarmnav.capi.metrics";
  j["schema_version"] = 1;
  j["time"] = host->time();
  j["control_steps"] = host->control_steps();
  int arrived = 0, collided = 0;
  nlohmann::json agents = nlohmann::json::array();
  for (int i = 0; i < host->brain().size(); ++i) {
    const swarmnav::Pose2 p = host->TruePose(i);
    const swarmnav::Vec2 v = host->TrueVelocity(i), g = host->config().agents[i].goal;
    const bool at_goal = host->brain().agent(i).at_goal();
    arrived += at_goal;
    collided += host->collided()[i] != 0;
    agents.push_back({{"name", host->config().agents[i].name}, {"x", p.position.x}, {"y", p.position.y},
                      {"heading", p.heading}, {"vx", v.x}, {"vy", v.y}, {"goal", {g.x, g.y}},
                      {"at_goal", at_goal}, {"collided", host->collided()[i] != 0}});
  }
  j["arrived"] = arrived;
  j["collided"] = collided;
  j["agents"] = std::move(agents);
  h->metrics = j.dump();
  return h->metrics.c_str();
}

void swarmnav_detach(swarmnav_handle* h) { delete h; }

}  // extern "C"
