// The run configuration a scene carries in its <custom> section (models/scenes/README.md): agents and
// their goals, rates, arena, obstacles and LiDAR, as the renderer and plots need them. Read once after
// loading the model; the plugin makes the full run configuration of them (plugin/plugin_config.h).
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/vec2.h"
#include "keys/scene_settings.h"
#include "world/entities.h"

namespace swarmnav {

// The scene's settings (keys/scene_settings.h: layout, map_size (0 when absent), rates, time limit (0
// when absent), goal radius, pedestrians, static obstacles, LiDAR, ...) and its cars with their goals.
struct SceneConfig : SceneSettings {
  std::vector<std::string> agents;  // swarmnav/agents: car prefixes
  std::vector<Vec2> goals;          // swarmnav/goal/<agent>, same order as agents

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
