// What a trajectory plot needs from a SwarmNav MuJoCo scene: the map size, each car's goal and the
// static obstacles (the rollout's trajectory CSV holds the cars' and pedestrians' poses only).
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "plot/trajectory_plot.h"

namespace swarmnav::render {

// Reads the scene's <custom> keys (swarmnav/map_size, swarmnav/agents, swarmnav/goal/<agent>,
// swarmnav/goal_radius, swarmnav/static_obstacles) and the obstacle geoms at the initial state:
// boxes become axis-aligned boxes (their x, y half sizes), other geoms discs of radius size[0]. Robot
// paths named like an agent get its goal; map_size is set when `data` has none. Throws InputError
// (naming `source`) for a scene whose keys are malformed; a model without swarmnav/agents adds nothing.
void AddSceneToPlot(const mjModel* m, const std::string& source, plot::TrajectoryData* data);

}  // namespace swarmnav::render
