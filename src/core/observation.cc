#include "core/observation.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace swarmnav {

Vec2 DesiredVelocity(Vec2 position, Vec2 goal, double v_max, bool at_goal) {
  const Vec2 to_goal = goal - position;
  if (at_goal || NormSq(to_goal) == 0.0) return {};
  return FromPolar(v_max, Angle(to_goal));  // α^t = angle of p_goal − p^t
}

const char* NeighborSelectionName(NeighborSelection s) {
  return s == NeighborSelection::kHighestRisk ? "highest_risk" : "nearest";
}

const char* ObservationFeaturesName(ObservationFeatures f) {
  return f == ObservationFeatures::kRlRvoCode ? "rl_rvo_code" : "swarmnav";
}

bool ParseObservationFeatures(const std::string& name, ObservationFeatures* out) {
  for (ObservationFeatures f : {ObservationFeatures::kSwarmNav, ObservationFeatures::kRlRvoCode})
    if (name == ObservationFeaturesName(f)) {
      *out = f;
      return true;
    }
  return false;
}

double RoundToHundredths(double x) { return std::nearbyint(x * 100.0) / 100.0; }

namespace {

// RL-RVO's authors' neighbour row (rvo_inter.config_vo_circle2 in test mode, the command being the
// robot's velocity): the cone (a VO for anything at rest), d_j from the robot's centre, ξ_j only for a
// velocity inside the cone.
NeighborFeature MakeRlRvoCodeFeature(const SelfState& self, const Neighbor& n, double d2, int index,
                                     const TableI& table, const ObservationParams& params) {
  const double combined = table.R_c + n.radius;  // their r + mr (r: the robot's radius_collision)
  const bool rvo = n.reciprocal() && NormSq(n.velocity) > 0.0;
  NeighborFeature f;
  f.cone = rvo ? ReciprocalVelocityObstacle(self.position, self.velocity, n.position, n.velocity, combined)
               : VelocityObstacle(self.position, n.position, n.velocity, combined);
  f.distance = std::sqrt(d2) - n.radius;  // their min_dis = real_dis_mr − mr
  // Their relative velocity 2v − v_j − v (RVO) or v − v_j (VO) is v − v_j either way when the command is v.
  f.ttc = InsideCone(f.cone, self.velocity)
              ? TimeToCollision(n.position - self.position, n.velocity - self.velocity, combined)
              : kInfinity;
  if (f.ttc >= params.risk_horizon) f.ttc = kInfinity;
  f.risk = CollisionRisk(f.ttc, table.D);  // their input_exp_time = 1 / (exp_time + 0.2)
  f.index = index;
  return f;
}

NeighborFeature MakeFeature(const SelfState& self, const Neighbor& n, double d2, int index, const TableI& table,
                            const ObservationParams& params) {
  if (params.features == ObservationFeatures::kRlRvoCode) return MakeRlRvoCodeFeature(self, n, d2, index, table, params);
  const double combined = table.R_c + n.radius;
  NeighborFeature f;
  f.cone = n.reciprocal()
               ? ReciprocalVelocityObstacle(self.position, self.velocity, n.position, n.velocity, combined)
               : VelocityObstacle(self.position, n.position, n.velocity, combined);
  f.distance = std::sqrt(d2) - combined;
  f.ttc = TimeToCollision(n.position - self.position, n.velocity - self.velocity, combined);
  if (f.ttc >= params.risk_horizon) f.ttc = kInfinity;
  f.risk = CollisionRisk(f.ttc, table.D);
  f.index = index;
  return f;
}

}  // namespace

std::vector<NeighborFeature> NeighborFeatures(const SelfState& self, std::span<const Neighbor> candidates,
                                              const TableI& table, const ObservationParams& params) {
  // Everything whose centre lies within r_max.
  std::vector<std::pair<double, int>> near;
  near.reserve(candidates.size());
  const double r2 = table.r_max * table.r_max;
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    const double d2 = NormSq(candidates[i].position - self.position);
    if (d2 <= r2) near.emplace_back(d2, i);
  }
  const size_t m = std::min<size_t>(near.size(), static_cast<size_t>(table.m));
  std::vector<NeighborFeature> out;
  if (params.selection == NeighborSelection::kNearest) {
    std::partial_sort(near.begin(), near.begin() + m, near.end());  // the m nearest
    near.resize(m);
    out.reserve(m);
    for (const auto& [d2, i] : near) out.push_back(MakeFeature(self, candidates[i], d2, i, table, params));
  } else {
    out.reserve(near.size());
    for (const auto& [d2, i] : near) out.push_back(MakeFeature(self, candidates[i], d2, i, table, params));
    std::partial_sort(out.begin(), out.begin() + m, out.end(), [](const NeighborFeature& a, const NeighborFeature& b) {
      if (a.risk != b.risk) return a.risk > b.risk;
      if (a.distance != b.distance) return a.distance < b.distance;
      return a.index < b.index;
    });
    out.resize(m);
  }
  std::stable_sort(out.begin(), out.end(), [](const NeighborFeature& a, const NeighborFeature& b) {
    if (a.risk != b.risk) return a.risk < b.risk;
    return a.distance > b.distance;
  });
  return out;
}

Observation BuildObservation(const SelfState& self, std::span<const NeighborFeature> features, const TableI& table,
                             const ObservationParams& params) {
  Observation obs;
  const Vec2 v_des = DesiredVelocity(self.position, self.goal, table.v_max, self.at_goal);
  obs.self = {self.velocity.x, self.velocity.y, self.heading, v_des.x, v_des.y, table.R_c};  // o_self, eq. (4)
  obs.sur.assign(table.m, {});
  obs.count = static_cast<int>(std::min<size_t>(features.size(), table.m));
  const int pad = table.m - obs.count;
  for (int j = 0; j < obs.count; ++j) {
    const NeighborFeature& f = features[features.size() - obs.count + j];
    obs.sur[pad + j] = {f.cone.apex.x,  f.cone.apex.y,  f.cone.left.x, f.cone.left.y,
                        f.cone.right.x, f.cone.right.y, f.distance,    f.risk};  // o_sur,j = [c_j, d_j, r_j]
  }
  if (params.features == ObservationFeatures::kRlRvoCode) {  // their np.round(observation, 2)
    for (double& v : obs.self) v = RoundToHundredths(v);
    for (int j = pad; j < table.m; ++j)
      for (double& v : obs.sur[j]) v = RoundToHundredths(v);
  }
  return obs;
}

void FlattenObservation(const Observation& obs, std::span<float> out) {
  assert(out.size() == kSelfDim + obs.sur.size() * kSurDim);
  size_t k = 0;
  for (double v : obs.self) out[k++] = static_cast<float>(v);
  for (const auto& row : obs.sur)
    for (double v : row) out[k++] = static_cast<float>(v);
}

}  // namespace swarmnav
