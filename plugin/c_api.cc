// The C ABI of libswarmnav_mujoco.so over MujocoHost.
#include "plugin/swarmnav_mujoco.h"

#include <cstring>
#include <exception>
#include <string>

#include "plugin/mujoco_host.h"
#ifdef SWARMNAV_WITH_TORCH
#include "plugin/policy_factory.h"
#endif

struct swarmnav_handle {
  std::unique_ptr<swarmnav::MujocoHost> host;
  std::string error;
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
    return 0;
  } catch (const std::exception& e) {
    h->error = e.what();
    return -1;
  }
}

void swarmnav_reset(swarmnav_handle* h, unsigned long long seed) {
  if (h) h->host->Reset(seed);
}

const char* swarmnav_error(const swarmnav_handle* h) { return h ? h->error.c_str() : "null handle"; }

int swarmnav_agents(const swarmnav_handle* h) { return h ? h->host->brain().size() : 0; }

int swarmnav_at_goal(const swarmnav_handle* h, int i) {
  if (!h || i < 0 || i >= h->host->brain().size()) return 0;
  return h->host->brain().agent(i).at_goal() ? 1 : 0;
}

void swarmnav_detach(swarmnav_handle* h) { delete h; }

}  // extern "C"
