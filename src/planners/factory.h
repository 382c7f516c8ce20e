// Creates a planner by method name: "orca", "rvo", "pca" (and "swarmnav"/"rl-rvo" via the policy layer).
#pragma once

#include <memory>
#include <string>

#include "planners/planner.h"

namespace swarmnav {

// Whether `method` names a learned policy ("swarmnav", "rl-rvo"), which the policy layer loads from a
// checkpoint, rather than one of MakeGeometricPlanner's.
inline bool IsLearnedMethod(const std::string& method) { return method == "swarmnav" || method == "rl-rvo"; }

// Default checkpoint of a learned method (relative to the data root, core/data_path.h):
// models/policies/rl_rvo.pt for "rl-rvo", else models/policies/swarmnav.pt.
inline std::string DefaultPolicyPath(const std::string& method) {
  return method == "rl-rvo" ? "models/policies/rl_rvo.pt" : "models/policies/swarmnav.pt";
}

// Throws InputError for an unknown method name. dt is the control period.
std::unique_ptr<Planner> MakeGeometricPlanner(const std::string& method, const Config& config);

}  // namespace swarmnav
