// Training through the PPO module: swarmnav's PPO (network.cc, ppo.cc, the only code that needs
// libtorch) is built into libswarmnav_train.so, and the CLI loads it only when it trains (`swarmnav
// train`, the training rows of `swarmnav bench`). Every other process (rollout, render, eval with the
// Eigen forward pass, the plugin library and its hosts) starts without libtorch.
#pragma once

#include "policy/import_rl_rvo.h"
#include "policy/trainer.h"

namespace swarmnav {

// RunTraining (trainer.h) in the module: $SWARMNAV_TRAIN_MODULE, else libswarmnav_train.so beside the
// binary that holds this code (build tree: bin/ and lib/ side by side; an install: <prefix>/bin and
// <prefix>/lib). The module resolves the rest of SwarmNav against that binary (it exports its symbols),
// so both share one copy of every global (the MPI job's rank and size among them). A module that is
// missing or does not load is an InputError naming the paths tried.
TrainResult RunTrainingModule(const TrainOptions& options);

// ImportRlRvo (import_rl_rvo.h) in the module: it writes the checkpoint with libtorch.
void ImportRlRvoModule(const ImportRlRvoOptions& options);

// Loads the module (and with it libtorch) without training; the same errors. Returns its path.
std::string LoadTrainingModule();

}  // namespace swarmnav
