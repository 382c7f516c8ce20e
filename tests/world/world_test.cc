#include "world/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <random>
#include <limits>

#include "world/scenario.h"

namespace swarmnav {
namespace {

constexpr double kEps = 1e-9;

Scenario TwoRobots(Vec2 a, Vec2 ga, Vec2 b, Vec2 gb) {
  Scenario s;
  s.map_size = 10.0;
  Robot r;
  r.position = r.start = a;
  r.goal = ga;
  s.robots.push_back(r);
  r.position = r.start = b;
  r.goal = gb;
  s.robots.push_back(r);
  s.time_limit = 10.0;
  return s;
}

TEST(World, ClampVelocityEq6Bounds) {
  const TableI t;  // v_min = −1.5, v_max = 1.5
  EXPECT_EQ(World::ClampVelocity({2.0, 0.0}, t), (Vec2{1.5, 0.0}));
  // (−2, −2) → per component (−1.5, −1.5) → norm 2.1213 → scaled to 1.5: (−1.0606602, −1.0606602).
  const Vec2 v = World::ClampVelocity({-2.0, -2.0}, t);
  EXPECT_NEAR(v.x, -1.5 / std::sqrt(2.0), kEps);
  EXPECT_NEAR(v.y, -1.5 / std::sqrt(2.0), kEps);
}

TEST(World, IntegratesAndArrives) {
  World w(TwoRobots({0, 0}, {0.35, 0}, {0, 5}, {0, 6}), Config{}, 1);
  const std::vector<Vec2> cmd = {{1.0, 0.0}, {0.0, 0.0}};
  w.Step(cmd);  // x = 0.1, 0.25 from the goal
  EXPECT_NEAR(w.robots()[0].position.x, 0.1, kEps);
  EXPECT_NEAR(w.robots()[0].path_length, 0.1, kEps);
  EXPECT_FALSE(w.robots()[0].arrived);
  const StepEvents ev = w.Step(cmd);  // x = 0.2, 0.15 ≤ R_goal = 0.2 → arrived
  ASSERT_EQ(ev.arrived.size(), 1u);
  EXPECT_TRUE(w.robots()[0].arrived);
  EXPECT_NEAR(w.robots()[0].arrival_time, 0.2, kEps);
  w.Step(cmd);  // arrived robots ignore commands
  EXPECT_NEAR(w.robots()[0].position.x, 0.2, kEps);
  EXPECT_EQ(w.status(), TrialStatus::kRunning);
}

// A dynamic obstacle with a recorded track moves along it, one entry per step, its velocity the
// step's displacement / dt (0.1 s), and stays at the last entry once the track ends.
TEST(World, RecordedObstacleTrackIsFollowed) {
  Scenario s = TwoRobots({0, 0}, {3, 0}, {0, 3}, {3, 3});
  DynamicObstacle o;
  o.position = {1, 1};
  o.track = {{1, 1}, {1.1, 1}, {1.1, 1.2}};
  s.dynamic_obstacles.push_back(o);
  World w(s, Config{}, 1);
  const std::vector<Vec2> cmd = {{0.0, 0.0}, {0.0, 0.0}};
  w.Step(cmd);
  EXPECT_NEAR(w.dynamic_obstacles()[0].position.x, 1.1, kEps);
  EXPECT_NEAR(w.dynamic_obstacles()[0].velocity.x, 1.0, kEps);  // 0.1 m in 0.1 s
  w.Step(cmd);
  EXPECT_NEAR(w.dynamic_obstacles()[0].position.y, 1.2, kEps);
  EXPECT_NEAR(w.dynamic_obstacles()[0].velocity.y, 2.0, kEps);
  w.Step(cmd);
  EXPECT_NEAR(w.dynamic_obstacles()[0].position.y, 1.2, kEps);  // the track has ended
  EXPECT_NEAR(w.dynamic_obstacles()[0].velocity.y, 0.0, kEps);
}

Config CarConfig() {
  Config c;
  c.world.dynamics = "ackermann";  // car limits: 0.6 m/s, 0.5 m/s², wheelbase 0.2 m, steer 0.4173 rad at 3 rad/s
  return c;
}

TEST(World, AckermannCarAcceleratesAtItsLimit) {
  // From rest, heading 0, command (0.6, 0): the speed grows by a·dt = 0.05 per step, no steering.
  World w(TwoRobots({0, 0}, {5, 0}, {0, 5}, {5, 5}), CarConfig(), 1);
  const std::vector<Vec2> cmd = {{0.6, 0.0}, {0.0, 0.0}};
  const double speeds[] = {0.05, 0.10, 0.15};
  for (double v : speeds) {
    w.Step(cmd);
    EXPECT_NEAR(w.robots()[0].velocity.x, v, kEps);
    EXPECT_NEAR(w.robots()[0].velocity.y, 0.0, kEps);
  }
  EXPECT_NEAR(w.robots()[0].position.x, 0.005 + 0.010 + 0.015, kEps);
  EXPECT_NEAR(w.robots()[0].path_length, 0.03, kEps);
  EXPECT_EQ(w.robots()[1].position, (Vec2{0, 5}));  // a zero command keeps a car parked
}

TEST(World, AckermannCarCannotMoveSideways) {
  // Command (0, 0.6) at heading 0: heading error π/2, target speed 0.6·0.3 = 0.18 (min_speed_fraction),
  // reached at 0.05 after one step; the steering moves 3 rad/s · 0.1 s = 0.3 rad toward the limit.
  // Yaw rate ω = v·tan(δ)/L = 0.05·tan(0.3)/0.2; the car turns by ω·dt and drives along the mid heading.
  World w(TwoRobots({0, 0}, {0, 5}, {3, 3}, {5, 5}), CarConfig(), 1);
  const std::vector<Vec2> cmd = {{0.0, 0.6}, {0.0, 0.0}};
  w.Step(cmd);
  const double omega = 0.05 * std::tan(0.3) / 0.2;  // 0.077336
  const Robot& r = w.robots()[0];
  EXPECT_NEAR(r.heading, omega * 0.1, kEps);
  EXPECT_NEAR(r.position.x, 0.005 * std::cos(0.5 * omega * 0.1), kEps);
  EXPECT_NEAR(r.position.y, 0.005 * std::sin(0.5 * omega * 0.1), kEps);
  EXPECT_NEAR(Norm(r.velocity), 0.05, kEps);
  EXPECT_NEAR(Angle(r.velocity), omega * 0.1, kEps);  // along the body, never sideways
}

TEST(World, HeadOnCollisionFreezesBothAndFailsTheTrial) {
  // Centres 0.5 apart, closing at 2 m/s: after one step 0.3 < 0.2 + 0.2.
  World w(TwoRobots({0, 0}, {5, 0}, {0.5, 0}, {-5, 0}), Config{}, 1);
  const std::vector<Vec2> cmd = {{1.0, 0.0}, {-1.0, 0.0}};
  const StepEvents ev = w.Step(cmd);
  EXPECT_EQ(ev.collided.size(), 2u);
  EXPECT_TRUE(w.robots()[0].collided);
  EXPECT_EQ(w.status(), TrialStatus::kCollision);
  EXPECT_NEAR(w.min_separation(), 0.3 - 0.4, kEps);
  w.Step(cmd);
  EXPECT_NEAR(w.robots()[0].position.x, 0.1, kEps);  // frozen
  // One record per robot: each hit the other robot, at t = 0.1 s, at 1 m/s, overlapping by 0.1 m.
  ASSERT_EQ(w.collisions().size(), 2u);
  const CollisionRecord& c = w.collisions()[0];
  EXPECT_EQ(c.robot, 0);
  EXPECT_EQ(c.other_kind, HitKind::kRobot);
  EXPECT_EQ(c.other, 1);
  EXPECT_NEAR(c.time, 0.1, kEps);
  EXPECT_NEAR(c.speed, 1.0, kEps);
  EXPECT_NEAR(c.depth, 0.1, kEps);
  EXPECT_NEAR(c.position.x, 0.1, kEps);
  EXPECT_EQ(w.collisions()[1].robot, 1);
  EXPECT_EQ(w.collisions()[1].other, 0);
  EXPECT_EQ(c.rank_before, 0);  // one step earlier the other robot was its nearest (and only) neighbour
}

// Training's restart (RL-RVO's code): a collided robot goes back to its start at rest, active again, and
// the others perceive it there at once.
TEST(World, RespawnPutsACollidedRobotBackOnItsStart) {
  World w(TwoRobots({0, 0}, {5, 0}, {0.5, 0}, {-5, 0}), Config{}, 1);
  const std::vector<Vec2> cmd = {{1.0, 0.0}, {-1.0, 0.0}};
  w.Step(cmd);
  ASSERT_TRUE(w.robots()[1].collided);
  w.Respawn(1);
  const Robot& r = w.robots()[1];
  EXPECT_TRUE(r.active());
  EXPECT_EQ(r.position, (Vec2{0.5, 0}));
  EXPECT_EQ(r.velocity, (Vec2{0, 0}));
  EXPECT_NEAR(r.heading, M_PI, kEps);  // facing its goal at (−5, 0)
  EXPECT_EQ(r.path_length, 0.0);
  std::vector<Neighbor> seen;
  w.Perceive(0, seen);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].position, (Vec2{0.5, 0}));
  EXPECT_EQ(seen[0].kind, Neighbor::Kind::kRobot);  // active again: reciprocal
  const std::vector<Vec2> away = {{0.0, 0.0}, {1.0, 0.0}};
  w.Step(away);  // robot 0 stays frozen; robot 1 moves again
  EXPECT_NEAR(w.robots()[1].position.x, 0.6, kEps);
  EXPECT_TRUE(w.robots()[1].active());
}

TEST(World, CollisionRecordRanksTheHitObjectAmongTheNeighboursOneStepEarlier) {
  // Robot 0 at rest at the origin, six tiny static discs (r = 0.01) 0.25 m away on its +x side (gap
  // 0.04, no contact). A dynamic obstacle comes in from −x at 1.5 m/s, 0.15 m per step: 0.56 → 0.41
  // (gap 0.11) → 0.26 m (gap −0.04: hit at t = 0.2). One step before the hit it was 0.41 m away and the
  // six discs were nearer: rank 6, so an m = 5 observation did not hold it.
  Scenario s;
  s.map_size = 10.0;
  s.time_limit = 10.0;
  Robot me;
  me.position = me.start = {0, 0};
  me.goal = {0, 4};
  s.robots.push_back(me);
  for (int k = 0; k < 6; ++k) {
    StaticObstacle d;
    d.center = FromPolar(0.25, -0.75 + 0.3 * k);
    d.radius = 0.01;
    s.static_obstacles.push_back(d);
  }
  DynamicObstacle ob;
  ob.position = {-0.56, 0.0};
  ob.velocity = {1.5, 0.0};
  ob.next_turn = 1e9;
  s.dynamic_obstacles.push_back(ob);
  World w(s, Config{}, 1);
  const std::vector<Vec2> still(1, Vec2{});
  w.Step(still);
  ASSERT_TRUE(w.collisions().empty());
  w.Step(still);
  ASSERT_EQ(w.collisions().size(), 1u);
  const CollisionRecord& c = w.collisions()[0];
  EXPECT_EQ(c.other_kind, HitKind::kDynamicObstacle);
  EXPECT_NEAR(c.time, 0.2, kEps);
  EXPECT_NEAR(c.depth, 0.04, kEps);
  EXPECT_EQ(c.rank_before, 6);
}

TEST(World, CollisionMarginCountsNearMissesAsCollisions) {
  // Centres 0.43 apart at rest: gap 0.03. No collision at contact (margin 0); with a 0.05 m margin
  // both robots collide at t = 0 (the training rule, training.collision_margin).
  const Scenario s = TwoRobots({0, 0}, {5, 0}, {0.43, 0}, {-5, 0});
  EXPECT_EQ(World(s, Config{}, 1).status(), TrialStatus::kRunning);
  Config c;
  c.world.collision_margin = 0.05;
  const World w(s, c, 1);
  EXPECT_EQ(w.status(), TrialStatus::kCollision);
  ASSERT_EQ(w.collisions().size(), 2u);
  EXPECT_NEAR(w.collisions()[0].depth, -0.03, kEps);  // depth is −gap: 3 cm short of contact
  EXPECT_NEAR(w.min_separation(), 0.03, kEps);
}

// A training obstacle margin separate from the robot margin: 0.12 m from an obstacle collides under an
// obstacle margin of 0.15 m, while two robots 0.12 m apart do not under a collision margin of 0.05 m.
TEST(World, ObstacleMarginAppliesToObstaclesOnly) {
  Scenario s = TwoRobots({0, 0}, {5, 0}, {0.52, 0}, {5, 1});  // surface gap 0.12 m
  DynamicObstacle o;
  o.position = {0, -0.42};  // gap to robot 0: 0.42 − 0.2 − 0.1 = 0.12 m
  o.radius = 0.1;
  o.speed = 0.0;
  o.next_turn = 1e9;
  s.dynamic_obstacles.push_back(o);
  Config c;
  c.world.collision_margin = 0.05;
  c.world.obstacle_margin = 0.15;
  World w(s, c, 1);
  const std::vector<CollisionRecord>& hits = w.collisions();
  ASSERT_EQ(hits.size(), 1u);  // robot 0 on the obstacle; the robots' 0.12 m gap is above 0.05
  EXPECT_EQ(hits[0].robot, 0);
  EXPECT_EQ(hits[0].other_kind, HitKind::kDynamicObstacle);
  c.world.obstacle_margin = -1.0;  // falls back to collision_margin: nothing collides
  EXPECT_TRUE(World(s, c, 1).collisions().empty());
}

// Robot-robot contacts against a brute force over every pair, in crowded random worlds with mixed radii
// and a margin: which robots collide, what each record names (the deepest overlap, ties to the lower
// index) and the smallest gap (over the pairs within r_i + robot_radius + 1 of the lower index i).
TEST(World, RobotContactsMatchABruteForceOverEveryPair) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const double radii[] = {0.2, 0.15, 0.35};
  for (int trial = 0; trial < 20; ++trial) {
    Scenario s;
    s.map_size = 10.0;
    s.time_limit = 10.0;
    const int n = 40 + trial * 5;
    for (int i = 0; i < n; ++i) {
      Robot r;
      r.position = r.start = {u(rng), u(rng)};
      r.goal = {u(rng), u(rng)};
      r.radius = radii[i % 3];
      s.robots.push_back(r);
    }
    Config c;
    c.world.collision_margin = 0.05 * (trial % 3);
    const World w(s, c, 1);
    // The brute force: every pair i < j.
    std::vector<CollisionRecord> deepest(n);
    double min_gap = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const Robot& a = s.robots[i];
        const Robot& b = s.robots[j];
        const double reach = a.radius + c.world.robot_radius + 1.0;
        if (NormSq(b.position - a.position) > reach * reach) continue;
        const double gap = Norm(a.position - b.position) - a.radius - b.radius;
        min_gap = std::min(min_gap, gap);
        if (!(gap < c.world.collision_margin)) continue;
        for (auto [me, other] : {std::pair{i, j}, std::pair{j, i}})
          if (deepest[me].other < 0 || -gap > deepest[me].depth || (-gap == deepest[me].depth && other < deepest[me].other)) {
            deepest[me].other = other;
            deepest[me].depth = -gap;
          }
      }
    EXPECT_EQ(w.min_separation(), min_gap) << "trial " << trial;
    std::vector<CollisionRecord> want;
    for (int i = 0; i < n; ++i)
      if (deepest[i].other >= 0) {
        want.push_back(deepest[i]);
        want.back().robot = i;
      }
    ASSERT_EQ(w.collisions().size(), want.size()) << "trial " << trial;
    ASSERT_GT(want.size(), 0u);
    for (size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(w.collisions()[k].robot, want[k].robot) << "trial " << trial << " record " << k;
      EXPECT_EQ(w.collisions()[k].other_kind, HitKind::kRobot);
      EXPECT_EQ(w.collisions()[k].other, want[k].other) << "trial " << trial << " record " << k;
      EXPECT_EQ(w.collisions()[k].depth, want[k].depth) << "trial " << trial << " record " << k;
    }
  }
}

TEST(World, CollisionRecordNamesTheDeepestOverlap) {
  // Robot 0 at rest overlaps a static disc by 0.05 m and a dynamic obstacle by 0.15 m: the record
  // names the dynamic obstacle (the deeper one).
  Scenario s = TwoRobots({0, 0}, {5, 0}, {0, 5}, {0, 6});
  StaticObstacle disc;
  disc.center = {0.45, 0.0};
  disc.radius = 0.3;  // gap 0.45 − 0.3 − 0.2 = −0.05
  s.static_obstacles.push_back(disc);
  DynamicObstacle o;
  o.position = {-0.15, 0.0};  // gap 0.15 − 0.1 − 0.2 = −0.15
  o.speed = 0.0;
  o.next_turn = 1e9;
  s.dynamic_obstacles.push_back(o);
  World w(s, Config{}, 1);  // overlapping starts count at t = 0
  ASSERT_EQ(w.collisions().size(), 1u);
  EXPECT_EQ(w.collisions()[0].other_kind, HitKind::kDynamicObstacle);
  EXPECT_EQ(w.collisions()[0].other, 0);
  EXPECT_NEAR(w.collisions()[0].depth, 0.15, kEps);
  EXPECT_NEAR(w.collisions()[0].time, 0.0, kEps);
  EXPECT_STREQ(HitKindName(HitKind::kStaticObstacle), "static_obstacle");
}

TEST(World, TimeoutAfterTheLimit) {
  Scenario s = TwoRobots({0, 0}, {5, 0}, {0, 3}, {5, 3});
  s.time_limit = 0.3;
  World w(s, Config{}, 1);
  const std::vector<Vec2> stop = {{0, 0}, {0, 0}};
  for (int k = 0; k < 2; ++k) w.Step(stop);
  EXPECT_EQ(w.status(), TrialStatus::kRunning);
  w.Step(stop);
  EXPECT_EQ(w.status(), TrialStatus::kTimeout);
}

TEST(World, PerceiveRangeSelfAndStaticBoxClosestPoint) {
  Scenario s = TwoRobots({0, 0}, {5, 0}, {3, 0}, {-5, 0});
  Robot far;
  far.position = {4.5, 0};
  s.robots.push_back(far);
  StaticObstacle box;
  box.shape = StaticObstacle::Shape::kBox;
  box.center = {0, 2};
  box.half_extents = {1, 0.5};
  s.static_obstacles.push_back(box);
  World w(s, Config{}, 1);
  std::vector<Neighbor> n;
  w.Perceive(0, n);  // r_max = 4: robot 1 at 3 m and the box's closest point (0, 1.5)
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n[0].position, (Vec2{3, 0}));
  EXPECT_EQ(n[1].kind, Neighbor::Kind::kStaticObstacle);
  EXPECT_EQ(n[1].position, (Vec2{0, 1.5}));
  EXPECT_EQ(n[1].radius, 0.0);
}

TEST(World, DynamicObstaclesKeepSpeedStayInsideAndAreSeedDeterministic) {
  Scenario s = TwoRobots({0, 0}, {5, 0}, {0, 3}, {5, 3});
  s.map_size = 4.0;
  DynamicObstacle o;
  o.position = {1.8, 0};
  o.velocity = {0.3, 0};
  o.speed = 0.3;
  o.next_turn = 100.0;
  s.dynamic_obstacles.push_back(o);
  World a(s, Config{}, 42), b(s, Config{}, 42), c(s, Config{}, 43);
  const std::vector<Vec2> stop = {{0, 0}, {0, 0}};
  a.Step(stop);  // 1.8 + 0.03 = 1.83 < 1.9 (half map − radius)
  EXPECT_NEAR(a.dynamic_obstacles()[0].position.x, 1.83, kEps);
  for (int k = 0; k < 5; ++k) a.Step(stop);  // 1.83 + 0.15 = 1.98 → reflected: 2·1.9 − 1.98 = 1.82
  EXPECT_NEAR(a.dynamic_obstacles()[0].position.x, 1.82, 1e-9);
  EXPECT_LT(a.dynamic_obstacles()[0].velocity.x, 0.0);
  s.dynamic_obstacles[0].next_turn = 0.0;  // heading re-drawn at random
  World d(s, Config{}, 42), e(s, Config{}, 42), f(s, Config{}, 43);
  for (int k = 0; k < 200; ++k) {
    d.Step(stop);
    e.Step(stop);
    f.Step(stop);
    EXPECT_NEAR(Norm(d.dynamic_obstacles()[0].velocity), 0.3, 1e-9);
    EXPECT_LE(std::abs(d.dynamic_obstacles()[0].position.x), 1.9 + 1e-9);
    EXPECT_LE(std::abs(d.dynamic_obstacles()[0].position.y), 1.9 + 1e-9);
  }
  EXPECT_EQ(d.dynamic_obstacles()[0].position, e.dynamic_obstacles()[0].position);
  EXPECT_NE(d.dynamic_obstacles()[0].position, f.dynamic_obstacles()[0].position);
}

// A world saved mid-run and loaded into another World of the same config (built from any scenario) goes
// on exactly as the original: positions, velocities, collision records, status, and the obstacles' walks
// (whose RNG is part of the state). Under both dynamics.
TEST(World, SavedStateLoadedIntoAnotherWorldGoesOnExactly) {
  for (const char* dynamics : {"holonomic", "ackermann"}) {
    Config c;
    c.world.dynamics = dynamics;
    const Scenario start = MakeScenario(ScenarioSpec{"random", 6.0, 12, 4, 2}, c, 17);
    World a(start, c, 99);
    auto commands = [&](const World& w, int t) {
      std::vector<Vec2> v;
      for (size_t i = 0; i < w.robots().size(); ++i)
        v.push_back(Rotated(Vec2{1.2, 0.0}, 0.37 * static_cast<double>(i) + 0.05 * t));
      return v;
    };
    for (int t = 0; t < 25; ++t) a.Step(commands(a, t));
    dist::ByteWriter saved;
    a.SaveState(saved);
    World b(MakeScenario(ScenarioSpec{"circle", 9.0, 3, 0, 0}, c, 1), c, 5);  // another scenario and seed
    dist::ByteReader in(saved.bytes());
    b.LoadState(in);
    EXPECT_TRUE(in.done());
    ASSERT_EQ(b.robots().size(), a.robots().size());
    for (int t = 25; t < 60; ++t) {
      a.Step(commands(a, t));
      b.Step(commands(b, t));
    }
    EXPECT_EQ(a.steps(), b.steps()) << dynamics;
    EXPECT_EQ(a.time(), b.time());
    EXPECT_EQ(a.status(), b.status());
    EXPECT_EQ(a.min_separation(), b.min_separation());
    EXPECT_EQ(a.overlap_steps(), b.overlap_steps());
    for (size_t i = 0; i < a.robots().size(); ++i) {
      EXPECT_EQ(a.robots()[i].position, b.robots()[i].position) << dynamics << " robot " << i;
      EXPECT_EQ(a.robots()[i].velocity, b.robots()[i].velocity);
      EXPECT_EQ(a.robots()[i].heading, b.robots()[i].heading);
    }
    for (size_t k = 0; k < a.dynamic_obstacles().size(); ++k)
      EXPECT_EQ(a.dynamic_obstacles()[k].position, b.dynamic_obstacles()[k].position) << "obstacle " << k;
    ASSERT_EQ(a.collisions().size(), b.collisions().size());
    EXPECT_GT(a.collisions().size(), 0u);  // the commands make robots collide: records are compared
    for (size_t k = 0; k < a.collisions().size(); ++k) {
      EXPECT_EQ(a.collisions()[k].robot, b.collisions()[k].robot);
      EXPECT_EQ(a.collisions()[k].time, b.collisions()[k].time);
      EXPECT_EQ(a.collisions()[k].depth, b.collisions()[k].depth);
    }
    // The same state saves to the same bytes (field by field: no padding in the file).
    dist::ByteWriter again_a, again_b;
    a.SaveState(again_a);
    b.SaveState(again_b);
    EXPECT_EQ(again_a.bytes(), again_b.bytes());
  }
}

TEST(World, DamagedStateIsRefusedAndNamed) {
  Config c;
  World a(MakeScenario(ScenarioSpec{"circle", 6.0, 4, 1, 0}, c, 3), c, 3);
  dist::ByteWriter saved;
  a.SaveState(saved);
  const std::string bytes = saved.bytes();
  World b(MakeScenario(ScenarioSpec{"circle", 6.0, 4, 1, 0}, c, 3), c, 3);
  const std::string truncated = bytes.substr(0, bytes.size() / 2);
  dist::ByteReader cut(truncated);
  EXPECT_THROW(b.LoadState(cut), std::runtime_error);
  // A robot count far beyond the scenario limit (the count follows the layout string and two doubles).
  std::string huge = bytes;
  const size_t count_at = 8 + std::string("circle").size() + 16;
  const unsigned long long n = 1ULL << 40;
  std::memcpy(huge.data() + count_at, &n, sizeof n);
  dist::ByteReader big(huge);
  try {
    b.LoadState(big);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("robot count"), std::string::npos) << e.what();
  }
  // A world of Ackermann cars refuses a holonomic world's state (no controllers in it).
  Config car = c;
  car.world.dynamics = "ackermann";
  World w(MakeScenario(ScenarioSpec{"circle", 6.0, 4, 1, 0}, car, 3), car, 3);
  dist::ByteReader plain(bytes);
  EXPECT_THROW(w.LoadState(plain), std::runtime_error);
}

// world.sensing_noise: every sensed position off by a Gaussian error of that standard deviation, per
// step, observer and object; which objects are seen and the true state are unchanged.
TEST(World, SensingNoiseIsGaussianPerStepAndObserverAndLeavesTheTruthAlone) {
  Config exact;
  Config noisy;
  noisy.world.sensing_noise = 0.05;
  const Scenario s = TwoRobots({0, 0}, {3, 0}, {1, 0}, {-2, 0});
  World a(s, exact, 7), b(s, noisy, 7), b2(s, noisy, 7), c(s, noisy, 8);
  std::vector<Neighbor> na, nb, nb2, nc, near;
  a.Perceive(0, na);
  b.Perceive(0, nb);
  b2.Perceive(0, nb2);
  c.Perceive(0, nc);
  ASSERT_EQ(na.size(), 1u);
  ASSERT_EQ(nb.size(), 1u);
  EXPECT_EQ(na[0].position, (Vec2{1, 0}));          // exact sensing: the true centre
  EXPECT_NE(nb[0].position, na[0].position);         // noisy: off it
  EXPECT_EQ(nb[0].position, nb2[0].position);        // the same world seed: the same error
  EXPECT_NE(nb[0].position, nc[0].position);         // another seed: another error
  b.PerceiveNearest(0, 5, near);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].position, nb[0].position);       // both Perceive paths see the same error
  EXPECT_EQ(nb[0].velocity, na[0].velocity);         // velocities and radii are not perturbed
  EXPECT_EQ(nb[0].radius, na[0].radius);
  // Over 4000 steps (robots held still: zero commands), the error of each axis has mean ≈ 0 and standard
  // deviation ≈ 0.05 m: with n = 4000 the sample mean's s.d. is 0.05/√4000 ≈ 0.0008 and the sample
  // s.d.'s about 0.05/√8000 ≈ 0.0006, so the bounds below are about 5 of those.
  double sx = 0, sy = 0, sxx = 0, syy = 0;
  const int n = 4000;
  Scenario still = s;
  still.time_limit = 1e4;
  World w(still, noisy, 11);
  const std::vector<Vec2> zero(2);
  Vec2 previous{};
  int repeats = 0;
  for (int t = 0; t < n; ++t) {
    w.Perceive(1, nb);
    ASSERT_EQ(nb.size(), 1u);
    const Vec2 e = nb[0].position - w.robots()[0].position;
    if (t > 0 && e == previous) ++repeats;
    previous = e;
    sx += e.x; sy += e.y; sxx += e.x * e.x; syy += e.y * e.y;
    w.Step(zero);
  }
  EXPECT_EQ(repeats, 0);  // a new error each step
  EXPECT_NEAR(sx / n, 0.0, 0.004);
  EXPECT_NEAR(sy / n, 0.0, 0.004);
  EXPECT_NEAR(std::sqrt(sxx / n), 0.05, 0.003);
  EXPECT_NEAR(std::sqrt(syy / n), 0.05, 0.003);
  EXPECT_EQ(w.robots()[0].position, (Vec2{0, 0}));  // the truth does not move
}

TEST(World, SensingNoiseSurvivesSaveAndLoad) {
  Config noisy;
  noisy.world.sensing_noise = 0.1;
  const Scenario s = TwoRobots({0, 0}, {3, 0}, {1, 0}, {-2, 0});
  World a(s, noisy, 21);
  const std::vector<Vec2> v = {{0.1, 0.0}, {-0.1, 0.0}};
  for (int t = 0; t < 3; ++t) a.Step(v);
  dist::ByteWriter saved;
  a.SaveState(saved);
  World b(s, noisy, 999);  // another seed: its own errors until the state is loaded
  dist::ByteReader in(saved.bytes());
  b.LoadState(in);
  EXPECT_TRUE(in.done());
  std::vector<Neighbor> na, nb;
  a.Perceive(0, na);
  b.Perceive(0, nb);
  ASSERT_EQ(na.size(), 1u);
  ASSERT_EQ(nb.size(), 1u);
  EXPECT_EQ(na[0].position, nb[0].position);
}

}  // namespace
}  // namespace swarmnav
