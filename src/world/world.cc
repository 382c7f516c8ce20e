#include "world/world.h"

#include <algorithm>
#include <cmath>

namespace swarmnav {

const char* HitKindName(HitKind k) {
  switch (k) {
    case HitKind::kRobot: return "robot";
    case HitKind::kDynamicObstacle: return "dynamic_obstacle";
    case HitKind::kStaticObstacle: return "static_obstacle";
  }
  return "robot";
}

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
    // Cells of half the sensing range: a k-nearest query in a crowd stops within a few cells, a radius
    // query over r_max visits at most 5 x 5 (measured on the ORCA classic circle and 60-robot rows).
    : s_(std::move(scenario)), config_(std::move(config)), rng_(seed), grid_(std::max(config_.table.r_max / 2.0, 0.5)) {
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

Neighbor World::RobotNeighbor(int j) const {
  const Robot& o = s_.robots[j];
  // A robot parked at its goal (or frozen after a collision) no longer reacts: it is a static obstacle.
  return {o.position, o.velocity, o.radius, o.active() ? Neighbor::Kind::kRobot : Neighbor::Kind::kStaticObstacle};
}

Neighbor World::DynamicNeighbor(int d) const {
  const DynamicObstacle& o = s_.dynamic_obstacles[d];
  return {o.position, o.velocity, o.radius, Neighbor::Kind::kDynamicObstacle};
}

Neighbor World::StaticNeighbor(int s, Vec2 p) const {
  const StaticObstacle& o = s_.static_obstacles[s];
  if (o.shape == StaticObstacle::Shape::kDisc) return {o.center, {}, o.radius, Neighbor::Kind::kStaticObstacle};
  return {o.ClosestPoint(p), {}, 0.0, Neighbor::Kind::kStaticObstacle};  // a box: its closest point
}

void World::Perceive(int i, std::vector<Neighbor>& out, double range) const {
  out.clear();
  if (range < 0.0) range = config_.table.r_max;
  const Vec2 p = s_.robots[i].position;
  query_.clear();
  grid_.Query(p, range, query_);
  std::sort(query_.begin(), query_.end());  // deterministic order whatever the grid layout
  for (int j : query_)
    if (j != i) out.push_back(RobotNeighbor(j));
  const double r2 = range * range;
  for (int d = 0; d < static_cast<int>(s_.dynamic_obstacles.size()); ++d)
    if (NormSq(s_.dynamic_obstacles[d].position - p) <= r2) out.push_back(DynamicNeighbor(d));
  for (int s = 0; s < static_cast<int>(s_.static_obstacles.size()); ++s) {
    const Neighbor nb = StaticNeighbor(s, p);
    if (NormSq(nb.position - p) <= r2) out.push_back(nb);
  }
}

void World::PerceiveNearest(int i, int k, std::vector<Neighbor>& out, double range) const {
  out.clear();
  if (k <= 0) return;
  if (range < 0.0) range = config_.table.r_max;
  const Vec2 p = s_.robots[i].position;
  const double r2 = range * range;
  // Keys in Perceive's order: robot j -> j, dynamic obstacle d -> n + d, static obstacle s -> n + D + s.
  const int n = static_cast<int>(s_.robots.size());
  const int n_dyn = static_cast<int>(s_.dynamic_obstacles.size());
  // At most min(k, n) robots per answer (the stride): a k of "all of them" keeps n per robot, not k.
  const size_t stride = static_cast<size_t>(std::min(k, n));
  if (k != last_k_ || range != last_range_ || last_count_.size() != static_cast<size_t>(n)) {
    last_k_ = k;
    last_range_ = range;
    last_count_.assign(n, 0);
    last_nearest_.resize(static_cast<size_t>(n) * stride);
  }
  int* last = last_nearest_.data() + static_cast<size_t>(i) * stride;
  // The k nearest robots, (distance², index) ascending; last time's as the hint.
  grid_.Nearest(p, range, k, i, nearest_, std::span<const int>(last, static_cast<size_t>(last_count_[i])));
  const size_t robots_found = nearest_.size();
  for (size_t j = 0; j < robots_found; ++j) last[j] = nearest_[j].second;
  last_count_[i] = static_cast<int>(robots_found);
  for (int d = 0; d < n_dyn; ++d) {
    const double d2 = NormSq(s_.dynamic_obstacles[d].position - p);
    if (d2 <= r2) nearest_.emplace_back(d2, n + d);
  }
  for (int s = 0; s < static_cast<int>(s_.static_obstacles.size()); ++s) {
    const double d2 = NormSq(StaticNeighbor(s, p).position - p);
    if (d2 <= r2) nearest_.emplace_back(d2, n + n_dyn + s);
  }
  if (nearest_.size() > robots_found) {  // merge in the obstacles: the k smallest (distance², key)
    const size_t keep = std::min<size_t>(nearest_.size(), static_cast<size_t>(k));
    std::partial_sort(nearest_.begin(), nearest_.begin() + keep, nearest_.end());
    nearest_.resize(keep);
  }
  for (const auto& [d2, key] : nearest_)
    out.push_back(key < n ? RobotNeighbor(key) : key < n + n_dyn ? DynamicNeighbor(key - n) : StaticNeighbor(key - n - n_dyn, p));
}

void World::Respawn(int i) {
  Robot& r = s_.robots[i];
  r.position = r.start;
  r.velocity = {};
  r.heading = Angle(r.goal - r.start);
  r.arrived = r.collided = false;
  r.arrival_time = -1.0;
  r.path_length = 0.0;
  if (!cars_.empty()) cars_[i].Reset();
  robot_pos_[i] = r.position;
  grid_.Build(robot_pos_);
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
    if (!o.track.empty()) {  // a recorded walk: no draws, so the other obstacles' walks are unchanged
      const Vec2 next = o.track[std::min(o.track.size() - 1, static_cast<size_t>(steps_) + 1)];
      o.velocity = (next - o.position) / dt;
      o.position = next;
      continue;
    }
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
  std::vector<char>& hit = hit_;  // reused, as deepest_
  hit.assign(n, 0);
  // The deepest overlap of each robot this step (what it hit), for its CollisionRecord.
  std::vector<CollisionRecord>& deepest = deepest_;  // reused: DetectEvents runs every step
  deepest.assign(n, CollisionRecord{});
  // Equal depths: the first kind (robot, dynamic, static), then the lowest index, whatever order the
  // grid lists the robots in.
  auto note = [&](int i, HitKind kind, int other, double gap) {
    const CollisionRecord& d = deepest[i];
    if (d.other < 0 || -gap > d.depth ||
        (-gap == d.depth && std::pair(static_cast<int>(kind), other) < std::pair(static_cast<int>(d.other_kind), d.other))) {
      deepest[i].other_kind = kind;
      deepest[i].other = other;
      deepest[i].depth = -gap;
    }
  };
  const double max_r = config_.world.robot_radius;
  const double margin = config_.world.collision_margin;
  const double obstacle_margin = config_.world.ObstacleMargin();
  for (int i = 0; i < n; ++i) {
    const Robot& a = s_.robots[i];
    grid_.ForEachWithin(a.position, a.radius + max_r + 1.0, [&](int j, Vec2) {
      if (j <= i) return;
      const Robot& b = s_.robots[j];
      // Only a gap below the smallest so far or the margin matters: skip the square root for pairs
      // clearly farther apart (the slack keeps the exact test below the one that decides).
      const double reach = std::max(min_separation_, margin) + a.radius + b.radius;
      if (reach > 0.0 && NormSq(a.position - b.position) > reach * reach * (1.0 + 1e-9) + 1e-12) return;
      const double gap = Norm(a.position - b.position) - a.radius - b.radius;
      min_separation_ = std::min(min_separation_, gap);
      // A collision needs at least one robot that is still moving; frozen robots are already counted.
      if (gap < margin && (a.active() || b.active())) {
        hit[i] = hit[j] = 1;
        note(i, HitKind::kRobot, j, gap);
        note(j, HitKind::kRobot, i, gap);
      }
    });
    for (size_t k = 0; k < s_.dynamic_obstacles.size(); ++k) {
      const DynamicObstacle& o = s_.dynamic_obstacles[k];
      const double gap = Norm(a.position - o.position) - a.radius - o.radius;
      min_separation_ = std::min(min_separation_, gap);
      if (gap < obstacle_margin && a.active()) {
        hit[i] = 1;
        note(i, HitKind::kDynamicObstacle, static_cast<int>(k), gap);
      }
    }
    for (size_t k = 0; k < s_.static_obstacles.size(); ++k) {
      const double gap = s_.static_obstacles[k].Distance(a.position) - a.radius;
      min_separation_ = std::min(min_separation_, gap);
      if (gap < obstacle_margin && a.active()) {
        hit[i] = 1;
        note(i, HitKind::kStaticObstacle, static_cast<int>(k), gap);
      }
    }
  }
  for (int i = 0; i < n; ++i) overlap_steps_ += hit[i];
  if (!config_.world.stop_on_collision) std::fill(hit.begin(), hit.end(), 0);
  // Records first, while every robot still has this step's velocity (RankBefore moves them back by it).
  for (int i = 0; i < n; ++i) {
    const Robot& r = s_.robots[i];
    if (!hit[i] || r.collided || !r.active()) continue;
    CollisionRecord c = deepest[i];
    c.time = time_;
    c.robot = i;
    c.position = r.position;
    c.speed = Norm(r.velocity);
    c.rank_before = RankBefore(i, c.other_kind, c.other);
    collisions_.push_back(c);
  }
  for (int i = 0; i < n; ++i) {
    Robot& r = s_.robots[i];
    if (hit[i] && !r.collided) {
      if (r.active()) ev.collided.push_back(i);
      r.collided = r.active() ? true : r.collided;
      any_collision_ = true;
      r.velocity = {};
    }
    // The square root only near the goal: farther (a radius whose square neither under- nor overflows),
    // |p - goal| > R_goal whatever the rounding.
    const double goal = config_.table.R_goal;
    const bool far = goal > 1e-140 && goal < 1e140 && NormSq(r.position - r.goal) > goal * goal * (1.0 + 1e-9);
    if (r.active() && !far && Norm(r.position - r.goal) <= goal) {
      r.arrived = true;
      r.arrival_time = time_;
      r.velocity = {};
      ev.arrived.push_back(i);
    }
  }
}

int World::RankBefore(int robot, HitKind kind, int other) const {
  // Positions one step back (robots and dynamic obstacles moved back by their velocity of this step).
  const double dt = steps_ > 0 ? config_.world.dt : 0.0;
  const Robot& me = s_.robots[robot];
  const Vec2 p = me.position - me.velocity * dt;
  auto robot_d2 = [&](int j) {
    const Robot& o = s_.robots[j];
    return NormSq(o.position - o.velocity * dt - p);
  };
  auto dynamic_d2 = [&](int k) {
    const DynamicObstacle& o = s_.dynamic_obstacles[k];
    return NormSq(o.position - o.velocity * dt - p);
  };
  auto static_d2 = [&](int k) {
    const StaticObstacle& o = s_.static_obstacles[k];
    return NormSq((o.shape == StaticObstacle::Shape::kDisc ? o.center : o.ClosestPoint(p)) - p);
  };
  const double target = kind == HitKind::kRobot ? robot_d2(other)
                        : kind == HitKind::kDynamicObstacle ? dynamic_d2(other)
                                                            : static_d2(other);
  const double r2 = config_.table.r_max * config_.table.r_max;
  if (target > r2) return -1;
  int rank = 0;
  for (int j = 0; j < static_cast<int>(s_.robots.size()); ++j)
    if (j != robot && !(kind == HitKind::kRobot && j == other) && robot_d2(j) < target) ++rank;
  for (int k = 0; k < static_cast<int>(s_.dynamic_obstacles.size()); ++k)
    if (!(kind == HitKind::kDynamicObstacle && k == other) && dynamic_d2(k) < target) ++rank;
  for (int k = 0; k < static_cast<int>(s_.static_obstacles.size()); ++k)
    if (!(kind == HitKind::kStaticObstacle && k == other) && static_d2(k) < target) ++rank;
  return rank;
}

TrialStatus World::status() const {
  if (any_collision_) return TrialStatus::kCollision;
  if (std::all_of(s_.robots.begin(), s_.robots.end(), [](const Robot& r) { return r.arrived; }))
    return TrialStatus::kSuccess;
  if (time_ >= s_.time_limit - 1e-9) return TrialStatus::kTimeout;
  return TrialStatus::kRunning;
}

}  // namespace swarmnav
