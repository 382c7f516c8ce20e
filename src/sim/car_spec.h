// The Ackermann car's dimensions, masses and limits, read from its URDF (models/cars/ackermann_car.urdf).
// The URDF is the source of truth; car_mjcf.h turns a CarSpec into MJCF.
#pragma once

#include <array>
#include <string>

#include "keys/scene_settings.h"

namespace swarmnav {

// A rigid link's inertial: mass [kg], centre of mass in the link frame [m], principal moments [kg m^2]
// (the URDF's off-diagonal terms must be zero).
struct LinkInertial {
  double mass = 0.0;
  std::array<double, 3> com{};
  std::array<double, 3> inertia{};
};

inline constexpr double kPaperVMax = 0.6;      // the paper's real cars (Sec. V-C) [m/s]
inline constexpr double kPaperOmegaMax = 1.1;  // [rad/s]

struct CarSpec {
  std::string source;  // URDF path, for messages
  // Chassis shell box in base_link (origin on the ground under the geometric centre; x forward, z up).
  std::array<double, 3> shell_size{};    // full extents [m]
  std::array<double, 3> shell_center{};  // [m]
  LinkInertial chassis, knuckle, wheel;
  double wheelbase = 0.0;      // front axle x - rear axle x [m]
  double track = 0.0;          // left wheel y - right wheel y [m]
  double axle_x_front = 0.0;   // [m]
  double axle_x_rear = 0.0;    // [m]
  double axle_height = 0.0;    // wheel centre z [m]
  double wheel_radius = 0.0;   // [m]
  double wheel_width = 0.0;    // [m]
  double steer_limit = 0.0;    // |delta| <= steer_limit [rad] (symmetric joint limit)
  double steer_rate = 0.0;     // [rad/s] (URDF limit velocity of the steering joints)
  double steer_torque = 0.0;   // servo torque limit [N m] (URDF limit effort)
  double wheel_speed_limit = 0.0;  // rear wheel speed limit [rad/s]
  double drive_torque = 0.0;       // rear wheel motor torque limit [N m]
  double lidar_height = 0.0;   // scan plane above the ground [m]
  double imu_height = 0.0;     // [m]
  // Vehicle limits: the paper's real cars' (Sec. V-C), lowered by CarSpecFromUrdf to what this car can
  // do (v_max <= wheel speed limit x wheel radius, omega_max <= v_max / MinTurnRadius).
  double v_max = kPaperVMax;          // [m/s]
  double omega_max = kPaperOmegaMax;  // [rad/s]
  double a_max = 0.5;                 // [m/s^2]
  // LiDAR ring (a horizontal slice of the Mid-360): rays evenly spaced over 360 deg from +x, CCW. The
  // ray count and range default to the scene keys' (swarmnav/lidar/*, keys/scene_settings.h).
  int lidar_rays = SettingsProbe().lidar_rays;
  double lidar_range = SettingsProbe().lidar_range;  // r_max [m]; a farther hit reads as -1 (see sim/lidar.h)
  double lidar_noise = 0.02;   // Gaussian range noise std [m]: the Livox Mid-360's 1-2 cm (models/scenes/README.md); 0 = off
};

// The car's outline about the base_link origin (the chassis centre the onboard layers use): the
// rectangle that holds the chassis shell and the wheels, and the tyres' half-width.
struct CarOutline {
  double half_length = 0.0;       // [m]
  double half_width = 0.0;        // [m]
  double wheel_half_width = 0.0;  // [m]
};
CarOutline OutlineOf(const CarSpec& spec);

// The avoidance radius (sensing/radius) of a car of that outline: R_c plus the growth of its
// circumscribed radius beyond the shipped car's (never below R_c) [m].
double AvoidanceRadius(const CarOutline& outline);

// The tightest turn of the rear-axle centre: L / tan(steer_limit) + track / 2 (the inner knuckle at its
// limit; the front track equals the rear's, see CarSpecFromUrdf) [m].
double MinTurnRadius(const CarSpec& spec);

// Parses `path` with urdfdom. Expects the links base_link, steer_{fl,fr}_link, wheel_{fl,fr,rl,rr}_link,
// lidar_link, imu_link and the joints steer_fl, steer_fr (revolute about z), wheel_fl, wheel_fr
// (continuous, children of the knuckles), wheel_rl, wheel_rr (continuous, children of base_link),
// lidar_joint, imu_joint (fixed). Throws InputError naming the file and the link/joint/field that is
// missing or inconsistent (asymmetric wheels, non-box chassis, non-cylinder wheels, ...).
CarSpec CarSpecFromUrdf(const std::string& path);

// Range checks on the LiDAR and limit fields (the ranges of the scene keys they become, each message
// naming the `swarmnav scene` option that sets it; v_max > 0, ...); throws InputError.
void ValidateCarSpec(const CarSpec& spec);

}  // namespace swarmnav
