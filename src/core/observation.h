// The observation o^t = [o_self, o_sur,1..m] of eq. (4) and the neighbour features it is built from.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/velocity_obstacle.h"

namespace swarmnav {

// What a robot knows about itself.
struct SelfState {
  Vec2 position;
  Vec2 velocity;
  double heading = 0.0;  // θ^t [rad]
  Vec2 goal;
  bool at_goal = false;
};

// One perceived object: another robot (reciprocal → RVO), a dynamic or a static obstacle (→ VO).
struct Neighbor {
  enum class Kind { kRobot, kDynamicObstacle, kStaticObstacle };
  Vec2 position;
  Vec2 velocity;
  double radius = 0.0;  // physical radius of the object
  Kind kind = Kind::kRobot;
  bool reciprocal() const { return kind == Kind::kRobot; }
};

// Per-neighbour quantities shared by the observation and the reward.
struct NeighborFeature {
  VelocityCone cone;       // c_j: RVO for robots, VO for obstacles, built with R_c + radius_j
  double distance = 0.0;   // d_j: gap between the virtual disc R_c and the object, |p_j − p| − R_c − radius_j
  double ttc = kInfinity;  // ξ_j: exact time to collision at the current velocities (same radii)
  double risk = 0.0;       // r_j, eq. (5)
  int index = -1;          // index into the candidate list it came from
};

inline constexpr int kSelfDim = 6;  // [v_x, v_y, θ, v_des_x, v_des_y, R_c]
inline constexpr int kSurDim = 8;   // [v_px, v_py, v_lx, v_ly, v_rx, v_ry, d, r]

// v_des = v_max (cos α, sin α) towards the goal; 0 once the robot is at its goal (Sec. IV-E.1).
Vec2 DesiredVelocity(Vec2 position, Vec2 goal, double v_max, bool at_goal);

// Which m neighbours the observation holds, and how their risk is gated. The default is SwarmNav's
// (eq. 4: the m nearest); RL-RVO's authors' code keeps the m of highest risk and zeroes the risk of an
// object whose time to collision is at least 5 s (models/configs/rl_rvo.yaml, src/policy/README.md).
enum class NeighborSelection { kNearest, kHighestRisk };
// How the features are computed. kSwarmNav: eq. (4)-(5) as below. kRlRvoCode: as RL-RVO's authors'
// code builds them (gym_env rvo_inter.config_vo_circle2 and ir_gym.observation, test mode):
//   - a robot at rest (v_j = 0) gets a VO, not an RVO (their `if mvx == 0 and mvy == 0: mode = 'vo'`);
//   - d_j = |p_j − p| − radius_j, from the robot's centre (their min_dis = real_dis_mr − mr);
//   - ξ_j is computed only when the robot's velocity lies in the cone c_j (their vo_out_jud_vector on
//     the commanded velocity, which in our world is the velocity the robot then has), else +∞;
//   - every observation value is rounded to 2 decimals (their np.round(observation, 2)).
enum class ObservationFeatures { kSwarmNav, kRlRvoCode };
struct ObservationParams {
  NeighborSelection selection = NeighborSelection::kNearest;
  double risk_horizon = kInfinity;  // ξ_j ≥ this → r_j = 0 (and ξ_j = +∞) [s]
  ObservationFeatures features = ObservationFeatures::kSwarmNav;
};
const char* NeighborSelectionName(NeighborSelection s);  // "nearest" | "highest_risk"
const char* ObservationFeaturesName(ObservationFeatures f);  // "swarmnav" | "rl_rvo_code"
// The value named `name` ("swarmnav" | "rl_rvo_code"); false when there is none.
bool ParseObservationFeatures(const std::string& name, ObservationFeatures* out);

// np.round(x, 2) as NumPy computes it: rint(x · 100) / 100 (halves to even).
double RoundToHundredths(double x);

// Chooses (at most) m candidates whose centre lies within r_max and computes their features, returned in
// the order the network reads them (Sec. IV-C): ascending risk r_j, ties in descending distance d_j, so
// the most dangerous and closest object comes last in the sequence. kNearest keeps the m nearest by
// centre distance (ties by candidate index); kHighestRisk the m highest risks (ties: nearest first, then
// candidate index).
std::vector<NeighborFeature> NeighborFeatures(const SelfState& self, std::span<const Neighbor> candidates,
                                              const TableI& table, const ObservationParams& params = {});

struct Observation {
  std::array<double, kSelfDim> self{};
  // m rows, zero-padded. Padding rows come first, real neighbours after them in NeighborFeatures order,
  // so the forward GRU always ends on the most critical neighbour. `count` real rows.
  std::vector<std::array<double, kSurDim>> sur;
  int count = 0;
};

// o_self and o_sur of eq. (4).
// With params.features = kRlRvoCode every value is rounded to 2 decimals (RoundToHundredths).
Observation BuildObservation(const SelfState& self, std::span<const NeighborFeature> features, const TableI& table,
                             const ObservationParams& params = {});

// Writes the observation as kSelfDim + m·kSurDim floats (self first), the layout the policy consumes.
void FlattenObservation(const Observation& obs, std::span<float> out);

}  // namespace swarmnav
