#include "core/reward.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace swarmnav {

double RvoReward(bool in_rvo, double xi, double dis_des, const TableI& t) {
  // eq. (10), branches in the paper's order.
  if (!in_rvo || xi > 5.0) return t.a_1 - t.b * dis_des;
  if (xi > 0.1) return t.a_2 - t.c_1 / (xi + t.f);
  return -t.c_2 / (xi + t.f);
}

double AdvancePlanningReward(double heading, const RewardRegion& region, std::span<const PenaltyRegion> penalties,
                             double h) {
  if (!region.valid) return 0.0;
  const double theta_max = std::max(std::abs(region.theta1), std::abs(region.theta2));
  const double mag = h * std::abs(theta_max - heading);  // eq. (12)
  for (const PenaltyRegion& p : penalties)
    if (HeadingInPenaltyRegion(p, heading)) return -mag;
  return HeadingInRewardRegion(region, heading) ? mag : 0.0;
}

double GoalReward(bool reached_goal, double g) { return reached_goal ? g : 0.0; }  // eq. (13)
double CollisionReward(bool collided, double g) { return collided ? -g : 0.0; }    // eq. (14)

RewardTerms ComputeReward(const RewardInput& in, const TableI& t, bool use_ap) {
  RewardTerms r;
  bool in_rvo = false;
  double xi = kInfinity;
  for (const NeighborFeature& f : in.features) {
    in_rvo = in_rvo || InsideCone(f.cone, in.self.velocity);
    xi = std::min(xi, f.ttc);
  }
  const Vec2 v_des = DesiredVelocity(in.self.position, in.self.goal, t.v_max, in.self.at_goal);
  r.rvo = RvoReward(in_rvo, xi, Norm(in.self.velocity - v_des), t);
  if (use_ap) {
    const RewardRegion region = MakeRewardRegion(in.self.position, in.self.goal, AmplifiedGoalRadius(t.K, t.R_goal));
    std::vector<double> inflated(in.dynamic_radii.size());
    for (size_t i = 0; i < inflated.size(); ++i) inflated[i] = t.R_c + in.dynamic_radii[i];
    std::vector<PenaltyRegion> pens;
    PenaltyRegions(region, in.dynamic_obstacles, inflated, pens);
    r.ap = AdvancePlanningReward(in.self.heading, region, pens, t.h);
  }
  r.goal = GoalReward(in.reached_goal, t.g);
  r.collision = CollisionReward(in.collided, t.g);
  return r;
}

double RlRvoReward(bool in_vo, double xi, double dis_des) {
  if (!in_vo) return 0.3 - dis_des;
  if (xi < 0.1) return 0.3 - 3.6 / (xi + 0.2);
  return 0.3 - 1.2 / (xi + 0.2);
}

double RlRvoStepReward(const SelfState& self, Vec2 command, std::span<const Neighbor> candidates, const TableI& t) {
  bool in_vo = false;
  double xi = kInfinity;
  const double r2 = t.r_max * t.r_max;
  for (const Neighbor& n : candidates) {
    if (NormSq(n.position - self.position) > r2) continue;
    const double combined = t.R_c + n.radius;
    const bool rvo = n.reciprocal() && NormSq(n.velocity) > 0.0;
    const VelocityCone cone = rvo ? ReciprocalVelocityObstacle(self.position, self.velocity, n.position, n.velocity, combined)
                                  : VelocityObstacle(self.position, n.position, n.velocity, combined);
    if (!InsideCone(cone, command)) continue;
    // Relative velocity of the other as seen from us (TimeToCollision's convention: v_B − v_A).
    const Vec2 rel_vel = rvo ? self.velocity + n.velocity - command * 2.0 : n.velocity - command;
    const double ttc = TimeToCollision(n.position - self.position, rel_vel, combined);
    if (ttc >= kRlRvoHorizon) continue;
    in_vo = true;
    xi = std::min(xi, ttc);
  }
  const Vec2 v_des = DesiredVelocity(self.position, self.goal, t.v_max, self.at_goal);
  return RlRvoReward(in_vo, xi, Norm(command - v_des));
}

}  // namespace swarmnav
