// How the plugin gets its "brain": a factory injected by the host application. Every planner comes from
// the planner registry (planners/registry.h); the default factory makes the geometric ones, and a host
// with the policy layer passes one that also loads the learned policy's checkpoint (policy_factory.h).
#pragma once

#include <functional>
#include <memory>

#include "planners/planner.h"
#include "planners/registry.h"
#include "plugin/plugin_config.h"

namespace swarmnav {

using PluginPlannerFactory = std::function<std::unique_ptr<Planner>(const PluginConfig&)>;

// The registered planner config.planner, made from config.planner_config and the scene's values of the
// planner's own keys (PlannerInfo::keys, e.g. swarmnav/orca/* for orca). A learned planner is loaded by
// `loader` from config.policy, else its default checkpoint (ResolveDataPath, core/data_path.h). InputError
// naming the scene for an unregistered name, or a learned one when `loader` is empty.
std::unique_ptr<Planner> MakePluginPlanner(const PluginConfig& config, const CheckpointLoader& loader);

// MakePluginPlanner without a checkpoint loader: the planners that are not learned (orca, rvo, pca).
std::unique_ptr<Planner> MakeDefaultPlanner(const PluginConfig& config);

}  // namespace swarmnav
