// Collision-checked Ackermann commands from the raw LiDAR returns (ours; the paper's cars need none:
// its holonomic policy drives a car whose controller follows it closely in open space).
//
// The planners are holonomic and see the world as discs; the car is a 0.3 × 0.2 m box that cannot move
// sideways. A lateral command turns the car, and the car keeps moving along its heading while it turns:
// in the corridor scene it drove diagonally into a wall it had seen, and beside a pillar it swung into
// it. SafetyFilter checks each control step's command against the scan points themselves, with the
// car's rectangle, in the spirit of the dynamic window approach (Fox, Burgard, Thrun 1997):
//
//   a command (v, δ) is safe when applying it for one control period and then braking at a_max with the
//   steering held keeps every scan point outside the car's rectangle grown by `margin` (the bicycle
//   model about the rear axle, sampled every `sample_time`). A car already closer than `margin` may let
//   the path dip 5 mm below its current clearance (a lock swings the nose while it backs away) but must
//   end no closer than it starts (creeping on a millimetre per step would end in contact).
//
//   1. the controller's command, if safe, is used unchanged (in open space the filter does nothing);
//   2. otherwise the safe command reachable within the acceleration and steering-rate limits that is
//      closest to it (|Δv|/v_max + |Δδ|/(2 δ_max): slowing on the same path first, then steering);
//   3. if none is safe, the car brakes at a_max (steering for the latest first contact) and, once
//      stopped, backs off for `recovery_time` in the other direction with the lock that turns its
//      heading towards the command's (the first half of a three-point turn), while that is safe.
//
// Returns on moving objects (`moving`, a subset of the points: the caller tags the returns near a tracked
// mover) are also checked as if the object closed in on the car: relative displacement `mover_factor` ×
// the car's own (1: where the scan sees them now; 2: another car mirroring our motion; the default 1.5,
// an oncoming mover at half our speed, was chosen on seeds 101-140 of the real-world scenes, see
// plugin/README.md). Two cars meeting head-on each kept only their own stopping distance, and their two
// braking paths added up to a touch. Value-type state, no globals (like AckermannController).
#pragma once

#include <string>
#include <vector>

#include "control/ackermann_controller.h"
#include "control/ackermann_params.h"
#include "core/vec2.h"

namespace swarmnav {

struct SafetyFilterParams {
  double range = 1.5;          // scan points further than this from the chassis centre are ignored [m]; 0 = off
  double margin = 0.02;        // clearance kept around the car's rectangle [m]
  double half_length = 0.15;   // the car's rectangle about the chassis centre [m]
  double half_width = 0.10;
  double sample_time = 0.05;   // collision-check step along a predicted path [s]
  double recovery_time = 1.0;  // how long a blocked, stopped car backs off [s]
  double recovery_speed = 0.2; // |v| while backing off [m/s]
  double mover_factor = 1.5;   // relative displacement of moving returns, × the car's own [-], >= 1
};

enum class SafetyAction { kPass, kAdjusted, kBraking, kRecovering };
// "pass", "adjusted", "braking", "recovering" (the trajectory CSV's safety column).
const char* SafetyActionName(SafetyAction action);

class SafetyFilter {
 public:
  // Validates `params` (InputError "<source>/<field> ..."): range, margin ≥ 0; half_length, half_width,
  // sample_time, recovery_time > 0; recovery_speed in (0, min(max_speed, max_reverse_speed)].
  // `rear_axle_x` places the rear axle (the bicycle model's reference point) in the chassis frame.
  static SafetyFilter Create(const SafetyFilterParams& params, const AckermannParams& car, double rear_axle_x,
                             const std::string& source = "safety filter");

  void Reset();

  // One control step of length dt. `previous`: the command applied last step (speed, steering);
  // `nominal`: the controller's command for this step; `command_heading_error`: wrap(atan2 u − θ) of the
  // planner's velocity command (which way the car wants to go); `points`: scan returns in the chassis
  // frame (x forward, y left) [m], `moving`: those of them on moving objects. Returns the command to apply
  // (wheel targets filled in).
  AckermannCommand Filter(const AckermannControllerState& previous, const AckermannCommand& nominal,
                          double command_heading_error, const std::vector<Vec2>& points,
                          const std::vector<Vec2>& moving, double dt);
  AckermannCommand Filter(const AckermannControllerState& previous, const AckermannCommand& nominal,
                          double command_heading_error, const std::vector<Vec2>& points, double dt) {
    return Filter(previous, nominal, command_heading_error, points, {}, dt);
  }

  SafetyAction action() const { return action_; }

  // Whether (v, δ) applied for dt, then braking at a_max with δ held, keeps the clearance to `points`
  // (chassis frame) at or above the margin (see the top); sets `contact_time` to the time of the first
  // violation (infinity when none).
  bool Safe(double v, double steering, const std::vector<Vec2>& points, double dt,
            double* contact_time = nullptr) const {
    return Safe(v, steering, points, {}, dt, contact_time);
  }
  bool Safe(double v, double steering, const std::vector<Vec2>& points, const std::vector<Vec2>& moving,
            double dt, double* contact_time = nullptr) const;

 private:
  SafetyFilter(const SafetyFilterParams& p, const AckermannParams& car, double rear_axle_x)
      : params_(p), car_(car), rear_axle_x_(rear_axle_x) {}
  // Smallest signed distance from `p` to the car's rectangle at chassis pose (centre, θ), negative inside.
  double Clearance(Vec2 p, Vec2 centre, double theta) const;
  // The closest any point is to the rectangle at that pose.
  double Closest(const std::vector<Vec2>& points, Vec2 centre, double theta) const;
  // Safe() for a car whose clearance now is `start` (Closest at the origin).
  bool SafeFrom(double start, double v, double steering, const std::vector<Vec2>& points,
                const std::vector<Vec2>& moving, double dt, double* contact_time) const;

  SafetyFilterParams params_;
  AckermannParams car_;
  double rear_axle_x_;  // the rear axle (the bicycle model's reference point) in the chassis frame [m]
  SafetyAction action_ = SafetyAction::kPass;
  double recovery_left_ = 0.0;  // [s]
  double recovery_speed_ = 0.0;  // signed
  double recovery_steering_ = 0.0;
};

}  // namespace swarmnav
