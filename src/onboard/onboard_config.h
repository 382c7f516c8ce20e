// The configuration of one car's onboard pipeline (onboard/onboard_pipeline.h): each stage's params
// struct and the on/off switches of the hand-written stages. Value types only.
#pragma once

#include <string>

#include "control/ackermann_params.h"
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

// Everything one car's pipeline needs (plugin/plugin_config.h builds it from the scene's keys).
struct OnboardConfig {
  std::string name;          // car prefix, e.g. "car0"
  Vec2 goal;                 // [m]
  double goal_radius = 0.2;  // arrival latch [m]
  LocalizationParams localization;
  PerceptionParams perception;   // sensor_offset: the LiDAR in the chassis frame
  StuckEscapeParams escape;
  KeepRightParams keep_right;
  SensingParams sensing;         // the planner's view
  double pref_perturbation = 0.0;      // [m/s], seeded offset of v_pref per control step
  bool self_velocity_command = false;  // the planner is told its previous command, not the measured velocity
  GoalApproachParams approach;
  AckermannParams car;
  double rear_axle_x = 0.0;      // [m], chassis frame
  SafetyFilterParams safety;
  OnboardStages stages;
  // swarmnav/perception/source = truth: the planner side gets CarMeasurement::truth instead of the
  // LiDAR perception's tracks.
  bool truth_neighbors = false;
};

}  // namespace swarmnav
