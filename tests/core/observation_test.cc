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

// features: rl_rvo_code, worked out by hand from RL-RVO's authors' rvo_inter.config_vo_circle2 and
// ir_gym.observation (their test world: radius_collision r = 0.4, here R_c; neighbours' radius mr = 0.2).
// The robot at (0, 0) moves at (1, 0) towards (10, 0).
//   A, a robot at (2, 0) coming at (-1, 0): RVO apex ((1 - 1)/2, 0) = (0, 0); half-angle asin(0.6/2) =
//      0.3046927; left (cos, sin) = (0.9539392, 0.3), right (0.9539392, -0.3); min_dis = 2 - 0.2 = 1.8;
//      (1, 0) is in the cone, relative velocity 2(1, 0) - (-1, 0) - (1, 0) = (2, 0) from (-2, 0):
//      4t² - 8t + 3.64 = 0, t = (8 - 2.4)/8 = 0.7 s; 1/(0.7 + 0.2) = 1.1111 -> 1.11.
//   B, a robot at rest at (0, 1): their VO (mvx = mvy = 0), apex (0, 0), half-angle asin(0.6) = 0.6435011,
//      left at π/2 + 0.6435 -> (-0.6, 0.8), right at π/2 - 0.6435 -> (0.6, 0.8); (1, 0) lies outside:
//      exp_time = inf, risk 0; min_dis = 1 - 0.2 = 0.8. (SwarmNav's features: an RVO, apex (0.5, 0).)
//   C, a static disc at (-0.5, 0), inside r + mr = 0.6: the cone is clamped to the half-plane towards it
//      (left at -π/2 -> (0, -1), right at π/2 -> (0, 1)); (1, 0) points away: risk 0 (SwarmNav's: ξ = 0,
//      risk 5); min_dis = 0.5 - 0.2 = 0.3.
// Order (their sort: ascending risk, then descending min_dis; the last m kept): B, C, A after 2 padding rows.
TEST(Observation, RlRvoCodeFeaturesAreTheirRvoInterRows) {
  TableI t;
  t.R_c = 0.4;
  ObservationParams p;
  p.selection = NeighborSelection::kHighestRisk;
  p.risk_horizon = 5.0;
  p.features = ObservationFeatures::kRlRvoCode;
  const std::vector<Neighbor> cand = {{{2, 0}, {-1, 0}, 0.2, Neighbor::Kind::kRobot},
                                      {{0, 1}, {0, 0}, 0.2, Neighbor::Kind::kRobot},
                                      {{-0.5, 0}, {0, 0}, 0.2, Neighbor::Kind::kStaticObstacle}};
  const auto f = NeighborFeatures(MovingRight(), cand, t, p);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].index, 1);
  EXPECT_EQ(f[1].index, 2);
  EXPECT_EQ(f[2].index, 0);
  EXPECT_NEAR(f[2].ttc, 0.7, kEps);
  EXPECT_NEAR(f[2].risk, 1.0 / 0.9, kEps);
  EXPECT_EQ(f[1].ttc, kInfinity);
  const Observation o = BuildObservation(MovingRight(), f, t, p);
  const std::array<double, kSelfDim> self = {1, 0, 0, 1.5, 0, 0.4};
  for (int k = 0; k < kSelfDim; ++k) EXPECT_NEAR(o.self[k], self[k], kEps) << k;
  const std::vector<std::array<double, kSurDim>> rows = {{0, 0, 0, 0, 0, 0, 0, 0},
                                                         {0, 0, 0, 0, 0, 0, 0, 0},
                                                         {0, 0, -0.6, 0.8, 0.6, 0.8, 0.8, 0},
                                                         {0, 0, 0, -1, 0, 1, 0.3, 0},
                                                         {0, 0, 0.95, 0.3, 0.95, -0.3, 1.8, 1.11}};
  ASSERT_EQ(o.sur.size(), rows.size());
  for (size_t j = 0; j < rows.size(); ++j)
    for (int k = 0; k < kSurDim; ++k) EXPECT_NEAR(o.sur[j][k], rows[j][k], kEps) << j << "," << k;
  // SwarmNav's features for B differ where their code does: RVO apex (0.5, 0), d = 1 - 0.4 - 0.2 = 0.4.
  const std::vector<Neighbor> b(cand.begin() + 1, cand.begin() + 2);
  const auto ours = NeighborFeatures(MovingRight(), b, t);
  EXPECT_NEAR(ours[0].cone.apex.x, 0.5, kEps);
  EXPECT_NEAR(ours[0].distance, 0.4, kEps);
}

// NumPy's np.round(x, 2): rint(100 x) / 100, halves to even on the scaled value.
TEST(Observation, RoundToHundredthsIsNumpysRound) {
  EXPECT_EQ(RoundToHundredths(1.1111), 1.11);
  EXPECT_EQ(RoundToHundredths(-0.2999), -0.3);
  EXPECT_EQ(RoundToHundredths(0.125), 0.12);   // 12.5 -> 12 (even)
  EXPECT_EQ(RoundToHundredths(0.375), 0.38);   // 37.5 -> 38 (even)
  EXPECT_EQ(RoundToHundredths(6.123e-17), 0.0);
}

}  // namespace
}  // namespace swarmnav
