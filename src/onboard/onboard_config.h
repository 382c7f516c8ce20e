// The configuration of one car's onboard pipeline (onboard/onboard_pipeline.h): each stage's params
// struct and the on/off switches of the hand-written stages. Value types only.
#pragma once

#include <string>

#include "control/ackermann_params.h"
#include "core/config.h"
#include "core/vec2.h"
#include "onboard/goal_approach.h"
#include "onboard/keep_right.h"
#include "onboard/safety_filter.h"
#include "onboard/stuck_escape.h"
#include "perception/localization.h"
#include "perception/perception_params.h"
#include "planners/planner.h"

namespace swarmnav {

// The hand-written stages around the planner, each on by default. A stage that is off passes its input
// through unchanged (no substitute goal, no turn to the right, no manoeuvre, no filtering).
struct OnboardStages {
  bool stuck_escape = true;   // swarmnav/escape/enabled
  bool keep_right = true;     // swarmnav/keep_right/enabled
  bool goal_approach = true;  // swarmnav/approach/enabled
  bool safety_filter = true;  // swarmnav/safety/enabled
};

// Everything one car's pipeline needs but its name and goal: the same for every car of a scene. The
// scene's keys set each member (keys/scene_settings.h binds them; a key's default is the member's).
struct OnboardSettings {
  double goal_radius = TableI{}.R_goal;  // arrival latch [m]
  LocalizationParams localization;
  PerceptionParams perception;   // sensor_offset: the LiDAR in the chassis frame
  StuckEscapeParams escape;
  KeepRightParams keep_right;
  // The planner's view: the 10 nearest perceived objects (RVO2's usual value). A learned policy still
  // reads only Table I's m = 5 of them (its observation builder selects them), but ORCA needs more: in
  // the corridor scene the 4 wall discs and the car behind fill 5 slots and hide the oncoming car. The
  // range, radius and speed limit are the LiDAR's r_max, Table I's R_c and the car's v_max unless the
  // scene says otherwise (plugin/plugin_config.cc).
  SensingParams sensing{10};
  // Each control step the preferred velocity gets a seeded random offset, uniform in a disc of this
  // radius [m/s] (RVO2's examples do the same): it breaks the exact symmetry of scenes like the 4-car
  // circle, in which every ORCA car otherwise stops in the centre.
  double pref_perturbation = 0.05;
  // The velocity the planner is told the car has: its own previous command (as in the 2-D world, where
  // a robot's velocity is its last command; eq. (6) then accumulates Δv even while the car's steering
  // catches up), or the localiser's estimate (false).
  bool self_velocity_command = false;
  GoalApproachParams approach;
  AckermannParams car;
  double rear_axle_x = 0.0;      // [m], chassis frame
  SafetyFilterParams safety;
  OnboardStages stages;
  // swarmnav/perception/source = truth: the planner side gets CarMeasurement::truth instead of the
  // LiDAR perception's tracks.
  bool truth_neighbors = false;
};

// One car's pipeline configuration (plugin/plugin_config.h builds it from the scene's keys).
struct OnboardConfig : OnboardSettings {
  std::string name;  // car prefix, e.g. "car0"
  Vec2 goal;         // [m]
};

}  // namespace swarmnav
