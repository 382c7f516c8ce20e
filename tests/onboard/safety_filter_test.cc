// SafetyFilter with the default car (L = 0.2, δ_max = 0.5, a_max = 0.5, steering rate 3 rad/s), rear axle
// 0.1 m behind the centre, rectangle 0.15 × 0.1 m, margin 0.02, samples every 0.05 s, dt = 0.1 s.
//
// Straight-line distance of a candidate v: v·dt over the period, then braking by a·h = 0.025 m/s per
// sample while the speed exceeds 0.025, each sample moving speed·h:
//   d(v) = 0.1·v + 0.05 · 0.025 · (1 + 2 + … + (v/0.025 − 1)).
//   d(0.5) = 0.05 + 0.00125 · 190 = 0.2875;  d(0.475) = 0.0475 + 0.00125 · 171 = 0.26125;
//   d(0.45) = 0.045 + 0.00125 · 153 = 0.23625.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "onboard/safety_filter.h"
#include "core/config.h"

namespace swarmnav {
namespace {

constexpr double kDt = 0.1;

SafetyFilter Make(SafetyFilterParams p = {}) { return SafetyFilter::Create(p, AckermannParams{}, -0.1); }

AckermannCommand Nominal(double v, double steering) {
  return MakeAckermannCommand(AckermannParams{}, v, steering);
}

TEST(SafetyFilter, StoppingDistanceDecidesWhatIsSafe) {
  const SafetyFilter f = Make();
  // At 0.5 m/s straight the front (x = 0.15) travels 0.2875 m: with the margin it needs x > 0.4575 free.
  EXPECT_TRUE(f.Safe(0.5, 0.0, {{0.46, 0.0}}, kDt));
  EXPECT_FALSE(f.Safe(0.5, 0.0, {{0.455, 0.0}}, kDt));
  // Reversing at 0.3: d(0.3) = 0.03 + 0.00125 · 66 = 0.1125 behind the rear (x = −0.15).
  EXPECT_TRUE(f.Safe(-0.3, 0.0, {{-0.29, 0.0}}, kDt));
  EXPECT_FALSE(f.Safe(-0.3, 0.0, {{-0.28, 0.0}}, kDt));
  // Nothing in the way: anything is safe.
  EXPECT_TRUE(f.Safe(0.6, 0.5, {}, kDt));
}

TEST(SafetyFilter, InOpenSpaceTheCommandPassesUnchanged) {
  SafetyFilter f = Make();
  const AckermannCommand nominal = Nominal(0.4, 0.2);
  const AckermannCommand out = f.Filter({0.4, 0.2, false}, nominal, 0.0, {{3.0, 0.0}, {0.0, 1.0}}, kDt);
  EXPECT_EQ(f.action(), SafetyAction::kPass);
  EXPECT_EQ(out.speed, nominal.speed);
  EXPECT_EQ(out.steering, nominal.steering);
  EXPECT_EQ(out.wheels.left_wheel, nominal.wheels.left_wheel);
}

TEST(SafetyFilter, SlowsDownOnItsPathBeforeSteering) {
  // Rolling at 0.5, the controller asks 0.55 straight; a return at (0.45, 0). Reachable speeds
  // 0.5 + {−1, −½, 0, ½, 1}·0.05: 0.5 needs 0.4575 free (unsafe), 0.475 needs 0.15 + 0.26125 + 0.02 =
  // 0.43125 (safe). Cost |Δv|/0.6 + |Δδ|/1.0: 0.475 straight costs 0.125; the cheapest steered
  // alternative (0.525 with δ = ±0.125) costs 0.0417 + 0.125 = 0.167.
  SafetyFilter f = Make();
  const AckermannCommand out = f.Filter({0.5, 0.0, false}, Nominal(0.55, 0.0), 0.0, {{0.45, 0.0}}, kDt);
  EXPECT_EQ(f.action(), SafetyAction::kAdjusted);
  EXPECT_NEAR(out.speed, 0.475, 1e-12);
  EXPECT_NEAR(out.steering, 0.0, 1e-12);
  EXPECT_NEAR(out.yaw_rate, 0.0, 1e-12);
}

TEST(SafetyFilter, BrakesWhenNothingReachableIsSafe) {
  // Rolling at 0.3 with a return 0.05 ahead of the front (x = 0.2): the slowest reachable speed, 0.25,
  // still moves 0.025 + 0.00125 · 45 = 0.08125 > 0.05 − 0.02, and ±0.3 of steering cannot clear a
  // point dead ahead in that distance. The car brakes at a_max: 0.3 − 0.05.
  SafetyFilter f = Make();
  const AckermannCommand out = f.Filter({0.3, 0.0, false}, Nominal(0.3, 0.0), 0.0, {{0.2, 0.0}}, kDt);
  EXPECT_EQ(f.action(), SafetyAction::kBraking);
  EXPECT_NEAR(out.speed, 0.25, 1e-12);
}

TEST(SafetyFilter, BrakingKeepsTheWheelsWhereTheyAreUnlessAnotherSteeringDelaysTheContact) {
  // Rolling at 0.3 on a 0.4 rad left lock with a return 0.015 ahead of the front (x = 0.165, inside the
  // 0.02 margin): every reachable command brings it closer in the first 0.05 s sample, whatever the
  // steering, so every braking candidate touches at the same time. The wheels stay at 0.4 (swinging
  // them to the first candidate, 0.4 − 0.3 = 0.1 towards the right lock, is what swung cars' noses into
  // pillars in MuJoCo); the car brakes at a_max.
  SafetyFilter f = Make();
  const AckermannCommand out = f.Filter({0.3, 0.4, false}, Nominal(0.3, 0.4), 0.0, {{0.165, 0.0}}, kDt);
  EXPECT_EQ(f.action(), SafetyAction::kBraking);
  EXPECT_NEAR(out.speed, 0.25, 1e-12);
  EXPECT_EQ(out.steering, 0.4);
}

TEST(SafetyFilter, StoppedAndBlockedItBacksOffTurningTowardsTheCommand) {
  // At rest, the command 1 rad to the left, a return at the margin ahead (x = 0.17). Forward is blocked.
  // Reversing at 0.2 for 1 s turns the heading by −0.2·tan(lock)/0.2 = −tan(lock): right lock (−0.5)
  // gives +0.546 (error 1 − 0.546 = 0.454), straight 1, left lock 1.546. So: right lock, the speed
  // ramping to −0.05 and the steering to −0.3 (rate limit) in the first step.
  SafetyFilter f = Make();
  const std::vector<Vec2> wall{{0.17, 0.0}};
  AckermannCommand out = f.Filter({0.0, 0.0, false}, Nominal(0.05, 0.3), 1.0, wall, kDt);
  EXPECT_EQ(f.action(), SafetyAction::kRecovering);
  EXPECT_NEAR(out.speed, -0.05, 1e-12);
  EXPECT_NEAR(out.steering, -0.3, 1e-12);
  EXPECT_TRUE(out.reversing);
  // It keeps backing off (recovery_time 1 s) although the controller asks to go forward again.
  out = f.Filter({out.speed, out.steering, true}, Nominal(0.05, 0.3), 1.0, wall, kDt);
  EXPECT_EQ(f.action(), SafetyAction::kRecovering);
  EXPECT_NEAR(out.speed, -0.1, 1e-12);
  EXPECT_NEAR(out.steering, -0.5, 1e-12);
}

TEST(SafetyFilter, InsideTheMarginItMayNotEndCloser) {
  const SafetyFilter f = Make();
  // A return 0.01 ahead of the front: creeping on is refused, backing away is fine.
  EXPECT_FALSE(f.Safe(0.05, 0.0, {{0.16, 0.0}}, kDt));
  EXPECT_TRUE(f.Safe(-0.05, 0.0, {{0.16, 0.0}}, kDt));
  // A return 0.01 beside the car: driving along it keeps the clearance, which is allowed
  // (0.1·0.1 + 0.00125·6 = 0.0175 m forward, the return stays beside the side).
  EXPECT_TRUE(f.Safe(0.1, 0.0, {{0.0, 0.11}}, kDt));
}

TEST(SafetyFilter, InsideTheMarginAPathMayDipButNotBelowHalfTheMargin) {
  // InsideFloor: start − 5 mm, but not below margin/2 = 0.01; no dip at all from 0.01 or closer.
  EXPECT_NEAR(InsideFloor(0.018, 0.02), 0.013, 1e-12);
  EXPECT_NEAR(InsideFloor(0.012, 0.02), 0.010, 1e-12);
  EXPECT_NEAR(InsideFloor(0.008, 0.02), 0.008, 1e-5);
  const SafetyFilter f = Make();
  // Reversing at 0.1 m/s on full right lock swings the nose left, past a return beside the front-left
  // corner (x = 0.145 < 0.15), then away from it (the bicycle model, samples of 0.05 s: lowest and final
  // clearance 0.0138 and 0.0188 m from 0.118, 0.0087 and 0.0176 m from 0.112).
  EXPECT_TRUE(f.Safe(-0.1, -0.5, {{0.145, 0.118}}, kDt));   // start 0.018: 0.0138 ≥ 0.013
  EXPECT_FALSE(f.Safe(-0.1, -0.5, {{0.145, 0.112}}, kDt));  // start 0.012: 0.0087 < 0.010
}

TEST(SafetyFilter, TheSteeredFrontWheelsAreChecked) {
  // Default car: knuckles at x = −0.1 + 0.2 = 0.1, y = ±0.08; wheel boxes 0.035 × 0.015 (half sizes).
  // On full left lock (δ = 0.5, R = 0.2/tan 0.5 = 0.3661) the inner (left) knuckle turns to
  // atan(0.2/(0.3661 − 0.08)) = 0.610 rad: its front-outer corner sits at (0.1 + 0.035 cos 0.61 −
  // 0.015 sin 0.61, 0.08 + 0.035 sin 0.61 + 0.015 cos 0.61) = (0.1201, 0.1123), 1.8 cm below a return at
  // (0.12, 0.13), which is 3 cm from the chassis side.
  const Vec2 p{0.12, 0.13};
  const SafetyFilter f = Make();
  EXPECT_TRUE(f.Safe(0.05, 0.0, {p}, kDt));   // wheels straight: flush with the side
  EXPECT_FALSE(f.Safe(0.05, 0.5, {p}, kDt));  // the wheel starts 1.8 cm away (< margin) and turns closer
  SafetyFilterParams no_wheels;
  no_wheels.wheel_half_width = 0.0;
  EXPECT_TRUE(Make(no_wheels).Safe(0.05, 0.5, {p}, kDt));  // the chassis alone keeps the margin
}

TEST(SafetyFilter, EachReturnInsideTheMarginIsKeptAtItsOwnDistance) {
  const SafetyFilter f = Make();
  // Two returns inside the margin: A 0.005 ahead of the front, B 0.015 beside the left side.
  const Vec2 a{0.155, 0.0}, b{0.0, 0.115};
  // Backing straight away from A keeps B at 0.015: safe.
  EXPECT_TRUE(f.Safe(-0.1, 0.0, {a, b}, kDt));
  // Backing on right lock (turn centre (−0.1, −0.366)) travels d(0.1) = 0.01375 m, turning the car by
  // 0.01375/0.366 = 0.0376 rad: B, 0.491 from the centre at 78°, comes 0.491·cos 78°·0.0376 ≈ 0.004
  // closer to the side and ends at about 0.011 < its 0.015. The nearest return (A) recedes, so a rule
  // on the nearest return alone let this pass, and a car ratcheted along a wall by a few mm per step.
  EXPECT_TRUE(f.Safe(-0.1, -0.5, {a}, kDt));
  EXPECT_FALSE(f.Safe(-0.1, -0.5, {a, b}, kDt));
}

TEST(SafetyFilter, FilterPointsBridgesRayAdjacentReturns) {
  SafetyFilterParams p;
  std::vector<RingReturn> ring(4);
  ring[0] = {{0.5, 0.0}, true, true};
  ring[1] = {{0.5, 0.05}, true, true};   // 0.05 from ray 0: ceil(0.05/0.01) = 5 pieces, 4 points between
  ring[2] = {{0.0, 0.0}, false, false};  // a miss: nothing bridges to it
  ring[3] = {{-0.5, 0.0}, true, false};  // 1.0 from ray 0 (the ring wraps): too far to bridge
  std::vector<Vec2> points, moving, fixed;
  FilterPoints(ring, p, points, moving, &fixed);
  ASSERT_EQ(points.size(), 3u + 4u);
  for (int k = 1; k <= 4; ++k) {
    EXPECT_NEAR(points[2 + k].x, 0.5, 1e-12);
    EXPECT_NEAR(points[2 + k].y, 0.01 * k, 1e-12);
  }
  EXPECT_EQ(moving.size(), 2u + 4u);  // both ends on a mover: the bridge is too
  ASSERT_EQ(fixed.size(), 1u);
  EXPECT_NEAR(fixed[0].x, -0.5, 1e-12);
  // Beyond bridge_range (0.6 from the LiDAR) or with bridge_gap 0: the returns only.
  p.bridge_range = 0.4;
  FilterPoints(ring, p, points, moving);
  EXPECT_EQ(points.size(), 3u);
  p = {};
  p.bridge_gap = 0.0;
  FilterPoints(ring, p, points, moving);
  EXPECT_EQ(points.size(), 3u);
}

TEST(SafetyFilter, CarryForwardMovesThePreviousScanIntoTheNewFrame) {
  std::vector<Vec2> out;
  // Straight at 0.2 m/s for 0.1 s: the car moved 0.02 forward, a point 1 m ahead is 0.98 ahead now.
  CarryForward({{1.0, 0.0}, {0.0, 0.5}}, 0.2, 0.0, 0.1, -0.1, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].x, 0.98, 1e-12);
  EXPECT_NEAR(out[0].y, 0.0, 1e-12);
  EXPECT_NEAR(out[1].x, -0.02, 1e-12);
  EXPECT_NEAR(out[1].y, 0.5, 1e-12);
  // Turning on the spot would be ω only (v = 0 cannot turn a bicycle, but the frame change is exact):
  // ω = 1 rad/s for 0.1 s about the rear axle at x = −0.1: the centre moves to
  // (−0.1 + 0.1 cos 0.1, 0.1 sin 0.1) and the heading is 0.1.
  out.clear();
  CarryForward({{1.0, 0.0}}, 0.0, 1.0, 0.1, -0.1, out);
  const Vec2 centre{-0.1 + 0.1 * std::cos(0.1), 0.1 * std::sin(0.1)};
  const Vec2 expected = Rotated(Vec2{1.0, 0.0} - centre, -0.1);
  EXPECT_NEAR(out[0].x, expected.x, 1e-12);
  EXPECT_NEAR(out[0].y, expected.y, 1e-12);
}

TEST(SafetyFilter, AMovingReturnIsCheckedAsIfItMirroredTheCar) {
  // Straight at 0.3 m/s: d(0.3) = 0.03 + 0.00125 · 66 = 0.1125. A static return needs
  // x > 0.15 + 0.1125 + 0.02 = 0.2825; a moving one (mover_factor 2) x > 0.15 + 0.225 + 0.02 = 0.395.
  SafetyFilterParams two;
  two.mover_factor = 2.0;
  const SafetyFilter f = Make(two);
  EXPECT_TRUE(f.Safe(0.3, 0.0, {{0.35, 0.0}}, {}, kDt));
  EXPECT_FALSE(f.Safe(0.3, 0.0, {{0.35, 0.0}}, {{0.35, 0.0}}, kDt));
  EXPECT_TRUE(f.Safe(0.3, 0.0, {{0.40, 0.0}}, {{0.40, 0.0}}, kDt));
  EXPECT_FALSE(f.Safe(0.3, 0.0, {{0.39, 0.0}}, {{0.39, 0.0}}, kDt));
  // mover_factor 1: where the scan sees it.
  SafetyFilterParams p;
  p.mover_factor = 1.0;
  EXPECT_TRUE(Make(p).Safe(0.3, 0.0, {{0.35, 0.0}}, {{0.35, 0.0}}, kDt));
  // The default 1.5: x > 0.15 + 0.16875 + 0.02 = 0.33875.
  EXPECT_TRUE(Make().Safe(0.3, 0.0, {{0.34, 0.0}}, {{0.34, 0.0}}, kDt));
  EXPECT_FALSE(Make().Safe(0.3, 0.0, {{0.335, 0.0}}, {{0.335, 0.0}}, kDt));
  // In Filter: rolling at 0.3 towards a mover at 0.35 the filter slows down (0.25 needs
  // 0.15 + 2·(0.025 + 0.00125 · 45) + 0.02 = 0.3325 free; 0.275 needs 0.3625).
  SafetyFilter g = Make(two);
  const AckermannCommand out = g.Filter({0.3, 0.0, false}, Nominal(0.3, 0.0), 0.0, {{0.35, 0.0}}, {{0.35, 0.0}}, kDt);
  EXPECT_EQ(g.action(), SafetyAction::kAdjusted);
  EXPECT_NEAR(out.speed, 0.25, 1e-12);
  EXPECT_NEAR(out.steering, 0.0, 1e-12);
}

TEST(SafetyFilter, RangeZeroTurnsItOff) {
  SafetyFilterParams p;
  p.range = 0.0;
  SafetyFilter f = Make(p);
  const AckermannCommand out = f.Filter({0.5, 0.0, false}, Nominal(0.5, 0.0), 0.0, {{0.16, 0.0}}, kDt);
  EXPECT_EQ(f.action(), SafetyAction::kPass);
  EXPECT_EQ(out.speed, 0.5);
}

TEST(SafetyFilter, CreateRefusesBadParamsNamingTheField) {
  auto message = [](SafetyFilterParams p) {
    try {
      SafetyFilter::Create(p, AckermannParams{}, -0.1, "scene.xml: swarmnav/safety");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SafetyFilterParams p;
  p.margin = -0.01;
  EXPECT_NE(message(p).find("scene.xml: swarmnav/safety/margin"), std::string::npos);
  p = {};
  p.recovery_speed = 0.5;  // above max_reverse_speed 0.3
  EXPECT_NE(message(p).find("recovery_speed"), std::string::npos);
  p = {};
  p.mover_factor = 0.5;
  EXPECT_NE(message(p).find("scene.xml: swarmnav/safety/mover_factor"), std::string::npos);
  p = {};
  p.half_width = 0.0;
  EXPECT_NE(message(p).find("half_width"), std::string::npos);
  EXPECT_EQ(message(SafetyFilterParams{}), "");
}

}  // namespace
}  // namespace swarmnav
