#include "core/reward.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmnav {
namespace {

constexpr double kEps = 1e-9;

TEST(RvoReward, EachBranchOfEq10) {
  const TableI t;  // a1 = a2 = 0.3, b = 1, c1 = 1.2, c2 = 3, f = 0.2
  EXPECT_NEAR(RvoReward(false, 0.05, 0.5, t), 0.3 - 0.5, kEps);   // outside the RVO: a1 − b·dis
  EXPECT_NEAR(RvoReward(true, 6.0, 0.5, t), 0.3 - 0.5, kEps);     // inside but ξ > 5
  EXPECT_NEAR(RvoReward(true, 1.0, 0.5, t), 0.3 - 1.2 / 1.2, kEps);  // a2 − c1/(ξ+f) = −0.7
  EXPECT_NEAR(RvoReward(true, 0.1, 0.5, t), -3.0 / 0.3, kEps);    // ξ ≤ 0.1: −c2/(ξ+f) = −10
  EXPECT_NEAR(RvoReward(true, 0.05, 0.5, t), -3.0 / 0.25, kEps);  // −12
}

TEST(Reward, GoalAndCollisionEq13And14) {
  EXPECT_EQ(GoalReward(true, 6.0), 6.0);
  EXPECT_EQ(GoalReward(false, 6.0), 0.0);
  EXPECT_EQ(CollisionReward(true, 6.0), -6.0);
  EXPECT_EQ(CollisionReward(false, 6.0), 0.0);
}

TEST(Reward, TotalEq15FromARobotStateHeadOn) {
  const TableI t;
  SelfState s;
  s.position = {0, 0};
  s.velocity = {1, 0};
  s.goal = {10, 0};
  const std::vector<Neighbor> cand = {{{2, 0}, {-1, 0}, 0.2, Neighbor::Kind::kRobot}};
  const auto f = NeighborFeatures(s, cand, t);
  RewardInput in;
  in.self = s;
  in.features = f;
  // In the RVO with ξ = 0.75: a2 − c1/(0.75 + 0.2) = 0.3 − 1.2/0.95.
  const RewardTerms r = ComputeReward(in, t, false);
  EXPECT_NEAR(r.rvo, 0.3 - 1.2 / 0.95, kEps);
  EXPECT_EQ(r.ap, 0.0);
  in.reached_goal = true;
  EXPECT_NEAR(ComputeReward(in, t, false).Total(), 0.3 - 1.2 / 0.95 + 6.0, kEps);
}

TEST(Reward, FreeRobotTrackingVdesGetsA1) {
  const TableI t;
  SelfState s;
  s.velocity = {1.5, 0};
  s.goal = {10, 0};
  RewardInput in;
  in.self = s;
  // No neighbours, v = v_des: a1 − b·0 = 0.3. With r_ap: robot at (0,0), |Δy| = 0 → tangent wedge
  // (half-angle asin(0.8/10)); heading 0 is inside: h·|θ_max − 0| = 0.9·asin(0.08).
  EXPECT_NEAR(ComputeReward(in, t, false).Total(), 0.3, kEps);
  EXPECT_NEAR(ComputeReward(in, t, true).ap, 0.9 * std::asin(0.08), 1e-12);
}

// RL-RVO's authors' reward (reward.h): 0.3 − |v′ − v_des| outside every cone, 0.3 − 1.2/(ξ + 0.2) inside,
// 0.3 − 3.6/(ξ + 0.2) below ξ = 0.1 s.
TEST(RlRvoReward, EachBranch) {
  EXPECT_NEAR(RlRvoReward(false, 0.05, 0.5), -0.2, kEps);
  EXPECT_NEAR(RlRvoReward(true, 1.0, 0.5), 0.3 - 1.0, kEps);
  EXPECT_NEAR(RlRvoReward(true, 0.1, 0.5), 0.3 - 1.2 / 0.3, kEps);  // 0.1 is not below 0.1
  EXPECT_NEAR(RlRvoReward(true, 0.05, 0.5), 0.3 - 3.6 / 0.25, kEps);
}

// Before the step, on the command v′. Robot at the origin moving (1, 0), a robot at (2, 0) moving (−1, 0).
TEST(RlRvoReward, StepRewardUsesTheCommandAndTheRvoImpliedRelativeVelocity) {
  const TableI t;
  SelfState s;
  s.velocity = {1, 0};
  s.goal = {10, 0};
  const std::vector<Neighbor> robot = {{{2, 0}, {-1, 0}, 0.2, Neighbor::Kind::kRobot}};
  // v′ = (1, 0) lies in the RVO (apex 0); relative velocity 2v′ − v − v_j = (2, 0): ξ = (2 − 0.5) / 2.
  EXPECT_NEAR(RlRvoStepReward(s, {1, 0}, robot, t), 0.3 - 1.2 / (0.75 + 0.2), kEps);
  // v′ = (1.5, 0): relative velocity (3, 0), ξ = 0.5.
  EXPECT_NEAR(RlRvoStepReward(s, {1.5, 0}, robot, t), 0.3 - 1.2 / 0.7, kEps);
  // v′ = (0, 1.5) leaves the cone: 0.3 − |(0, 1.5) − (1.5, 0)|.
  EXPECT_NEAR(RlRvoStepReward(s, {0, 1.5}, robot, t), 0.3 - std::sqrt(4.5), kEps);
  // An obstacle at rest 3.9 m ahead (VO, combined radius 0.4): at 0.5 m/s ξ = 7 s ≥ 5 s, no penalty;
  // at 1.5 m/s ξ = 3.5 / 1.5.
  const std::vector<Neighbor> post = {{{3.9, 0}, {0, 0}, 0.1, Neighbor::Kind::kDynamicObstacle}};
  EXPECT_NEAR(RlRvoStepReward(s, {0.5, 0}, post, t), 0.3 - 1.0, kEps);
  EXPECT_NEAR(RlRvoStepReward(s, {1.5, 0}, post, t), 0.3 - 1.2 / (3.5 / 1.5 + 0.2), kEps);
  // Beyond r_max = 4 nothing counts.
  const std::vector<Neighbor> far = {{{4.5, 0}, {0, 0}, 0.1, Neighbor::Kind::kDynamicObstacle}};
  EXPECT_NEAR(RlRvoStepReward(s, {1.5, 0}, far, t), 0.3, kEps);
  // Overlapping already (centres 0.45 apart < 0.5): ξ = 0 → 0.3 − 3.6 / 0.2.
  const std::vector<Neighbor> touching = {{{0.45, 0}, {0, 0}, 0.2, Neighbor::Kind::kRobot}};
  EXPECT_NEAR(RlRvoStepReward(s, {1, 0}, touching, t), 0.3 - 18.0, kEps);
}

}  // namespace
}  // namespace swarmnav
