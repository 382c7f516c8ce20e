// One car's onboard pipeline, MuJoCo-free, as one object with its stages in order:
//   Perceive: localisation → LiDAR perception → goal modifiers (StuckEscape, then KeepRight) → LocalView
//   (the planner or policy answers with a velocity command, batched over the cars by plugin/swarm_brain)
//   Act:      goal approach (GoalApproach) → Ackermann controller → safety filter (SafetyFilter) → command
// Each stage has its own params struct (OnboardConfig) and an explicit on/off (OnboardStages; the scene
// keys escape/enabled, keep_right/enabled, approach/enabled, safety/enabled), so a gap study can switch
// the hand-written layers off and measure what the planner alone does. Only the car uses what is here;
// src/control holds what both worlds share (the Ackermann controller).
#pragma once

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "control/ackermann_controller.h"
#include "onboard/goal_approach.h"
#include "onboard/keep_right.h"
#include "onboard/onboard_config.h"
#include "onboard/safety_filter.h"
#include "onboard/stuck_escape.h"
#include "perception/localization.h"
#include "perception/perception.h"
#include "planners/planner.h"

namespace swarmnav {

// What the car's sensors report at one instant (ground truth from the simulator; the agent adds the
// localisation noise/latency itself).
struct CarMeasurement {
  double time = 0.0;
  Pose2 pose;             // chassis centre and heading, world frame
  Vec2 velocity;          // chassis centre velocity, world frame [m/s]
  double yaw_rate = 0.0;  // [rad/s]
  LidarScan scan;         // the ring, angles in the car frame (LiDAR at the chassis centre)
  // With OnboardConfig::truth_neighbors: the true objects around the car (world frame), which the
  // planner, KeepRight and GoalApproach then get instead of the LiDAR perception's tracks (the safety
  // filter still checks the scan). A gap-study ablation: what perception costs.
  std::vector<Neighbor> truth;
};

class OnboardPipeline {
 public:
  // `index` decorrelates the agents' noise streams under one run seed. Throws InputError for bad params.
  OnboardPipeline(const OnboardConfig& config, int index);

  void Reset(uint64_t seed);

  // Localises, perceives and fills `view` (the LocalView every planner consumes). Latches "at goal"
  // once the estimated position comes within goal_radius of the goal.
  void Perceive(const CarMeasurement& m, LocalView& view);

  // Turns the planner's velocity command into the car's command (dt = the control period). A car at
  // its goal parks (zero command); near the goal, GoalApproach may substitute a manoeuvre command.
  // last_command() is what the controller got; SafetyFilter then checks the controller's command against
  // the latest scan (safety() tells what it did).
  AckermannCommand Act(Vec2 velocity_command, double dt);
  Vec2 last_command() const { return last_command_; }

  const std::string& name() const { return name_; }
  Vec2 goal() const { return goal_; }
  const OnboardStages& stages() const { return stages_; }
  const PoseEstimate& estimate() const { return estimate_; }
  const Perception& perception() const { return perception_; }
  bool at_goal() const { return at_goal_; }
  const SafetyFilter& safety() const { return safety_; }
  // What the planner, KeepRight and GoalApproach see: the perception's tracks, or the truth.
  const std::vector<Neighbor>& PlannerNeighbors() const { return truth_neighbors_ ? truth_ : perception_.neighbors(); }

 private:
  std::string name_;
  Vec2 goal_;
  OnboardStages stages_;
  int index_;
  double goal_radius_;
  SensingParams sensing_;
  double perturbation_;
  std::mt19937_64 rng_;
  Localizer localizer_;
  Perception perception_;
  AckermannController controller_;
  GoalApproach approach_;
  StuckEscape escape_;
  KeepRightParams keep_right_;
  SafetyFilter safety_;
  Vec2 sensor_offset_;
  double range_min_;  // shorter returns are the car's own body
  std::vector<RingReturn> ring_;     // the latest scan's rays, chassis frame
  std::vector<Vec2> scan_points_;    // its returns and bridges for the SafetyFilter (FilterPoints)
  std::vector<Vec2> moving_points_;  // those of them on a moving tracked object
  std::vector<Vec2> fixed_points_;   // the others (FilterPoints' `fixed`)
  std::vector<Vec2> previous_fixed_; // the previous scan's, for safety/previous_scan
  bool has_previous_ = false;
  double previous_time_ = 0.0;       // [s]
  AckermannCommand applied_;         // the command applied since
  std::vector<std::pair<Vec2, double>> movers_;  // moving tracks: chassis-frame centre, squared reach
  PoseEstimate estimate_;
  bool at_goal_ = false;
  bool self_velocity_command_ = false;
  bool truth_neighbors_ = false;
  std::vector<Neighbor> truth_;  // the last measurement's truth (truth_neighbors_)
  Vec2 last_command_;
};

}  // namespace swarmnav
