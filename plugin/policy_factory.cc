#include "plugin/policy_factory.h"

#include <cstdlib>
#include <filesystem>

#include "policy/policy_planner.h"

namespace swarmnav {

std::string ResolvePolicyPath(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute() || fs::exists(path)) return path;
  const char* roots[] = {std::getenv("SWARMNAV_ROOT"), SWARMNAV_SOURCE_DIR};
  for (const char* root : roots) {
    if (root == nullptr || *root == '\0') continue;
    const fs::path candidate = fs::path(root) / path;
    if (fs::exists(candidate)) return candidate.string();
  }
  return path;
}

std::unique_ptr<Planner> MakePolicyOrDefaultPlanner(const PluginConfig& config) {
  if (config.planner != "swarmnav" && config.planner != "rl-rvo") return MakeDefaultPlanner(config);
  const std::string fallback = config.planner == "rl-rvo" ? "models/policies/rl_rvo.pt" : "models/policies/swarmnav.pt";
  return LoadPolicyPlanner(ResolvePolicyPath(config.policy.empty() ? fallback : config.policy), config.planner_config);
}

}  // namespace swarmnav
