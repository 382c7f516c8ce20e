// The MuJoCo plugin's brain as the CLI builds it: the learned policy for "swarmnav" / "rl-rvo" / "rl-rvo-ours"
// (checkpoint from --policy or the scene's swarmnav/policy, default models/policies/<method>.pt),
// otherwise the geometric planners.
#pragma once

#include <memory>

#include "plugin/planner_factory.h"

namespace swarmnav::cli {

std::unique_ptr<Planner> MakePluginBrain(const PluginConfig& config);

}  // namespace swarmnav::cli
