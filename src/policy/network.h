// The actor-critic of Fig. 1 (Sec. IV-C) in libtorch. Include only from src/policy/*.cc and tests that
// link torch; the rest of the code uses policy_planner.h / trainer.h.
#pragma once

#include <torch/torch.h>

#include <string>
#include <utility>

#include "policy/checkpoint.h"
#include "policy/fast_policy.h"
#include "policy/policy_config.h"

namespace swarmnav {

// obs [B, kSelfDim + m·kSurDim] -> BiGRU over the m o_sur rows (padding rows first, zero-padded as in
// the paper, no masking) -> [h_fwd, h_bwd, o_self] -> LayerNorm -> actor (2 × tanh FC -> 2-D mean Δv,
// state-independent log-std) and critic (2 × ReLU FC -> value).
class ActorCriticImpl : public torch::nn::Module {
 public:
  ActorCriticImpl(const NetworkParams& params, int self_dim, int sur_dim, int m);
  torch::Tensor Encode(const torch::Tensor& obs);
  // {mean [B, 2], value [B]}
  std::pair<torch::Tensor, torch::Tensor> Forward(const torch::Tensor& obs);
  torch::Tensor Value(const torch::Tensor& obs);

  int self_dim, sur_dim, m;
  NetworkParams params;
  torch::nn::GRU gru{nullptr};
  torch::nn::LayerNorm norm{nullptr};
  torch::nn::Linear a1{nullptr}, a2{nullptr}, a3{nullptr};
  torch::nn::Linear c1{nullptr}, c2{nullptr}, c3{nullptr};
  torch::Tensor log_std;
};
TORCH_MODULE(ActorCritic);

// Parameter groups for the two learning rates: encoder + actor + log_std (l_a), critic (l_v).
std::vector<torch::Tensor> ActorParameters(ActorCritic& net);
std::vector<torch::Tensor> CriticParameters(ActorCritic& net);

// Copies the actor's parameters into plain weights for FastPolicy.
PolicyWeights ExportWeights(ActorCritic& net);

// Builds the network a sidecar describes (layout and sizes).
ActorCritic MakeNetwork(const CheckpointMeta& meta);

// Whether the .pt (and, with_optimizer, its .opt) match the sidecar's hashes: a whole checkpoint.
bool CheckpointIsConsistent(const std::string& path, bool with_optimizer);
// Before a resumable checkpoint (one with optimizer state) is overwritten, its whole files are kept as
// <path>.prev, <path>.prev.json, <path>.prev.opt, <path>.prev.env (hard links, each renamed into place).
void KeepPrevious(const std::string& path);
// The checkpoint --resume continues from: <last_path> when whole, else <last_path>.prev when whole (a
// kill cut the last write off; said on stderr), else an InputError. Whole means with its optimizer
// state, or a final checkpoint whose sidecar names none (a shipped policy copied to last.pt: the trainer
// continues it only into a stage with reset_optimizer).
std::string ResumeCheckpoint(const std::string& last_path);

// `path` (parameters) and its sidecar, atomically; the optimizer state to `path`.opt when given, the
// training environment's state (RolloutEnv::SaveState) to `path`.env when given (else no .env belongs
// to the checkpoint: one left from an earlier write is removed).
void SaveCheckpoint(const std::string& path, ActorCritic& net, const CheckpointMeta& meta,
                    torch::optim::Optimizer* optimizer = nullptr, const std::string* env_state = nullptr);
// The environment state of `path` (its .env, checked against the sidecar's files.env_sha256), or "" when
// the checkpoint has none. InputError naming the file when it does not match.
std::string LoadEnvState(const std::string& path);
// Reads the sidecar, rebuilds the network from it and loads the parameters (and the optimizer state
// from `path`.opt when `optimizer` is given and the file exists).
ActorCritic LoadCheckpoint(const std::string& path, CheckpointMeta* meta = nullptr);
void LoadOptimizer(const std::string& path, torch::optim::Optimizer& optimizer);

}  // namespace swarmnav
