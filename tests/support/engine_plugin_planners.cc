// Test programs above the plugin layer load the shipped scenes, which declare SwarmNav's engine plugin:
// this registers it, with the learned policy's planners where the build has them (as the CLI and
// libswarmnav_mujoco.so do).
#include "plugin/engine_plugin.h"
#ifdef SWARMNAV_WITH_TORCH
#include "plugin/policy_factory.h"
#endif

namespace {

const bool kRegistered = [] {
#ifdef SWARMNAV_WITH_TORCH
  swarmnav::RegisterEnginePlugin(swarmnav::MakePolicyOrDefaultPlanner);
#else
  swarmnav::RegisterEnginePlugin();
#endif
  return true;
}();

}  // namespace
