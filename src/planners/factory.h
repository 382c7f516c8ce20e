// Creates a planner by method name: "orca", "rvo", "pca" (and "swarmnav", "rl-rvo", "rl-rvo-ours" via the
// policy layer).
#pragma once

#include <memory>
#include <string>

#include "planners/planner.h"

namespace swarmnav {

// The learned methods, which the policy layer loads from a checkpoint rather than MakeGeometricPlanner:
// SwarmNav, RL-RVO as its authors published it (their trained policy, converted by swarmnav
// import-rl-rvo), and RL-RVO as we retrained it with their recipe (models/configs/rl_rvo.yaml).
inline bool IsLearnedMethod(const std::string& method) {
  return method == "swarmnav" || method == "rl-rvo" || method == "rl-rvo-ours";
}

// Default checkpoint of a learned method (relative to the data root, core/data_path.h):
// models/policies/rl_rvo_authors.pt for "rl-rvo", models/policies/rl_rvo.pt for "rl-rvo-ours", else
// models/policies/swarmnav.pt.
inline std::string DefaultPolicyPath(const std::string& method) {
  if (method == "rl-rvo") return "models/policies/rl_rvo_authors.pt";
  if (method == "rl-rvo-ours") return "models/policies/rl_rvo.pt";
  return "models/policies/swarmnav.pt";
}

// Throws InputError for an unknown method name. dt is the control period.
std::unique_ptr<Planner> MakeGeometricPlanner(const std::string& method, const Config& config);

}  // namespace swarmnav
