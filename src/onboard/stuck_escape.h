// Escape from a local minimum (ours; the paper's real-world runs do not need one, our reconstructed
// scenes do). A reactive planner, learned or not, can settle where its goal pull and its obstacle
// aversion balance: in front of a gap between two pillars narrower than its virtual discs allow, or nose
// to nose with an oncoming car in a corridor. StuckEscape watches the distance to the goal; when it has
// not shrunk by `progress` for `stuck_time`, it hands the planner a substitute goal for `escape_time`:
// the point `distance` ahead along the goal direction turned by `angle`, to the right first, then to the
// left the next time, and so on. Not within `min_goal_distance` of the goal (GoalApproach's zone).
// Given the static obstacles the robot sees, a side whose way to the substitute goal is blocked within
// `min_free` (an obstacle point within `clearance` of the line) is skipped for the other one; with both
// blocked (inside a corridor: both sides are walls) there is no escape and the window starts afresh.
// Value-type state, no globals; one instance per robot.
#pragma once

#include <span>
#include <string>

#include "core/vec2.h"

namespace swarmnav {

struct StuckEscapeParams {
  double stuck_time = 4.0;         // no progress for this long means stuck [s]; 0 turns escapes off
  double progress = 0.15;          // what counts as progress towards the goal [m]
  double escape_time = 3.0;        // how long a substitute goal is kept [s]
  double angle = 1.2;              // its direction off the goal direction [rad]
  double distance = 1.5;           // its distance from where the car was stuck [m]
  double min_goal_distance = 1.0;  // no escapes this close to the goal [m]
  double clearance = 0.15;         // an obstacle point this close to the way out blocks it [m]
  double min_free = 0.6;           // a way out blocked nearer than this is not taken [m]; 0: sides not checked
};

// How far the robot at `from` can go in the unit direction `direction` before a point of `obstacles`
// comes within `clearance` of its path (centre line); `limit` when none does.
double FreeLength(Vec2 from, Vec2 direction, std::span<const Vec2> obstacles, double clearance, double limit);

class StuckEscape {
 public:
  // Validates `params` (InputError "<source>/<field> ...").
  static StuckEscape Create(const StuckEscapeParams& params, const std::string& source = "escape");

  void Reset();

  // The goal the planner should use at `time`, for a robot at `position` whose goal is `goal`;
  // `obstacles`: the static obstacle points it sees now, in its own frame (origin at `position`, x along
  // `heading`), looked at only when it is stuck.
  Vec2 Goal(double time, Vec2 position, Vec2 goal, std::span<const Vec2> obstacles = {}, double heading = 0.0);

  bool escaping() const { return escaping_; }
  int escapes() const { return escapes_; }  // started since Reset
  int refused() const { return refused_; }  // stuck with both sides blocked, since Reset

 private:
  explicit StuckEscape(const StuckEscapeParams& p) : params_(p) {}
  StuckEscapeParams params_;
  bool started_ = false;
  double window_start_ = 0.0;  // when the best distance was last improved
  double best_distance_ = 0.0;
  bool escaping_ = false;
  double escape_end_ = 0.0;
  Vec2 escape_goal_;
  int escapes_ = 0;
  int refused_ = 0;
};

}  // namespace swarmnav
