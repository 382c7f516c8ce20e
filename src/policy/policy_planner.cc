#include "policy/policy_planner.h"

#include "policy/checkpoint.h"
#include "policy/vec_env.h"

namespace swarmnav {

PolicyPlanner::PolicyPlanner(std::string name, PolicyWeights weights, const TableI& table, double action_clip,
                             const ObservationParams& observation, int action_decimals)
    : name_(std::move(name)),
      policy_(std::move(weights)),
      table_(table),
      action_clip_(action_clip),
      observation_(observation),
      action_decimals_(action_decimals) {}

SelfState ViewObservation(const LocalView& view, const TableI& table, std::span<float> out,
                          std::vector<NeighborFeature>& features, std::vector<Neighbor>& scaled,
                          const ObservationParams& observation) {
  return ScaledPolicyObservation(view.self, view.neighbors, SpeedFrameScale(table, view.max_speed), table, out,
                                 features, scaled, observation);
}

Vec2 ViewVelocity(const LocalView& view, const TableI& table, float ax, float ay, double action_clip) {
  const double k = SpeedFrameScale(table, view.max_speed);
  return ApplyAction(view.self.velocity * k, ax, ay, table.mu, action_clip) / k;
}

void PolicyPlanner::Plan(std::span<const LocalView> views, std::span<Vec2> velocities) {
  const int n = static_cast<int>(views.size());
  const int D = policy_.weights().obs_dim();
  obs_.resize(static_cast<size_t>(n) * D);
  mean_.resize(static_cast<size_t>(n) * 2);
  for (int i = 0; i < n; ++i)
    ViewObservation(views[i], table_, std::span<float>(obs_.data() + i * D, D), features_, scaled_, observation_);
  if (n > 0) policy_.Mean(obs_, n, mean_);
  if (action_decimals_ == 2)
    for (float& a : mean_) a = static_cast<float>(RoundToHundredths(a));
  for (int i = 0; i < n; ++i) velocities[i] = ViewVelocity(views[i], table_, mean_[2 * i], mean_[2 * i + 1], action_clip_);
}

std::unique_ptr<Planner> LoadPolicyPlanner(const std::string& checkpoint_path, const Config& config) {
  CheckpointMeta meta = ReadSidecar(checkpoint_path);
  CheckLayout(meta, config.table, checkpoint_path);
  PolicyWeights w = LoadPolicyWeights(checkpoint_path, &meta);
  // The policy reads velocities in the frame it was trained in (v_max of its sidecar): a caller whose
  // config has another v_max (the MuJoCo cars: 0.6 m/s) is run in the speed frame of Plan().
  TableI table = config.table;
  table.mu = meta.mu;  // the μ it was trained with (eq. 6)
  if (meta.trained_v_max > 0.0) {
    table.v_max = meta.trained_v_max;
    table.v_min = -meta.trained_v_max;
  }
  return std::make_unique<PolicyPlanner>(meta.method, std::move(w), table, meta.action_clip, meta.observation,
                                         meta.action_decimals);
}

}  // namespace swarmnav
