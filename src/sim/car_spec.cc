#include "sim/car_spec.h"

#include "keys/scene_keys.h"
#include "keys/scene_settings.h"

#include <console_bridge/console.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "core/config.h"

namespace swarmnav {
namespace {

constexpr double kTol = 1e-9;

struct Reader {
  const std::string& path;
  urdf::ModelInterfaceSharedPtr model;

  [[noreturn]] void Fail(const std::string& what) const { throw InputError(path + ": " + what); }

  urdf::LinkConstSharedPtr Link(const std::string& name) const {
    auto link = model->getLink(name);
    if (!link) Fail("link '" + name + "' is missing");
    return link;
  }
  urdf::JointConstSharedPtr Joint(const std::string& name, int type, const std::string& parent,
                                  const std::string& child) const {
    auto j = model->getJoint(name);
    if (!j) Fail("joint '" + name + "' is missing");
    if (j->type != type) Fail("joint '" + name + "' has the wrong type");
    if (j->parent_link_name != parent || j->child_link_name != child)
      Fail("joint '" + name + "' must connect " + parent + " -> " + child);
    const urdf::Rotation& r = j->parent_to_joint_origin_transform.rotation;
    if (std::abs(std::abs(r.w) - 1.0) > 1e-6) Fail("joint '" + name + "': origin rpy must be zero");
    return j;
  }
  LinkInertial Inertial(const std::string& link_name) const {
    auto link = Link(link_name);
    if (!link->inertial) Fail("link '" + link_name + "': <inertial> is missing");
    const urdf::Inertial& in = *link->inertial;
    if (!(in.mass > 0.0)) Fail("link '" + link_name + "': inertial mass must be > 0");
    if (std::abs(in.ixy) > kTol || std::abs(in.ixz) > kTol || std::abs(in.iyz) > kTol)
      Fail("link '" + link_name + "': inertia must be diagonal (ixy = ixz = iyz = 0)");
    if (!(in.ixx > 0.0 && in.iyy > 0.0 && in.izz > 0.0))
      Fail("link '" + link_name + "': ixx, iyy, izz must be > 0");
    LinkInertial out;
    out.mass = in.mass;
    out.com = {in.origin.position.x, in.origin.position.y, in.origin.position.z};
    out.inertia = {in.ixx, in.iyy, in.izz};
    return out;
  }
  std::array<double, 3> Origin(const urdf::JointConstSharedPtr& j) const {
    const urdf::Vector3& p = j->parent_to_joint_origin_transform.position;
    return {p.x, p.y, p.z};
  }
  void Axis(const urdf::JointConstSharedPtr& j, double x, double y, double z) const {
    if (std::abs(j->axis.x - x) > 1e-6 || std::abs(j->axis.y - y) > 1e-6 || std::abs(j->axis.z - z) > 1e-6) {
      std::ostringstream s;
      s << "joint '" << j->name << "': axis must be " << x << " " << y << " " << z;
      Fail(s.str());
    }
  }
  const urdf::JointLimits& Limits(const urdf::JointConstSharedPtr& j) const {
    if (!j->limits) Fail("joint '" + j->name + "': <limit> is missing");
    return *j->limits;
  }
};

}  // namespace

CarOutline OutlineOf(const CarSpec& s) {
  const double axle = std::max(std::abs(s.axle_x_front), std::abs(s.axle_x_rear));
  CarOutline o;
  o.half_length = std::max(std::abs(s.shell_center[0]) + s.shell_size[0] / 2, axle + s.wheel_radius);
  o.half_width = std::max(std::abs(s.shell_center[1]) + s.shell_size[1] / 2, s.track / 2 + s.wheel_width / 2);
  o.wheel_half_width = s.wheel_width / 2;
  return o;
}

double AvoidanceRadius(const CarOutline& o) {
  const SafetyFilterParams reference;  // the shipped car's rectangle (0.3 x 0.2 m)
  const double grown = std::hypot(o.half_length, o.half_width) - std::hypot(reference.half_length, reference.half_width);
  return TableI{}.R_c + std::max(0.0, grown);
}

double MinTurnRadius(const CarSpec& s) { return s.wheelbase / std::tan(s.steer_limit) + s.track / 2; }

void ValidateCarSpec(const CarSpec& s) {
  auto fail = [&](const std::string& what) { throw InputError(s.source + ": " + what); };
  // The ranges of the scene keys these become (keys/scene_keys.cc).
  auto check = [&](const SceneKey& key, double value, const char* what) {
    CheckKeyValue(key.name, value, s.source + ": " + what + " (" + key.flag + ")");
  };
  check(KeyOf(&SceneSettings::lidar_rays), s.lidar_rays, "lidar rays");
  check(KeyOf(&SceneSettings::lidar_range), s.lidar_range, "lidar range");
  check(KeyOf(&SceneSettings::lidar_noise), s.lidar_noise, "lidar noise");
  if (!(s.v_max > 0.0 && s.omega_max > 0.0 && s.a_max > 0.0)) fail("v_max, omega_max, a_max must be > 0");
  if (!(s.wheelbase > 0.0)) fail("wheelbase (front axle x - rear axle x) must be > 0");
  if (!(s.track > 0.0)) fail("track (left wheel y - right wheel y) must be > 0");
  if (!(s.steer_limit > 0.0 && s.steer_limit < M_PI / 2)) fail("steering limit must be in (0, pi/2)");
  if (s.lidar_height <= s.axle_height + s.wheel_radius)
    fail("lidar_joint must lie above the wheel tops (own wheels would block the rays)");
  if (s.lidar_height <= s.shell_center[2] - s.shell_size[2] / 2 ||
      s.lidar_height >= s.shell_center[2] + s.shell_size[2] / 2)
    fail("lidar_joint must lie within the chassis shell's height (other cars' rays must hit the shell)");
}

CarSpec CarSpecFromUrdf(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such URDF file");
  // urdfdom logs what it could not parse (e.g. "Inertial: mass [nan] is not a float") and may still
  // return a model with that element dropped: its first error is the message, not a later symptom.
  struct Capture : console_bridge::OutputHandler {
    std::string first_error;
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
      if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
    }
  } capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  console_bridge::restorePreviousOutputHandler();
  auto trim = [](std::string t) {
    while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
    return t;
  };
  if (!capture.first_error.empty()) throw InputError(path + ": " + trim(capture.first_error));
  if (!model) throw InputError(path + ": urdfdom could not parse the URDF");
  const Reader r{path, model};
  CarSpec s;
  s.source = path;

  // Chassis shell: the base_link collision box.
  auto base = r.Link("base_link");
  if (!base->collision || !base->collision->geometry || base->collision->geometry->type != urdf::Geometry::BOX)
    r.Fail("link 'base_link': <collision> must be a <box>");
  const auto& box = static_cast<const urdf::Box&>(*base->collision->geometry);
  s.shell_size = {box.dim.x, box.dim.y, box.dim.z};
  const urdf::Vector3& bp = base->collision->origin.position;
  s.shell_center = {bp.x, bp.y, bp.z};
  s.chassis = r.Inertial("base_link");
  s.knuckle = r.Inertial("steer_fl_link");
  s.wheel = r.Inertial("wheel_rl_link");

  // Wheels: every wheel link has the same cylinder.
  for (const char* name : {"wheel_fl_link", "wheel_fr_link", "wheel_rl_link", "wheel_rr_link"}) {
    auto link = r.Link(name);
    if (!link->collision || !link->collision->geometry ||
        link->collision->geometry->type != urdf::Geometry::CYLINDER)
      r.Fail(std::string("link '") + name + "': <collision> must be a <cylinder>");
    const auto& c = static_cast<const urdf::Cylinder&>(*link->collision->geometry);
    if (s.wheel_radius == 0.0) {
      s.wheel_radius = c.radius;
      s.wheel_width = c.length;
    } else if (std::abs(c.radius - s.wheel_radius) > kTol || std::abs(c.length - s.wheel_width) > kTol) {
      r.Fail(std::string("link '") + name + "': all wheels must have the same cylinder");
    }
  }
  if (!(s.wheel_radius > 0.0 && s.wheel_width > 0.0)) r.Fail("wheel cylinder radius and length must be > 0");

  const int rev = urdf::Joint::REVOLUTE, cont = urdf::Joint::CONTINUOUS, fixed = urdf::Joint::FIXED;
  auto sfl = r.Joint("steer_fl", rev, "base_link", "steer_fl_link");
  auto sfr = r.Joint("steer_fr", rev, "base_link", "steer_fr_link");
  auto wfl = r.Joint("wheel_fl", cont, "steer_fl_link", "wheel_fl_link");
  auto wfr = r.Joint("wheel_fr", cont, "steer_fr_link", "wheel_fr_link");
  auto wrl = r.Joint("wheel_rl", cont, "base_link", "wheel_rl_link");
  auto wrr = r.Joint("wheel_rr", cont, "base_link", "wheel_rr_link");
  for (const auto& j : {sfl, sfr}) r.Axis(j, 0, 0, 1);
  for (const auto& j : {wfl, wfr, wrl, wrr}) r.Axis(j, 0, 1, 0);
  for (const auto& j : {wfl, wfr}) {
    const auto o = r.Origin(j);
    if (std::abs(o[0]) + std::abs(o[1]) + std::abs(o[2]) > kTol)
      r.Fail("joint '" + j->name + "': the wheel must sit at the knuckle origin (xyz = 0 0 0)");
  }
  const auto fl = r.Origin(sfl), fr = r.Origin(sfr), rl = r.Origin(wrl), rr = r.Origin(wrr);
  if (std::abs(fl[0] - fr[0]) > kTol || std::abs(rl[0] - rr[0]) > kTol)
    r.Fail("left and right wheels of an axle must share x");
  if (std::abs(fl[1] + fr[1]) > kTol || std::abs(rl[1] + rr[1]) > kTol || std::abs(fl[1] - rl[1]) > kTol)
    r.Fail("wheels must be symmetric about the x axis with equal front and rear track");
  if (std::abs(fl[2] - rl[2]) > kTol || std::abs(fl[2] - fr[2]) > kTol || std::abs(rl[2] - rr[2]) > kTol)
    r.Fail("all wheel centres must have the same z");
  if (std::abs(fl[2] - s.wheel_radius) > 1e-6)
    r.Fail("wheel centre z must equal the wheel radius (base_link lies on the ground)");
  s.axle_x_front = fl[0];
  s.axle_x_rear = rl[0];
  s.wheelbase = fl[0] - rl[0];
  s.track = fl[1] - fr[1];
  s.axle_height = fl[2];

  const urdf::JointLimits& ls = r.Limits(sfl);
  const urdf::JointLimits& ls2 = r.Limits(sfr);
  if (std::abs(ls.lower + ls.upper) > kTol || std::abs(ls.lower - ls2.lower) > kTol ||
      std::abs(ls.upper - ls2.upper) > kTol)
    r.Fail("joint 'steer_fl'/'steer_fr': limits must be symmetric (lower = -upper) and equal");
  s.steer_limit = ls.upper;
  s.steer_rate = ls.velocity;
  s.steer_torque = ls.effort;
  if (!(s.steer_rate > 0.0 && s.steer_torque > 0.0))
    r.Fail("joint 'steer_fl': limit velocity and effort must be > 0");
  const urdf::JointLimits& ld = r.Limits(wrl);
  if (!(ld.velocity > 0.0 && ld.effort > 0.0)) r.Fail("joint 'wheel_rl': limit velocity and effort must be > 0");
  s.wheel_speed_limit = ld.velocity;
  s.drive_torque = ld.effort;

  auto lidar = r.Joint("lidar_joint", fixed, "base_link", "lidar_link");
  auto imu = r.Joint("imu_joint", fixed, "base_link", "imu_link");
  const auto lo = r.Origin(lidar), io = r.Origin(imu);
  if (std::abs(lo[0]) + std::abs(lo[1]) > kTol) r.Fail("joint 'lidar_joint': the LiDAR must sit at x = y = 0");
  if (std::abs(io[0]) + std::abs(io[1]) > kTol) r.Fail("joint 'imu_joint': the IMU must sit at x = y = 0");
  s.lidar_height = lo[2];
  s.imu_height = io[2];
  // The paper's limits where this car reaches them, else its own: the drive wheels' speed limit, and
  // the yaw rate of its tightest turn at that speed (the shipped car: 0.8 m/s, 1.33 rad/s; the paper's).
  if (s.wheelbase > 0.0 && s.steer_limit > 0.0 && s.steer_limit < M_PI / 2) {
    s.v_max = std::min(kPaperVMax, s.wheel_speed_limit * s.wheel_radius);
    s.omega_max = std::min(kPaperOmegaMax, s.v_max / MinTurnRadius(s));
  }
  ValidateCarSpec(s);
  return s;
}

}  // namespace swarmnav
