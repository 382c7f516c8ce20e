#include "world/world.h"

#include "dist/engine_bytes.h"
#include "world/scenario.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>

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
    : s_(std::move(scenario)), config_(std::move(config)), rng_(seed), noise_key_(seed ^ 0x6e6f697365ULL), grid_(std::max(config_.table.r_max / 2.0, 0.5)) {
  if (config_.world.ackermann()) cars_.assign(s_.robots.size(), MakeCar());
  robot_pos_.resize(s_.robots.size());
  for (size_t i = 0; i < s_.robots.size(); ++i) robot_pos_[i] = s_.robots[i].position;
  grid_.Build(robot_pos_);
  StepEvents ignored;
  DetectEvents(ignored);  // overlapping starts count as collisions at t = 0
}

AckermannController World::MakeCar() const {
  AckermannParams p;
  p.max_speed = config_.world.car_max_speed;
  p.max_yaw_rate = config_.world.car_max_yaw_rate;
  p.max_accel = config_.world.car_max_accel;
  p.wheelbase = config_.world.car_wheelbase;
  p.max_steer = config_.world.car_max_steer;
  p.max_steer_rate = config_.world.car_max_steer_rate;
  return AckermannController::Create(p);
}

namespace {

// Field by field (never a struct's bytes: its padding would make equal states differ in the file).
bool GetBool(dist::ByteReader& in) {
  const auto b = in.Get<uint8_t>();  // Put(bool) wrote one byte, 0 or 1
  if (b > 1) throw std::runtime_error("world state: a flag byte is " + std::to_string(b) + ", not 0 or 1");
  return b == 1;
}
void PutRobot(dist::ByteWriter& out, const Robot& r) {
  out.Put(r.position).Put(r.velocity).Put(r.heading).Put(r.start).Put(r.goal).Put(r.radius).Put(r.arrived)
      .Put(r.collided).Put(r.arrival_time).Put(r.path_length);
}
Robot GetRobot(dist::ByteReader& in) {
  Robot r;
  r.position = in.Get<Vec2>();
  r.velocity = in.Get<Vec2>();
  r.heading = in.Get<double>();
  r.start = in.Get<Vec2>();
  r.goal = in.Get<Vec2>();
  r.radius = in.Get<double>();
  r.arrived = GetBool(in);
  r.collided = GetBool(in);
  r.arrival_time = in.Get<double>();
  r.path_length = in.Get<double>();
  return r;
}
void PutDynamic(dist::ByteWriter& out, const DynamicObstacle& o) {
  out.Put(o.position).Put(o.velocity).Put(o.radius).Put(o.speed).Put(o.next_turn);
  out.Put(static_cast<unsigned long long>(o.track.size()));
  for (const Vec2& q : o.track) out.Put(q);
}
unsigned long long GetCount(dist::ByteReader& in, unsigned long long limit, const char* what);
DynamicObstacle GetDynamic(dist::ByteReader& in) {
  DynamicObstacle o;
  o.position = in.Get<Vec2>();
  o.velocity = in.Get<Vec2>();
  o.radius = in.Get<double>();
  o.speed = in.Get<double>();
  o.next_turn = in.Get<double>();
  o.track.resize(GetCount(in, 1ULL << 24, "track point"));
  for (Vec2& q : o.track) q = in.Get<Vec2>();
  return o;
}
void PutStatic(dist::ByteWriter& out, const StaticObstacle& o) {
  out.Put(static_cast<int>(o.shape)).Put(o.center).Put(o.radius).Put(o.half_extents);
}
StaticObstacle GetStatic(dist::ByteReader& in) {
  StaticObstacle o;
  const int shape = in.Get<int>();
  if (shape != static_cast<int>(StaticObstacle::Shape::kDisc) && shape != static_cast<int>(StaticObstacle::Shape::kBox))
    throw std::runtime_error("world state: unknown static obstacle shape " + std::to_string(shape));
  o.shape = static_cast<StaticObstacle::Shape>(shape);
  o.center = in.Get<Vec2>();
  o.radius = in.Get<double>();
  o.half_extents = in.Get<Vec2>();
  return o;
}
void PutRecord(dist::ByteWriter& out, const CollisionRecord& c) {
  out.Put(c.time).Put(c.robot).Put(static_cast<int>(c.other_kind)).Put(c.other).Put(c.position).Put(c.speed)
      .Put(c.depth).Put(c.rank_before);
}
CollisionRecord GetRecord(dist::ByteReader& in) {
  CollisionRecord c;
  c.time = in.Get<double>();
  c.robot = in.Get<int>();
  const int kind = in.Get<int>();
  if (kind < static_cast<int>(HitKind::kRobot) || kind > static_cast<int>(HitKind::kStaticObstacle))
    throw std::runtime_error("world state: unknown collision kind " + std::to_string(kind));
  c.other_kind = static_cast<HitKind>(kind);
  c.other = in.Get<int>();
  c.position = in.Get<Vec2>();
  c.speed = in.Get<double>();
  c.depth = in.Get<double>();
  c.rank_before = in.Get<int>();
  return c;
}
void PutCar(dist::ByteWriter& out, const AckermannControllerState& c) {
  out.Put(c.speed).Put(c.steering).Put(c.reversing).Put(c.reversed).Put(c.turning_round);
}
AckermannControllerState GetCar(dist::ByteReader& in) {
  AckermannControllerState c;
  c.speed = in.Get<double>();
  c.steering = in.Get<double>();
  c.reversing = GetBool(in);
  c.reversed = in.Get<double>();
  c.turning_round = GetBool(in);
  return c;
}
unsigned long long GetCount(dist::ByteReader& in, unsigned long long limit, const char* what) {
  const auto n = in.Get<unsigned long long>();
  if (n > limit)
    throw std::runtime_error(std::string("world state: ") + what + " count " + std::to_string(n) + " exceeds " +
                             std::to_string(limit));
  return n;
}

}  // namespace

void World::SaveState(dist::ByteWriter& out) const {
  out.Put(s_.layout).Put(s_.map_size).Put(s_.time_limit);
  out.Put(static_cast<unsigned long long>(s_.robots.size()));
  for (const Robot& r : s_.robots) PutRobot(out, r);
  out.Put(static_cast<unsigned long long>(s_.dynamic_obstacles.size()));
  for (const DynamicObstacle& o : s_.dynamic_obstacles) PutDynamic(out, o);
  out.Put(static_cast<unsigned long long>(s_.static_obstacles.size()));
  for (const StaticObstacle& o : s_.static_obstacles) PutStatic(out, o);
  dist::PutEngine(out, rng_);
  out.Put(time_).Put(steps_).Put(any_collision_).Put(min_separation_).Put(overlap_steps_);
  out.Put(static_cast<unsigned long long>(collisions_.size()));
  for (const CollisionRecord& c : collisions_) PutRecord(out, c);
  out.Put(static_cast<unsigned long long>(cars_.size()));
  for (const AckermannController& c : cars_) PutCar(out, c.state());
  if (config_.world.sensing_noise > 0) out.Put(static_cast<unsigned long long>(noise_key_));  // only then
}

void World::LoadState(dist::ByteReader& in) {
  const auto limit = static_cast<unsigned long long>(kMaxScenarioRobots);
  Scenario s;
  s.layout = in.GetString();
  s.map_size = in.Get<double>();
  s.time_limit = in.Get<double>();
  if (!(s.map_size > 0.0) || !(s.map_size <= kMaxScenarioMap))
    throw std::runtime_error("world state: map size " + std::to_string(s.map_size) + " outside (0, " +
                             std::to_string(kMaxScenarioMap) + "]");
  auto finite = [](std::initializer_list<double> values, const char* what) {
    for (double v : values)
      if (!std::isfinite(v)) throw std::runtime_error(std::string("world state: ") + what + " is not finite");
  };
  s.robots.resize(GetCount(in, limit, "robot"));
  for (Robot& r : s.robots) {
    r = GetRobot(in);
    finite({r.position.x, r.position.y, r.velocity.x, r.velocity.y, r.heading, r.start.x, r.start.y, r.goal.x,
            r.goal.y, r.radius, r.arrival_time, r.path_length},
           "a robot's state");
  }
  s.dynamic_obstacles.resize(GetCount(in, limit, "dynamic obstacle"));
  for (DynamicObstacle& o : s.dynamic_obstacles) {
    o = GetDynamic(in);
    for (const Vec2& q : o.track) {
      finite({q.x, q.y}, "a recorded track point");
    }
    finite({o.position.x, o.position.y, o.velocity.x, o.velocity.y, o.radius, o.speed, o.next_turn},
           "a dynamic obstacle's state");
  }
  s.static_obstacles.resize(GetCount(in, limit, "static obstacle"));
  for (StaticObstacle& o : s.static_obstacles) {
    o = GetStatic(in);
    finite({o.center.x, o.center.y, o.radius, o.half_extents.x, o.half_extents.y}, "a static obstacle");
  }
  const std::mt19937_64 engine = dist::GetEngine(in);
  const double time = in.Get<double>();
  const int steps = in.Get<int>();
  const bool any_collision = GetBool(in);
  const double min_separation = in.Get<double>();
  const long long overlap_steps = in.Get<long long>();
  std::vector<CollisionRecord> collisions(GetCount(in, 1ULL << 24, "collision record"));
  for (CollisionRecord& c : collisions) c = GetRecord(in);
  std::vector<AckermannControllerState> cars(GetCount(in, limit, "car"));
  for (AckermannControllerState& c : cars) c = GetCar(in);
  const uint64_t noise_key = config_.world.sensing_noise > 0 ? in.Get<unsigned long long>() : noise_key_;
  if (!std::isfinite(time) || !(time >= 0.0) || steps < 0 || overlap_steps < 0 || std::isnan(min_separation) ||
      !std::isfinite(s.time_limit))
    throw std::runtime_error("world state: clock or counters out of range");
  for (const CollisionRecord& c : collisions)
    finite({c.time, c.position.x, c.position.y, c.speed, c.depth}, "a collision record");
  for (const AckermannControllerState& c : cars) finite({c.speed, c.steering, c.reversed}, "a car controller's state");
  if (cars.size() != (config_.world.ackermann() ? s.robots.size() : 0))
    throw std::runtime_error("world state: " + std::to_string(cars.size()) + " car controllers for " +
                             std::to_string(s.robots.size()) + " robots under this config's dynamics");
  // Everything read: now replace this world's state.
  s_ = std::move(s);
  rng_ = engine;
  noise_key_ = noise_key;
  time_ = time;
  steps_ = steps;
  any_collision_ = any_collision;
  min_separation_ = min_separation;
  overlap_steps_ = overlap_steps;
  collisions_ = std::move(collisions);
  cars_.clear();
  for (const AckermannControllerState& c : cars) {
    cars_.push_back(MakeCar());
    cars_.back().Restore(c);
  }
  robot_pos_.resize(s_.robots.size());
  for (size_t i = 0; i < s_.robots.size(); ++i) robot_pos_[i] = s_.robots[i].position;
  grid_.Build(robot_pos_);
  last_count_.clear();  // PerceiveNearest's hints start afresh (speed only)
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
  const bool noisy = config_.world.sensing_noise > 0;
  const int n = static_cast<int>(s_.robots.size()), n_dyn = static_cast<int>(s_.dynamic_obstacles.size());
  for (int j : query_)
    if (j != i) {
      out.push_back(RobotNeighbor(j));
      if (noisy) AddSensingNoise(i, j, out.back());
    }
  const double r2 = range * range;
  for (int d = 0; d < n_dyn; ++d)
    if (NormSq(s_.dynamic_obstacles[d].position - p) <= r2) {
      out.push_back(DynamicNeighbor(d));
      if (noisy) AddSensingNoise(i, n + d, out.back());
    }
  for (int s = 0; s < static_cast<int>(s_.static_obstacles.size()); ++s) {
    const Neighbor nb = StaticNeighbor(s, p);
    if (NormSq(nb.position - p) <= r2) {
      out.push_back(nb);
      if (noisy) AddSensingNoise(i, n + n_dyn + s, out.back());
    }
  }
}

namespace {
uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
}  // namespace

void World::AddSensingNoise(int i, int key, Neighbor& nb) const {
  uint64_t h = SplitMix64(noise_key_ ^ SplitMix64(static_cast<uint64_t>(steps_) ^
                                                  SplitMix64((static_cast<uint64_t>(i) << 32) | static_cast<uint32_t>(key))));
  const uint64_t h2 = SplitMix64(h);
  // Box-Muller on two uniforms in (0, 1].
  const double u1 = (static_cast<double>(h >> 11) + 1.0) * 0x1.0p-53, u2 = static_cast<double>(h2 >> 11) * 0x1.0p-53;
  const double r = config_.world.sensing_noise * std::sqrt(-2.0 * std::log(u1));
  nb.position += Vec2{r * std::cos(2.0 * M_PI * u2), r * std::sin(2.0 * M_PI * u2)};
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
  for (const auto& [d2, key] : nearest_) {
    out.push_back(key < n ? RobotNeighbor(key) : key < n + n_dyn ? DynamicNeighbor(key - n) : StaticNeighbor(key - n - n_dyn, p));
    if (config_.world.sensing_noise > 0) AddSensingNoise(i, key, out.back());
  }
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
  // Robot pairs: robot i < j counts when j lies within i.radius + max_r + 1 of i. Every pair that can is
  // visited once, from a grid of cells as wide as the largest such reach; nothing below depends on the
  // order (the minimum, the flags, and `note`'s total order).
  double max_radius = 0.0;
  for (const Robot& r : s_.robots) max_radius = std::max(max_radius, r.radius);
  const double cutoff = max_radius + max_r + 1.0;
  if (cutoff != contact_cutoff_) {
    contact_cutoff_ = cutoff;
    contact_grid_ = SpatialGrid(std::max(cutoff, 0.5) * (1.0 + 1e-6));  // a pair at most one cell apart
  }
  contact_grid_.Build(robot_pos_);
  contact_grid_.ForEachPair(cutoff, [&](int i, int j, double d2) {
    const Robot& a = s_.robots[i];
    const Robot& b = s_.robots[j];
    const double radius = a.radius + max_r + 1.0;
    if (!(d2 <= radius * radius)) return;
    // Only a gap below the smallest so far or the margin matters: skip the square root for pairs
    // clearly farther apart (the slack keeps the exact test below the one that decides).
    const double reach = std::max(min_separation_, margin) + a.radius + b.radius;
    if (reach > 0.0 && d2 > reach * reach * (1.0 + 1e-9) + 1e-12) return;
    const double gap = Norm(a.position - b.position) - a.radius - b.radius;
    min_separation_ = std::min(min_separation_, gap);
    // A collision needs at least one robot that is still moving; frozen robots are already counted.
    if (gap < margin && (a.active() || b.active())) {
      hit[i] = hit[j] = 1;
      note(i, HitKind::kRobot, j, gap);
      note(j, HitKind::kRobot, i, gap);
    }
  });
  for (int i = 0; i < n; ++i) {
    const Robot& a = s_.robots[i];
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
