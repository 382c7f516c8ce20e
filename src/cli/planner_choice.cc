#include "cli/planner_choice.h"

#include <filesystem>
#include <sstream>

#include "dist/job.h"
#include "planners/factory.h"
#ifdef SWARMNAV_WITH_TORCH
#include "policy/policy_planner.h"
#endif

namespace swarmnav::cli {

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::unique_ptr<OutputLock> LockOutput(const std::string& path, const std::string& option, bool is_file) {
  if (path.empty() || !dist::IsRoot()) return nullptr;
  if (is_file && ResolveOutput(path, option).direct) return nullptr;
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::is_character_file(st) || std::filesystem::is_block_file(st) || std::filesystem::is_fifo(st))
    return nullptr;  // a device or pipe is written in place; nothing to lock beside it
  return std::make_unique<OutputLock>(path, option);
}

Config LoadCliConfig(const std::string& path) { return LoadConfig(ResolveDataPath(path)); }

PlannerFactory MakePlannerFactory(const std::string& method, const std::string& policy_path, const Config& config,
                                  const std::string& option) {
  if (IsLearnedMethod(method)) {
#ifdef SWARMNAV_WITH_TORCH
    const std::string path = ResolveDataPath(policy_path.empty() ? DefaultPolicyPath(method) : policy_path);
    LoadPolicyPlanner(path, config);  // fail early on a missing or mismatched checkpoint
    return [path, config] { return LoadPolicyPlanner(path, config); };
#else
    throw InputError(option + ": '" + method + "' needs the learned policy, but this build has no libtorch");
#endif
  }
  if (method != "orca" && method != "rvo" && method != "pca")
    throw InputError(option + ": unknown method '" + method + "' (expected orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours)");
  if (!policy_path.empty())
    throw InputError("--policy and " + option + " " + method +
                     " cannot be combined: a checkpoint is for the learned methods (swarmnav, rl-rvo, rl-rvo-ours)");
  MakeGeometricPlanner(method, config);
  return [method, config] { return MakeGeometricPlanner(method, config); };
}

}  // namespace swarmnav::cli
