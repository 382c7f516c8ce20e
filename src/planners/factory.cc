#include "planners/factory.h"

#include "core/data_path.h"

namespace swarmnav {

bool IsLearnedMethod(const std::string& method) {
  const PlannerInfo* p = FindPlanner(method);
  return p && p->learned;
}

std::unique_ptr<Planner> MakeGeometricPlanner(const std::string& method, const Config& config) {
  const PlannerInfo* p = FindPlanner(method);
  if (!p || p->learned)
    throw InputError("--method: unknown method '" + method + "' (expected " + JoinNames(PlannerNames(false)) + ")");
  PlannerArgs args;
  args.config = config;
  return p->make(args);
}

std::function<std::unique_ptr<Planner>()> MakeWorldPlannerFactory(const std::string& method, const std::string& policy,
                                                                  const Config& config, const std::string& option,
                                                                  const CheckpointLoader& loader) {
  const PlannerInfo& p = RequirePlanner(method, option, "method");
  PlannerArgs args;
  args.config = config;
  if (p.learned) {
    if (!loader) throw InputError(option + ": '" + method + "' needs the learned policy, but this build has no libtorch");
    args.checkpoint = ResolveDataPath(policy.empty() ? p.default_checkpoint : policy);
    args.load_checkpoint = loader;
  } else if (!policy.empty()) {
    RefusePolicyUnlessLearned(method, option, "methods");
  }
  p.make(args);  // fail early on a bad config or a missing or mismatched checkpoint
  return [make = p.make, args] { return make(args); };
}

}  // namespace swarmnav
