#include "policy/network.h"

#include "core/output_file.h"

#include "core/crash_point.h"

#include <fstream>
#include <iterator>
#include "core/file_hash.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace swarmnav {
namespace {

// CleanRL's layer_init: orthogonal weights with gain `std`, zero bias.
torch::nn::Linear Layer(int in, int out, double std) {
  torch::nn::Linear l(in, out);
  torch::NoGradGuard ng;
  torch::nn::init::orthogonal_(l->weight, std);
  torch::nn::init::constant_(l->bias, 0.0);
  return l;
}

Eigen::MatrixXf ToMatrix(const torch::Tensor& t) {
  torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  const int rows = static_cast<int>(c.size(0)), cols = c.dim() > 1 ? static_cast<int>(c.size(1)) : 1;
  Eigen::MatrixXf m(rows, cols);
  const float* p = c.data_ptr<float>();
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) m(r, k) = p[r * cols + k];
  return m;
}

Eigen::VectorXf ToVector(const torch::Tensor& t) { return ToMatrix(t.reshape({-1, 1})).col(0); }

}  // namespace

ActorCriticImpl::ActorCriticImpl(const NetworkParams& p, int self_dim_, int sur_dim_, int m_)
    : self_dim(self_dim_), sur_dim(sur_dim_), m(m_), params(p) {
  const int H = p.gru_hidden, F = p.feature_width(self_dim);
  gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(sur_dim, H).batch_first(true).bidirectional(true)));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({F}).eps(1e-5)));
  const double s2 = std::sqrt(2.0);
  a1 = register_module("a1", Layer(F, p.actor_hidden, s2));
  a2 = register_module("a2", Layer(p.actor_hidden, p.actor_hidden, s2));
  a3 = register_module("a3", Layer(p.actor_hidden, 2, 0.01));
  c1 = register_module("c1", Layer(F, p.critic_hidden, s2));
  c2 = register_module("c2", Layer(p.critic_hidden, p.critic_hidden, s2));
  c3 = register_module("c3", Layer(p.critic_hidden, 1, 1.0));
  log_std = register_parameter("log_std", torch::full({2}, p.log_std_init));
}

torch::Tensor ActorCriticImpl::Encode(const torch::Tensor& obs) {
  const int64_t B = obs.size(0);
  torch::Tensor self = obs.slice(1, 0, self_dim);
  torch::Tensor sur = obs.slice(1, self_dim, self_dim + m * sur_dim).reshape({B, m, sur_dim});
  torch::Tensor h_fwd, h_bwd;
  if (params.packed()) {
    // Each robot's real rows only: from its first row that is not all zero (the padding comes first), or
    // its last (zero) row when it sees nothing, as RL-RVO's authors feed one zero row then.
    const torch::Tensor real = (sur != 0).any(2).to(torch::kCPU);  // [B, m]
    std::vector<torch::Tensor> f(B), b(B);
    for (int64_t i = 0; i < B; ++i) {
      int64_t start = m - 1;
      for (int64_t k = 0; k < m; ++k)
        if (real[i][k].item<bool>()) {
          start = k;
          break;
        }
      auto [out, h_n] = gru->forward(sur[i].slice(0, start, m).unsqueeze(0));  // h_n: [2, 1, H]
      (void)out;
      f[i] = h_n[0][0];
      b[i] = h_n[1][0];
    }
    h_fwd = torch::stack(f);
    h_bwd = torch::stack(b);
  } else {
    auto [out, h_n] = gru->forward(sur);  // h_n: [2, B, H] = final forward, final backward
    (void)out;
    h_fwd = h_n[0];
    h_bwd = h_n[1];
  }
  if (params.sum_merge()) return norm(torch::cat({h_fwd + h_bwd, self}, 1));
  return norm(torch::cat({h_fwd, h_bwd, self}, 1));
}

std::pair<torch::Tensor, torch::Tensor> ActorCriticImpl::Forward(const torch::Tensor& obs) {
  torch::Tensor x = Encode(obs);
  auto act = [&](const torch::Tensor& t) { return params.relu_actor() ? torch::relu(t) : torch::tanh(t); };
  torch::Tensor mean = a3(act(a2(act(a1(x)))));
  if (params.tanh_mean()) mean = torch::tanh(mean);
  torch::Tensor value = c3(torch::relu(c2(torch::relu(c1(x))))).squeeze(1);
  return {mean, value};
}

torch::Tensor ActorCriticImpl::Value(const torch::Tensor& obs) {
  torch::Tensor x = Encode(obs);
  return c3(torch::relu(c2(torch::relu(c1(x))))).squeeze(1);
}

std::vector<torch::Tensor> ActorParameters(ActorCritic& net) {
  std::vector<torch::Tensor> out;
  for (const auto& p : net->gru->parameters()) out.push_back(p);
  for (const auto& p : net->norm->parameters()) out.push_back(p);
  for (auto& l : {net->a1, net->a2, net->a3})
    for (const auto& p : l->parameters()) out.push_back(p);
  out.push_back(net->log_std);
  return out;
}

std::vector<torch::Tensor> CriticParameters(ActorCritic& net) {
  std::vector<torch::Tensor> out;
  for (auto& l : {net->c1, net->c2, net->c3})
    for (const auto& p : l->parameters()) out.push_back(p);
  return out;
}

PolicyWeights ExportWeights(ActorCritic& net) {
  PolicyWeights w;
  w.self_dim = net->self_dim;
  w.sur_dim = net->sur_dim;
  w.m = net->m;
  w.gru_hidden = net->params.gru_hidden;
  w.actor_hidden = net->params.actor_hidden;
  w.tanh_mean = net->params.tanh_mean();
  w.relu_actor = net->params.relu_actor();
  w.sum_merge = net->params.sum_merge();
  w.packed = net->params.packed();
  auto gp = net->gru->named_parameters();
  auto dir = [&](const std::string& suffix) {
    GruWeights g;
    g.w_ih = ToMatrix(gp["weight_ih_l0" + suffix]);
    g.w_hh = ToMatrix(gp["weight_hh_l0" + suffix]);
    g.b_ih = ToVector(gp["bias_ih_l0" + suffix]);
    g.b_hh = ToVector(gp["bias_hh_l0" + suffix]);
    return g;
  };
  w.forward = dir("");
  w.backward = dir("_reverse");
  w.ln_weight = ToVector(net->norm->weight);
  w.ln_bias = ToVector(net->norm->bias);
  w.w1 = ToMatrix(net->a1->weight);
  w.b1 = ToVector(net->a1->bias);
  w.w2 = ToMatrix(net->a2->weight);
  w.b2 = ToVector(net->a2->bias);
  w.w3 = ToMatrix(net->a3->weight);
  w.b3 = ToVector(net->a3->bias);
  const Eigen::VectorXf ls = ToVector(net->log_std);
  w.log_std = Eigen::Vector2f(ls(0), ls(1));
  return w;
}

ActorCritic MakeNetwork(const CheckpointMeta& meta) {
  return ActorCritic(meta.network, meta.self_dim, meta.sur_dim, meta.m);
}

namespace {

std::vector<std::pair<std::string, std::vector<int64_t>>> Shapes(ActorCritic& net) {
  std::vector<std::pair<std::string, std::vector<int64_t>>> out;
  for (const auto& p : net->named_parameters()) out.emplace_back(p.key(), p.value().sizes().vec());
  return out;
}


// Where one file of a checkpoint set is written, by the output rules (core/output_file.h): a symlink's
// target is replaced and the link kept; a device or FIFO is refused (a checkpoint is a regular file).
OutputPath CheckpointFile(const std::string& path) {
  OutputPath out = ResolveOutput(path, "checkpoint");
  if (out.direct) throw InputError(path + ": a checkpoint is written as a regular file, not into a device or FIFO");
  return out;
}

// Renames a fully written temporary over its target; a failure names the checkpoint file.
void CommitCheckpointFile(const std::string& tmp, const OutputPath& out) {
  std::error_code ec;
  std::filesystem::rename(tmp, out.target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(out.given + ": cannot write the checkpoint file (" + ec.message() + ")");
  }
}

}  // namespace

void SaveCheckpoint(const std::string& path, ActorCritic& net, const CheckpointMeta& meta_in,
                    torch::optim::Optimizer* optimizer, const std::string* env_state) {
  CheckpointMeta meta = meta_in;
  const OutputPath pt = CheckpointFile(path), opt = CheckpointFile(path + ".opt"), env = CheckpointFile(path + ".env");
  CheckpointFile(SidecarPath(path));  // refused before anything is written
  if (optimizer) KeepPrevious(path);  // a resumable checkpoint: the previous whole triple stays as <path>.prev
  CrashPoint("checkpoint.prev");
  const std::string tmp = TemporaryFor(pt);
  torch::save(net, tmp);
  meta.weights_sha256 = Sha256File(tmp);
  meta.tensor_shapes = Shapes(net);
  if (optimizer) {
    const std::string opt_tmp = TemporaryFor(opt);
    torch::save(*optimizer, opt_tmp);
    meta.optimizer_sha256 = Sha256File(opt_tmp);
    CommitCheckpointFile(opt_tmp, opt);
    CrashPoint("checkpoint.opt");
  }
  if (env_state) {
    const std::string env_tmp = TemporaryFor(env);
    {
      std::ofstream f(env_tmp, std::ios::binary | std::ios::trunc);
      f.write(env_state->data(), static_cast<std::streamsize>(env_state->size()));
      if (!f) throw InputError(env.given + ": cannot write the checkpoint file");
    }
    meta.env_sha256 = Sha256File(env_tmp);
    CommitCheckpointFile(env_tmp, env);
    CrashPoint("checkpoint.env");
  } else {
    meta.env_sha256.clear();
    std::error_code ec;
    std::filesystem::remove(path + ".env", ec);  // the new sidecar names none; .prev keeps its own
  }
  CommitCheckpointFile(tmp, pt);
  CrashPoint("checkpoint.pt");
  // Last: a sidecar always describes a complete .pt; a kill before it leaves a .pt whose hash the old
  // sidecar does not match, which every loader refuses (--resume then takes <path>.prev, see
  // ResumeCheckpoint).
  WriteSidecar(path, meta);
  CrashPoint("checkpoint.sidecar");
}

bool CheckpointIsConsistent(const std::string& path, bool with_optimizer) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || !fs::is_regular_file(SidecarPath(path), ec)) return false;
  if (with_optimizer && !fs::is_regular_file(path + ".opt", ec)) return false;
  try {
    const CheckpointMeta meta = ReadSidecar(path);
    if (Sha256File(path) != meta.weights_sha256) return false;
    if (!meta.env_sha256.empty() && (!fs::is_regular_file(path + ".env", ec) || Sha256File(path + ".env") != meta.env_sha256))
      return false;
    return !with_optimizer || meta.optimizer_sha256.empty() || Sha256File(path + ".opt") == meta.optimizer_sha256;
  } catch (const InputError&) {
    return false;
  }
}

void KeepPrevious(const std::string& path) {
  namespace fs = std::filesystem;
  if (!CheckpointIsConsistent(path, fs::exists(path + ".opt"))) return;  // nothing whole to keep
  // Hard links of the current files, each renamed into place: until all three are linked the current
  // triple is untouched; afterwards <path>.prev is whole while the new files are renamed in.
  std::error_code gone;
  fs::remove(path + ".prev.env", gone);  // the old .prev's, if any; the current one is linked below when it has one
  for (const std::string& suffix : {std::string(".json"), std::string(".opt"), std::string(".env"), std::string("")}) {
    const std::string from = (suffix == ".json" ? SidecarPath(path) : path + suffix);
    const std::string to = (suffix == ".json" ? SidecarPath(path + ".prev") : path + ".prev" + suffix);
    if (!fs::exists(from)) continue;
    std::error_code ec;
    fs::remove(to + ".tmp", ec);
    fs::create_hard_link(from, to + ".tmp", ec);
    if (ec) fs::copy_file(from, to + ".tmp", fs::copy_options::overwrite_existing);
    fs::rename(to + ".tmp", to);
    CrashPoint("checkpoint.prev_link");
  }
}

namespace {

// A final checkpoint (final.pt or a shipped policy copied to last.pt): weights and sidecar whole, and the
// sidecar names no optimiser state. Resumable only into a stage with reset_optimizer (the trainer checks).
bool IsFinalCheckpoint(const std::string& path) {
  if (std::filesystem::exists(path + ".opt") || !CheckpointIsConsistent(path, false)) return false;
  try {
    const CheckpointMeta meta = ReadSidecar(path);
    return !meta.weights_sha256.empty() && meta.optimizer_sha256.empty();
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

std::string ResumeCheckpoint(const std::string& last_path) {
  if (CheckpointIsConsistent(last_path, true) || IsFinalCheckpoint(last_path)) return last_path;
  const std::string prev = last_path + ".prev";
  if (CheckpointIsConsistent(prev, true)) {
    std::fprintf(stderr, "[train] %s is incomplete (a checkpoint write was cut off): resuming from %s\n",
                 last_path.c_str(), prev.c_str());
    return prev;
  }
  if (!std::filesystem::exists(last_path))
    throw InputError(last_path + ": checkpoint file not found (needed by --resume)");
  throw InputError(last_path + ": the checkpoint and its sidecar, optimizer or environment state do not match, and no whole " +
                   prev + " is there to resume from");
}

ActorCritic LoadCheckpoint(const std::string& path, CheckpointMeta* meta_out) {
  CheckpointMeta meta = ReadSidecar(path);  // also refuses a missing .pt
  CheckWeightsHash(path, meta);
  ActorCritic net = MakeNetwork(meta);
  const auto expected = Shapes(net);  // what the sidecar's network section implies
  try {
    torch::load(net, path);
  } catch (const c10::Error& e) {
    throw InputError(path + ": cannot load the parameters (does the sidecar " + SidecarPath(path) +
                     " match the file?): " + e.what_without_backtrace());
  }
  CheckParameterShapes(path, meta, expected, Shapes(net));
  if (meta_out) *meta_out = meta;
  return net;
}

std::string LoadEnvState(const std::string& path) {
  const CheckpointMeta meta = ReadSidecar(path);
  if (meta.env_sha256.empty()) return "";
  const std::string env = path + ".env";
  if (!std::filesystem::exists(env)) throw InputError(env + ": environment state not found (named by files.env_sha256 in " + SidecarPath(path) + ")");
  if (Sha256File(env) != meta.env_sha256)
    throw InputError(env + ": its content does not match files.env_sha256 in " + SidecarPath(path) +
                     " (corrupted, or a checkpoint write was cut off)");
  std::ifstream f(env, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void LoadOptimizer(const std::string& path, torch::optim::Optimizer& optimizer) {
  const std::string opt = path + ".opt";
  if (!std::filesystem::exists(opt))
    throw InputError(opt + ": optimizer state not found (needed by --resume; a final checkpoint without it can be "
                     "continued only into a stage with reset_optimizer: true)");
  const CheckpointMeta meta = ReadSidecar(path);
  if (!meta.optimizer_sha256.empty() && Sha256File(opt) != meta.optimizer_sha256)
    throw InputError(opt + ": its content does not match files.opt_sha256 in " + SidecarPath(path) +
                     " (corrupted, or a checkpoint write was cut off)");
  torch::load(optimizer, opt);
}

}  // namespace swarmnav
