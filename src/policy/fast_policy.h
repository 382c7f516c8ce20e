// The trained actor's forward pass in plain Eigen (no torch): BiGRU -> concat o_self -> LayerNorm ->
// 2 tanh layers -> mean Δv (optionally squashed by tanh). RL-RVO's authors' network (NetworkParams:
// actor_activation relu, gru_merge sum, sequence packed) is the same with ReLU layers, the two GRU
// directions summed and each robot's GRU reading only its real rows. Exactly the math of ActorCritic::Forward (network.h), checked against it to
// 1e-5 in tests/policy. Used for deterministic inference (the mean action) in the Planner.
#pragma once

#include <Eigen/Core>

#include <span>
#include <vector>

namespace swarmnav {

// One GRU direction, PyTorch's layout: gates stacked [r; z; n].
struct GruWeights {
  Eigen::MatrixXf w_ih;  // 3H × input
  Eigen::MatrixXf w_hh;  // 3H × H
  Eigen::VectorXf b_ih, b_hh;  // 3H
};

// Everything the actor needs, plus the observation layout it was trained on.
struct PolicyWeights {
  int self_dim = 0, sur_dim = 0, m = 0;  // observation layout: self_dim + m · sur_dim floats
  int gru_hidden = 0, actor_hidden = 0;
  GruWeights forward, backward;
  Eigen::VectorXf ln_weight, ln_bias;  // LayerNorm over 2H + self_dim
  Eigen::MatrixXf w1, w2, w3;          // actor layers (out × in)
  Eigen::VectorXf b1, b2, b3;
  Eigen::Vector2f log_std = Eigen::Vector2f::Zero();
  bool tanh_mean = false;  // network.mean_activation = tanh: mean = tanh(w3 · a2 + b3)
  bool relu_actor = false;  // network.actor_activation = relu: ReLU hidden layers instead of tanh
  bool sum_merge = false;   // network.gru_merge = sum: feature [h_fwd + h_bwd, o_self] (H + self_dim)
  bool packed = false;      // network.sequence = packed: the GRU skips the leading all-zero rows
  int obs_dim() const { return self_dim + m * sur_dim; }
};

class FastPolicy {
 public:
  explicit FastPolicy(PolicyWeights weights);
  const PolicyWeights& weights() const { return w_; }
  // obs: batch × obs_dim floats (row per robot, FlattenObservation layout); out: batch × 2 mean actions.
  void Mean(std::span<const float> obs, int batch, std::span<float> out);

 private:
  void Gru(const GruWeights& g, bool reverse, int batch);
  std::vector<int> start_;  // packed: each robot's first row read (the rows before it are skipped)
  Eigen::MatrixXf h_prev_;
  PolicyWeights w_;
  // Workspaces (columns = robots), reused across calls.
  Eigen::MatrixXf h_, gi_, gh_, rz_, n_, feat_, a1_, a2_, mean_;
  std::vector<Eigen::MatrixXf> seq_;
};

}  // namespace swarmnav
