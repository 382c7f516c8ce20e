#include "world/scenario.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace swarmnav {

void ValidateSpec(const ScenarioSpec& spec) {
  // Upper limits keep a run bounded in time and memory (2e9 robots or an infinite map would hang).
  if (spec.robots < 1) throw InputError("--robots: must be >= 1 (got " + std::to_string(spec.robots) + ")");
  if (spec.robots > kMaxScenarioRobots)
    throw InputError("--robots: must be <= " + std::to_string(kMaxScenarioRobots) + " (got " + std::to_string(spec.robots) + ")");
  if (!(spec.map_size > 0.0)) throw InputError("--map: must be > 0 (got " + std::to_string(spec.map_size) + ")");
  if (!(spec.map_size <= kMaxScenarioMap))
    throw InputError("--map: must be a finite size <= " + std::to_string(static_cast<int>(kMaxScenarioMap)) + " m (got " +
                     std::to_string(spec.map_size) + ")");
  if (spec.dynamic_obstacles < 0) throw InputError("--obstacles: must be >= 0");
  if (spec.dynamic_obstacles > kMaxScenarioRobots)
    throw InputError("--obstacles: must be <= " + std::to_string(kMaxScenarioRobots));
  if (spec.static_obstacles < 0) throw InputError("--static-obstacles: must be >= 0");
  if (spec.static_obstacles > kMaxScenarioRobots)
    throw InputError("--static-obstacles: must be <= " + std::to_string(kMaxScenarioRobots));
  if (spec.layout != "circle" && spec.layout != "random" && spec.layout != "corridor")
    throw InputError("--layout: unknown layout '" + spec.layout + "' (expected circle, random or corridor)");
  if (!(spec.start_jitter >= 0.0 && spec.start_jitter <= 1.0))
    throw InputError("--start-jitter: must be in [0, 1] m (got " + std::to_string(spec.start_jitter) + ")");
  if (spec.start_jitter > 0.0 && spec.layout != "circle")
    throw InputError("--start-jitter moves the circle's starts; it does not apply to --layout " + spec.layout);
  if (spec.layout == "corridor" && spec.map_size < 2.0)
    throw InputError("--map: the corridor layout needs L >= 2 m (got " + std::to_string(spec.map_size) + ")");
}

void SetTimeLimit(Scenario& s, const Config& c) {
  double longest = 0.0;
  for (const Robot& r : s.robots) longest = std::max(longest, Norm(r.goal - r.start));
  s.time_limit = c.world.time_limit_factor * longest / c.world.MaxSpeed(c.table.v_max) + c.world.time_limit_slack;
}

namespace {

Robot MakeRobot(Vec2 start, Vec2 goal, const Config& c) {
  Robot r;
  r.position = r.start = start;
  r.goal = goal;
  r.radius = c.world.robot_radius;
  r.heading = Angle(goal - start);
  return r;
}

DynamicObstacle MakeObstacle(Vec2 p, const Config& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> speed(c.world.obstacle_speed_min, c.world.obstacle_speed_max);
  std::exponential_distribution<double> turn(1.0 / c.world.obstacle_turn_mean);
  DynamicObstacle o;
  o.position = p;
  o.radius = c.world.obstacle_radius;
  o.speed = speed(rng);
  o.velocity = FromPolar(o.speed, angle(rng));
  o.next_turn = turn(rng);
  return o;
}

bool FarFromAll(Vec2 p, const std::vector<Vec2>& others, double min_dist) {
  return std::all_of(others.begin(), others.end(), [&](Vec2 q) { return NormSq(p - q) >= min_dist * min_dist; });
}

// Rejection sampling with a bounded number of tries; the last draw is kept when the map is too crowded.
template <typename Draw>
Vec2 Place(Draw draw, const std::vector<Vec2>& avoid, double min_dist, std::mt19937_64& rng) {
  Vec2 p = draw(rng);
  for (int tries = 0; tries < 1000 && !FarFromAll(p, avoid, min_dist); ++tries) p = draw(rng);
  return p;
}

// A point uniform in the disc of radius `radius` about the origin (√u radial scaling).
Vec2 DrawInDisc(double radius, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = radius * std::sqrt(unit(rng)), a = 2.0 * M_PI * unit(rng);
  return FromPolar(r, a);
}

StaticObstacle Disc(Vec2 center, double radius) {
  StaticObstacle o;
  o.shape = StaticObstacle::Shape::kDisc;
  o.center = center;
  o.radius = radius;
  return o;
}

}  // namespace

Scenario MakeScenario(const ScenarioSpec& spec, const Config& c, uint64_t seed) {
  ValidateSpec(spec);
  std::mt19937_64 rng(seed);
  Scenario s;
  s.layout = spec.layout;
  s.map_size = spec.map_size;
  const double half = spec.map_size / 2.0;
  std::vector<Vec2> taken;  // starts and goals, kept clear of obstacles
  const double inner = 0.6 * half;
  auto draw_inner = [&](std::mt19937_64& g) { return DrawInDisc(inner, g); };
  // Where dynamic obstacles start: the inner disc of radius 0.6·L/2 (the corridor: inside it).
  std::function<Vec2(std::mt19937_64&)> draw_dynamic = draw_inner;
  if (spec.layout == "circle") {
    for (int i = 0; i < spec.robots; ++i) {
      const double a = 2.0 * M_PI * i / spec.robots;
      Vec2 start = FromPolar(half, a);
      if (spec.start_jitter > 0.0) start += DrawInDisc(spec.start_jitter, rng);  // no draw at 0
      s.robots.push_back(MakeRobot(start, -start, c));
      taken.push_back(start);
    }
    // Static discs in the inner disc of radius 0.6·L/2 (as the MuJoCo scene generator places them),
    // clear of starts, goals and each other. No random numbers are drawn when there are none, so
    // circle scenarios without static discs are unchanged.
    std::uniform_real_distribution<double> rad(0.2, 0.4);
    std::vector<Vec2> placed = taken;
    for (const Robot& r : s.robots) placed.push_back(r.goal);
    for (int i = 0; i < spec.static_obstacles; ++i) {
      const double radius = rad(rng);
      s.static_obstacles.push_back(Disc(Place(draw_inner, placed, radius + 0.6, rng), radius));
      placed.push_back(s.static_obstacles.back().center);
    }
  } else if (spec.layout == "corridor") {
    // After the MuJoCo corridor scene (models/scenes/README.md): a corridor along x of width W drawn in
    // [1.2, 1.8] m, walled on each side by two 0.1 m thick boxes over x in [−0.3 L, 0.3 L] with a
    // 0.2 m gap between them. Even robots start 0.4 m in from the left end of the map, odd ones from
    // the right, in rows of at most 2 across the corridor (lanes W − 0.3 m apart over the width, rows
    // 0.5 m apart along x); each goal is its start mirrored in x, so robots in a lane meet head-on.
    // Static discs are not added (the walls are the static obstacles).
    std::uniform_real_distribution<double> width(1.2, 1.8);
    const double w = width(rng), span = 0.6 * spec.map_size;
    const int left = (spec.robots + 1) / 2, right = spec.robots / 2;
    auto place = [&](int k, int n, double x_end, double dir) {
      const int row = k / 2, col = k % 2, in_row = std::min(2, n - row * 2);
      const double lane = w - 0.3;
      return Vec2{x_end + dir * 0.5 * row, -lane / 2 + lane * (col + 0.5) / in_row};
    };
    int li = 0, ri = 0;
    for (int i = 0; i < spec.robots; ++i) {
      const Vec2 start = i % 2 == 0 ? place(li++, left, -half + 0.4, 1.0) : place(ri++, right, half - 0.4, -1.0);
      s.robots.push_back(MakeRobot(start, {-start.x, start.y}, c));
      taken.push_back(start);
      taken.push_back({-start.x, start.y});
    }
    for (double side : {1.0, -1.0})
      for (int k = 0; k < 2; ++k) {
        StaticObstacle o;
        o.shape = StaticObstacle::Shape::kBox;
        o.center = {-span / 2 + span * (k + 0.5) / 2, side * (w / 2 + 0.05)};
        o.half_extents = {(span / 2 - 0.2) / 2, 0.05};
        s.static_obstacles.push_back(o);
      }
    draw_dynamic = [span, w](std::mt19937_64& g) {
      std::uniform_real_distribution<double> ux(-span / 2, span / 2), uy(-w / 2 + 0.15, w / 2 - 0.15);
      const double x = ux(g);
      return Vec2{x, uy(g)};
    };
  } else {  // random
    std::uniform_real_distribution<double> u(-half + c.world.robot_radius, half - c.world.robot_radius);
    auto draw = [&](std::mt19937_64& g) { return Vec2{u(g), u(g)}; };
    std::vector<Vec2> starts, goals;
    for (int i = 0; i < spec.robots; ++i) {
      starts.push_back(Place(draw, starts, 4.0 * c.world.robot_radius, rng));
      goals.push_back(Place(draw, goals, 4.0 * c.world.robot_radius, rng));
      s.robots.push_back(MakeRobot(starts.back(), goals.back(), c));
    }
    taken = starts;
    taken.insert(taken.end(), goals.begin(), goals.end());
    std::uniform_real_distribution<double> rad(0.2, 0.4);
    for (int i = 0; i < spec.static_obstacles; ++i) {
      const double radius = rad(rng);
      s.static_obstacles.push_back(Disc(Place(draw, taken, radius + 3.0 * c.world.robot_radius, rng), radius));
    }
  }
  // Dynamic obstacles clear of the starts (and goals).
  for (int i = 0; i < spec.dynamic_obstacles; ++i) {
    const Vec2 p = Place(draw_dynamic, taken, 1.0, rng);
    s.dynamic_obstacles.push_back(MakeObstacle(p, c, rng));
  }
  SetTimeLimit(s, c);
  return s;
}

}  // namespace swarmnav
