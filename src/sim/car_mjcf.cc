#include "sim/car_mjcf.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "sim/car_names.h"
#include "sim/mjcf_text.h"

namespace swarmnav {
namespace {

std::string Inertial(const LinkInertial& in) {
  return "<inertial pos=\"" + Nums({in.com[0], in.com[1], in.com[2]}) + "\" mass=\"" + Num(in.mass) +
         "\" diaginertia=\"" + Nums({in.inertia[0], in.inertia[1], in.inertia[2]}) + "\"/>";
}

void WriteWheel(std::ostream& os, const CarSpec& s, const std::string& name, const std::string& joint,
                const std::string& pos, const std::string& indent) {
  os << indent << "<body name=\"" << name << "\"" << pos << ">\n"
     << indent << "  <joint name=\"" << joint << "\" class=\"swarmnav_car_spin\"/>\n"
     << indent << "  " << Inertial(s.wheel) << "\n"
     << indent << "  <geom name=\"" << name << "\" class=\"swarmnav_car_wheel\" size=\""
     << Nums({s.wheel_radius, s.wheel_width / 2}) << "\" zaxis=\"0 1 0\"/>\n"
     << indent << "  <geom name=\"" << name << "_contact\" class=\"swarmnav_car_tyre\" size=\"" << Num(s.wheel_radius)
     << "\"/>\n"
     << indent << "</body>\n";
}

}  // namespace

void WriteOption(std::ostream& os) {
  os << "  <option timestep=\"" << Num(kSimTimestep) << "\" jacobian=\"sparse\"/>\n";
}

void WriteCarDefaults(std::ostream& os, const CarSpec& s, const CarGains& g) {
  // contype 1 / conaffinity 3: cars collide with the floor, each other, obstacles (1) and pedestrians (2).
  // The tyres touch the floor as spheres of the wheel radius (contype 4, which only the floor's
  // conaffinity 5 accepts): one contact per wheel, where a cylinder on a plane makes two that scrub in
  // turns (the turning radius was 4% above the kinematic one, now 0.5%); the wheel cylinders (contype /
  // conaffinity 2) still touch other cars, obstacles and pedestrians, not the floor. Group 3 and alpha 0:
  // hidden, and skipped by MuJoCo's rays (mj_ray ignores geoms of alpha 0), so the LiDAR rays, whose
  // plane lies above them anyway, do not test them (-10 to -20 % ray time with 30 cars).
  os << "    <default class=\"swarmnav_car\">\n"
     << "      <geom contype=\"1\" conaffinity=\"3\" condim=\"3\" friction=\"" << Num(g.shell_friction)
     << " 0.005 0.0001\"/>\n"
     << "      <default class=\"swarmnav_car_shell\">\n"
     << "        <geom type=\"box\" rgba=\"0.2 0.45 0.85 1\"/>\n"
     << "      </default>\n"
     << "      <default class=\"swarmnav_car_marker\">\n"
     << "        <geom type=\"box\" contype=\"0\" conaffinity=\"0\" rgba=\"0.95 0.95 0.95 1\"/>\n"
     << "      </default>\n"
     << "      <default class=\"swarmnav_car_wheel\">\n"
     << "        <geom type=\"cylinder\" contype=\"2\" conaffinity=\"2\" friction=\"" << Num(g.wheel_friction)
     << " 0.005 0.0001\" rgba=\"0.1 0.1 0.1 1\"/>\n"
     << "      </default>\n"
     << "      <default class=\"swarmnav_car_tyre\">\n"
     << "        <geom type=\"sphere\" contype=\"4\" conaffinity=\"0\" group=\"3\" rgba=\"0 0 0 0\" friction=\""
     << Num(g.wheel_friction)
     << " 0.005 0.0001\"/>\n"
     << "      </default>\n"
     << "      <default class=\"swarmnav_car_steer\">\n"
     << "        <joint type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\""
     << Nums({-s.steer_limit, s.steer_limit}) << "\" damping=\"" << Num(g.steer_damping) << "\" armature=\""
     << Num(g.steer_armature) << "\"/>\n"
     << "      </default>\n"
     << "      <default class=\"swarmnav_car_spin\">\n"
     << "        <joint type=\"hinge\" axis=\"0 1 0\" damping=\"" << Num(g.spin_damping) << "\" armature=\""
     << Num(g.spin_armature) << "\"/>\n"
     << "      </default>\n"
     << "      <default class=\"swarmnav_car_frame\">\n"
     << "        <site type=\"sphere\" size=\"0.01\" rgba=\"0.9 0.9 0.1 1\" group=\"4\"/>\n"
     << "      </default>\n"
     << "      <default class=\"swarmnav_car_ray\">\n"
     << "        <site type=\"sphere\" size=\"0.005\" rgba=\"1 0.3 0.3 0.5\" group=\"5\"/>\n"
     << "      </default>\n"
     << "    </default>\n";
}

void WriteCarBody(std::ostream& os, const CarSpec& s, const std::string& prefix, double x, double y,
                  double yaw) {
  const CarNames n{prefix};
  const std::string in = "    ";
  os << in << "<body name=\"" << n.Chassis() << "\" pos=\"" << Nums({x, y, 0}) << "\" euler=\""
     << Nums({0, 0, yaw}) << "\" childclass=\"swarmnav_car\">\n"
     << in << "  <freejoint name=\"" << n.Root() << "\"/>\n"
     << in << "  " << Inertial(s.chassis) << "\n"
     << in << "  <geom name=\"" << n.Name("shell") << "\" class=\"swarmnav_car_shell\" size=\""
     << Nums({s.shell_size[0] / 2, s.shell_size[1] / 2, s.shell_size[2] / 2}) << "\" pos=\""
     << Nums({s.shell_center[0], s.shell_center[1], s.shell_center[2]}) << "\"/>\n";
  // A visual stripe on the roof's front half shows the heading (above the scan plane, no contacts).
  const double roof = s.shell_center[2] + s.shell_size[2] / 2;
  os << in << "  <geom name=\"" << n.Name("marker") << "\" class=\"swarmnav_car_marker\" size=\""
     << Nums({s.shell_size[0] / 4, s.shell_size[1] / 6, 0.002}) << "\" pos=\""
     << Nums({s.shell_center[0] + s.shell_size[0] / 4, s.shell_center[1], roof + 0.002}) << "\"/>\n"
     << in << "  <site name=\"" << n.Imu() << "\" class=\"swarmnav_car_frame\" pos=\""
     << Nums({0, 0, s.imu_height}) << "\"/>\n"
     << in << "  <site name=\"" << n.Lidar() << "\" class=\"swarmnav_car_frame\" pos=\""
     << Nums({0, 0, s.lidar_height}) << "\"/>\n";
  for (int k = 0; k < s.lidar_rays; ++k) {
    const double a = 2.0 * M_PI * k / s.lidar_rays;  // ray k points at angle a from +x, CCW
    os << in << "  <site name=\"" << n.Ray(k) << "\" class=\"swarmnav_car_ray\" pos=\""
       << Nums({0, 0, s.lidar_height}) << "\" zaxis=\"" << Nums({std::cos(a), std::sin(a), 0}) << "\"/>\n";
  }
  const std::string half_track = Num(s.track / 2), minus_half_track = Num(-s.track / 2);
  for (const char* side : {"fl", "fr"}) {
    const double yy = side[1] == 'l' ? s.track / 2 : -s.track / 2;
    os << in << "  <body name=\"" << n.Name((std::string("knuckle_") + side).c_str()) << "\" pos=\""
       << Nums({s.axle_x_front, yy, s.axle_height}) << "\">\n"
       << in << "    <joint name=\"" << n.Name((std::string("steer_") + side).c_str())
       << "\" class=\"swarmnav_car_steer\"/>\n"
       << in << "    " << Inertial(s.knuckle) << "\n";
    WriteWheel(os, s, n.Name((std::string("wheel_") + side).c_str()), n.Name((std::string("spin_") + side).c_str()),
               "", in + "    ");
    os << in << "  </body>\n";
  }
  for (const char* side : {"rl", "rr"}) {
    const double yy = side[1] == 'l' ? s.track / 2 : -s.track / 2;
    WriteWheel(os, s, n.Name((std::string("wheel_") + side).c_str()), n.Name((std::string("spin_") + side).c_str()),
               " pos=\"" + Nums({s.axle_x_rear, yy, s.axle_height}) + "\"", in + "  ");
  }
  os << in << "</body>\n";
}

void WriteCarExcludes(std::ostream& os, const std::string& prefix) {
  const CarNames n{prefix};
  for (const char* w : {"wheel_fl", "wheel_fr"})
    os << "    <exclude body1=\"" << n.Chassis() << "\" body2=\"" << n.Name(w) << "\"/>\n";
}

void WriteCarActuators(std::ostream& os, const CarSpec& s, const std::string& prefix, const CarGains& g) {
  const CarNames n{prefix};
  for (const auto& [act, joint] : {std::pair{n.ActSteerFL(), n.SteerFL()}, std::pair{n.ActSteerFR(), n.SteerFR()}})
    os << "    <position name=\"" << act << "\" joint=\"" << joint << "\" kp=\"" << Num(g.steer_kp)
       << "\" ctrllimited=\"true\" ctrlrange=\"" << Nums({-s.steer_limit, s.steer_limit})
       << "\" forcelimited=\"true\" forcerange=\"" << Nums({-s.steer_torque, s.steer_torque}) << "\"/>\n";
  for (const auto& [act, joint] : {std::pair{n.ActDriveRL(), n.SpinRL()}, std::pair{n.ActDriveRR(), n.SpinRR()}})
    os << "    <velocity name=\"" << act << "\" joint=\"" << joint << "\" kv=\"" << Num(g.drive_kv)
       << "\" ctrllimited=\"true\" ctrlrange=\"" << Nums({-s.wheel_speed_limit, s.wheel_speed_limit})
       << "\" forcelimited=\"true\" forcerange=\"" << Nums({-s.drive_torque, s.drive_torque}) << "\"/>\n";
}

void WriteCarSensors(std::ostream& os, const CarSpec& s, const std::string& prefix) {
  const CarNames n{prefix};
  // No rangefinders: the LiDAR ring's rays are the sites <car>_lidar_NN, cast by the engine plugin at the
  // control rate (MuJoCo would evaluate a rangefinder at every physics step).
  os << "    <framepos name=\"" << n.Pos() << "\" objtype=\"site\" objname=\"" << n.Imu() << "\"/>\n"
     << "    <framequat name=\"" << n.Quat() << "\" objtype=\"site\" objname=\"" << n.Imu() << "\"/>\n"
     << "    <velocimeter name=\"" << n.Vel() << "\" site=\"" << n.Imu() << "\"/>\n"
     << "    <gyro name=\"" << n.Gyro() << "\" site=\"" << n.Imu() << "\"/>\n"
     << "    <jointpos name=\"" << n.Name("steer_fl_pos") << "\" joint=\"" << n.SteerFL() << "\"/>\n"
     << "    <jointpos name=\"" << n.Name("steer_fr_pos") << "\" joint=\"" << n.SteerFR() << "\"/>\n"
     << "    <jointvel name=\"" << n.Name("spin_rl_vel") << "\" joint=\"" << n.SpinRL() << "\"/>\n"
     << "    <jointvel name=\"" << n.Name("spin_rr_vel") << "\" joint=\"" << n.SpinRR() << "\"/>\n";
}

void WriteCarCustom(std::ostream& os, const CarSpec& s, const std::vector<std::string>& set_elsewhere) {
  using S = SceneSettings;
  using Car = AckermannParams;
  const CarOutline o = OutlineOf(s);
  for (const auto& [key, data] : std::initializer_list<std::pair<const SceneKey&, std::string>>{
           {KeyOf(&S::car, &Car::wheelbase), Num(s.wheelbase)},
           {KeyOf(&S::car, &Car::track), Num(s.track)},
           {KeyOf(&S::car, &Car::wheel_radius), Num(s.wheel_radius)},
           {KeyOf(&S::rear_axle_x), Num(s.axle_x_rear)},
           {KeyOf(&S::steer_limit), Num(s.steer_limit)},
           {KeyOf(&S::car, &Car::max_steer_rate), Num(s.steer_rate)},
           {KeyOf(&S::wheel_speed_limit), Num(s.wheel_speed_limit)},
           {KeyOf(&S::car, &Car::max_speed), Nums({s.v_max, s.omega_max, s.a_max})},  // car/limits
           {KeyOf(&S::lidar_rays), Num(s.lidar_rays)},
           {KeyOf(&S::lidar_range), Num(s.lidar_range)},
           {KeyOf(&S::lidar_noise), Num(s.lidar_noise)},
           {KeyOf(&S::lidar_height), Num(s.lidar_height)},
           // The car's outline for the onboard layers (the shipped car's values are their defaults).
           {KeyOf(&S::safety, &SafetyFilterParams::half_length), Num(o.half_length)},
           {KeyOf(&S::safety, &SafetyFilterParams::half_width), Num(o.half_width)},
           {KeyOf(&S::safety, &SafetyFilterParams::wheel_half_width), Num(o.wheel_half_width)},
           {KeyOf(&S::approach, &GoalApproachParams::half_length), Num(o.half_length)},
           {KeyOf(&S::sensing, &SensingParams::radius), Num(AvoidanceRadius(o))}})
    if (std::find(set_elsewhere.begin(), set_elsewhere.end(), key.name) == set_elsewhere.end())
      WriteCustomKey(os, key, data);
}

void WriteArenaAssets(std::ostream& os) {
  os << "  <asset>\n"
     << "    <texture name=\"swarmnav_grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.32 0.34 0.36\" "
        "rgb2=\"0.26 0.28 0.30\" width=\"300\" height=\"300\" mark=\"edge\" markrgb=\"0.5 0.5 0.5\"/>\n"
     << "    <material name=\"swarmnav_floor\" texture=\"swarmnav_grid\" texrepeat=\"1 1\" texuniform=\"true\" "
        "reflectance=\"0.1\"/>\n"
     << "  </asset>\n";
}

void WriteFloor(std::ostream& os, double size) {
  const double half = size / 2 + 1.0;  // 1 m apron around the arena
  os << "    <light name=\"swarmnav_sun\" pos=\"0 0 " << Num(size + 5) << "\" dir=\"0 0 -1\" directional=\"true\"/>\n"
     << "    <geom name=\"floor\" type=\"plane\" size=\"" << Nums({half, half, 0.05})
     << "\" material=\"swarmnav_floor\" contype=\"1\" conaffinity=\"5\"/>\n";  // 4: the tyres
}

void WriteSize(std::ostream& os, int cars, int pedestrians) {
  // Contacts: a resting car makes 4 (one per tyre; 8 with the cylinder tyres before); 12 per car leaves room for car-car and
  // car-obstacle contacts in a pile-up, plus 8 per pedestrian and a fixed margin of 32 (20 cars driven
  // into one another at 0.5 m/s peaked at 108 contacts, 174 with the cylinder tyres; see models/scenes/README.md). Each condim-3
  // contact adds at most 4 pyramidal constraint rows; each car has 2 steering-limit rows.
  const int ncon = 12 * cars + 8 * pedestrians + 32;
  const int njmax = 4 * ncon + 2 * cars + 32;
  os << "  <size nconmax=\"" << ncon << "\" njmax=\"" << njmax << "\"/>\n";
}

std::string CarModelXml(const CarSpec& s, const std::string& source_name) {
  std::ostringstream os;
  os << "<!-- SwarmNav Ackermann car, generated by `swarmnav urdf2mjcf` from " << XmlEscape(source_name)
     << ".\n     Do not edit: change the URDF and regenerate. Names: models/cars/README.md. -->\n"
     << "<mujoco model=\"swarmnav_ackermann_car\">\n"
     << "  <compiler angle=\"radian\"/>\n";
  WriteOption(os);
  WriteSize(os, 1, 0);
  WriteArenaAssets(os);
  os << "  <default>\n";
  WriteCarDefaults(os, s);
  os << "  </default>\n  <custom>\n";
  WriteCustomKey(os, AgentsKey(), "car0");
  WriteCarCustom(os, s);
  os << "  </custom>\n  <worldbody>\n";
  WriteFloor(os, 10.0);
  WriteCarBody(os, s, "car0", 0, 0, 0);
  os << "  </worldbody>\n  <contact>\n";
  WriteCarExcludes(os, "car0");
  os << "  </contact>\n  <actuator>\n";
  WriteCarActuators(os, s, "car0");
  os << "  </actuator>\n  <sensor>\n";
  WriteCarSensors(os, s, "car0");
  os << "  </sensor>\n</mujoco>\n";
  return os.str();
}

}  // namespace swarmnav
