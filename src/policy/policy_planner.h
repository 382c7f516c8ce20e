// The learned policy as a Planner (torch-free header): observation of eq. (4) from each LocalView, the
// actor's mean Δv (deterministic), v^{t+1} = v^t + μ·clip(Δv) (eq. 6). One batched forward per step.
// Views with another max_speed than the training v_max are run in a time-scaled speed frame (Plan()).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "planners/planner.h"
#include "policy/fast_policy.h"

namespace swarmnav {

// The two halves of PolicyPlanner::Plan for one view, shared with the MuJoCo training back-end
// (plugin/mujoco_vec_env.h), which puts PPO's sampled action between them. The view is seen in its speed
// frame k = SpeedFrameScale(table, view.max_speed) (vec_env.h).
// o^t of eq. (4) into `out`; returns `view.self` in the speed frame (what the reward sees).
SelfState ViewObservation(const LocalView& view, const TableI& table, std::span<float> out,
                          std::vector<NeighborFeature>& features, std::vector<Neighbor>& scaled,
                          const ObservationParams& observation);
// v^{t+1} of eq. (6) for action (ax, ay): the view's velocity in the speed frame plus μ·clip(a), back in
// the view's frame.
Vec2 ViewVelocity(const LocalView& view, const TableI& table, float ax, float ay, double action_clip);

class PolicyPlanner : public Planner {
 public:
  // `table.mu` is the μ of eq. (6) the policy was trained with; `observation` its neighbour selection.
  // `action_decimals` 2: the mean action is rounded to 2 decimals first (CheckpointMeta::action_decimals).
  PolicyPlanner(std::string name, PolicyWeights weights, const TableI& table, double action_clip,
                const ObservationParams& observation = {}, int action_decimals = -1);
  std::string name() const override { return name_; }
  void Plan(std::span<const LocalView> views, std::span<Vec2> velocities) override;

 private:
  std::string name_;
  FastPolicy policy_;
  TableI table_;
  double action_clip_;
  ObservationParams observation_;
  int action_decimals_;
  std::vector<float> obs_, mean_;
  std::vector<NeighborFeature> features_;
  std::vector<Neighbor> scaled_;    // neighbours in the policy's speed frame
};

// Loads `checkpoint_path` (+ its .json sidecar). name() is the checkpoint's method ("swarmnav" or
// "rl-rvo", "rl-rvo-ours"). InputError when the files are missing or the observation layout does not match `config`.
std::unique_ptr<Planner> LoadPolicyPlanner(const std::string& checkpoint_path, const Config& config);

}  // namespace swarmnav
