// Making planners by name, through the registry (planners/registry.h).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "planners/planner.h"
#include "planners/registry.h"

namespace swarmnav {

// `method` is a registered learned planner (false for an unknown name).
bool IsLearnedMethod(const std::string& method);

// A registered planner that is not learned, with its defaults from `config` (no scene keys). InputError
// for any other name, listing the ones it can make.
std::unique_ptr<Planner> MakeGeometricPlanner(const std::string& method, const Config& config);

// The 2-D world's factory of `method` (eval, the tables, bench). Checks the name, and that `policy` goes
// with a learned planner only; a learned planner loads `policy`, else its default checkpoint (both
// through ResolveDataPath, core/data_path.h), with `loader`: without one (a build without the policy
// layer) it is refused. One planner is made here, so a bad name, config or checkpoint surfaces before any
// trial runs. `option` names the command-line option in messages ("--method", "--methods").
std::function<std::unique_ptr<Planner>()> MakeWorldPlannerFactory(const std::string& method, const std::string& policy,
                                                                  const Config& config, const std::string& option,
                                                                  const CheckpointLoader& loader);

}  // namespace swarmnav
