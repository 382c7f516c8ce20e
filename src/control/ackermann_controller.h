// Turns a holonomic velocity command (what a planner or the policy outputs) into a feasible Ackermann
// command and the car's actuator targets. Value-type state, no globals (in the spirit of MuJoCo's pid.h).
#pragma once

#include "control/ackermann_geometry.h"
#include "control/ackermann_params.h"
#include "core/vec2.h"

namespace swarmnav {

// What the controller needs to know about the car.
struct AckermannState {
  double heading = 0.0;  // θ, world frame [rad]
};

struct AckermannCommand {
  double speed = 0.0;     // rear-axle centre speed, signed (< 0: reversing) [m/s]
  double steering = 0.0;  // bicycle-model steering angle δ [rad]
  double yaw_rate = 0.0;  // v·tan δ / L [rad/s]
  bool reversing = false;
  WheelTargets wheels;    // actuator targets
};

// The controller's own state between calls: the previous command (rate limits act on it).
struct AckermannControllerState {
  double speed = 0.0;
  double steering = 0.0;
  bool reversing = false;
  double reversed = 0.0;       // distance driven in the current reverse episode [m]
  bool turning_round = false;  // a reverse episode ended with the command behind; forward until |e| < π/2
};

// The command for rear-axle speed v and steering δ: yaw rate, reversing flag and wheel targets filled in.
AckermannCommand MakeAckermannCommand(const AckermannParams& params, double speed, double steering);

class AckermannController {
 public:
  // Validates `params` (InputError).
  static AckermannController Create(const AckermannParams& params);

  // Back to rest (or to a known speed/steering, e.g. a car that starts rolling).
  void Reset(double speed = 0.0, double steering = 0.0);
  // Another component (SafetyFilter) applied (speed, steering) instead of the last command: the rate
  // limits go on from it; the reverse-episode state (reversing, reversed, turning_round) is kept.
  void Applied(double speed, double steering);

  // One control step of length dt > 0 for the world-frame velocity command u = (vx, vy):
  //  1. heading error e = wrap(atan2 u − θ); reverse (σ = −1) when |e| ≥ reverse_angle and
  //     |u| ≤ reverse_max_command; keep reversing until |e| < π/2 or |u| > 1.5·reverse_max_command,
  //     or until reverse_max_distance has been reversed. An episode that ends with |e| ≥ π/2 turns the
  //     car round: forward, with no new reverse episode until |e| < π/2 (meanwhile the forward speed
  //     is |u|, not scaled by cos e).
  //     The travel direction's error is e_σ = e (forward) or wrap(e − π) (reverse).
  //  2. target speed v* = σ·min(|u|·max(cos e_σ, min_speed_fraction), v_max or v_reverse);
  //     0 when |u| < stop_speed.
  //  3. speed: v = v_prev + clamp(v* − v_prev, ±a_max·dt)   (acceleration limit).
  //  4. target yaw rate ω* = clamp(heading_gain·e_σ, ±ω_max); steering δ* = atan(L·ω*/v), clamped to
  //     ±max_steer (when stopping, δ* = δ_prev).
  //  5. δ = δ_prev + clamp(δ* − δ_prev, ±max_steer_rate·dt)   (steering rate limit).
  //  6. yaw-rate limit: if |v·tan δ/L| > ω_max (the rate-limited steering lags behind), |v| is reduced to
  //     ω_max·L/|tan δ| — the yaw-rate limit takes precedence over the deceleration limit.
  //  7. wheel and knuckle targets from WheelTargetsFor.
  AckermannCommand Compute(const AckermannState& car, Vec2 command, double dt);

  const AckermannControllerState& state() const { return state_; }
  // Puts back a state read from state() (a world restored from a training checkpoint).
  void Restore(const AckermannControllerState& state) { state_ = state; }
  const AckermannParams& params() const { return params_; }

 private:
  explicit AckermannController(const AckermannParams& params) : params_(params) {}
  AckermannParams params_;
  AckermannControllerState state_;
};

}  // namespace swarmnav
