// The SwarmNav reward (paper Sec. IV-E, eq. 10, 12–15).
#pragma once

#include <span>

#include "core/config.h"
#include "core/goal_region.h"
#include "core/observation.h"

namespace swarmnav {

// r_rvo, eq. (10). `in_rvo`: v^t lies in some neighbour's cone (eq. 11); `xi`: the shortest time to
// collision over the perceived neighbours (+∞ for none); `dis_des` = |v^t − v_des^t|.
double RvoReward(bool in_rvo, double xi, double dis_des, const TableI& t);

// r_ap, eq. (12): h·|θ_max − θ^t| inside A_re and outside every A_pen, −h·|θ_max − θ^t| inside an
// A_pen, 0 otherwise; θ_max = max(|θ_1|, |θ_2|).
double AdvancePlanningReward(double heading, const RewardRegion& region, std::span<const PenaltyRegion> penalties,
                             double h);

double GoalReward(bool reached_goal, double g);  // r_g, eq. (13)
double CollisionReward(bool collided, double g);  // r_c, eq. (14)

struct RewardTerms {
  double rvo = 0.0, ap = 0.0, goal = 0.0, collision = 0.0;
  double Total() const { return rvo + ap + goal + collision; }  // eq. (15)
};

// Everything the reward needs about one robot at one step.
struct RewardInput {
  SelfState self;                            // after the step
  std::span<const NeighborFeature> features;  // of the perceived neighbours, after the step
  std::span<const Vec2> dynamic_obstacles;    // centres of dynamic obstacles (for A_pen)
  std::span<const double> dynamic_radii;      // their physical radii
  bool reached_goal = false;                  // reached the goal at this step
  bool collided = false;                      // collided at this step
};

// All four terms. `use_ap` switches r_ap on (stage 2);
RewardTerms ComputeReward(const RewardInput& in, const TableI& t, bool use_ap);

// ---- The RL-RVO baseline's reward, as its authors' code computes it ----
// Han et al., RA-L 2022, public code rl_rvo_nav (gym_env ir_gym.rvo_reward_cal with the training
// scripts' reward_parameter (3.0, 0.3, 0.0, 6.0, 0.3, 3.0, 0, 0)): no goal and no collision term.
// `in_vo`: the commanded velocity lies in some neighbour's cone with a time to collision ξ < 5 s;
//   in_vo, ξ ≥ 0.1:  0.3 − 1.2 / (ξ + 0.2)
//   in_vo, ξ < 0.1:  0.3 − 3.6 / (ξ + 0.2)
//   otherwise:       0.3 − |v′ − v_des|
double RlRvoReward(bool in_vo, double xi, double dis_des);
inline constexpr double kRlRvoHorizon = 5.0;  // their ctime_threshold [s]: later collisions do not count

// RlRvoReward of a robot in state `self` (before the step) commanding v′ = `command`, against every
// candidate within r_max: robots in motion by their RVO (apex (v + v_j)/2; ξ from the relative velocity
// 2v′ − v − v_j), everything else (obstacles, robots at rest) by its VO (apex v_j; ξ from v′ − v_j),
// both with the combined radius R_c + r_j.
double RlRvoStepReward(const SelfState& self, Vec2 command, std::span<const Neighbor> candidates, const TableI& t);

}  // namespace swarmnav
