#include "cli/planner_choice.h"

#include <filesystem>
#include <sstream>

#include "dist/job.h"
#include "planners/factory.h"
#include "planners/registry.h"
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
#ifdef SWARMNAV_WITH_TORCH
  const CheckpointLoader loader = LoadPolicyPlanner;
#else
  const CheckpointLoader loader;  // no policy layer: the learned planners are refused
#endif
  return MakeWorldPlannerFactory(method, policy_path, config, option, loader);
}

std::string MethodListHelp() { return "comma-separated, each one of " + PlannerChoices(","); }

}  // namespace swarmnav::cli
