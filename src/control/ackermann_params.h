// Geometry and limits of an Ackermann car (the paper's real cars: v ≤ 0.6 m/s, ω ≤ 1.1 rad/s,
// a ≤ 0.5 m/s²) and the gains of the controller that drives it.
#pragma once

#include <string>

namespace swarmnav {

struct AckermannParams {
  // --- geometry ---
  double wheelbase = 0.20;     // L: rear axle to front axle [m]
  double track = 0.16;         // W: distance between the rear wheels' contact points [m]
  double front_track = 0.16;   // W_f: distance between the two steering knuckle pivots [m]
  double wheel_radius = 0.035; // rear (driven) wheel radius [m]

  // --- limits ---
  double max_speed = 0.6;          // forward speed limit of the rear-axle centre [m/s]
  double max_reverse_speed = 0.3;  // reverse speed limit [m/s]
  double max_yaw_rate = 1.1;       // |ω| limit [rad/s]
  double max_accel = 0.5;          // |dv/dt| limit [m/s²]
  double max_steer = 0.5;          // |δ| limit of the virtual centre wheel (bicycle model) [rad]
  double max_steer_rate = 3.0;     // |dδ/dt| limit [rad/s]

  // --- behaviour ---
  double heading_gain = 2.0;        // ω_des = heading_gain · heading error [1/s]
  double min_speed_fraction = 0.3;  // forward speed is |u|·max(cos e, this): the car keeps rolling
                                    // (an Ackermann car cannot turn on the spot) [-], in [0, 1]
  double reverse_angle = 2.0;       // reverse when the command points more than this behind [rad]
  double reverse_max_command = 0.3; // … and the commanded speed |u| is at most this [m/s]
  // A reverse episode ends after this distance: the car then drives forward (turning round) and does
  // not reverse again until the command is less than π/2 off its heading [m]; 0: no limit. Without it a
  // car whose goal lay behind it backed the whole way there at max_reverse_speed (measured: 3.6 m round
  // the MuJoCo corridor, 15 s).
  double reverse_max_distance = 0.5;
  double stop_speed = 0.02;         // commands slower than this mean "stop" [m/s]

  // Geometry from a car description, default limits and gains; validated (InputError).
  static AckermannParams FromValues(double wheelbase, double track, double front_track, double wheel_radius,
                                    double max_steer);
};

// Throws InputError naming `source` and the field: non-positive geometry or limits, max_steer ≥ π/2, a
// minimum turn radius L/tan(max_steer) not beyond the inner knuckle (≤ W_f/2), reverse_angle outside
// (π/2, π], min_speed_fraction outside [0, 1].
void ValidateAckermannParams(const AckermannParams& params, const std::string& source = "AckermannParams");

}  // namespace swarmnav
