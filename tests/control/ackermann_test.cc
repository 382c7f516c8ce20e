// Kinematic cases with hand-computed answers. Defaults: L = 0.2, W = W_f = 0.16, r_w = 0.035,
// v_max = 0.6, v_rev = 0.3, ω_max = 1.1, a_max = 0.5, δ_max = 0.5, δ̇_max = 3, heading_gain 2,
// min_speed_fraction 0.3, reverse_angle 2.0, reverse_max_command 0.3, reverse_max_distance 0.5. dt = 0.1 everywhere:
// Δv ≤ 0.05 and Δδ ≤ 0.3 per step.
#include <gtest/gtest.h>

#include <cmath>

#include "control/ackermann_controller.h"
#include "core/config.h"

namespace swarmnav {
namespace {

constexpr double kDt = 0.1;

AckermannController Default() { return AckermannController::Create(AckermannParams{}); }

TEST(AckermannGeometry, CommandedRadiusGivesAckermannAngles) {
  const AckermannParams p;
  // R = 1 m: δ = atan(0.2/1) = 0.197396.
  const double delta = SteeringForRadius(p.wheelbase, 1.0);
  EXPECT_NEAR(delta, 0.197396, 1e-6);
  const WheelTargets w = WheelTargetsFor(p, 0.5, delta);
  // Inner (left) knuckle atan(0.2/(1 − 0.08)) = atan(0.217391) = 0.214060,
  // outer (right) atan(0.2/(1 + 0.08)) = atan(0.185185) = 0.183110.
  EXPECT_NEAR(w.left_steer, 0.214060, 1e-6);
  EXPECT_NEAR(w.right_steer, 0.183110, 1e-6);
  // Ackermann condition cot δ_r − cot δ_l = W_f/L = 0.8 (= (1.08 − 0.92)/0.2).
  EXPECT_NEAR(1.0 / std::tan(w.right_steer) - 1.0 / std::tan(w.left_steer), 0.8, 1e-9);
  // Differential: 0.5·0.92/0.035 = 13.142857 rad/s inner, 0.5·1.08/0.035 = 15.428571 outer.
  EXPECT_NEAR(w.left_wheel, 13.142857, 1e-6);
  EXPECT_NEAR(w.right_wheel, 15.428571, 1e-6);
  // The mirror turn (R = −1) swaps and negates the knuckles and swaps the wheels.
  const WheelTargets m = WheelTargetsFor(p, 0.5, SteeringForRadius(p.wheelbase, -1.0));
  EXPECT_NEAR(m.left_steer, -0.183110, 1e-6);
  EXPECT_NEAR(m.right_steer, -0.214060, 1e-6);
  EXPECT_NEAR(m.left_wheel, 15.428571, 1e-6);
  EXPECT_NEAR(m.right_wheel, 13.142857, 1e-6);
  // Yaw rate v·tan δ/L = 0.5·0.2/0.2 = 0.5 rad/s = v/R.
  EXPECT_NEAR(YawRate(p.wheelbase, 0.5, delta), 0.5, 1e-12);
}

TEST(AckermannController, StraightLineRampsAtMaxAcceleration) {
  AckermannController c = Default();
  // Command 0.4 m/s straight ahead from rest: v_k = min(0.05·k, 0.4), no steering.
  for (int k = 1; k <= 10; ++k) {
    const AckermannCommand cmd = c.Compute({0.0}, {0.4, 0.0}, kDt);
    EXPECT_NEAR(cmd.speed, std::min(0.05 * k, 0.4), 1e-12) << k;
    EXPECT_EQ(cmd.steering, 0.0);
    EXPECT_EQ(cmd.wheels.left_steer, 0.0);
    EXPECT_EQ(cmd.wheels.right_steer, 0.0);
    EXPECT_FALSE(cmd.reversing);
  }
  // Both rear wheels at 0.4/0.035 = 11.428571 rad/s.
  const AckermannCommand cmd = c.Compute({0.0}, {0.4, 0.0}, kDt);
  EXPECT_NEAR(cmd.wheels.left_wheel, 11.428571, 1e-6);
  EXPECT_NEAR(cmd.wheels.right_wheel, 11.428571, 1e-6);
}

TEST(AckermannController, AccelerationClampOverOneStep) {
  AckermannController c = Default();
  EXPECT_NEAR(c.Compute({0.0}, {0.6, 0.0}, kDt).speed, 0.05, 1e-12);   // 0 + 0.5·0.1
  EXPECT_NEAR(c.Compute({0.0}, {0.6, 0.0}, 0.02).speed, 0.06, 1e-12);  // 0.05 + 0.5·0.02
  c.Reset(0.6);
  EXPECT_NEAR(c.Compute({0.0}, {0.0, 0.0}, kDt).speed, 0.55, 1e-12);   // stop: 0.6 − 0.05
  // A command above v_max is capped: from 0.58, target min(1.0, 0.6) = 0.6, reached in one step.
  c.Reset(0.58);
  EXPECT_NEAR(c.Compute({0.0}, {1.0, 0.0}, kDt).speed, 0.6, 1e-12);
}

TEST(AckermannController, TurnsTowardsTheCommandAtTheTargetYawRate) {
  AckermannController c = Default();
  c.Reset(0.5);
  const Vec2 u = FromPolar(0.5, M_PI / 6);  // 30° left of the heading
  // Step 1: e = π/6; v* = 0.5·cos 30° = 0.433013, v = max(v*, 0.5 − 0.05) = 0.45;
  // ω* = 2·0.523599 = 1.047198, δ* = atan(0.2·1.047198/0.45) = 0.4355, rate-limited to 0 + 0.3 = 0.3;
  // ω = 0.45·tan 0.3/0.2 = 0.45·0.309336/0.2 = 0.696006.
  AckermannCommand cmd = c.Compute({0.0}, u, kDt);
  EXPECT_NEAR(cmd.speed, 0.45, 1e-12);
  EXPECT_NEAR(cmd.steering, 0.3, 1e-12);
  EXPECT_NEAR(cmd.yaw_rate, 0.696006, 1e-6);
  // Step 2 (same heading): v = 0.433013 (v* is within 0.05), δ* = atan(0.2·1.047198/0.433013) = 0.4504,
  // within 0.3 + 0.3, so the yaw rate is exactly ω* = heading_gain·e = 1.047198.
  cmd = c.Compute({0.0}, u, kDt);
  EXPECT_NEAR(cmd.speed, 0.433013, 1e-6);
  EXPECT_NEAR(cmd.yaw_rate, 1.047198, 1e-6);
  EXPECT_GT(cmd.wheels.left_steer, cmd.wheels.right_steer);  // left is the inner wheel
  EXPECT_LT(cmd.wheels.left_wheel, cmd.wheels.right_wheel);
}

TEST(AckermannController, ClampsYawRate) {
  AckermannController c = Default();
  c.Reset(0.6);
  const Vec2 u{0.0, 0.6};  // 90° left
  // Step 1: ω* = clamp(2·π/2, ±1.1) = 1.1; v* = 0.6·max(cos 90°, 0.3) = 0.18, v = 0.6 − 0.05 = 0.55;
  // δ* = atan(0.2·1.1/0.55) = atan 0.4, rate-limited to 0.3.
  c.Compute({0.0}, u, kDt);
  // Step 2: v = 0.5, δ* = atan(0.2·1.1/0.5) = atan 0.44 = 0.414507 (< 0.6): ω = 0.5·0.44/0.2 = 1.1.
  const AckermannCommand cmd = c.Compute({0.0}, u, kDt);
  EXPECT_NEAR(cmd.speed, 0.5, 1e-12);
  EXPECT_NEAR(cmd.steering, 0.414507, 1e-6);
  EXPECT_NEAR(cmd.yaw_rate, 1.1, 1e-9);
}

TEST(AckermannController, LaggingSteeringSlowsTheCarToTheYawRateLimit) {
  AckermannParams p;
  p.max_steer_rate = 0.5;  // 0.05 rad per step
  AckermannController c = AckermannController::Create(p);
  c.Reset(0.55, 0.5);
  // Straight command at 0.6: v = 0.6; δ* = 0 but δ = 0.5 − 0.05 = 0.45, tan 0.45 = 0.483055;
  // ω = 0.6·0.483055/0.2 = 1.449 > 1.1, so v = 1.1·0.2/0.483055 = 0.455435.
  const AckermannCommand cmd = c.Compute({0.0}, {0.6, 0.0}, kDt);
  EXPECT_NEAR(cmd.steering, 0.45, 1e-12);
  EXPECT_NEAR(cmd.speed, 0.455435, 1e-6);
  EXPECT_NEAR(cmd.yaw_rate, 1.1, 1e-9);
}

TEST(AckermannController, ReversesWhenTheGoalIsBehindAndSlow) {
  AckermannController c = Default();
  // (−0.2, 0): e = π ≥ 2.0 and |u| = 0.2 ≤ 0.3 → reverse; e_σ = 0, v* = −0.2, ramp −0.05 per step.
  for (int k = 1; k <= 4; ++k) {
    const AckermannCommand cmd = c.Compute({0.0}, {-0.2, 0.0}, kDt);
    EXPECT_TRUE(cmd.reversing);
    EXPECT_NEAR(cmd.speed, -0.05 * k, 1e-12);
    EXPECT_EQ(cmd.steering, 0.0);
    EXPECT_NEAR(cmd.wheels.left_wheel, -0.05 * k / 0.035, 1e-9);
  }
  // Behind and a little left, (−0.2, 0.05): e = atan2(0.05, −0.2) = 2.896614, e_σ = e − π = −0.244979;
  // v* = −0.206155·cos 0.244979 = −0.2; ω* = −0.489957 (turn clockwise: the rear swings to +y);
  // δ* = atan(0.2·(−0.489957)/(−0.2)) = +0.4558, rate-limited to 0.3; ω = −0.2·tan 0.3/0.2 = −0.309336.
  const AckermannCommand cmd = c.Compute({0.0}, {-0.2, 0.05}, kDt);
  EXPECT_TRUE(cmd.reversing);
  EXPECT_NEAR(cmd.speed, -0.2, 1e-9);
  EXPECT_NEAR(cmd.steering, 0.3, 1e-12);
  EXPECT_NEAR(cmd.yaw_rate, -0.309336, 1e-6);
  // Hysteresis: 100° off (1.745 rad: < reverse_angle but ≥ π/2) keeps reversing once reversing …
  EXPECT_TRUE(c.Compute({0.0}, FromPolar(0.2, 100.0 * M_PI / 180.0), kDt).reversing);
  // … but does not start it.
  AckermannController fresh = Default();
  EXPECT_FALSE(fresh.Compute({0.0}, FromPolar(0.2, 100.0 * M_PI / 180.0), kDt).reversing);
  // The command's speed has hysteresis too: once reversing, |u| = 0.4 (> 0.3, ≤ 1.5·0.3 = 0.45) keeps
  // reversing, |u| = 0.5 ends it; a fresh controller does not reverse for 0.4.
  EXPECT_TRUE(c.Compute({0.0}, {-0.4, 0.0}, kDt).reversing);
  EXPECT_FALSE(c.Compute({0.0}, {-0.5, 0.0}, kDt).reversing);
  AckermannController fresh2 = Default();
  EXPECT_FALSE(fresh2.Compute({0.0}, {-0.4, 0.0}, kDt).reversing);
}

TEST(AckermannController, AReverseEpisodeEndsAfterReverseMaxDistanceAndTheCarTurnsRound) {
  AckermannController c = Default();
  // (−0.2, 0) straight behind: v ramps −0.05 per step to −0.2. Reversed |v|·dt: 0.005 + 0.01 + 0.015 +
  // 0.02 = 0.05 m after 4 steps, then 0.02 m per step: 0.49 m after 26, 0.51 m after 27.
  for (int k = 1; k <= 27; ++k) EXPECT_TRUE(c.Compute({0.0}, {-0.2, 0.0}, kDt).reversing) << k;
  EXPECT_NEAR(c.state().reversed, 0.51, 1e-9);
  // Step 28 on: forward (turning round), v* = +|u| = 0.2 (not 0.3·|u|): −0.15, −0.10, …, 0.2 at step 35.
  AckermannCommand cmd;
  for (int k = 28; k <= 35; ++k) {
    cmd = c.Compute({0.0}, {-0.2, 0.0}, kDt);
    EXPECT_FALSE(cmd.reversing) << k;
    EXPECT_NEAR(cmd.speed, -0.2 + 0.05 * (k - 27), 1e-9) << k;
  }
  EXPECT_TRUE(c.state().turning_round);
  EXPECT_EQ(c.state().reversed, 0.0);
  // Once the command is within π/2 of the heading (θ = 2: e = π − 2 = 1.14) the turn is done; a command
  // behind may start a new reverse episode.
  EXPECT_FALSE(c.Compute({2.0}, {-0.2, 0.0}, kDt).reversing);
  EXPECT_FALSE(c.state().turning_round);
  EXPECT_TRUE(c.Compute({0.0}, {-0.2, 0.0}, kDt).reversing);
  // reverse_max_distance = 0: no limit.
  AckermannParams p;
  p.reverse_max_distance = 0.0;
  AckermannController unlimited = AckermannController::Create(p);
  for (int k = 1; k <= 60; ++k) EXPECT_TRUE(unlimited.Compute({0.0}, {-0.2, 0.0}, kDt).reversing) << k;
}

TEST(AckermannController, AReverseEpisodeEndedByAFastCommandTurnsRound) {
  AckermannController c = Default();
  // (−0.2, 0) straight behind: reversing, v = −0.05, −0.10.
  EXPECT_TRUE(c.Compute({0.0}, {-0.2, 0.0}, kDt).reversing);
  EXPECT_TRUE(c.Compute({0.0}, {-0.2, 0.0}, kDt).reversing);
  // |u| = 0.5 > 1.5·0.3 ends the episode with the command still behind: the car turns round.
  EXPECT_FALSE(c.Compute({0.0}, {-0.5, 0.0}, kDt).reversing);
  EXPECT_TRUE(c.state().turning_round);
  // A slow command behind again (|u| = 0.2 ≤ 0.3, |e| = π ≥ reverse_angle) no longer reverses: v goes on
  // up from −0.05 towards v* = +0.2 (turning round runs at |u|). Before, the car flipped back into reverse
  // and a command hovering around 0.45 m/s kept it rocking on the spot.
  const AckermannCommand cmd = c.Compute({0.0}, {-0.2, 0.0}, kDt);
  EXPECT_FALSE(cmd.reversing);
  EXPECT_NEAR(cmd.speed, 0.0, 1e-12);
  EXPECT_TRUE(c.state().turning_round);
}

TEST(AckermannController, AppliedKeepsTheReverseEpisode) {
  AckermannController c = Default();
  for (int k = 1; k <= 4; ++k) c.Compute({0.0}, {-0.2, 0.0}, kDt);  // reversed 0.05 m (see above)
  // SafetyFilter applied something else: the rate limits go on from it, the episode goes on.
  c.Applied(-0.1, 0.7);
  EXPECT_NEAR(c.state().speed, -0.1, 1e-12);
  EXPECT_NEAR(c.state().steering, 0.5, 1e-12);  // clamped to δ_max
  EXPECT_TRUE(c.state().reversing);
  EXPECT_NEAR(c.state().reversed, 0.05, 1e-12);
  // Reset starts afresh.
  c.Reset(-0.1, 0.0);
  EXPECT_EQ(c.state().reversed, 0.0);
  EXPECT_FALSE(c.state().turning_round);
}

TEST(AckermannController, FastCommandBehindTurnsAroundForward) {
  AckermannController c = Default();
  // (−0.6, 0): |u| = 0.6 > 0.3, so no reversing: e = π, v* = 0.6·max(cos π, 0.3) = 0.18, v = 0.05;
  // ω* = clamp(2π, ±1.1) = 1.1, δ* = atan(0.2·1.1/0.05) clamps to 0.5, rate-limited to 0.3.
  const AckermannCommand cmd = c.Compute({0.0}, {-0.6, 0.0}, kDt);
  EXPECT_FALSE(cmd.reversing);
  EXPECT_NEAR(cmd.speed, 0.05, 1e-12);
  EXPECT_NEAR(cmd.steering, 0.3, 1e-12);
}

TEST(AckermannController, StopHoldsSteeringAndDecelerates) {
  AckermannController c = Default();
  c.Reset(0.3, 0.2);
  const AckermannCommand cmd = c.Compute({1.0}, {0.0, 0.0}, kDt);
  EXPECT_NEAR(cmd.speed, 0.25, 1e-12);
  EXPECT_NEAR(cmd.steering, 0.2, 1e-12);
}

TEST(AckermannController, UsesTheWorldFrameHeading) {
  AckermannController a = Default(), b = Default();
  a.Reset(0.5);
  b.Reset(0.5);
  // The same command relative to the car: car b faces +y (θ = π/2) and is commanded along +y and 30° left.
  const AckermannCommand ca = a.Compute({0.0}, FromPolar(0.5, M_PI / 6), kDt);
  const AckermannCommand cb = b.Compute({M_PI / 2}, FromPolar(0.5, M_PI / 2 + M_PI / 6), kDt);
  EXPECT_NEAR(ca.speed, cb.speed, 1e-12);
  EXPECT_NEAR(ca.steering, cb.steering, 1e-12);
}

TEST(AckermannParams, CreateRefusesBadParams) {
  auto refuses = [](auto edit) {
    AckermannParams p;
    edit(p);
    EXPECT_THROW(AckermannController::Create(p), InputError);
  };
  refuses([](AckermannParams& p) { p.wheelbase = 0.0; });
  refuses([](AckermannParams& p) { p.track = -0.1; });
  refuses([](AckermannParams& p) { p.wheel_radius = std::nan(""); });
  refuses([](AckermannParams& p) { p.max_steer = 1.6; });
  // tan 1.3 = 3.6 → L/tan δ = 0.2/3.6 = 0.056 m < W_f/2 = 0.08 m: the inner knuckle would pass 90°.
  refuses([](AckermannParams& p) { p.max_steer = 1.3; });
  refuses([](AckermannParams& p) { p.max_accel = 0.0; });
  refuses([](AckermannParams& p) { p.reverse_angle = 1.0; });
  refuses([](AckermannParams& p) { p.min_speed_fraction = 1.5; });
  refuses([](AckermannParams& p) { p.reverse_max_distance = -0.1; });
  EXPECT_THROW(AckermannParams::FromValues(0.2, 0.0, 0.16, 0.035, 0.5), InputError);
  const AckermannParams p = AckermannParams::FromValues(0.25, 0.18, 0.17, 0.04, 0.45);
  EXPECT_EQ(p.wheelbase, 0.25);
  EXPECT_EQ(p.front_track, 0.17);
  EXPECT_EQ(p.max_speed, 0.6);  // limits keep the paper's defaults
  AckermannController c = Default();
  EXPECT_THROW(c.Compute({0.0}, {0.1, 0.0}, 0.0), InputError);
}

}  // namespace
}  // namespace swarmnav
