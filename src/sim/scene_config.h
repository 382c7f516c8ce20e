// The run configuration a scene carries in its <custom> section (models/scenes/README.md): agents and
// their goals, rates, arena, obstacles and LiDAR, as the renderer and plots need them. Read once after
// loading the model; the plugin reads the full run configuration (plugin/plugin_config.h).
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/vec2.h"
#include "world/entities.h"

namespace swarmnav {

struct SceneConfig {
  std::string layout;                // swarmnav/layout ("" when absent)
  double map_size = 0.0;             // swarmnav/map_size [m] (0 when absent)
  double control_rate = 10.0;        // swarmnav/control_rate [Hz]
  double time_limit = 0.0;           // swarmnav/time_limit [s] (0 when absent)
  double goal_radius = 0.2;          // swarmnav/goal_radius [m]
  std::vector<std::string> agents;   // swarmnav/agents: car prefixes
  std::vector<Vec2> goals;           // swarmnav/goal/<agent>, same order as agents
  std::vector<std::string> pedestrians;       // swarmnav/pedestrians
  std::vector<std::string> static_obstacles;  // swarmnav/static_obstacles: geom names
  int lidar_rays = 72;               // swarmnav/lidar/rays
  double lidar_range = 4.0;          // swarmnav/lidar/range [m]

  // Reads a SwarmNav scene's keys (through the key table: defaults, ranges, unknown keys refused).
  // Required: swarmnav/agents and each agent's goal; every agent's chassis body must exist. Throws
  // InputError naming `source` and the key.
  static SceneConfig FromModel(const mjModel* m, const std::string& source);
};

// The scene's static obstacles (swarmnav/static_obstacles) as the 2-D world's shapes, at their poses in
// the model's initial state: boxes (axis-aligned half extents) and discs (any other geom, its radius).
// Throws InputError naming `source` for a name without a geom.
std::vector<StaticObstacle> StaticObstaclesOfScene(const mjModel* m, const std::vector<std::string>& names,
                                                   const std::string& source);

// The largest radius (geom_size[0]) of a body's geoms: a pedestrian's capsule radius.
double BodyRadius(const mjModel* m, int body);

}  // namespace swarmnav
