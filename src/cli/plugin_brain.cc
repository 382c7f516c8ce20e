#include "cli/plugin_brain.h"

#include "planners/factory.h"

#ifdef SWARMNAV_WITH_TORCH
#include "plugin/policy_factory.h"
#endif

namespace swarmnav::cli {

std::unique_ptr<Planner> MakePluginBrain(const PluginConfig& pc) {
#ifdef SWARMNAV_WITH_TORCH
  return MakePolicyOrDefaultPlanner(pc);
#else
  if (IsLearnedMethod(pc.planner))
    throw InputError(pc.source + ": planner '" + pc.planner + "' needs the learned policy; this build has no libtorch");
  return MakeDefaultPlanner(pc);
#endif
}

}  // namespace swarmnav::cli
