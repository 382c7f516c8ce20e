// KeepRight with its defaults: the goal direction turns 0.3 rad right while a moving object closer than
// 1.5 m (and than the goal), within 0.6 rad of the goal direction, closes in.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/config.h"
#include "onboard/keep_right.h"

namespace swarmnav {
namespace {

const Vec2 kPosition{1.0, 1.0};
const Vec2 kGoal{5.0, 1.0};  // 4 m along +x

Neighbor Mover(Vec2 position, Vec2 velocity, Neighbor::Kind kind = Neighbor::Kind::kDynamicObstacle) {
  Neighbor n;
  n.position = position;
  n.velocity = velocity;
  n.radius = 0.15;
  n.kind = kind;
  return n;
}

TEST(KeepRight, AnOncomingCarAheadTurnsTheGoalRight) {
  const std::vector<Neighbor> ahead{Mover({2.0, 1.0}, {-0.5, 0.0})};
  const Vec2 g = KeepRightGoal({}, kPosition, kGoal, ahead);
  // 4 m at −0.3 rad about the robot: (1 + 4 cos 0.3, 1 − 4 sin 0.3).
  EXPECT_NEAR(g.x, 1.0 + 4.0 * std::cos(0.3), 1e-12);
  EXPECT_NEAR(g.y, 1.0 - 4.0 * std::sin(0.3), 1e-12);
  // A reciprocal robot counts the same.
  const std::vector<Neighbor> robot{Mover({2.0, 1.0}, {-0.5, 0.0}, Neighbor::Kind::kRobot)};
  EXPECT_NEAR(KeepRightGoal({}, kPosition, kGoal, robot).y, g.y, 1e-12);
}

TEST(KeepRight, OnlyAnOncomingMovingObjectAheadCounts) {
  const KeepRightParams p;
  EXPECT_FALSE(Oncoming(p, kPosition, kGoal, Mover({2.0, 1.0}, {0.5, 0.0})));    // moving away
  EXPECT_FALSE(Oncoming(p, kPosition, kGoal, Mover({2.0, 1.0}, {0.0, 0.0})));    // not closing
  EXPECT_FALSE(Oncoming(p, kPosition, kGoal, Mover({2.6, 1.0}, {-0.5, 0.0})));   // 1.6 m > 1.5 m
  EXPECT_FALSE(Oncoming(p, kPosition, kGoal, Mover({1.7, 1.7}, {-0.5, -0.5})));  // bearing π/4 > 0.6
  EXPECT_TRUE(Oncoming(p, kPosition, kGoal, Mover({2.0, 1.5}, {-0.5, 0.0})));    // bearing 0.46 < 0.6
  EXPECT_FALSE(Oncoming(p, kPosition, {1.5, 1.0}, Mover({2.0, 1.0}, {-0.5, 0.0})));  // beyond the goal
  EXPECT_FALSE(Oncoming(p, kPosition, kGoal, Mover({2.0, 1.0}, {-0.5, 0.0}, Neighbor::Kind::kStaticObstacle)));
  // Nothing oncoming, or the rule off: the goal as it is.
  const std::vector<Neighbor> away{Mover({2.0, 1.0}, {0.5, 0.0})};
  EXPECT_EQ(KeepRightGoal(p, kPosition, kGoal, away), kGoal);
  KeepRightParams off;
  off.angle = 0.0;
  const std::vector<Neighbor> ahead{Mover({2.0, 1.0}, {-0.5, 0.0})};
  EXPECT_EQ(KeepRightGoal(off, kPosition, kGoal, ahead), kGoal);
}

TEST(KeepRight, ValidateRefusesBadParamsNamingTheField) {
  KeepRightParams p;
  p.angle = 2.0;
  try {
    ValidateKeepRight(p, "scene.xml: <custom> key swarmnav/keep_right");
    FAIL() << "accepted angle 2";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("swarmnav/keep_right/angle"), std::string::npos) << e.what();
  }
  p = {};
  p.distance = 0.0;
  EXPECT_THROW(ValidateKeepRight(p), InputError);
  p = {};
  p.cone = -1.0;
  EXPECT_THROW(ValidateKeepRight(p), InputError);
}

}  // namespace
}  // namespace swarmnav
