// StuckEscape with its defaults: stuck after 4 s without 0.15 m of progress, a substitute goal for 3 s,
// 1.5 m away at 1.2 rad off the goal direction (right first), none within 1 m of the goal.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/config.h"
#include "onboard/stuck_escape.h"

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

// FreeLength: the path is a line of half-width c = 0.15 from the robot. A point off the centre line by
// 0.1 at 1 m ahead stops it at 1 − sqrt(0.15² − 0.1²) = 1 − 0.111803; one 0.2 off is passed; one just
// behind the robot but within c of it blocks at once; one 0.2 behind does not.
TEST(StuckEscape, FreeLengthAlongALineOfHalfWidthClearance) {
  const Vec2 east{1.0, 0.0};
  const std::vector<Vec2> one{{1.0, 0.1}};
  EXPECT_NEAR(FreeLength({0, 0}, east, one, 0.15, 1.5), 1.0 - std::sqrt(0.0125), 1e-12);
  const std::vector<Vec2> beside{{0.5, 0.2}};
  EXPECT_EQ(FreeLength({0, 0}, east, beside, 0.15, 1.5), 1.5);
  const std::vector<Vec2> behind{{-0.1, 0.0}};
  EXPECT_EQ(FreeLength({0, 0}, east, behind, 0.15, 1.5), 0.0);
  const std::vector<Vec2> far_behind{{-0.2, 0.0}};
  EXPECT_EQ(FreeLength({0, 0}, east, far_behind, 0.15, 1.5), 1.5);
  EXPECT_EQ(FreeLength({0, 0}, east, {}, 0.15, 1.5), 1.5);
}

std::vector<Vec2> WallAt(double y) {  // points every 0.05 m along y = const, x in [-2, 2]
  std::vector<Vec2> w;
  for (int i = -40; i <= 40; ++i) w.push_back({0.05 * i, y});
  return w;
}

// The right way out, direction −1.2 rad = (0.362358, −0.932039), meets a wall at y = −0.5 after about
// 0.5/0.932 = 0.54 m (< min_free 0.6): the escape goes left. A wall at y = −1 leaves it 0.9 m or more: right.
TEST(StuckEscape, ABlockedSideIsSkipped) {
  const std::vector<Vec2> near_right = WallAt(-0.5);
  StuckEscape e = StuckEscape::Create({});
  e.Goal(0.0, {0, 0}, kGoal, near_right);
  ExpectVec(e.Goal(4.0, {0, 0}, kGoal, near_right), (Vec2{1.5 * std::cos(1.2), 1.5 * std::sin(1.2)}));
  const std::vector<Vec2> far_right = WallAt(-1.0);
  StuckEscape f = StuckEscape::Create({});
  f.Goal(0.0, {0, 0}, kGoal, far_right);
  ExpectVec(f.Goal(4.0, {0, 0}, kGoal, far_right), (Vec2{1.5 * std::cos(-1.2), 1.5 * std::sin(-1.2)}));
  // min_free 0: the sides are not checked.
  StuckEscapeParams unchecked;
  unchecked.min_free = 0.0;
  StuckEscape g = StuckEscape::Create(unchecked);
  g.Goal(0.0, {0, 0}, kGoal, near_right);
  ExpectVec(g.Goal(4.0, {0, 0}, kGoal, near_right), (Vec2{1.5 * std::cos(-1.2), 1.5 * std::sin(-1.2)}));
}

// The obstacle points are in the robot's own frame. A robot at (3, 4) heading +y (π/2), its goal 5 m
// ahead: its right way out, world bearing π/2 − 1.2, is its own −1.2; a wall 0.5 m to its right (own
// y = −0.5) blocks it, and the escape goes left, to (3, 4) + 1.5·(cos(π/2 + 1.2), sin(π/2 + 1.2)).
TEST(StuckEscape, ObstaclesAreInTheRobotsFrame) {
  const std::vector<Vec2> right_wall = WallAt(-0.5);
  const Vec2 at{3.0, 4.0}, goal{3.0, 9.0};
  StuckEscape e = StuckEscape::Create({});
  e.Goal(0.0, at, goal, right_wall, 0.5 * M_PI);
  ExpectVec(e.Goal(4.0, at, goal, right_wall, 0.5 * M_PI),
            at + Vec2{1.5 * std::cos(0.5 * M_PI + 1.2), 1.5 * std::sin(0.5 * M_PI + 1.2)});
}

// In a corridor (walls at y = ±0.5) neither way out is free: no escape, and the 4 s window starts again.
TEST(StuckEscape, NoEscapeWhenBothSidesAreBlocked) {
  std::vector<Vec2> corridor = WallAt(-0.5);
  const std::vector<Vec2> left = WallAt(0.5);
  corridor.insert(corridor.end(), left.begin(), left.end());
  StuckEscape e = StuckEscape::Create({});
  e.Goal(0.0, {0, 0}, kGoal, corridor);
  ExpectVec(e.Goal(4.0, {0, 0}, kGoal, corridor), kGoal);
  EXPECT_FALSE(e.escaping());
  EXPECT_EQ(e.refused(), 1);
  ExpectVec(e.Goal(7.9, {0, 0}, kGoal), kGoal);  // still inside the new window
  EXPECT_FALSE(e.escaping());
  ExpectVec(e.Goal(8.0, {0, 0}, kGoal), (Vec2{1.5 * std::cos(-1.2), 1.5 * std::sin(-1.2)}));  // open now: right
  EXPECT_EQ(e.escapes(), 1);
}

TEST(StuckEscape, CreateRefusesBadParams) {
  StuckEscapeParams p;
  p.angle = M_PI;
  EXPECT_THROW(StuckEscape::Create(p), InputError);
  p = {};
  p.min_free = 2.0;  // > distance 1.5: no way out could ever be taken
  EXPECT_THROW(StuckEscape::Create(p), InputError);
  p = {};
  p.clearance = -0.1;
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
