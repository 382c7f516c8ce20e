#include "core/observation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmnav {
namespace {

constexpr double kEps = 1e-9;

SelfState MovingRight() {
  SelfState s;
  s.position = {0, 0};
  s.velocity = {1, 0};
  s.heading = 0.0;
  s.goal = {10, 0};
  return s;
}

TEST(DesiredVelocity, PointsAtTheGoalAtFullSpeedAndStopsThere) {
  const Vec2 v = DesiredVelocity({0, 0}, {3, 4}, 1.5, false);  // α = atan2(4, 3): (0.9, 1.2)
  EXPECT_NEAR(v.x, 0.9, kEps);
  EXPECT_NEAR(v.y, 1.2, kEps);
  EXPECT_EQ(DesiredVelocity({0, 0}, {3, 4}, 1.5, true), (Vec2{0, 0}));
}

TEST(Observation, SelfPartIsEq4) {
  const TableI t;
  const Observation o = BuildObservation(MovingRight(), {}, t);
  // [v, θ, v_des, R_c] = [1, 0, 0, 1.5, 0, 0.3]
  EXPECT_EQ(o.self[0], 1.0);
  EXPECT_EQ(o.self[2], 0.0);
  EXPECT_NEAR(o.self[3], 1.5, kEps);
  EXPECT_NEAR(o.self[4], 0.0, kEps);
  EXPECT_EQ(o.self[5], 0.3);
  EXPECT_EQ(o.count, 0);
  ASSERT_EQ(o.sur.size(), 5u);
  for (const auto& row : o.sur)
    for (double v : row) EXPECT_EQ(v, 0.0);
}

TEST(Observation, FeaturesOrderingAndPadding) {
  const TableI t;  // m = 5, r_max = 4, R_c = 0.3, D = 0.2
  const std::vector<Neighbor> cand = {
      {{2, 0}, {-1, 0}, 0.2, Neighbor::Kind::kRobot},            // head-on robot
      {{0, 3}, {0, 0}, 0.1, Neighbor::Kind::kDynamicObstacle},   // obstacle beside the path
      {{5, 0}, {0, 0}, 0.2, Neighbor::Kind::kRobot},             // beyond r_max
  };
  const auto f = NeighborFeatures(MovingRight(), cand, t);
  ASSERT_EQ(f.size(), 2u);
  // Ascending risk: the obstacle (never hit, r = 0) before the robot.
  EXPECT_EQ(f[0].index, 1);
  EXPECT_EQ(f[1].index, 0);
  // Robot: combined radius 0.3 + 0.2 = 0.5; d = 2 − 0.5 = 1.5; |2 − 2t| = 0.5 → ξ = 0.75; r = 1/0.95.
  EXPECT_NEAR(f[1].distance, 1.5, kEps);
  EXPECT_NEAR(f[1].ttc, 0.75, kEps);
  EXPECT_NEAR(f[1].risk, 1.0 / 0.95, kEps);
  // RVO apex (v_A + v_B)/2 = 0; left ray rotated by asin(0.5/2) = 0.25268: (0.9682458, 0.25).
  EXPECT_NEAR(f[1].cone.apex.x, 0.0, kEps);
  EXPECT_NEAR(f[1].cone.left.x, 0.9682458365518543, 1e-12);
  EXPECT_NEAR(f[1].cone.left.y, 0.25, 1e-12);
  // Obstacle: VO apex = its velocity 0; d = 3 − 0.4 = 2.6; passes → r = 0.
  EXPECT_NEAR(f[0].distance, 2.6, kEps);
  EXPECT_EQ(f[0].risk, 0.0);

  const Observation o = BuildObservation(MovingRight(), f, t);
  EXPECT_EQ(o.count, 2);
  for (int j = 0; j < 3; ++j)
    for (double v : o.sur[j]) EXPECT_EQ(v, 0.0);  // padding first
  EXPECT_NEAR(o.sur[3][6], 2.6, kEps);              // obstacle row
  EXPECT_NEAR(o.sur[4][6], 1.5, kEps);              // robot row last
  EXPECT_NEAR(o.sur[4][7], 1.0 / 0.95, kEps);

  std::vector<float> flat(kSelfDim + 5 * kSurDim);
  FlattenObservation(o, flat);
  EXPECT_FLOAT_EQ(flat[0], 1.0f);
  EXPECT_FLOAT_EQ(flat[kSelfDim + 4 * kSurDim + 6], 1.5f);
}

TEST(Observation, EqualRiskTiesInDescendingDistance) {
  const TableI t;
  const std::vector<Neighbor> cand = {
      {{0, 1.5}, {0, 0}, 0.1, Neighbor::Kind::kStaticObstacle},  // d = 1.1
      {{0, -3}, {0, 0}, 0.1, Neighbor::Kind::kStaticObstacle},   // d = 2.6
  };
  const auto f = NeighborFeatures(MovingRight(), cand, t);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].index, 1);  // farther first
  EXPECT_EQ(f[1].index, 0);
}

TEST(Observation, KeepsTheMNearest) {
  TableI t;
  t.m = 2;
  std::vector<Neighbor> cand;
  for (int i = 1; i <= 4; ++i) cand.push_back({{0, 0.5 + i * 0.5}, {0, 0}, 0.1, Neighbor::Kind::kStaticObstacle});
  const auto f = NeighborFeatures(MovingRight(), cand, t);
  ASSERT_EQ(f.size(), 2u);  // the two nearest: y = 1.0 and 1.5
  EXPECT_EQ(f[0].index, 1);
  EXPECT_EQ(f[1].index, 0);
}

// RL-RVO's selection: the m highest risks, not the m nearest. Two near discs beside the path (never hit,
// risk 0) and a robot 3 m ahead coming head-on: ξ = (3 − 0.5) / 2 = 1.25 s, r = 1 / (1.25 + 0.2).
TEST(Observation, HighestRiskSelectionKeepsTheThreatBeyondTheNearest) {
  TableI t;
  t.m = 2;
  const std::vector<Neighbor> cand = {{{0, 1.0}, {0, 0}, 0.1, Neighbor::Kind::kStaticObstacle},
                                      {{0, -1.2}, {0, 0}, 0.1, Neighbor::Kind::kStaticObstacle},
                                      {{3, 0}, {-1, 0}, 0.2, Neighbor::Kind::kRobot}};
  const auto nearest = NeighborFeatures(MovingRight(), cand, t);
  ASSERT_EQ(nearest.size(), 2u);
  EXPECT_EQ(nearest[0].index, 1);  // both risk 0: the farther (y = −1.2) first
  EXPECT_EQ(nearest[1].index, 0);
  ObservationParams risk;
  risk.selection = NeighborSelection::kHighestRisk;
  const auto f = NeighborFeatures(MovingRight(), cand, t, risk);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].index, 0);  // the nearer of the two risk-0 discs
  EXPECT_EQ(f[1].index, 2);  // the threat, last
  EXPECT_NEAR(f[1].ttc, 1.25, kEps);
  EXPECT_NEAR(f[1].risk, 1.0 / 1.45, kEps);
}

// The risk horizon: a collision 2.5 s away counts, one at 6.25 s does not (r = 0, ξ = ∞).
TEST(Observation, RiskHorizonZeroesLaterCollisions) {
  TableI t;
  ObservationParams p;
  p.risk_horizon = 5.0;
  const std::vector<Neighbor> cand = {{{3, 0}, {0, 0}, 0.2, Neighbor::Kind::kStaticObstacle},
                                      {{0, 0}, {0, 0}, 0.0, Neighbor::Kind::kStaticObstacle}};
  SelfState slow = MovingRight();
  slow.velocity = {0.4, 0};
  const std::vector<Neighbor> one(cand.begin(), cand.begin() + 1);
  const auto f = NeighborFeatures(slow, one, t, p);  // ξ = (3 − 0.5) / 0.4 = 6.25 s
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].risk, 0.0);
  EXPECT_EQ(f[0].ttc, kInfinity);
  slow.velocity = {1.0, 0};  // ξ = 2.5 s
  EXPECT_NEAR(NeighborFeatures(slow, one, t, p)[0].risk, 1.0 / 2.7, kEps);
}

}  // namespace
}  // namespace swarmnav
