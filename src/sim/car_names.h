// The MJCF names of one car's bodies, joints, actuators, sites and sensors. Every car in a scene has a
// prefix ("car0", "car1", ...); each name is "<prefix>_<part>" (models/cars/README.md lists them all).
// These names are a stable interface: the plugin and the controller look them up with mj_name2id.
#pragma once

#include <cstdio>
#include <string>

namespace swarmnav {

struct CarNames {
  std::string prefix;  // e.g. "car0"

  std::string Name(const char* part) const { return prefix + "_" + part; }
  // Bodies.
  std::string Chassis() const { return Name("chassis"); }    // free body; frame on the ground under the centre
  // Joints.
  std::string Root() const { return Name("root"); }          // freejoint of the chassis
  std::string SteerFL() const { return Name("steer_fl"); }   // knuckle hinge about z, + = left
  std::string SteerFR() const { return Name("steer_fr"); }
  std::string SpinRL() const { return Name("spin_rl"); }     // rear wheel hinge about y, + = forward
  std::string SpinRR() const { return Name("spin_rr"); }
  // Actuators.
  std::string ActSteerFL() const { return Name("act_steer_fl"); }  // position [rad]
  std::string ActSteerFR() const { return Name("act_steer_fr"); }
  std::string ActDriveRL() const { return Name("act_drive_rl"); }  // velocity [rad/s of the wheel]
  std::string ActDriveRR() const { return Name("act_drive_rr"); }
  // Sites and sensors.
  std::string Imu() const { return Name("imu"); }        // site; sensors _pos, _quat, _vel, _gyro use it
  std::string Lidar() const { return Name("lidar"); }    // site at the centre of the ring
  std::string Pos() const { return Name("pos"); }        // framepos of the imu site (world)
  std::string Quat() const { return Name("quat"); }      // framequat of the imu site (world)
  std::string Vel() const { return Name("vel"); }        // velocimeter (imu site frame)
  std::string Gyro() const { return Name("gyro"); }      // gyro (imu site frame)
  // Ray k (0-based, CCW from +x) of the ring: the site "<prefix>_lidar_07" (its z axis is the ray).
  std::string Ray(int k) const {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "_lidar_%02d", k);
    return prefix + buf;
  }
};

}  // namespace swarmnav
