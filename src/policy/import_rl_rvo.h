// `swarmnav import-rl-rvo`: RL-RVO's authors' published policy (hanruihua/rl_rvo_nav, a Python
// torch.save of their rnn_ac module, rl_rvo_nav/policy/policy_rnn_ac.py) as a SwarmNav checkpoint +
// sidecar. Their archive is read without PyTorch (torch_archive.h ReadPythonModuleArchive); the
// checkpoint is written with libtorch, so this runs in the training module (training_module.h).
#pragma once

#include <string>

namespace swarmnav {

struct ImportRlRvoOptions {
  std::string input;        // their .pt (rl_rvo_nav/pre_trained_model/pre_trained/pre_train.pt)
  std::string output;       // our checkpoint (its sidecar: output + ".json")
  std::string config_path;  // the config describing their setup (models/configs/rl_rvo_authors.yaml)
  std::string imported_from;  // provenance recorded in the sidecar (repository, path, the command)
  std::string commit = "unknown";
};

// Their network, checked class by class and attribute by attribute against what SwarmNav can run
// (rnn_ac with a one-layer biGRU, actor Linear-ReLU-Linear-ReLU-Linear-Tanh, critic ... -Identity, the
// actor's and critic's shared rnn_Reader), and against the config's network section. InputError naming
// the file and the field on any difference.
void ImportRlRvo(const ImportRlRvoOptions& options);

// Their feature vector is [o_self (their order: v_x, v_y, v_des_x, v_des_y, θ, r), h_fwd + h_bwd]; ours
// (NetworkParams gru_merge: sum) is [h_fwd + h_bwd, o_self (ours: v_x, v_y, θ, v_des_x, v_des_y, R_c)].
// The index in theirs of our feature `k` (H: the GRU width): the permutation the importer applies to
// the LayerNorm's weight and bias and to the first actor and critic layers' columns.
int RlRvoFeatureIndex(int k, int gru_hidden);

}  // namespace swarmnav
