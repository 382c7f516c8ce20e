// k-nearest sensing (World::PerceiveNearest, SwarmStepper's default) against the gather-and-sort path it
// replaced (World::Perceive, everything in range, then the nearest kept): the same neighbours in the same
// order, ties included, on random worlds with every kind of object, and bit-identical whole trials.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/observation.h"
#include "eval/evaluation.h"
#include "planners/factory.h"
#include "planners/planner.h"
#include "world/scenario.h"
#include "world/world.h"

namespace swarmnav {
namespace {

bool Same(const Neighbor& a, const Neighbor& b) {
  return a.position == b.position && a.velocity == b.velocity && a.radius == b.radius && a.kind == b.kind;
}

// A world of `n` robots (some arrived or collided, so seen as static), dynamic obstacles, static discs
// and boxes; on a lattice when `ties` (many equal distances, duplicated positions).
Scenario RandomWorld(std::mt19937_64& rng, int n, bool ties) {
  std::uniform_real_distribution<double> u(-8, 8), v(-1, 1);
  Scenario s;
  s.map_size = 20.0;
  s.time_limit = 100.0;
  auto spot = [&] {
    if (!ties) return Vec2{u(rng), u(rng)};
    return Vec2{std::floor(u(rng)) * 0.5, std::floor(u(rng)) * 0.5};
  };
  for (int i = 0; i < n; ++i) {
    Robot r;
    r.position = r.start = spot();
    r.goal = spot();
    r.velocity = {v(rng), v(rng)};
    r.arrived = rng() % 7 == 0;
    r.collided = !r.arrived && rng() % 11 == 0;
    s.robots.push_back(r);
  }
  for (int i = 0; i < 6; ++i) {
    DynamicObstacle o;
    o.position = spot();
    o.velocity = {v(rng), v(rng)};
    o.speed = Norm(o.velocity);
    o.radius = 0.3;
    o.next_turn = 1e9;
    s.dynamic_obstacles.push_back(o);
  }
  for (int i = 0; i < 6; ++i) {
    StaticObstacle o;
    o.shape = i % 2 ? StaticObstacle::Shape::kBox : StaticObstacle::Shape::kDisc;
    o.center = spot();
    o.radius = 0.3;
    o.half_extents = {0.5, 0.25};
    s.static_obstacles.push_back(o);
  }
  return s;
}

TEST(Sensing, PerceiveNearestIsTheFirstKOfPerceiveStablySortedByDistance) {
  std::mt19937_64 rng(17);
  int compared = 0, with_ties = 0;
  for (int world = 0; world < 30; ++world) {
    Config config;
    config.table.r_max = world % 3 == 0 ? 2.0 : 4.0;
    const World w(RandomWorld(rng, 20 + 10 * (world % 5), world % 2 == 1), config, 1);
    std::vector<Neighbor> all, nearest;
    for (int i = 0; i < static_cast<int>(w.robots().size()); ++i)
      for (int k : {1, 3, 5, 10, 100})
        for (double range : {-1.0, 1.5}) {
          w.Perceive(i, all, range);
          const Vec2 p = w.robots()[i].position;
          std::vector<Neighbor> want = all;
          std::stable_sort(want.begin(), want.end(), [&](const Neighbor& a, const Neighbor& b) {
            return NormSq(a.position - p) < NormSq(b.position - p);
          });
          for (size_t j = 1; j < want.size(); ++j)
            with_ties += NormSq(want[j].position - p) == NormSq(want[j - 1].position - p);
          if (static_cast<int>(want.size()) > k) want.resize(k);
          w.PerceiveNearest(i, k, nearest, range);
          ASSERT_EQ(nearest.size(), want.size()) << "world " << world << " robot " << i << " k " << k;
          for (size_t j = 0; j < want.size(); ++j)
            ASSERT_TRUE(Same(nearest[j], want[j])) << "world " << world << " robot " << i << " k " << k << " #" << j;
          ++compared;
        }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_GT(with_ties, 1000);  // the lattice worlds exercise the tie order
}

// PerceiveNearest hints the grid with each robot's last answer: over steps of moving robots (on a lattice:
// steps of whole lattice cells, so the ties stay exact), still the first k of Perceive stably sorted, also
// when calls with another (k, range) come in between.
TEST(Sensing, PerceiveNearestStaysExactAcrossStepsWithItsHints) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> v(-2, 2);
  int compared = 0;
  for (int world = 0; world < 12; ++world) {
    Config config;
    config.table.r_max = world % 3 == 0 ? 2.0 : 4.0;
    config.table.v_max = 2.0;
    config.table.v_min = -2.0;
    config.world.dt = 0.25;
    config.world.stop_on_collision = false;
    const bool ties = world % 2 == 1;
    World w(RandomWorld(rng, 40, ties), config, 1);
    std::vector<Neighbor> all, nearest;
    std::vector<Vec2> velocities(w.robots().size());
    for (int step = 0; step < 30; ++step) {
      for (int i = 0; i < static_cast<int>(w.robots().size()); ++i)
        for (int pass = 0; pass < (step % 7 == 3 ? 2 : 1); ++pass) {
          const int k = pass == 0 ? 5 : 3;  // the second pass: other parameters in between
          const double range = pass == 0 ? -1.0 : 1.5;
          w.Perceive(i, all, range);
          const Vec2 p = w.robots()[i].position;
          std::vector<Neighbor> want = all;
          std::stable_sort(want.begin(), want.end(), [&](const Neighbor& a, const Neighbor& b) {
            return NormSq(a.position - p) < NormSq(b.position - p);
          });
          if (static_cast<int>(want.size()) > k) want.resize(k);
          w.PerceiveNearest(i, k, nearest, range);
          ASSERT_EQ(nearest.size(), want.size()) << "world " << world << " step " << step << " robot " << i;
          for (size_t j = 0; j < want.size(); ++j)
            ASSERT_TRUE(Same(nearest[j], want[j])) << "world " << world << " step " << step << " robot " << i;
          ++compared;
        }
      for (Vec2& u : velocities) u = ties ? Vec2{2.0 * static_cast<double>(rng() % 3) - 2.0, 0.0} : Vec2{v(rng), v(rng)};
      w.Step(velocities);  // 0.5 m or none on the lattice (0.25 s at 2 m/s)
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(Sensing, PlannerViewsAndPolicyObservationsAreTheSameFromEitherPath) {
  std::mt19937_64 rng(23);
  for (int world = 0; world < 20; ++world) {
    Config config;
    const World w(RandomWorld(rng, 40, world % 2 == 1), config, 1);
    const SensingParams sensing = SensingParams::FromTable(config.table);
    std::vector<Neighbor> all, nearest;
    LocalView a, b;
    for (int i = 0; i < static_cast<int>(w.robots().size()); ++i) {
      w.Perceive(i, all);
      w.PerceiveNearest(i, sensing.max_neighbors, nearest);
      MakeLocalView(w.Self(i), all, sensing, a);
      MakeLocalView(w.Self(i), nearest, sensing, b);
      ASSERT_EQ(a.neighbors.size(), b.neighbors.size());
      for (size_t j = 0; j < a.neighbors.size(); ++j) ASSERT_TRUE(Same(a.neighbors[j], b.neighbors[j]));
      // Eq. (4)'s m nearest, with their features in the observation's order.
      w.PerceiveNearest(i, config.table.m, nearest);
      const auto fa = NeighborFeatures(w.Self(i), all, config.table, {});
      const auto fb = NeighborFeatures(w.Self(i), nearest, config.table, {});
      ASSERT_EQ(fa.size(), fb.size());
      for (size_t j = 0; j < fa.size(); ++j) {
        EXPECT_TRUE(Same(all[fa[j].index], nearest[fb[j].index]));
        EXPECT_EQ(fa[j].distance, fb[j].distance);
        EXPECT_EQ(fa[j].risk, fb[j].risk);
      }
    }
  }
}

TEST(Sensing, WholeTrialsAreBitIdenticalOnEitherPath) {
  Config config;
  for (const char* method : {"orca", "rvo", "pca"}) {
    for (const char* layout : {"circle", "random"}) {
      const ScenarioSpec spec{layout, 10.0, 20, 3, 2};
      std::vector<Vec2> end[2];
      int steps[2] = {0, 0};
      for (int path = 0; path < 2; ++path) {
        World w(MakeScenario(spec, config, 9), config, 9);
        auto planner = MakeGeometricPlanner(method, config);
        planner->Reset(9);
        SwarmStepper stepper;
        stepper.sensing_path = path ? SwarmStepper::SensingPath::kGatherAndSort : SwarmStepper::SensingPath::kNearest;
        while (!w.done() && w.steps() < 300) stepper.Step(w, *planner);
        steps[path] = w.steps();
        for (const Robot& r : w.robots()) end[path].push_back(r.position);
      }
      EXPECT_EQ(steps[0], steps[1]) << method << " " << layout;
      EXPECT_EQ(end[0], end[1]) << method << " " << layout;
    }
  }
}

// A CustomSensing replaces the stepper's own: Prepare once per step before any View, View for each
// active robot in index order; here it senses as kGatherAndSort does, so the trial is the same run.
TEST(Sensing, CustomSensingIsPreparedOncePerStepAndViewsEachActiveRobot) {
  struct Recording final : SwarmStepper::CustomSensing {
    void Prepare(const World& w) override {
      if (prepared > 0) EXPECT_EQ(views_this_step, active);  // the last step viewed every active robot
      ++prepared;
      views_this_step = 0;
      last_robot = -1;
      active = 0;
      for (const Robot& r : w.robots()) active += r.active();
    }
    void View(const World& w, int robot, const SensingParams& sensing, LocalView& view) override {
      EXPECT_GT(robot, last_robot);  // index order
      EXPECT_TRUE(w.robots()[robot].active());
      last_robot = robot;
      ++views_this_step;
      EXPECT_LE(views_this_step, active);
      w.Perceive(robot, candidates);
      MakeLocalView(w.Self(robot), candidates, sensing, view);
    }
    int prepared = 0, views_this_step = 0, last_robot = -1, active = 0;
    std::vector<Neighbor> candidates;
  };
  Config config;
  const ScenarioSpec spec{"random", 10.0, 20, 3, 2};
  std::vector<Vec2> end[2];
  int steps[2] = {0, 0};
  Recording custom;
  for (int path = 0; path < 2; ++path) {
    World w(MakeScenario(spec, config, 5), config, 5);
    auto planner = MakeGeometricPlanner("orca", config);
    planner->Reset(5);
    SwarmStepper stepper;
    stepper.sensing_path = SwarmStepper::SensingPath::kGatherAndSort;
    if (path == 1) stepper.custom_sensing = &custom;
    while (!w.done() && w.steps() < 200) stepper.Step(w, *planner);
    steps[path] = w.steps();
    for (const Robot& r : w.robots()) end[path].push_back(r.position);
  }
  EXPECT_EQ(custom.prepared, steps[1]);
  EXPECT_EQ(steps[0], steps[1]);
  EXPECT_EQ(end[0], end[1]);
}

}  // namespace
}  // namespace swarmnav
