// Checkpoints: `<name>.pt` (torch::save of the ActorCritic parameters) plus the JSON sidecar
// `<name>.pt.json` that says how to rebuild the network (observation layout, sizes, config, seed,
// commit, trainer counters). Torch-free API; the torch side is in network.h.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/config.h"
#include "policy/fast_policy.h"
#include "policy/policy_config.h"

namespace swarmnav {

inline constexpr const char* kCheckpointFormat = "swarmnav-policy-1";

struct CheckpointMeta {
  std::string method = "swarmnav";  // the Planner's name()
  int self_dim = 0, sur_dim = 0, m = 0;
  ObservationParams observation;  // layout.selection / layout.risk_horizon (absent: nearest, none)
  NetworkParams network;
  double action_clip = 1.5;
  double mu = 1.0;
  // 2: the mean action is rounded to 2 decimals before eq. (6) (RL-RVO's authors' np.round(a, 2));
  // -1 (absent in the sidecar): not rounded.
  int action_decimals = -1;
  uint64_t seed = 0;
  std::string commit = "unknown";
  std::string config_source;
  std::string init_from;            // checkpoint the run started from (train --init), "" if none
  // Where an imported checkpoint's weights came from (swarmnav import-rl-rvo: repository, path, command);
  // "" for a checkpoint SwarmNav trained.
  std::string imported_from;
  std::string config_json = "{}";  // table_i, world, training and stages as trained (JSON text)
  double trained_v_max = 0.0;       // config.table_i.v_max as trained: the policy's speed frame (0 = absent)
  // Trainer counters (for --resume).
  int stage = 0, stage_epoch = 0, total_epochs = 0;
  long long env_steps = 0;
  double best_success = -1.0;
  std::string rng_state;
  // Data-parallel training (mpirun -np K swarmnav train): the job's size (absent in the sidecar: 1) and,
  // in last.pt's sidecar, every rank's RNG state by rank (rank 0's is also rng_state).
  int world_size = 1;
  std::vector<std::string> rank_rng_states;
  // Integrity (sidecar "files" and "tensors"; absent in sidecars written before them): SHA-256 of the
  // .pt, of the optimizer state (.pt.opt, "" when none) and of the training environment's state
  // (.pt.env, written mid-stage so that --resume goes on exactly; "" when none), and each parameter's
  // name and shape.
  std::string weights_sha256, optimizer_sha256, env_sha256;
  std::vector<std::pair<std::string, std::vector<int64_t>>> tensor_shapes;
};

std::string SidecarPath(const std::string& checkpoint_path);

// Reads and checks the sidecar (format, layout against this build's kSelfDim / kSurDim). InputError
// naming the file and the field on any problem.
CheckpointMeta ReadSidecar(const std::string& checkpoint_path);
// Writes atomically (temp + rename).
void WriteSidecar(const std::string& checkpoint_path, const CheckpointMeta& meta);

// The observation layout of `meta` must match the config's m; InputError otherwise.
void CheckLayout(const CheckpointMeta& meta, const TableI& table, const std::string& checkpoint_path);

// The checks both checkpoint readers make (LoadCheckpoint with libtorch, LoadPolicyWeights without):
// the file against the sidecar's files.pt_sha256 (when it has one); then every parameter of `expected`
// (the network the sidecar's network section implies, in its parameter order) found in `loaded` with the
// same shape, and `loaded` against the sidecar's recorded tensor shapes (when it has them). InputError
// naming the file and what differs.
using ParameterShapes = std::vector<std::pair<std::string, std::vector<int64_t>>>;
void CheckWeightsHash(const std::string& checkpoint_path, const CheckpointMeta& meta);
void CheckParameterShapes(const std::string& checkpoint_path, const CheckpointMeta& meta,
                          const ParameterShapes& expected, const ParameterShapes& loaded);

// Loads a checkpoint (sidecar + parameters) into plain weights for FastPolicy.
PolicyWeights LoadPolicyWeights(const std::string& checkpoint_path, CheckpointMeta* meta = nullptr);

// The JSON text of the config as the sidecar records it.
// The fields every checkpoint of `pc` shares: method, layout (self_dim, sur_dim, m), observation,
// network, action clip and mu. Trainer and importer fill in the rest.
CheckpointMeta MetaFromConfig(const PolicyConfig& pc);

std::string ConfigJson(const PolicyConfig& config);

}  // namespace swarmnav
