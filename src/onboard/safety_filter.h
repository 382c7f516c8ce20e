// Collision-checked Ackermann commands from the raw LiDAR returns (ours; the paper's cars need none:
// its holonomic policy drives a car whose controller follows it closely in open space).
//
// The planners are holonomic and see the world as discs; the car is a 0.3 × 0.2 m box that cannot move
// sideways. A lateral command turns the car, and the car keeps moving along its heading while it turns:
// in the corridor scene it drove diagonally into a wall it had seen, and beside a pillar it swung into
// it. SafetyFilter checks each control step's command against the scan points themselves, with the
// car's rectangle and its steered front wheels, in the spirit of the dynamic window approach (Fox,
// Burgard, Thrun 1997):
//
//   a command (v, δ) is safe when applying it for one control period and then braking at a_max with the
//   steering held keeps every scan point outside the car grown by `margin` (the bicycle model about the
//   rear axle, sampled every `sample_time`). A point already closer than `margin` may come a little
//   closer on the way (InsideFloor: a lock swings the nose while the car backs away) but must end no
//   closer than it starts; each point on its own (with the nearest point alone as the reference, LiDAR
//   noise re-drawn every scan let a car creep along a wall into it).
//
//   1. the controller's command, if safe, is used unchanged (in open space the filter does nothing);
//   2. otherwise the safe command reachable within the acceleration and steering-rate limits that is
//      closest to it (|Δv|/v_max + |Δδ|/(2 δ_max): slowing on the same path first, then steering);
//   3. if none is safe, the car brakes at a_max (steering for the latest first contact; the wheels stay
//      where they are unless another steering delays it: issue #16's collisions on seeds 1-20) and, once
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

#include <cmath>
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
  // The steered front wheels stick out of the rectangle (a 0.04 m wheel on a 0.5 rad lock by 0.017 m):
  // each is a box of half-length car.wheel_radius and this half-width on its knuckle (x = rear axle + L,
  // y = ±W_f/2), turned by its Ackermann angle for the candidate's steering [m]; 0: not checked.
  double wheel_half_width = 0.015;
  // Ray-adjacent returns closer together than bridge_gap, the nearer within bridge_range of the LiDAR,
  // are joined by points every bridge_spacing (FilterPoints) [m]; bridge_gap 0: off.
  double bridge_gap = 0.15;
  double bridge_spacing = 0.01;
  double bridge_range = 0.6;
  // Also check the previous scan's returns on static objects, carried forward by the command applied
  // since (CarryForward) [-]: 1 on, 0 off.
  double previous_scan = 1.0;
};

// One LiDAR ray for FilterPoints: its return in the chassis frame; `valid` false for a miss or a return
// too close to be trusted; `moving` true on a tracked moving object.
struct RingReturn {
  Vec2 point;
  bool valid = false;
  bool moving = false;
};

// The point sets SafetyFilter::Filter checks, from a scan in ray order (the ring wraps): every valid
// return (`points`; those with `moving` also in `moving`), plus points every bridge_spacing (at most)
// between two ray-adjacent returns less than bridge_gap apart whose nearer lies within bridge_range of
// the LiDAR (on a moving object only when both are). A surface is sampled only where the rays hit it:
// a wall beside the car, hit at a grazing angle, had returns 3 cm apart next to the car's corner, so
// a corner touching the wall between two of them measured 1.5 cm of clearance. A gap narrower than
// bridge_gap (< the car's width) is closed: no car passes it anyway.
// `fixed` (optional) gets the points that are not on a moving object.
void FilterPoints(const std::vector<RingReturn>& ring, const SafetyFilterParams& params, std::vector<Vec2>& points,
                  std::vector<Vec2>& moving, std::vector<Vec2>* fixed = nullptr);

// Appends to `out` chassis-frame points of the previous scan as they lie from the car after it drove
// rear-axle speed v at yaw rate ω for dt (one bicycle-model step about the rear axle at x = rear_axle_x).
// SafetyFilter checks them beside the new scan (`previous_scan`): a return that the LiDAR noise pushed
// away from the car in one scan is unlikely to be pushed away in both.
void CarryForward(const std::vector<Vec2>& previous, double speed, double yaw_rate, double dt, double rear_axle_x,
                  std::vector<Vec2>& out);

// The lowest clearance a checked path may reach when the car starts inside the margin, at clearance
// `start` < margin: a lock swings the nose while the car backs away, so the path may dip 5 mm, but not
// below margin/2, and not at all once the car is that close. Without the floor a car creeping beside a
// wall dipped 5 mm per control step, each step measured anew (and LiDAR noise of σ = 1 cm re-drawn):
// it ratcheted into the wall (seeds 123 and 132 of real_corridor; plugin/README.md).
double InsideFloor(double start, double margin);

enum class SafetyAction { kPass, kAdjusted, kBraking, kRecovering };
// "pass", "adjusted", "braking", "recovering" (the trajectory CSV's safety column).
const char* SafetyActionName(SafetyAction action);

class SafetyFilter {
 public:
  // Validates `params` (InputError "<source>/<field> ..."): range, margin ≥ 0; half_length, half_width,
  // recovery_time > 0; sample_time in [0.001, 1] s; recovery_speed in (0, min(max_speed, max_reverse_speed)].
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
  const SafetyFilterParams& params() const { return params_; }
  double rear_axle_x() const { return rear_axle_x_; }

  // Whether (v, δ) applied for dt, then braking at a_max with δ held, keeps the clearance to `points`
  // (chassis frame) at or above the margin (see the top); sets `contact_time` to the time of the first
  // violation (infinity when none). The front wheels are at δ from the start (Filter measures the start
  // with them at the steering applied last).
  bool Safe(double v, double steering, const std::vector<Vec2>& points, double dt,
            double* contact_time = nullptr) const {
    return Safe(v, steering, points, {}, dt, contact_time);
  }
  bool Safe(double v, double steering, const std::vector<Vec2>& points, const std::vector<Vec2>& moving,
            double dt, double* contact_time = nullptr) const;

 private:
  SafetyFilter(const SafetyFilterParams& p, const AckermannParams& car, double rear_axle_x)
      : params_(p), car_(car), rear_axle_x_(rear_axle_x),
        wheel_reach_(std::hypot(car.wheel_radius, p.wheel_half_width)),
        reach_(std::max(std::hypot(p.half_length, p.half_width),
                        p.wheel_half_width > 0.0
                            ? std::hypot(rear_axle_x + car.wheelbase, 0.5 * car.front_track) + wheel_reach_
                            : 0.0)) {}
  // The front wheels' boxes for bicycle steering δ: centres and angles in the chassis frame.
  struct Footprint {
    Vec2 wheel[2];
    double angle[2] = {0.0, 0.0};
    double cos_back[2] = {1.0, 1.0}, sin_back[2] = {0.0, 0.0};  // cos, sin of −angle[k]
  };
  Footprint FootprintFor(double steering) const;
  // A chassis pose (centre, θ) with cos(−θ) and sin(−θ) computed once for all the returns it is
  // checked against (the same values Rotated(·, −θ) computes, so the results are unchanged).
  struct Pose {
    Vec2 centre;
    double cos_back = 1.0, sin_back = 0.0;
    Pose(Vec2 c, double theta) : centre(c), cos_back(std::cos(-theta)), sin_back(std::sin(-theta)) {}
  };
  // Smallest signed distance from `p` to the car (rectangle and front wheels) at `pose`, negative inside.
  double Clearance(Vec2 p, const Pose& pose, const Footprint& f) const;
  // Per return, the lowest clearance a checked path may reach on the way (`floor`) and at its end
  // (`end`: its start clearance for a return inside the margin, else −∞), from the car at the origin.
  struct Bounds {
    std::vector<double> floor, end;
  };
  Bounds BoundsFor(const std::vector<Vec2>& points, const Footprint& f) const;
  // Safe() with each return's bounds computed already (once per Filter step, for every candidate).
  bool SafeFrom(const Bounds& bounds, const Bounds& bounds_moving, double v, double steering,
                const std::vector<Vec2>& points, const std::vector<Vec2>& moving, double dt,
                double* contact_time) const;

  SafetyFilterParams params_;
  AckermannParams car_;
  double rear_axle_x_;  // the rear axle (the bicycle model's reference point) in the chassis frame [m]
  double wheel_reach_;  // a front wheel box's half-diagonal: no point further from its knuckle touches it [m]
  // The footprint (rectangle and front wheels, any steering) lies within this distance of the chassis
  // centre, so a return at distance d has a clearance of at least d − reach_ [m].
  double reach_;
  SafetyAction action_ = SafetyAction::kPass;
  double recovery_left_ = 0.0;  // [s]
  double recovery_speed_ = 0.0;  // signed
  double recovery_steering_ = 0.0;
};

}  // namespace swarmnav
