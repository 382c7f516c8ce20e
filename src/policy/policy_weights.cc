// LoadPolicyWeights (checkpoint.h) without libtorch: the sidecar, then the parameters read from the
// torch::save archive by torch_archive.h, checked against the shapes the sidecar's network section
// implies (in the network's parameter order, as LoadCheckpoint checks them) and against the shapes the
// sidecar records.
#include "policy/checkpoint.h"
#include "policy/torch_archive.h"

namespace swarmnav {
namespace {

using Shape = std::vector<int64_t>;

// ActorCriticImpl's parameters (network.cc) in its named_parameters() order, with their shapes.
ParameterShapes ExpectedShapes(const CheckpointMeta& meta) {
  const int64_t H = meta.network.gru_hidden, F = meta.network.feature_width(meta.self_dim), A = meta.network.actor_hidden,
                C = meta.network.critic_hidden, S = meta.sur_dim;
  ParameterShapes out = {{"log_std", {2}}};
  for (const std::string suffix : {"", "_reverse"}) {
    out.push_back({"gru.weight_ih_l0" + suffix, {3 * H, S}});
    out.push_back({"gru.weight_hh_l0" + suffix, {3 * H, H}});
    out.push_back({"gru.bias_ih_l0" + suffix, {3 * H}});
    out.push_back({"gru.bias_hh_l0" + suffix, {3 * H}});
  }
  const std::vector<std::pair<std::string, Shape>> rest = {
      {"norm.weight", {F}}, {"norm.bias", {F}},   {"a1.weight", {A, F}}, {"a1.bias", {A}},
      {"a2.weight", {A, A}}, {"a2.bias", {A}},    {"a3.weight", {2, A}}, {"a3.bias", {2}},
      {"c1.weight", {C, F}}, {"c1.bias", {C}},    {"c2.weight", {C, C}}, {"c2.bias", {C}},
      {"c3.weight", {1, C}}, {"c3.bias", {1}}};
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

Eigen::MatrixXf Matrix(const ArchiveTensor& t) {
  const int rows = static_cast<int>(t.shape[0]), cols = t.shape.size() > 1 ? static_cast<int>(t.shape[1]) : 1;
  Eigen::MatrixXf m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) m(r, k) = t.values[static_cast<size_t>(r) * cols + k];
  return m;
}
Eigen::VectorXf Vector(const ArchiveTensor& t) { return Eigen::Map<const Eigen::VectorXf>(t.values.data(), t.values.size()); }

}  // namespace

PolicyWeights LoadPolicyWeights(const std::string& path, CheckpointMeta* meta_out) {
  const CheckpointMeta meta = ReadSidecar(path);  // also refuses a missing .pt
  CheckWeightsHash(path, meta);
  std::map<std::string, ArchiveTensor> tensors;
  try {
    tensors = ReadTorchArchive(path);
  } catch (const std::runtime_error& e) {
    throw InputError(path + ": cannot load the parameters (does the sidecar " + SidecarPath(path) +
                     " match the file?): " + e.what());
  }
  ParameterShapes loaded;
  for (const auto& [name, t] : tensors) loaded.emplace_back(name, t.shape);
  CheckParameterShapes(path, meta, ExpectedShapes(meta), loaded);
  PolicyWeights w;
  w.self_dim = meta.self_dim;
  w.sur_dim = meta.sur_dim;
  w.m = meta.m;
  w.gru_hidden = meta.network.gru_hidden;
  w.actor_hidden = meta.network.actor_hidden;
  w.tanh_mean = meta.network.tanh_mean();
  w.relu_actor = meta.network.relu_actor();
  w.sum_merge = meta.network.sum_merge();
  w.packed = meta.network.packed();
  auto dir = [&](const std::string& suffix) {
    GruWeights g;
    g.w_ih = Matrix(tensors.at("gru.weight_ih_l0" + suffix));
    g.w_hh = Matrix(tensors.at("gru.weight_hh_l0" + suffix));
    g.b_ih = Vector(tensors.at("gru.bias_ih_l0" + suffix));
    g.b_hh = Vector(tensors.at("gru.bias_hh_l0" + suffix));
    return g;
  };
  w.forward = dir("");
  w.backward = dir("_reverse");
  w.ln_weight = Vector(tensors.at("norm.weight"));
  w.ln_bias = Vector(tensors.at("norm.bias"));
  w.w1 = Matrix(tensors.at("a1.weight"));
  w.b1 = Vector(tensors.at("a1.bias"));
  w.w2 = Matrix(tensors.at("a2.weight"));
  w.b2 = Vector(tensors.at("a2.bias"));
  w.w3 = Matrix(tensors.at("a3.weight"));
  w.b3 = Vector(tensors.at("a3.bias"));
  const Eigen::VectorXf ls = Vector(tensors.at("log_std"));
  w.log_std = Eigen::Vector2f(ls(0), ls(1));
  if (meta_out) *meta_out = meta;
  return w;
}

}  // namespace swarmnav
