// The plugin's seam to the MuJoCo API (see mujoco_host.h).
#include "plugin/mujoco_host.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "sim/car_names.h"
#include "sim/custom_section.h"
#include "sim/lidar.h"
#include "sim/lidar_caster.h"
#include "sim/mj_model.h"
#include "sim/pedestrian_driver.h"
#include "sim/scene_config.h"

namespace swarmnav {

namespace {


int Require(const mjModel* m, mjtObj type, const std::string& name, const char* what, const std::string& source) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(source + ": " + what + " '" + name + "' is missing (names: models/cars/README.md)");
  return id;
}

double YawOfQuat(const mjtNum* q) {  // q = (w, x, y, z)
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

}  // namespace

struct MujocoHost::Bindings {
  struct Car {
    int body = -1;
    int imu = -1;  // the IMU site: the pose and velocities the car measures
    int steer_fl = -1, steer_fr = -1, drive_rl = -1, drive_rr = -1;  // actuator ids
    std::unique_ptr<LidarRing> lidar;
  };
  std::vector<Car> cars;
  std::unique_ptr<LidarCaster> caster;  // the cars' LiDAR rays (sim/lidar_caster.h)
  std::vector<PedestrianDriver> pedestrians;
  std::vector<int> pedestrian_bodies;
  std::vector<std::string> pedestrian_names;
  std::vector<double> ring_angles;
  std::vector<int> agent_of_root;  // body id (a root) → agent index, or −1
  std::vector<int> pedestrian_of_root;
  std::vector<StaticObstacle> statics;  // swarmnav/static_obstacles (for perception/source = truth)
  std::vector<Vec2> pedestrian_last;  // positions at the previous control step (their true velocity)
  std::vector<double> pedestrian_radius;  // their largest geom's radius [m]
  // The model's values at attach, for ScaleDynamics: every geom's sliding friction; the cars' bodies
  // (every body whose root is a car's chassis) and their masses and inertias.
  std::vector<double> friction0;
  std::vector<int> car_bodies;
  std::vector<double> mass0, inertia0;
};

namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

MujocoHost::~MujocoHost() = default;

std::unique_ptr<MujocoHost> MujocoHost::Attach(const mjModel* m, mjData* d, const HostOptions& options) {
  InstallMujocoErrorHandlers();
  const std::string& src = options.source;
  CustomKeys keys = ReadCustomKeys(m, src);
  ApplyOptions(options.options, keys);
  PluginConfig config = PluginConfigFromKeys(keys);
  const KeyReader reader(keys);

  if (options.threads < 1 || options.threads > 256)
    throw InputError(src + ": threads must be in [1, 256], got " + std::to_string(options.threads));
  std::unique_ptr<MujocoHost> h(new MujocoHost());
  h->m_ = m;
  h->d_ = d;
  if (options.threads > 1) h->pool_ = std::make_unique<WorkerPool>(options.threads);
  h->b_ = std::make_unique<Bindings>();
  Bindings& b = *h->b_;
  for (const AgentConfig& a : config.agents) {
    const CarNames n{a.name};
    Bindings::Car car;
    car.body = Require(m, mjOBJ_BODY, n.Chassis(), "body", src);
    car.imu = Require(m, mjOBJ_SITE, n.Imu(), "site", src);
    car.steer_fl = Require(m, mjOBJ_ACTUATOR, n.ActSteerFL(), "actuator", src);
    car.steer_fr = Require(m, mjOBJ_ACTUATOR, n.ActSteerFR(), "actuator", src);
    car.drive_rl = Require(m, mjOBJ_ACTUATOR, n.ActDriveRL(), "actuator", src);
    car.drive_rr = Require(m, mjOBJ_ACTUATOR, n.ActDriveRR(), "actuator", src);
    LidarRing::Config lc = LidarRing::Config::FromModel(m, a.name, reader);
    lc.range = config.lidar_range;
    lc.noise = config.lidar_noise;
    car.lidar = std::make_unique<LidarRing>(LidarRing::Create(lc));
    if (static_cast<int>(lc.site_id.size()) != config.lidar_rays)
      throw InputError(src + ": car '" + a.name + "' has " + std::to_string(lc.site_id.size()) + " rays, expected " +
                       std::to_string(config.lidar_rays));
    b.cars.push_back(std::move(car));
  }
  // The rays are cast by LidarCaster (mj_ray's values, faster) from the ring's sites.
  {
    std::vector<std::vector<int>> rings;
    for (const Bindings::Car& car : b.cars) rings.push_back(car.lidar->config().site_id);
    b.caster = std::make_unique<LidarCaster>(m, std::move(rings), h->pool_.get());
  }
  // The LiDAR origin in the chassis frame (the ring's centre site; every car is the same model).
  {
    const int site = Require(m, mjOBJ_SITE, CarNames{config.agents[0].name}.Lidar(), "site", src);
    if (m->site_bodyid[site] == b.cars[0].body)
      config.perception.sensor_offset = {m->site_pos[3 * site], m->site_pos[3 * site + 1]};
  }
  b.ring_angles = RingAngles(config.lidar_rays);
  if (config.truth_neighbors) b.statics = StaticObstaclesOfScene(m, config.static_obstacles, src);
  if (options.drive_pedestrians && !config.pedestrians.empty()) b.pedestrians = PedestrianDriversFromModel(m, reader);
  b.agent_of_root.assign(m->nbody, -1);
  b.pedestrian_of_root.assign(m->nbody, -1);
  for (int i = 0; i < static_cast<int>(b.cars.size()); ++i) b.agent_of_root[m->body_rootid[b.cars[i].body]] = i;
  for (const std::string& p : config.pedestrians) {
    const int body = Require(m, mjOBJ_BODY, p, "pedestrian body", src);
    b.pedestrian_of_root[m->body_rootid[body]] = static_cast<int>(b.pedestrian_bodies.size());
    b.pedestrian_bodies.push_back(body);
    b.pedestrian_radius.push_back(BodyRadius(m, body));
    b.pedestrian_names.push_back(p);
  }
  for (int g = 0; g < m->ngeom; ++g) b.friction0.push_back(m->geom_friction[3 * g]);
  for (int body = 1; body < m->nbody; ++body)
    if (b.agent_of_root[m->body_rootid[body]] >= 0) {
      b.car_bodies.push_back(body);
      b.mass0.push_back(m->body_mass[body]);
      for (int k = 0; k < 3; ++k) b.inertia0.push_back(m->body_inertia[3 * body + k]);
    }

  h->brain_ = std::make_unique<SwarmBrain>(config, options.planner_factory(config), h->pool_.get());
  h->measurements_.resize(config.agents.size());
  for (CarMeasurement& cm : h->measurements_) cm.scan.angles = b.ring_angles;
  h->commands_.assign(b.cars.size(), AckermannCommand{});
  return h;
}

void MujocoHost::Reset(uint64_t seed) {
  resetting_ = true;
  try {
    JitterStarts(seed);
  } catch (...) {
    resetting_ = false;
    throw;
  }
  resetting_ = false;
  brain_->Reset(seed);
  for (size_t i = 0; i < b_->cars.size(); ++i) b_->cars[i].lidar->Reset(seed * 31u + i * 7u + 3u);
  for (size_t k = 0; k < b_->pedestrians.size(); ++k) b_->pedestrians[k].Reset(seed * 131u + k * 17u + 5u);
  commands_.assign(b_->cars.size(), AckermannCommand{});
  next_control_ = d_->time;
  last_compute_time_ = -1.0;
  control_steps_ = 0;
  controlled_ = false;
  pending_ = false;
  profile_ = {};
  collided_.assign(b_->cars.size(), 0);
}

void MujocoHost::Compute() {
  if (resetting_ || d_->time == last_compute_time_) return;
  last_compute_time_ = d_->time;
  const auto t0 = Clock::now();
  controlled_ = d_->time >= next_control_ - 1e-9;
  if (controlled_) {
    b_->caster->Cast(m_, d_);
    profile_.sensors += Seconds(t0, Clock::now());
    Measure();
    pending_ = true;
    if (!split_) FinishControl();
  }
  const auto t2 = Clock::now();
  for (PedestrianDriver& p : b_->pedestrians) p.Compute(m_, d_);
  // This step's contacts (mj_collision ran before this stage); no names needed here.
  ForEachCarContact([&](int agent, int) { collided_[agent] = 1; });
  const auto t3 = Clock::now();
  profile_.pedestrians += Seconds(t2, t3);
  profile_.plugin += Seconds(t0, t3);
}

void MujocoHost::FinishControl() {
  if (!pending_) throw std::logic_error("MujocoHost::FinishControl without a pending control step");
  const auto t0 = Clock::now();
  pending_ = false;
  Command();
  // The next instant on the schedule that lies ahead (robust to a host that skipped steps).
  const double period = 1.0 / config().control_rate;
  while (next_control_ <= d_->time + 1e-9) next_control_ += period;
  if (split_) profile_.plugin += Seconds(t0, Clock::now());
}

void MujocoHost::ScaleDynamics(mjModel* m, double friction, double mass) {
  if (m != m_) throw std::logic_error("MujocoHost::ScaleDynamics: not this host's model");
  for (int g = 0; g < m->ngeom; ++g) m->geom_friction[3 * g] = b_->friction0[g] * friction;
  for (size_t k = 0; k < b_->car_bodies.size(); ++k) {
    const int body = b_->car_bodies[k];
    m->body_mass[body] = b_->mass0[k] * mass;
    for (int j = 0; j < 3; ++j) m->body_inertia[3 * body + j] = b_->inertia0[3 * k + j] * mass;
  }
}

double MujocoHost::PedestrianRadius(int k) const { return b_->pedestrian_radius[k]; }

void MujocoHost::JitterStarts(uint64_t seed) {
  const PluginConfig& c = config();
  if (c.start_position_sigma <= 0.0 && c.start_heading_sigma <= 0.0) return;
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + 0x243F6A8885A308D3ULL);
  std::normal_distribution<double> unit(0.0, 1.0);
  auto draw = [&](double sigma) { return sigma * std::clamp(unit(rng), -3.0, 3.0); };
  for (const Bindings::Car& car : b_->cars) {
    const int j = m_->body_jntadr[car.body];
    if (j < 0 || m_->jnt_type[j] != mjJNT_FREE) continue;  // a car fixed to the world (tests): no start pose to move
    const int q = m_->jnt_qposadr[j], v = m_->jnt_dofadr[j];
    for (int k = 0; k < 7; ++k) d_->qpos[q + k] = m_->qpos0[q + k];
    for (int k = 0; k < 6; ++k) d_->qvel[v + k] = 0.0;
    d_->qpos[q] += draw(c.start_position_sigma);
    d_->qpos[q + 1] += draw(c.start_position_sigma);
    // Turn about the world z axis: q' = (cos δ/2, 0, 0, sin δ/2) ⊗ q.
    const double half = 0.5 * draw(c.start_heading_sigma);
    const mjtNum turn[4] = {std::cos(half), 0.0, 0.0, std::sin(half)};
    mjtNum out[4];
    mju_mulQuat(out, turn, d_->qpos + q + 3);
    mju_normalize4(out);
    for (int k = 0; k < 4; ++k) d_->qpos[q + 3 + k] = out[k];
  }
  mj_forward(m_, d_);
}

void MujocoHost::Measure() {
  const auto measure_start = Clock::now();
  const double t = d_->time;
  for (size_t i = 0; i < b_->cars.size(); ++i) {
    const Bindings::Car& c = b_->cars[i];
    CarMeasurement& cm = measurements_[i];
    cm.time = t;
    cm.pose = ImuPose(static_cast<int>(i));
    // What the velocimeter and gyro at the IMU site report (mj_objectVelocity in the site's frame),
    // computed here: in the engine plugin's stage mj_sensorVel has not yet run for this step.
    mjtNum v[6];
    mj_objectVelocity(m_, d_, mjOBJ_SITE, c.imu, v, 1);  // [angular; linear], local frame
    cm.velocity = Rotated({v[3], v[4]}, cm.pose.heading);  // chassis frame → world
    cm.yaw_rate = v[2];
    c.lidar->Compute(b_->caster->ranges(static_cast<int>(i)), cm.scan.ranges);
  }
  if (config().truth_neighbors) TruthNeighbors();
  const auto start = Clock::now();
  profile_.measure += Seconds(measure_start, start);
  brain_->Perceive(measurements_);
  last_control_seconds_ = Seconds(start, Clock::now());
}

void MujocoHost::Command() {
  const auto start = Clock::now();
  brain_->Decide(commands_);
  last_control_seconds_ += Seconds(start, Clock::now());
  profile_.brain += last_control_seconds_;
  for (size_t i = 0; i < b_->cars.size(); ++i) {
    const Bindings::Car& c = b_->cars[i];
    const WheelTargets& w = commands_[i].wheels;
    d_->ctrl[c.steer_fl] = w.left_steer;
    d_->ctrl[c.steer_fr] = w.right_steer;
    d_->ctrl[c.drive_rl] = w.left_wheel;
    d_->ctrl[c.drive_rr] = w.right_wheel;
  }
  ++control_steps_;
}

void MujocoHost::TruthNeighbors() {
  // What a perfect perception would report, in the perception's terms: cars as robots only under
  // perception/classification = by_radius (else as the non-reciprocal movers the LiDAR tracker reports),
  // a car slower than perception/static_speed as static, pedestrians as dynamic obstacles, static
  // geoms as discs (boxes: their closest point, radius 0, as the 2-D world does); all within the LiDAR range.
  const PluginConfig& c = config();
  const double period = 1.0 / c.control_rate;
  const bool robots = c.perception.classification == NeighborClassification::kByRadius;
  const double car_radius = std::hypot(c.safety.half_length, c.safety.half_width);
  std::vector<Vec2> ped(pedestrians()), ped_velocity(pedestrians());
  b_->pedestrian_last.resize(pedestrians());
  for (int k = 0; k < pedestrians(); ++k) {
    ped[k] = PedestrianPosition(k);
    ped_velocity[k] = control_steps_ > 0 ? (ped[k] - b_->pedestrian_last[k]) / period : Vec2{};
    b_->pedestrian_last[k] = ped[k];
  }
  for (size_t i = 0; i < b_->cars.size(); ++i) {
    const Vec2 p = TruePose(static_cast<int>(i)).position;
    std::vector<Neighbor>& out = measurements_[i].truth;
    out.clear();
    auto near = [&](Vec2 q) { return Norm(q - p) <= c.lidar_range; };
    for (size_t j = 0; j < b_->cars.size(); ++j) {
      if (j == i) continue;
      const Vec2 q = TruePose(static_cast<int>(j)).position;
      if (!near(q)) continue;
      const Vec2 v = TrueVelocity(static_cast<int>(j));
      const bool still = Norm(v) < c.perception.static_speed;
      out.push_back({q, still ? Vec2{} : v, car_radius,
                     still ? Neighbor::Kind::kStaticObstacle
                           : robots ? Neighbor::Kind::kRobot : Neighbor::Kind::kDynamicObstacle});
    }
    for (int k = 0; k < pedestrians(); ++k)
      if (near(ped[k])) out.push_back({ped[k], ped_velocity[k], b_->pedestrian_radius[k], Neighbor::Kind::kDynamicObstacle});
    for (const StaticObstacle& o : b_->statics) {
      if (o.shape == StaticObstacle::Shape::kBox) {
        const Vec2 closest = o.ClosestPoint(p);
        if (near(closest)) out.push_back({closest, {}, 0.0, Neighbor::Kind::kStaticObstacle});
      } else if (Norm(o.center - p) - o.radius <= c.lidar_range) {
        out.push_back({o.center, {}, o.radius, Neighbor::Kind::kStaticObstacle});
      }
    }
  }
}

Pose2 MujocoHost::ImuPose(int agent) const {
  // What the framepos and framequat sensors of the IMU site report: its position, and its body's
  // orientation times the site's own (as MuJoCo's framequat computes it), here from the state (a host
  // may disable sensors).
  const int site = b_->cars[agent].imu;
  const mjtNum* x = d_->site_xpos + 3 * site;
  mjtNum q[4];
  mju_mulQuat(q, d_->xquat + 4 * m_->site_bodyid[site], m_->site_quat + 4 * site);
  return {{x[0], x[1]}, YawOfQuat(q)};
}

Pose2 MujocoHost::TruePose(int agent) const {
  const int body = b_->cars[agent].body;
  const mjtNum* x = d_->xpos + 3 * body;
  const mjtNum* q = d_->xquat + 4 * body;
  return {{x[0], x[1]}, YawOfQuat(q)};
}

Vec2 MujocoHost::TrueVelocity(int agent) const {
  mjtNum v[6];
  mj_objectVelocity(m_, d_, mjOBJ_BODY, b_->cars[agent].body, v, 0);  // [angular; linear], world frame
  return {v[3], v[4]};
}

int MujocoHost::pedestrians() const { return static_cast<int>(b_->pedestrian_bodies.size()); }

Vec2 MujocoHost::PedestrianPosition(int k) const {
  const mjtNum* x = d_->xpos + 3 * b_->pedestrian_bodies[k];
  return {x[0], x[1]};
}

const std::string& MujocoHost::PedestrianName(int k) const { return b_->pedestrian_names[k]; }

template <class F>
void MujocoHost::ForEachCarContact(F&& f) const {
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    const int g[2] = {con.geom1, con.geom2};
    for (int side = 0; side < 2; ++side) {
      const int agent = b_->agent_of_root[m_->body_rootid[m_->geom_bodyid[g[side]]]];
      if (agent < 0) continue;
      const int other = g[1 - side];
      if (m_->geom_type[other] == mjGEOM_PLANE) continue;  // the ground
      const int other_agent = b_->agent_of_root[m_->body_rootid[m_->geom_bodyid[other]]];
      if (other_agent == agent) continue;  // its own parts
      f(agent, other);
    }
  }
}

void MujocoHost::Contacts(std::vector<ContactRecord>& out) const {
  out.clear();
  auto describe = [&](int geom) -> std::string {
    const int root = m_->body_rootid[m_->geom_bodyid[geom]];
    if (b_->agent_of_root[root] >= 0) return config().agents[b_->agent_of_root[root]].name;
    if (b_->pedestrian_of_root[root] >= 0) return b_->pedestrian_names[b_->pedestrian_of_root[root]];
    const char* name = mj_id2name(m_, mjOBJ_GEOM, geom);
    return name ? name : "geom" + std::to_string(geom);
  };
  ForEachCarContact([&](int agent, int other) { out.push_back({agent, describe(other)}); });
}

}  // namespace swarmnav
