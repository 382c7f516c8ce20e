#include "control/ackermann_controller.h"

#include <algorithm>
#include <cmath>

#include "core/config.h"

namespace swarmnav {

namespace {
// A reversing car keeps reversing for commands up to this × reverse_max_command.
constexpr double kReverseExitFactor = 1.5;
}  // namespace

AckermannCommand MakeAckermannCommand(const AckermannParams& params, double speed, double steering) {
  AckermannCommand out;
  out.speed = speed;
  out.steering = steering;
  out.yaw_rate = YawRate(params.wheelbase, speed, steering);
  out.reversing = speed < 0.0;
  out.wheels = WheelTargetsFor(params, speed, steering);
  return out;
}

AckermannController AckermannController::Create(const AckermannParams& params) {
  ValidateAckermannParams(params);
  return AckermannController(params);
}

void AckermannController::Reset(double speed, double steering) {
  state_ = {speed, std::clamp(steering, -params_.max_steer, params_.max_steer), speed < 0.0, 0.0, false};
}

void AckermannController::Applied(double speed, double steering) {
  state_.speed = speed;
  state_.steering = std::clamp(steering, -params_.max_steer, params_.max_steer);
}

AckermannCommand AckermannController::Compute(const AckermannState& car, Vec2 command, double dt) {
  if (!(dt > 0.0)) throw InputError("AckermannController::Compute: dt must be > 0");
  const AckermannParams& p = params_;
  const double demand = Norm(command);
  const bool stopping = demand < p.stop_speed;

  // 1. Heading error and the reversing rule (with hysteresis).
  const double e = stopping ? 0.0 : WrapAngle(Angle(command) - car.heading);
  bool reversing = state_.reversing;
  bool turning_round = state_.turning_round && std::abs(e) >= 0.5 * M_PI;
  if (stopping) {
    reversing = state_.speed < 0.0;
  } else if (reversing) {
    // Both thresholds have hysteresis: a command that hovers around reverse_max_command or reverse_angle
    // would otherwise flip the car between forward and reverse, undoing each half of a three-point turn.
    reversing = std::abs(e) >= 0.5 * M_PI && demand <= kReverseExitFactor * p.reverse_max_command;
    if (reversing && p.reverse_max_distance > 0.0 && state_.reversed >= p.reverse_max_distance) reversing = false;
    // A reverse episode that ends while the command still points behind (capped, or the command grew
    // too fast to reverse) turns the car round: a command hovering around the speed threshold flipped
    // the car between forward and reverse every few tenths of a second, and it went nowhere.
    if (!reversing && std::abs(e) >= 0.5 * M_PI) turning_round = true;
  } else {
    reversing = !turning_round && std::abs(e) >= p.reverse_angle && demand <= p.reverse_max_command;
  }
  const double sigma = reversing ? -1.0 : 1.0;
  const double e_travel = reversing ? WrapAngle(e - M_PI) : e;

  // 2. Target speed.
  double v_target = 0.0;
  if (!stopping) {
    const double limit = reversing ? p.max_reverse_speed : p.max_speed;
    // Turning round (after a reverse episode) goes at the commanded speed: at min_speed_fraction a U-turn
    // on full lock took 15 s.
    const double fraction = turning_round ? 1.0 : std::max(std::cos(e_travel), p.min_speed_fraction);
    v_target = sigma * std::min(demand * fraction, limit);
  }

  // 3. Acceleration limit.
  const double dv = p.max_accel * dt;
  double v = state_.speed + std::clamp(v_target - state_.speed, -dv, dv);
  v = std::clamp(v, -p.max_reverse_speed, p.max_speed);

  // 4. Steering that gives the target yaw rate at this speed.
  double steer_target = state_.steering;
  if (!stopping) {
    const double omega_target = std::clamp(p.heading_gain * e_travel, -p.max_yaw_rate, p.max_yaw_rate);
    if (std::abs(v) > 1e-9)
      steer_target = std::atan(p.wheelbase * omega_target / v);
    else  // not rolling yet: pre-steer to the side the turn needs
      steer_target = omega_target == 0.0 ? 0.0 : std::copysign(p.max_steer, sigma * omega_target);
    steer_target = std::clamp(steer_target, -p.max_steer, p.max_steer);
  }

  // 5. Steering rate limit.
  const double ds = p.max_steer_rate * dt;
  double steer = state_.steering + std::clamp(steer_target - state_.steering, -ds, ds);
  steer = std::clamp(steer, -p.max_steer, p.max_steer);

  // 6. Yaw-rate limit: slow down where the lagging steering would turn too fast.
  const double tan_steer = std::abs(std::tan(steer));
  if (tan_steer > 0.0 && std::abs(v) * tan_steer / p.wheelbase > p.max_yaw_rate)
    v = std::copysign(p.max_yaw_rate * p.wheelbase / tan_steer, v);

  state_ = {v, steer, reversing, reversing ? state_.reversed + std::abs(v) * dt : 0.0, turning_round};
  AckermannCommand out = MakeAckermannCommand(p, v, steer);
  out.reversing = reversing;
  return out;
}

}  // namespace swarmnav
