// StuckEscape with its defaults: stuck after 4 s without 0.15 m of progress, a substitute goal for 3 s,
// 1.5 m away at 1.2 rad off the goal direction (right first), none within 1 m of the goal.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config.h"
#include "planners/stuck_escape.h"

namespace swarmnav {
namespace {

void ExpectVec(Vec2 a, Vec2 b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
}

const Vec2 kGoal{5.0, 0.0};

TEST(StuckEscape, AStandingRobotEscapesRightThenLeft) {
  StuckEscape e = StuckEscape::Create({});
  ExpectVec(e.Goal(0.0, {0, 0}, kGoal), kGoal);
  ExpectVec(e.Goal(3.9, {0, 0}, kGoal), kGoal);
  // t = 4: 4 s without progress. Right of the goal direction (0 rad): 1.5·(cos −1.2, sin −1.2).
  const Vec2 right{1.5 * std::cos(-1.2), 1.5 * std::sin(-1.2)};
  ExpectVec(e.Goal(4.0, {0, 0}, kGoal), right);
  EXPECT_TRUE(e.escaping());
  ExpectVec(e.Goal(6.9, {0.3, -0.5}, kGoal), right);  // kept for 3 s, wherever the robot goes
  // t = 7: over; a new window starts where the robot is now.
  ExpectVec(e.Goal(7.0, {0, 0}, kGoal), kGoal);
  EXPECT_FALSE(e.escaping());
  ExpectVec(e.Goal(10.9, {0, 0}, kGoal), kGoal);
  ExpectVec(e.Goal(11.0, {0, 0}, kGoal), (Vec2{1.5 * std::cos(1.2), 1.5 * std::sin(1.2)}));  // left
  EXPECT_EQ(e.escapes(), 2);
}

TEST(StuckEscape, ProgressRestartsTheWindow) {
  StuckEscape e = StuckEscape::Create({});
  e.Goal(0.0, {0, 0}, kGoal);
  e.Goal(3.0, {0.2, 0}, kGoal);  // 0.2 m closer (> 0.15): the window restarts at t = 3
  ExpectVec(e.Goal(6.9, {0.2, 0}, kGoal), kGoal);
  EXPECT_FALSE(e.escaping());
  e.Goal(7.0, {0.2, 0}, kGoal);
  EXPECT_TRUE(e.escaping());
  // 0.1 m closer is not progress.
  StuckEscape f = StuckEscape::Create({});
  f.Goal(0.0, {0, 0}, kGoal);
  f.Goal(3.0, {0.1, 0}, kGoal);
  f.Goal(4.0, {0.1, 0}, kGoal);
  EXPECT_TRUE(f.escaping());
}

TEST(StuckEscape, NoEscapeNearTheGoalOrWhenOff) {
  StuckEscape e = StuckEscape::Create({});
  for (double t = 0.0; t < 20.0; t += 0.5) ExpectVec(e.Goal(t, {4.2, 0}, kGoal), kGoal);  // 0.8 m from it
  EXPECT_EQ(e.escapes(), 0);
  StuckEscapeParams off;
  off.stuck_time = 0.0;
  StuckEscape o = StuckEscape::Create(off);
  for (double t = 0.0; t < 20.0; t += 0.5) ExpectVec(o.Goal(t, {0, 0}, kGoal), kGoal);
}

TEST(StuckEscape, ResetForgetsEverything) {
  StuckEscape e = StuckEscape::Create({});
  e.Goal(0.0, {0, 0}, kGoal);
  e.Goal(4.0, {0, 0}, kGoal);
  ASSERT_TRUE(e.escaping());
  e.Reset();
  EXPECT_FALSE(e.escaping());
  EXPECT_EQ(e.escapes(), 0);
  ExpectVec(e.Goal(4.0, {0, 0}, kGoal), kGoal);
}

TEST(StuckEscape, CreateRefusesBadParams) {
  StuckEscapeParams p;
  p.angle = M_PI;
  EXPECT_THROW(StuckEscape::Create(p), InputError);
  p = {};
  p.progress = 0.0;
  try {
    StuckEscape::Create(p, "scene.xml: swarmnav/escape");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.xml: swarmnav/escape/progress must be > 0"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarmnav
