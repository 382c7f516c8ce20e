#include "policy/network.h"

#include <cmath>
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
  const int H = p.gru_hidden, F = 2 * H + self_dim;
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
  auto [out, h_n] = gru->forward(sur);  // h_n: [2, B, H] = final forward, final backward
  (void)out;
  return norm(torch::cat({h_n[0], h_n[1], self}, 1));
}

std::pair<torch::Tensor, torch::Tensor> ActorCriticImpl::Forward(const torch::Tensor& obs) {
  torch::Tensor x = Encode(obs);
  torch::Tensor mean = a3(torch::tanh(a2(torch::tanh(a1(x)))));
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

void SaveCheckpoint(const std::string& path, ActorCritic& net, const CheckpointMeta& meta,
                    torch::optim::Optimizer* optimizer) {
  const std::string tmp = path + ".tmp";
  torch::save(net, tmp);
  std::filesystem::rename(tmp, path);
  if (optimizer) {
    torch::save(*optimizer, path + ".opt.tmp");
    std::filesystem::rename(path + ".opt.tmp", path + ".opt");
  }
  WriteSidecar(path, meta);  // last: a sidecar always describes a complete .pt
}

ActorCritic LoadCheckpoint(const std::string& path, CheckpointMeta* meta_out) {
  CheckpointMeta meta = ReadSidecar(path);  // also refuses a missing .pt
  ActorCritic net = MakeNetwork(meta);
  try {
    torch::load(net, path);
  } catch (const c10::Error& e) {
    throw InputError(path + ": cannot load the parameters (does the sidecar " + SidecarPath(path) +
                     " match the file?): " + e.what_without_backtrace());
  }
  if (meta_out) *meta_out = meta;
  return net;
}

void LoadOptimizer(const std::string& path, torch::optim::Optimizer& optimizer) {
  const std::string opt = path + ".opt";
  if (!std::filesystem::exists(opt)) throw InputError(opt + ": optimizer state not found (needed by --resume)");
  torch::load(optimizer, opt);
}

PolicyWeights LoadPolicyWeights(const std::string& checkpoint_path, CheckpointMeta* meta) {
  ActorCritic net = LoadCheckpoint(checkpoint_path, meta);
  return ExportWeights(net);
}

}  // namespace swarmnav
