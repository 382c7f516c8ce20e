// Ackermann steering geometry: the bicycle model's (speed, steering) → per-wheel actuator targets.
#pragma once

#include "control/ackermann_params.h"
#include "core/vec2.h"

namespace swarmnav {

// Actuator targets of one car.
struct WheelTargets {
  double left_steer = 0.0;     // left front knuckle angle [rad], counter-clockwise positive
  double right_steer = 0.0;    // right front knuckle angle [rad]
  double left_wheel = 0.0;     // rear-left wheel angular speed [rad/s], positive rolls forward
  double right_wheel = 0.0;    // rear-right wheel angular speed [rad/s]
};

// Steering angle of the bicycle model for a turn of signed radius R (> 0: left) about a centre on the
// rear-axle line: δ = atan(L / R).
double SteeringForRadius(double wheelbase, double radius);

// Yaw rate of the bicycle model: ω = v·tan δ / L.
double YawRate(double wheelbase, double speed, double steering);

// One step of the kinematic bicycle at constant speed v and yaw rate ω: the reference point moves v·dt
// along the heading at the step's midpoint, θ + ω·dt/2; the heading turns by ω·dt (not wrapped).
inline void AdvanceBicycle(Vec2& position, double& heading, double speed, double yaw_rate, double dt) {
  const double mid = heading + 0.5 * yaw_rate * dt;
  position += FromPolar(speed, mid) * dt;
  heading += yaw_rate * dt;
}

// True Ackermann geometry for rear-axle speed v and bicycle steering δ (turn radius R = L / tan δ):
//   knuckles  tan δ_left = L / (R − W_f/2),  tan δ_right = L / (R + W_f/2)   (left is inner in a left turn)
//   wheels    ω_left = v (1 − W/(2R)) / r_w,  ω_right = v (1 + W/(2R)) / r_w  (the differential:
//             each rear wheel rolls on its own circle about the turn centre, so v·(R ∓ W/2)/R).
// Written with tan δ = L/R so δ = 0 (R = ∞) needs no special case.
WheelTargets WheelTargetsFor(const AckermannParams& params, double speed, double steering);

}  // namespace swarmnav
