// `swarmnav train`: PPO over the staged curriculum (torch-free header; the trainer is ppo.cc).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "eval/train_log.h"  // EpochStats: one epoch, as train.csv shows it
#include "policy/rollout_env.h"

namespace swarmnav {

struct TrainOptions {
  std::string config_path;
  std::string out_dir;        // checkpoints (last.pt, best.pt, <stage>.pt, final.pt) and train.csv
  uint64_t seed = 0;
  bool resume = false;        // continue from out_dir/last.pt
  bool force = false;         // CLI: train into an out_dir that already holds a run (without --resume)
  std::string init_checkpoint;  // non-empty: start from these weights (fine-tuning); stage 1, fresh optimiser
  int threads = 2;            // torch intra-op threads (and evaluation threads)
  bool quiet = false;         // no per-epoch progress on stderr
  // > 0: stop after this many epochs of this invocation, last.pt written at the last of them (a run in
  // pieces: --resume goes on exactly where it stopped, mid-stage included).
  int stop_after_epochs = 0;
  std::string commit = "unknown";
  // The MuJoCo back-end for stages with backend: mujoco (the CLI passes plugin/mujoco_vec_env.h's; the
  // policy layer cannot build one itself). Empty: such a stage is refused before anything is written.
  // RunTraining builds each such stage once with one world per scene before it writes anything, so a
  // bad scene or key is refused first.
  RolloutEnvFactory mujoco_env;
};

struct TrainResult {
  std::vector<EpochStats> epochs;  // this run's epochs (not those before a resume)
  std::string final_checkpoint;  // final.pt; last.pt when the run stopped early (stop_after_epochs)
  double best_success = -1;
  bool stopped_early = false;
};

// Throws InputError for a bad config or a missing resume checkpoint.
TrainResult RunTraining(const TrainOptions& options);

}  // namespace swarmnav
