#include "plugin/policy_factory.h"

#include "core/data_path.h"
#include "planners/factory.h"
#include "policy/policy_planner.h"

namespace swarmnav {

std::unique_ptr<Planner> MakePolicyOrDefaultPlanner(const PluginConfig& config) {
  if (!IsLearnedMethod(config.planner)) return MakeDefaultPlanner(config);
  const std::string& path = config.policy.empty() ? DefaultPolicyPath(config.planner) : config.policy;
  return LoadPolicyPlanner(ResolveDataPath(path), config.planner_config);
}

}  // namespace swarmnav
