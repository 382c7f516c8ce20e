// Creates a planner by method name: "orca", "rvo", "pca" (and "swarmnav"/"rl-rvo" via the policy layer).
#pragma once

#include <memory>
#include <string>

#include "planners/planner.h"

namespace swarmnav {

// Whether `method` names a learned policy ("swarmnav", "rl-rvo"), which the policy layer loads from a
// checkpoint, rather than one of MakeGeometricPlanner's.
inline bool IsLearnedMethod(const std::string& method) { return method == "swarmnav" || method == "rl-rvo"; }

// Throws InputError for an unknown method name. dt is the control period.
std::unique_ptr<Planner> MakeGeometricPlanner(const std::string& method, const Config& config);

}  // namespace swarmnav
