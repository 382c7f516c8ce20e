#include "plugin/policy_factory.h"

#include "policy/policy_planner.h"

namespace swarmnav {

std::unique_ptr<Planner> MakePolicyOrDefaultPlanner(const PluginConfig& config) {
  return MakePluginPlanner(config, LoadPolicyPlanner);
}

}  // namespace swarmnav
