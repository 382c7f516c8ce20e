// Everything one scene run needs, read from the scene's MJCF <custom> keys (models/scenes/README.md and
// plugin/README.md) and the host's option string. MuJoCo-free: the host (mujoco_host.cc) gathers the
// keys into a CustomKeys table (sim/custom_section.h) and applies the options (ApplyOptions), this file
// interprets them: every scene-wide key is a member of SceneSettings (keys/scene_settings.h), read
// through the key table (its default the member's, its range the table's).
#pragma once

#include <string>
#include <vector>

#include "core/config.h"
#include "keys/key_reader.h"
#include "keys/scene_settings.h"
#include "onboard/onboard_config.h"

namespace swarmnav {

using AgentConfig = AgentKeys;  // a car's name prefix (names: models/cars/README.md) and goal

// The scene's settings (the members and defaults of SceneSettings, what every car's pipeline shares in
// OnboardSettings) and what the plugin makes of them: the cars and the planners' configuration.
//  - car.max_steer is the bicycle model's limit at which the inner knuckle reaches steer_limit;
//  - sensing.range and perception.range_max are the LiDAR's range;
//  - sensing/self_velocity defaults to the planner's own previous command for the learned planners
//    (the velocity they were trained with: the 2-D world's robot moves at its last command), to the
//    measured one for ORCA, RVO and PCA (plugin/README.md, "Which velocity the planner is told").
struct PluginConfig : SceneSettings {
  std::string source;
  std::vector<AgentConfig> agents;  // swarmnav/agents + swarmnav/goal/<agent>
  Config planner_config;            // Table I defaults, world.dt = 1/control_rate, the sensing limits

  // Car i's onboard pipeline configuration (its name and goal, and the shared settings).
  OnboardConfig Onboard(int i) const;
};

// Interprets `keys` through the key table (keys/scene_keys.h: every key's type, default and range;
// unknown keys, wrong types, sizes and ranges are refused, InputError naming keys.source and the key).
// Required: swarmnav/agents, swarmnav/goal/<agent>, swarmnav/car/{wheelbase, track, wheel_radius,
// steer_limit}. Cross-key rules (a goal inside the arena, approach/speed <= control/reverse_max_command,
// ...) are the parameter structs' own Create/Validate checks.
PluginConfig PluginConfigFromKeys(const CustomKeys& keys);

}  // namespace swarmnav
