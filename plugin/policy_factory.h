// The plugin's planner factory with the learned policy: MakePluginPlanner with the policy layer's
// checkpoint loader, so a learned planner (swarmnav, rl-rvo, rl-rvo-ours) loads the checkpoint the scene
// names (swarmnav/policy, or the host option policy=FILE; default: the planner's own, planners/registry.h)
// and every other one is made as MakeDefaultPlanner makes it. Built only with the policy layer (target
// swarmnav_plugin_policy); libswarmnav_mujoco.so and the CLI use it when it exists.
#pragma once

#include <memory>

#include "plugin/planner_factory.h"

namespace swarmnav {

// A relative checkpoint path is looked up by ResolveDataPath (core/data_path.h: the working directory,
// then $SWARMNAV_ROOT, then the source tree). The loader refuses a missing or mismatched checkpoint
// with an InputError naming the file.
std::unique_ptr<Planner> MakePolicyOrDefaultPlanner(const PluginConfig& config);

}  // namespace swarmnav
