// MJCF for the Ackermann car, generated from a CarSpec (the URDF's numbers). A scene writes the pieces
// into its own sections: the default classes once, then per car its body tree (in <worldbody>), contact
// excludes, actuators and sensors, all named "<prefix>_<part>" (sim/car_names.h); each car is written
// inline, so a scene file stands alone.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "sim/car_spec.h"

namespace swarmnav {

// Simulation settings shared by every generated model: a 4 ms step and MuJoCo's sparse Jacobian (chosen
// by measurement, issue #17: with the sphere tyres below 3.4x faster than 2 ms, dense and cylinder
// tyres on the 4-car scene, while speed, turning radius and stopping distance stay within the tolerances
// of tests/sim/car_dynamics_test.cc "StaysWithinToleranceOfThe2msCylinderModel").
inline constexpr double kSimTimestep = 0.004;  // [s]
// <option ...> with the settings above.
void WriteOption(std::ostream& os);

// Gains of the car's actuators and joint properties (not URDF fields; chosen so that the wheel speed
// servo settles within ~0.03 s on the ground and the steering servo within ~0.05 s, stable at 2 and 4 ms).
struct CarGains {
  double steer_kp = 10.0;        // [N m / rad]
  double steer_damping = 0.2;    // [N m s / rad]
  double steer_armature = 0.001; // [kg m^2]
  double drive_kv = 0.05;        // [N m s / rad]
  double spin_damping = 0.0001;  // [N m s / rad]
  double spin_armature = 0.0001; // [kg m^2]
  double wheel_friction = 1.0;   // sliding friction coefficient of the tyres
  double shell_friction = 0.5;
};

// <default class="swarmnav_car"> ... </default>, to be placed inside the model's <default>.
void WriteCarDefaults(std::ostream& os, const CarSpec& spec, const CarGains& gains = {});
// The chassis body (with freejoint) and its subtree, standing on the ground at (x, y) with heading yaw.
void WriteCarBody(std::ostream& os, const CarSpec& spec, const std::string& prefix, double x, double y,
                  double yaw);
// <exclude> elements (chassis vs the front wheels, which are not its children), inside <contact>.
void WriteCarExcludes(std::ostream& os, const std::string& prefix);
// Actuators, inside <actuator>.
void WriteCarActuators(std::ostream& os, const CarSpec& spec, const std::string& prefix,
                       const CarGains& gains = {});
// Sensors, inside <sensor>.
void WriteCarSensors(std::ostream& os, const CarSpec& spec, const std::string& prefix);
// The car-wide <custom> keys, inside <custom>: its geometry and limits (swarmnav/car/*), its LiDAR
// (swarmnav/lidar/*), and its outline as the onboard layers' sizes: safety/half_length, half_width and
// wheel_half_width and approach/half_length from OutlineOf, sensing/radius from AvoidanceRadius (all
// in sim/car_spec.h). Keys named in `set_elsewhere` (a spec's own `keys:`) are left to the caller.
void WriteCarCustom(std::ostream& os, const CarSpec& spec, const std::vector<std::string>& set_elsewhere = {});

// <asset> with the floor material, and the floor plane + light (inside <worldbody>) for a square
// arena of side `size` [m].
void WriteArenaAssets(std::ostream& os);
void WriteFloor(std::ostream& os, double size);

// A complete, standalone model: one car "car0" at the origin on a 10 x 10 m floor (what
// `swarmnav urdf2mjcf` writes to models/cars/ackermann_car.xml). `source_name` goes in the header comment.
std::string CarModelXml(const CarSpec& spec, const std::string& source_name);

// <size nconmax njmax> sized for `cars` cars and `pedestrians` pedestrians (see car_mjcf.cc).
void WriteSize(std::ostream& os, int cars, int pedestrians);

}  // namespace swarmnav
