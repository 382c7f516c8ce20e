#include "world/scenario.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmnav {
namespace {

TEST(Scenario, CircleStartsOnTheRimGoalsOpposite) {
  const Config c;
  const Scenario s = MakeScenario({"circle", 10.0, 4, 0, 0}, c, 3);
  ASSERT_EQ(s.robots.size(), 4u);
  // Robot 1 at angle 2π·1/4 on the circle of radius 5: (0, 5) → goal (0, −5).
  EXPECT_NEAR(s.robots[1].start.x, 0.0, 1e-12);
  EXPECT_NEAR(s.robots[1].start.y, 5.0, 1e-12);
  EXPECT_NEAR(s.robots[1].goal.y, -5.0, 1e-12);
  // Time limit: 4 · 10 / 1.5 + 10 = 36.667 s.
  EXPECT_NEAR(s.time_limit, 4.0 * 10.0 / 1.5 + 10.0, 1e-9);
}

TEST(Scenario, ObstaclesInTheInnerDiscAtBoundedSpeedAndDeterministic) {
  const Config c;
  const Scenario a = MakeScenario({"circle", 10.0, 10, 5, 0}, c, 7);
  const Scenario b = MakeScenario({"circle", 10.0, 10, 5, 0}, c, 7);
  const Scenario d = MakeScenario({"circle", 10.0, 10, 5, 0}, c, 8);
  ASSERT_EQ(a.dynamic_obstacles.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_LE(Norm(a.dynamic_obstacles[i].position), 0.6 * 5.0 + 1e-9);
    EXPECT_LE(a.dynamic_obstacles[i].speed, 0.3);
    EXPECT_GE(a.dynamic_obstacles[i].speed, 0.1);
    EXPECT_EQ(a.dynamic_obstacles[i].position, b.dynamic_obstacles[i].position);
  }
  EXPECT_NE(a.dynamic_obstacles[0].position, d.dynamic_obstacles[0].position);
}

TEST(Scenario, RandomLayoutSeparatesStarts) {
  const Config c;
  const Scenario s = MakeScenario({"random", 10.0, 10, 0, 3}, c, 5);
  ASSERT_EQ(s.static_obstacles.size(), 3u);
  for (size_t i = 0; i < s.robots.size(); ++i)
    for (size_t j = i + 1; j < s.robots.size(); ++j)
      EXPECT_GE(Norm(s.robots[i].start - s.robots[j].start), 0.8 - 1e-9);
}

// Circle static discs: radius in [0.2, 0.4], centre in the inner disc of radius 0.6·L/2 = 1.5 m, at
// least radius + 0.6 m from every start, goal and earlier disc (the MuJoCo generator's rule).
TEST(Scenario, CircleStaticDiscsInTheInnerDiscClearOfStartsAndGoals) {
  const Config c;
  const Scenario s = MakeScenario({"circle", 5.0, 4, 2, 4}, c, 11);
  ASSERT_EQ(s.static_obstacles.size(), 4u);
  for (size_t i = 0; i < s.static_obstacles.size(); ++i) {
    const StaticObstacle& o = s.static_obstacles[i];
    EXPECT_GE(o.radius, 0.2);
    EXPECT_LE(o.radius, 0.4);
    EXPECT_LE(Norm(o.center), 1.5 + 1e-9);
    for (const Robot& r : s.robots) {
      EXPECT_GE(Norm(o.center - r.start), o.radius + 0.6 - 1e-9);
      EXPECT_GE(Norm(o.center - r.goal), o.radius + 0.6 - 1e-9);
    }
    for (size_t j = 0; j < i; ++j)
      EXPECT_GE(Norm(o.center - s.static_obstacles[j].center), o.radius + 0.6 - 1e-9);
  }
  const Scenario none = MakeScenario({"circle", 10.0, 10, 5, 0}, c, 7);
  EXPECT_TRUE(none.static_obstacles.empty());
}

TEST(Scenario, RejectsBadSpecs) {
  const Config c;
  EXPECT_THROW(MakeScenario({"circle", 10.0, 0, 0, 0}, c, 1), InputError);
  EXPECT_THROW(MakeScenario({"circle", -1.0, 4, 0, 0}, c, 1), InputError);
  EXPECT_THROW(MakeScenario({"circle", 10.0, 4, -1, 0}, c, 1), InputError);
  EXPECT_THROW(MakeScenario({"spiral", 10.0, 4, 0, 0}, c, 1), InputError);
}

}  // namespace
}  // namespace swarmnav
