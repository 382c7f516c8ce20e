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

class PolicyPlanner : public Planner {
 public:
  // `table.mu` is the μ of eq. (6) the policy was trained with; `observation` its neighbour selection.
  PolicyPlanner(std::string name, PolicyWeights weights, const TableI& table, double action_clip,
                const ObservationParams& observation = {});
  std::string name() const override { return name_; }
  void Plan(std::span<const LocalView> views, std::span<Vec2> velocities) override;

 private:
  std::string name_;
  FastPolicy policy_;
  TableI table_;
  double action_clip_;
  ObservationParams observation_;
  std::vector<float> obs_, mean_;
  std::vector<NeighborFeature> features_;
  std::vector<double> scale_;       // per view: training v_max / view max_speed
  std::vector<Neighbor> scaled_;    // neighbours in the policy's speed frame
};

// Loads `checkpoint_path` (+ its .json sidecar). name() is the checkpoint's method ("swarmnav" or
// "rl-rvo"). InputError when the files are missing or the observation layout does not match `config`.
std::unique_ptr<Planner> LoadPolicyPlanner(const std::string& checkpoint_path, const Config& config);

}  // namespace swarmnav
