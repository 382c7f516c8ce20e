// The plugin's planner factory with the learned policy: "swarmnav", "rl-rvo" and "rl-rvo-ours" load the checkpoint the
// scene names (swarmnav/policy, or the host option policy=FILE; default models/policies/<method>.pt),
// every other name goes to MakeDefaultPlanner. Built only with libtorch (target swarmnav_plugin_policy);
// libswarmnav_mujoco.so and the CLI use it when it exists.
#pragma once

#include <memory>

#include "plugin/planner_factory.h"

namespace swarmnav {

// A relative checkpoint path is looked up by ResolveDataPath (core/data_path.h: the working directory,
// then $SWARMNAV_ROOT, then the source tree). The loader refuses a missing or mismatched checkpoint
// with an InputError naming the file.
std::unique_ptr<Planner> MakePolicyOrDefaultPlanner(const PluginConfig& config);

}  // namespace swarmnav
