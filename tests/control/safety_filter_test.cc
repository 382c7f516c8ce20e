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

#include "control/safety_filter.h"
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
