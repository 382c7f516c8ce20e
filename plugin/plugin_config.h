// Everything one scene run needs, read from the scene's MJCF <custom> keys (models/scenes/README.md and
// plugin/README.md) and the host's option string. MuJoCo-free: the host (mujoco_host.cc) gathers the
// keys into a CustomKeys table (sim/custom_keys.h) and applies the options (ApplyOptions), this file
// interprets them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/ackermann_params.h"
#include "onboard/goal_approach.h"
#include "onboard/safety_filter.h"
#include "core/config.h"
#include "core/vec2.h"
#include "keys/custom_keys.h"
#include "onboard/onboard_config.h"
#include "perception/localization.h"
#include "perception/perception_params.h"
#include "planners/planner.h"
#include "onboard/keep_right.h"
#include "onboard/stuck_escape.h"

namespace swarmnav {

struct AgentConfig {
  std::string name;  // car prefix, e.g. "car0" (names: models/cars/README.md)
  Vec2 goal;
};

struct PluginConfig {
  std::string source;
  std::vector<AgentConfig> agents;       // swarmnav/agents + swarmnav/goal/<agent>
  std::vector<std::string> pedestrians;  // swarmnav/pedestrians (driven by the host)
  double control_rate = 10.0;            // swarmnav/control_rate [Hz]: perception, planner, controller
  double goal_radius = 0.2;              // swarmnav/goal_radius [m]
  double time_limit = 0.0;               // swarmnav/time_limit [s] (0: none)
  std::string planner = "orca";          // swarmnav/planner, or option planner=
  std::string policy;                    // swarmnav/policy, or option policy= (for a learned planner)
  uint64_t seed = 0;                     // swarmnav/run_seed, or option seed= (noise, pedestrian walks)
  // Start-pose jitter: each Reset(seed) puts every car at its start pose moved by N(0, σ) in x and y
  // and turned by N(0, σ_heading), each clipped to 3 σ (0: the scene's pose exactly).
  double start_position_sigma = 0.0;     // swarmnav/start/position_sigma [m], in [0, 0.2]
  double start_heading_sigma = 0.0;      // swarmnav/start/heading_sigma [rad], in [0, 0.3]
  int lidar_rays = 72;                   // swarmnav/lidar/rays
  double lidar_range = 4.0;              // swarmnav/lidar/range (r_max)
  double lidar_noise = 0.0;              // swarmnav/lidar/noise [m]
  double rear_axle_x = 0.0;              // swarmnav/car/rear_axle_x: rear axle in the chassis frame [m]
  AckermannParams car;                   // swarmnav/car/* and swarmnav/control/*
  GoalApproachParams approach;           // swarmnav/approach/* (onboard/goal_approach.h; radius 0 = off)
  StuckEscapeParams escape;              // swarmnav/escape/* (onboard/stuck_escape.h; stuck_time 0 = off)
  KeepRightParams keep_right;            // swarmnav/keep_right/* (onboard/keep_right.h; angle 0 = off)
  SafetyFilterParams safety;             // swarmnav/safety/* (onboard/safety_filter.h; range 0 = off)
  PerceptionParams perception;           // swarmnav/perception/*
  LocalizationParams localization;       // swarmnav/localization/*
  // swarmnav/sensing/*: what the planner is given. range = the LiDAR's r_max, radius = Table I's R_c,
  // max_speed = the car's v_max, max_neighbors = 10 (RVO2's usual value): the view holds the 10 nearest
  // perceived objects. A learned policy still reads only Table I's m = 5 of them (its observation
  // builder selects them), but ORCA needs more: in the corridor scene the 4 wall discs and the car
  // behind fill 5 slots and hide the oncoming car.
  SensingParams sensing;
  // swarmnav/sensing/pref_perturbation [m/s]: each control step the preferred velocity gets a seeded
  // random offset, uniform in a disc of this radius (RVO2's examples do the same): it breaks the exact
  // symmetry of scenes like the 4-car circle, in which every ORCA car otherwise stops in the centre.
  double pref_perturbation = 0.05;
  // swarmnav/sensing/self_velocity (text): the velocity the planner is told the car has. "measured"
  // (the localiser's estimate) or "command" (the planner's own previous command, as in the 2-D world,
  // where a robot's velocity is its last command; eq. (6) then accumulates Δv even while the car's
  // steering catches up). Default: "command" for the learned planners (swarmnav, rl-rvo, rl-rvo-ours), "measured"
  // for the others.
  bool self_velocity_command = false;
  Config planner_config;                 // Table I defaults, world.dt = 1/control_rate
  // swarmnav/orca/time_horizon, swarmnav/orca/time_horizon_obstacle [s]: ORCA's τ for robots and for
  // obstacles; ≤ 0 (the default) keeps OrcaParams::FromConfig's values.
  double orca_time_horizon = 0.0;
  double orca_time_horizon_obstacle = 0.0;
  // swarmnav/{escape,keep_right,approach,safety}/enabled: the hand-written stages around the planner.
  OnboardStages stages;
  // swarmnav/perception/source = truth: the planner side gets the true objects around each car (other
  // cars, pedestrians, static obstacles within the LiDAR range) instead of the LiDAR perception's.
  bool truth_neighbors = false;

  // Car i's onboard pipeline configuration (its goal, every stage's params and the switches).
  OnboardConfig Onboard(int i) const;
};

// Interprets `keys` through the key table (keys/scene_keys.h: every key's type, default and range;
// unknown keys, wrong types, sizes and ranges are refused, InputError naming keys.source and the key).
// Required: swarmnav/agents, swarmnav/goal/<agent>, swarmnav/car/{wheelbase, track, wheel_radius,
// steer_limit}. Cross-key rules (a goal inside the arena, approach/speed <= control/reverse_max_command,
// ...) are the parameter structs' own Create/Validate checks.
PluginConfig PluginConfigFromKeys(const CustomKeys& keys);

}  // namespace swarmnav
