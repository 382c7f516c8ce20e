#include "world/world.h"

#include <algorithm>
#include <cmath>

namespace swarmnav {

Vec2 StaticObstacle::ClosestPoint(Vec2 p) const {
  if (shape == Shape::kDisc) {
    const Vec2 d = p - center;
    const double n = Norm(d);
    return n <= radius ? p : center + d * (radius / n);
  }
  return {std::clamp(p.x, center.x - half_extents.x, center.x + half_extents.x),
          std::clamp(p.y, center.y - half_extents.y, center.y + half_extents.y)};
}

double StaticObstacle::Distance(Vec2 p) const { return Norm(p - ClosestPoint(p)); }

World::World(Scenario scenario, Config config, uint64_t seed)
    : s_(std::move(scenario)), config_(std::move(config)), rng_(seed), grid_(std::max(config_.table.r_max, 1.0)) {
  if (config_.world.ackermann()) {
    AckermannParams p;
    p.max_speed = config_.world.car_max_speed;
    p.max_yaw_rate = config_.world.car_max_yaw_rate;
    p.max_accel = config_.world.car_max_accel;
    p.wheelbase = config_.world.car_wheelbase;
    p.max_steer = config_.world.car_max_steer;
    p.max_steer_rate = config_.world.car_max_steer_rate;
    const AckermannController car = AckermannController::Create(p);
    cars_.assign(s_.robots.size(), car);
  }
  robot_pos_.resize(s_.robots.size());
  for (size_t i = 0; i < s_.robots.size(); ++i) robot_pos_[i] = s_.robots[i].position;
  grid_.Build(robot_pos_);
  StepEvents ignored;
  DetectEvents(ignored);  // overlapping starts count as collisions at t = 0
}

SelfState World::Self(int i) const {
  const Robot& r = s_.robots[i];
  return {r.position, r.velocity, r.heading, r.goal, r.arrived};
}

void World::Perceive(int i, std::vector<Neighbor>& out, double range) const {
  out.clear();
  if (range < 0.0) range = config_.table.r_max;
  const Vec2 p = s_.robots[i].position;
  query_.clear();
  grid_.Query(p, range, query_);
  std::sort(query_.begin(), query_.end());  // deterministic order whatever the hash layout
  for (int j : query_) {
    if (j == i) continue;
    const Robot& o = s_.robots[j];
    // A robot parked at its goal (or frozen after a collision) no longer reacts: it is a static obstacle.
    out.push_back({o.position, o.velocity, o.radius,
                   o.active() ? Neighbor::Kind::kRobot : Neighbor::Kind::kStaticObstacle});
  }
  const double r2 = range * range;
  for (const DynamicObstacle& o : s_.dynamic_obstacles)
    if (NormSq(o.position - p) <= r2) out.push_back({o.position, o.velocity, o.radius, Neighbor::Kind::kDynamicObstacle});
  for (const StaticObstacle& o : s_.static_obstacles) {
    if (o.shape == StaticObstacle::Shape::kDisc) {
      if (NormSq(o.center - p) <= r2) out.push_back({o.center, {}, o.radius, Neighbor::Kind::kStaticObstacle});
    } else {
      const Vec2 q = o.ClosestPoint(p);
      if (NormSq(q - p) <= r2) out.push_back({q, {}, 0.0, Neighbor::Kind::kStaticObstacle});
    }
  }
}

Vec2 World::ClampVelocity(Vec2 v, const TableI& t) {
  v.x = std::clamp(v.x, t.v_min, t.v_max);
  v.y = std::clamp(v.y, t.v_min, t.v_max);
  return ClampNorm(v, t.v_max);
}

StepEvents World::Step(std::span<const Vec2> velocities) {
  const double dt = config_.world.dt;
  for (size_t i = 0; i < s_.robots.size(); ++i) {
    Robot& r = s_.robots[i];
    if (!r.active()) {
      r.velocity = {};
      continue;
    }
    if (!cars_.empty()) {
      // Kinematic bicycle: the controller turns the command into speed and steering.
      const Vec2 command = i < velocities.size() ? velocities[i] : Vec2{};
      const AckermannCommand u = cars_[i].Compute({r.heading}, command, dt);
      AdvanceBicycle(r.position, r.heading, u.speed, u.yaw_rate, dt);
      r.heading = WrapAngle(r.heading);
      r.velocity = FromPolar(u.speed, r.heading);
      r.path_length += std::abs(u.speed) * dt;
      continue;
    }
    const Vec2 v = i < velocities.size() ? ClampVelocity(velocities[i], config_.table) : Vec2{};
    r.velocity = v;
    if (NormSq(v) > 1e-12) r.heading = Angle(v);
    r.position += v * dt;
    r.path_length += Norm(v) * dt;
  }
  MoveObstacles(dt);
  time_ += dt;
  ++steps_;
  for (size_t i = 0; i < s_.robots.size(); ++i) robot_pos_[i] = s_.robots[i].position;
  grid_.Build(robot_pos_);
  StepEvents ev;
  DetectEvents(ev);
  return ev;
}

void World::MoveObstacles(double dt) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::exponential_distribution<double> turn(1.0 / config_.world.obstacle_turn_mean);
  const double half = s_.map_size / 2.0;
  for (DynamicObstacle& o : s_.dynamic_obstacles) {
    if (time_ >= o.next_turn) {
      o.velocity = FromPolar(o.speed, angle(rng_));
      o.next_turn = time_ + turn(rng_);
    }
    o.position += o.velocity * dt;
    // Reflect at the map edge.
    for (double* c : {&o.position.x, &o.position.y}) {
      double* v = c == &o.position.x ? &o.velocity.x : &o.velocity.y;
      const double lim = half - o.radius;
      if (*c > lim) { *c = 2 * lim - *c; *v = -std::abs(*v); }
      if (*c < -lim) { *c = -2 * lim - *c; *v = std::abs(*v); }
    }
  }
}

void World::DetectEvents(StepEvents& ev) {
  const int n = static_cast<int>(s_.robots.size());
  std::vector<char> hit(n, 0);
  const double max_r = config_.world.robot_radius;
  for (int i = 0; i < n; ++i) {
    const Robot& a = s_.robots[i];
    query_.clear();
    grid_.Query(a.position, a.radius + max_r + 1.0, query_);
    for (int j : query_) {
      if (j <= i) continue;
      const Robot& b = s_.robots[j];
      const double gap = Norm(a.position - b.position) - a.radius - b.radius;
      min_separation_ = std::min(min_separation_, gap);
      // A collision needs at least one robot that is still moving; frozen robots are already counted.
      if (gap < 0.0 && (a.active() || b.active())) hit[i] = hit[j] = 1;
    }
    for (const DynamicObstacle& o : s_.dynamic_obstacles) {
      const double gap = Norm(a.position - o.position) - a.radius - o.radius;
      min_separation_ = std::min(min_separation_, gap);
      if (gap < 0.0 && a.active()) hit[i] = 1;
    }
    for (const StaticObstacle& o : s_.static_obstacles) {
      const double gap = o.Distance(a.position) - a.radius;
      min_separation_ = std::min(min_separation_, gap);
      if (gap < 0.0 && a.active()) hit[i] = 1;
    }
  }
  for (int i = 0; i < n; ++i) overlap_steps_ += hit[i];
  if (!config_.world.stop_on_collision) std::fill(hit.begin(), hit.end(), 0);
  for (int i = 0; i < n; ++i) {
    Robot& r = s_.robots[i];
    if (hit[i] && !r.collided) {
      if (r.active()) ev.collided.push_back(i);
      r.collided = r.active() ? true : r.collided;
      any_collision_ = true;
      r.velocity = {};
    }
    if (r.active() && Norm(r.position - r.goal) <= config_.table.R_goal) {
      r.arrived = true;
      r.arrival_time = time_;
      r.velocity = {};
      ev.arrived.push_back(i);
    }
  }
}

TrialStatus World::status() const {
  if (any_collision_) return TrialStatus::kCollision;
  if (std::all_of(s_.robots.begin(), s_.robots.end(), [](const Robot& r) { return r.arrived; }))
    return TrialStatus::kSuccess;
  if (time_ >= s_.time_limit - 1e-9) return TrialStatus::kTimeout;
  return TrialStatus::kRunning;
}

}  // namespace swarmnav
