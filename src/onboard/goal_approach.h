// Final approach of an Ackermann car to its goal (ours; the paper does not say how its cars do it).
//
// A holonomic planner (the policy, ORCA, ...) near its goal simply points at it. A car cannot follow that
// when the goal lies inside one of its two minimum turning circles: driving forward at full lock it
// circles the goal for ever (what the MuJoCo rollouts showed: cars creeping beside their goals). Nor
// should it make a 2 m forward U-turn for a goal 0.4 m behind it. GoalApproach spots these cases from
// the car's pose and the goal alone and substitutes a slow manoeuvre command, expressed as a holonomic
// command that AckermannController turns into the intended motion:
//
//   goal inside the turning circle on side s (s = +1 left, -1 right), in front of the rear axle:
//       back out: reverse with lock -s (the nose swings towards the goal, which moves ahead);
//   goal inside that circle, behind the rear axle:
//       pull out: drive forward with lock -s (the tail swings towards the goal);
//   goal outside both circles, within `radius`, bearing beyond `behind_angle`:
//       reverse straight at the goal;
//   goal outside both circles, within `drive_radius`, ahead of that:
//       drive at the goal (`drive_speed`): near its goal the policy still keeps its distance from cars
//       parked at theirs, and a car that backs off beside its goal goes back to circling it.
//
// "Inside" means the chassis centre, at full lock, passes further than 0.75 goal radii from the goal;
// the manoeuvre ends once it would pass within 0.25 goal radii (hysteresis). A manoeuvre is skipped
// while a perceived object's surface comes within `clearance` of the line the car's centre sweeps: the
// segment to the goal (reverse or drive straight), or `sweep` along the car's axis lengthened by the
// car's half-length (back out / pull out); the planner's command is used then. Value-type state, no globals (like AckermannController).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/ackermann_params.h"
#include "core/observation.h"
#include "core/vec2.h"

namespace swarmnav {

struct GoalApproachParams {
  double radius = 1.0;           // manoeuvres only this close to the goal [m]; 0 turns them off
  double speed = 0.2;            // |u| of the substituted command [m/s] (≤ the controller's reverse_max_command)
  double behind_angle = 2.2;     // reverse straight at a goal whose bearing exceeds this [rad]
  double drive_radius = 0.6;     // drive forward at a reachable goal this close [m]; 0: leave it to the planner
  double drive_speed = 0.3;      // |u| of that command [m/s]
  double clearance = 0.0;        // free distance from the swept centre line [m] (SafetyFilter keeps the body clear)
  double sweep = 0.3;            // length of a back-out / pull-out checked for clearance [m]
  double half_length = 0.15;     // the car's half-length, added to the swept segment [m]
};

enum class ApproachManoeuvre { kNone, kBackOut, kPullOut, kReverseToGoal, kDriveToGoal };

class GoalApproach {
 public:
  // Validates `params` against the car (InputError "<source>/<field> ..."): speed in
  // (0, car.reverse_max_command], behind_angle in [car.reverse_angle, π], radius, clearance, sweep and
  // half_length ≥ 0, drive_radius in [0, radius], drive_speed > 0.
  // `rear_axle_x` places the rear axle in the chassis frame (the turning circles are centred beside it).
  static GoalApproach Create(const GoalApproachParams& params, const AckermannParams& car, double rear_axle_x,
                             const std::string& source = "goal approach");

  void Reset() { manoeuvre_ = ApproachManoeuvre::kNone; }

  // The command to use instead of the planner's this step, or nullopt to keep the planner's.
  // `position`/`heading`: the chassis centre's estimated pose; `goal_radius`: the arrival radius;
  // `around`: what the car perceives (world frame; only position and radius are used).
  std::optional<Vec2> Compute(Vec2 position, double heading, Vec2 goal, double goal_radius,
                              const std::vector<Neighbor>& around);

  ApproachManoeuvre manoeuvre() const { return manoeuvre_; }
  double turn_radius() const { return turn_radius_; }  // of the rear-axle centre, L / tan(max_steer) [m]

 private:
  GoalApproach(const GoalApproachParams& p, double turn_radius, double rear_axle_x)
      : params_(p), turn_radius_(turn_radius), rear_axle_x_(rear_axle_x) {}
  ApproachManoeuvre Choose(Vec2 goal_local, double goal_radius) const;

  GoalApproachParams params_;
  double turn_radius_;
  double rear_axle_x_;
  ApproachManoeuvre manoeuvre_ = ApproachManoeuvre::kNone;
};

}  // namespace swarmnav
