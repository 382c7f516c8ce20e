// GoalApproach with the default car (L = 0.2, δ_max = 0.5) and rear axle 0.1 m behind the centre:
// R = L/tan δ_max = 0.36610 m, circle centres (−0.1, ±R), the centre's full-lock radius
// ρ = hypot(R, 0.1) = 0.37951 m. Goal radius 0.2: a manoeuvre starts when the goal is inside a circle
// by more than 0.15 m (|g − c| < 0.22951) and ends once by less than 0.05 m.
#include <gtest/gtest.h>

#include <cmath>

#include "control/ackermann_controller.h"
#include "onboard/goal_approach.h"
#include "core/config.h"

namespace swarmnav {
namespace {

constexpr double kGoalRadius = 0.2;
constexpr double kRearAxle = -0.1;

GoalApproach Make(GoalApproachParams p = {}) { return GoalApproach::Create(p, AckermannParams{}, kRearAxle); }

void ExpectVec(Vec2 a, Vec2 b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
}

TEST(GoalApproach, TurnRadiusIsWheelbaseOverTanSteer) {
  EXPECT_NEAR(Make().turn_radius(), 0.2 / std::tan(0.5), 1e-12);
}

TEST(GoalApproach, GoalInsideTheLeftCircleAheadBacksOutWithRightLock) {
  GoalApproach a = Make();
  // Goal (0, R): 0.1 m from the left centre, inside by 0.28 m.
  auto u = a.Compute({0, 0}, 0.0, {0.0, a.turn_radius()}, kGoalRadius, {});
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(a.manoeuvre(), ApproachManoeuvre::kBackOut);
  // Direction π + 0.6 (behind, to the goal's side), |u| = 0.2.
  ExpectVec(*u, {0.2 * std::cos(M_PI + 0.6), 0.2 * std::sin(M_PI + 0.6)});
  // The controller reverses with right lock (δ < 0): the nose swings left, towards the goal.
  AckermannController c = AckermannController::Create(AckermannParams{});
  AckermannCommand cmd;
  for (int i = 0; i < 3; ++i) cmd = c.Compute({0.0}, *u, 0.1);
  EXPECT_TRUE(cmd.reversing);
  EXPECT_LT(cmd.speed, 0.0);
  EXPECT_LT(cmd.steering, 0.0);
  EXPECT_GT(cmd.yaw_rate, 0.0);
}

TEST(GoalApproach, GoalInsideTheRightCircleBehindTheAxlePullsOutWithLeftLock) {
  GoalApproach a = Make();
  // Goal (−0.3, −0.3): |g − c| = hypot(0.2, 0.0661) = 0.2106 < 0.2295, behind the axle (x < −0.1).
  auto u = a.Compute({0, 0}, 0.0, {-0.3, -0.3}, kGoalRadius, {});
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(a.manoeuvre(), ApproachManoeuvre::kPullOut);
  ExpectVec(*u, {0.2 * std::cos(0.6), 0.2 * std::sin(0.6)});  // forward, 0.6 rad to the left
}

TEST(GoalApproach, GoalBehindReversesStraightAtIt) {
  GoalApproach a = Make();
  // (−0.6, 0): 0.62 m from either centre, outside; bearing π > 2.2.
  auto u = a.Compute({0, 0}, 0.0, {-0.6, 0.0}, kGoalRadius, {});
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(a.manoeuvre(), ApproachManoeuvre::kReverseToGoal);
  ExpectVec(*u, {-0.2, 0.0});
}

TEST(GoalApproach, ReversingContinuesUntilTheGoalIsAbeam) {
  GoalApproach a = Make();
  ASSERT_TRUE(a.Compute({0, 0}, 0.0, {-0.6, 0.0}, kGoalRadius, {}).has_value());
  // Bearing 1.8 rad at 0.8 m: outside both circles (|g − c| = 0.42), below behind_angle, beyond
  // drive_radius. A reversing car keeps reversing (exit at π/2); a fresh one leaves it to the planner.
  const Vec2 g = FromPolar(0.8, 1.8);
  EXPECT_TRUE(a.Compute({0, 0}, 0.0, g, kGoalRadius, {}).has_value());
  EXPECT_EQ(a.manoeuvre(), ApproachManoeuvre::kReverseToGoal);
  GoalApproach fresh = Make();
  EXPECT_FALSE(fresh.Compute({0, 0}, 0.0, g, kGoalRadius, {}).has_value());
  EXPECT_EQ(fresh.manoeuvre(), ApproachManoeuvre::kNone);
}

TEST(GoalApproach, ReachableGoalCloseAheadIsDrivenAt) {
  GoalApproach a = Make();
  auto u = a.Compute({0, 0}, 0.0, {0.5, 0.0}, kGoalRadius, {});
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(a.manoeuvre(), ApproachManoeuvre::kDriveToGoal);
  ExpectVec(*u, {0.3, 0.0});
  // Beyond drive_radius (0.6) and beyond radius (1.0): the planner's command.
  EXPECT_FALSE(a.Compute({0, 0}, 0.0, {0.8, 0.0}, kGoalRadius, {}).has_value());
  EXPECT_FALSE(a.Compute({0, 0}, 0.0, {3.0, 0.0}, kGoalRadius, {}).has_value());
}

TEST(GoalApproach, AnObjectNearTheSweptSegmentCancelsTheManoeuvre) {
  GoalApproachParams p;
  p.clearance = 0.15;
  GoalApproach a = Make(p);
  // Reverse to (−0.6, 0): an object of radius 0.1 at (−0.3, 0.2) is 0.1 m from the segment (< 0.15).
  Neighbor near;
  near.position = {-0.3, 0.2};
  near.radius = 0.1;
  EXPECT_FALSE(a.Compute({0, 0}, 0.0, {-0.6, 0.0}, kGoalRadius, {near}).has_value());
  EXPECT_EQ(a.manoeuvre(), ApproachManoeuvre::kNone);
  // At (−0.3, 0.4) it is 0.3 m away: no obstacle to the manoeuvre.
  Neighbor clear = near;
  clear.position = {-0.3, 0.4};
  EXPECT_TRUE(a.Compute({0, 0}, 0.0, {-0.6, 0.0}, kGoalRadius, {clear}).has_value());
  // Back-out sweeps 0.3 + 0.15 m straight back: an object 0.4 m behind blocks it, one ahead does not.
  GoalApproach b = Make();
  Neighbor behind;
  behind.position = {-0.4, 0.0};
  behind.radius = 0.1;
  EXPECT_FALSE(b.Compute({0, 0}, 0.0, {0.0, b.turn_radius()}, kGoalRadius, {behind}).has_value());
  Neighbor ahead = behind;
  ahead.position = {0.4, 0.0};
  EXPECT_TRUE(b.Compute({0, 0}, 0.0, {0.0, b.turn_radius()}, kGoalRadius, {ahead}).has_value());
}

TEST(GoalApproach, WorksInTheCarFrame) {
  GoalApproach a = Make();
  // The back-out case, with the car at (1, 2) facing +y: the goal (0, R) in the car frame is (1 − R, 2).
  auto u = a.Compute({1.0, 2.0}, 0.5 * M_PI, {1.0 - a.turn_radius(), 2.0}, kGoalRadius, {});
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(a.manoeuvre(), ApproachManoeuvre::kBackOut);
  ExpectVec(*u, FromPolar(0.2, 0.5 * M_PI + M_PI + 0.6));
}

TEST(GoalApproach, RadiusZeroTurnsItOff) {
  GoalApproachParams p;
  p.radius = 0.0;
  p.drive_radius = 0.0;
  GoalApproach a = Make(p);
  EXPECT_FALSE(a.Compute({0, 0}, 0.0, {-0.1, 0.0}, kGoalRadius, {}).has_value());
}

TEST(GoalApproach, CreateRefusesBadParams) {
  GoalApproachParams p;
  p.speed = 0.4;  // > reverse_max_command 0.3: the controller would not reverse
  EXPECT_THROW(Make(p), InputError);
  p = {};
  p.behind_angle = 1.9;  // < reverse_angle 2.0
  EXPECT_THROW(Make(p), InputError);
  p = {};
  p.drive_radius = 1.5;  // > radius
  EXPECT_THROW(Make(p), InputError);
  p = {};
  p.clearance = -0.1;
  try {
    GoalApproach::Create(p, AckermannParams{}, kRearAxle, "scene.xml: swarmnav/approach");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.xml: swarmnav/approach/clearance"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarmnav
