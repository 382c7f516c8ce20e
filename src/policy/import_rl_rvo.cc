#include "policy/import_rl_rvo.h"

#include <array>
#include <cstdlib>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/observation.h"
#include "policy/network.h"
#include "policy/torch_archive.h"

namespace swarmnav {

int RlRvoFeatureIndex(int k, int gru_hidden) {
  if (k < gru_hidden) return kSelfDim + k;  // h_fwd + h_bwd follows their o_self
  // Our o_self [v_x, v_y, θ, v_des_x, v_des_y, R_c] in their propri_obs [v_x, v_y, v_des_x, v_des_y, θ, r].
  static constexpr std::array<int, kSelfDim> kTheirs = {0, 1, 4, 2, 3, 5};
  return kTheirs.at(static_cast<size_t>(k - gru_hidden));
}

namespace {

class Archive {
 public:
  explicit Archive(const std::string& path) : path_(path) {
    try {
      a_ = ReadPythonModuleArchive(path);
    } catch (const std::runtime_error& e) {
      throw InputError(path + ": not a readable torch.save archive of a module: " + e.what());
    }
  }
  // The class of module `name` must end in `suffix` (their module path differs between their trees).
  void Class(const std::string& name, const std::string& suffix) const {
    const auto it = a_.classes.find(name);
    const std::string found = it == a_.classes.end() ? "(no such module)" : it->second;
    if (found.size() < suffix.size() || found.compare(found.size() - suffix.size(), suffix.size(), suffix) != 0)
      Fail(name.empty() ? "(root module)" : name, "expected a " + suffix + ", found " + found);
  }
  std::string Attr(const std::string& name) const {
    const auto it = a_.attributes.find(name);
    if (it == a_.attributes.end()) Fail(name, "missing");
    return it->second;
  }
  void Expect(const std::string& name, const std::string& value) const {
    const std::string found = Attr(name);
    if (found != value) Fail(name, "expected " + value + ", found " + found);
  }
  int Int(const std::string& name) const {
    const std::string s = Attr(name);
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < 1 || v > 4096) Fail(name, "expected a size in [1, 4096], found " + s);
    return static_cast<int>(v);
  }
  const ArchiveTensor& Tensor(const std::string& name, std::vector<int64_t> shape) const {
    const auto it = a_.tensors.find(name);
    if (it == a_.tensors.end()) Fail(name, "missing");
    if (it->second.shape != shape) Fail(name, "has another shape than its module's sizes imply");
    return it->second;
  }
  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(path_ + ": " + field + ": " + what);
  }
  const PythonModuleArchive& raw() const { return a_; }

 private:
  std::string path_;
  PythonModuleArchive a_;
};

// Copies `from` (row-major) into parameter `to` of the same element count.
void Copy(torch::Tensor to, const ArchiveTensor& from) {
  torch::Tensor t = torch::from_blob(const_cast<float*>(from.values.data()), {static_cast<int64_t>(from.values.size())},
                                     torch::kFloat32);
  to.copy_(t.reshape(to.sizes()));
}

}  // namespace

void ImportRlRvo(const ImportRlRvoOptions& o) {
  const PolicyConfig pc = LoadPolicyConfig(o.config_path);
  const Archive a(o.input);
  // Their module tree (policy_rnn_ac.py: rnn_ac.pi = GaussianActor, rnn_ac.v = Critic, both holding one
  // rnn_Reader; mlp() builds Linear / activation pairs).
  a.Class("", ".rnn_ac");
  a.Class("pi", ".GaussianActor");
  a.Class("v", ".Critic");
  const std::string R = "pi.rnn_reader";
  a.Class(R, ".rnn_Reader");
  a.Class(R + ".rnn_net", "torch.nn.modules.rnn.GRU");
  a.Class(R + ".ln", "torch.nn.modules.normalization.LayerNorm");
  a.Expect(R + ".mode", "biGRU");
  a.Expect(R + ".rnn_net.num_layers", "1");
  a.Expect(R + ".rnn_net.bidirectional", "True");
  a.Expect(R + ".rnn_net.batch_first", "True");
  a.Expect(R + ".rnn_net.bias", "True");
  a.Expect(R + ".ln.elementwise_affine", "True");
  a.Expect(R + ".ln.eps", "1.0000000000000001e-05");  // torch's LayerNorm default, as ours
  if (a.Int(R + ".state_dim") != kSelfDim) a.Fail(R + ".state_dim", "expected " + std::to_string(kSelfDim));
  if (a.Int(R + ".input_dim") != kSurDim) a.Fail(R + ".input_dim", "expected " + std::to_string(kSurDim));
  const int H = a.Int(R + ".hidden_dim");
  if (a.Int(R + ".rnn_net.hidden_size") != H) a.Fail(R + ".rnn_net.hidden_size", "expected the reader's hidden_dim");
  const std::array<const char*, 6> actor = {"linear.Linear", "activation.ReLU", "linear.Linear", "activation.ReLU",
                                            "linear.Linear", "activation.Tanh"};
  const std::array<const char*, 6> critic = {"linear.Linear", "activation.ReLU", "linear.Linear", "activation.ReLU",
                                             "linear.Linear", "linear.Identity"};
  for (int k = 0; k < 6; ++k) {
    a.Class("pi.net_out." + std::to_string(k), std::string("torch.nn.modules.") + actor[k]);
    a.Class("v.v_net." + std::to_string(k), std::string("torch.nn.modules.") + critic[k]);
  }
  const int A = a.Int("pi.net_out.0.out_features"), C = a.Int("v.v_net.0.out_features"), F = H + kSelfDim;

  // The config describes their network; the file must be that network.
  const NetworkParams& n = pc.network;
  auto config_fail = [&](const std::string& field, const std::string& what) {
    throw InputError(o.config_path + ": network." + field + ": " + what + " (" + o.input + " holds " +
                     "GRU " + std::to_string(H) + ", actor " + std::to_string(A) + ", critic " + std::to_string(C) + ")");
  };
  if (n.gru_hidden != H) config_fail("gru_hidden", "does not match the checkpoint");
  if (n.actor_hidden != A) config_fail("actor_hidden", "does not match the checkpoint");
  if (n.critic_hidden != C) config_fail("critic_hidden", "does not match the checkpoint");
  if (!n.sum_merge()) config_fail("gru_merge", "must be sum (their torch.sum over the two directions)");
  if (!n.relu_actor()) config_fail("actor_activation", "must be relu (their hidden activation)");
  if (!n.tanh_mean()) config_fail("mean_activation", "must be tanh (their output activation)");
  if (!n.packed()) config_fail("sequence", "must be packed (their GRU reads only the real rows)");
  if (pc.observation.features != ObservationFeatures::kRlRvoCode)
    throw InputError(o.config_path + ": observation.features: must be rl_rvo_code (their rvo_inter.py rows)");

  CheckpointMeta meta = MetaFromConfig(pc);
  meta.network.log_std_init = a.Tensor("pi.log_std", {2}).values[0];
  meta.action_decimals = 2;  // their np.round(a_inc, 2)
  meta.commit = o.commit;
  meta.config_source = o.config_path;
  // Their run's table_i and world as this config states them; our training and stages sections would
  // describe a run that never happened (theirs: pre_train.txt in their repository).
  nlohmann::json config = nlohmann::json::parse(ConfigJson(pc));
  config.erase("training");
  config.erase("stages");
  meta.config_json = config.dump();
  meta.imported_from = o.imported_from;

  ActorCritic net = MakeNetwork(meta);
  auto params = net->named_parameters();
  torch::NoGradGuard no_grad;
  for (const std::string suffix : {"", "_reverse"}) {
    const std::string g = R + ".rnn_net.";
    Copy(params["gru.weight_ih_l0" + suffix], a.Tensor(g + "weight_ih_l0" + suffix, {3 * H, kSurDim}));
    Copy(params["gru.weight_hh_l0" + suffix], a.Tensor(g + "weight_hh_l0" + suffix, {3 * H, H}));
    Copy(params["gru.bias_ih_l0" + suffix], a.Tensor(g + "bias_ih_l0" + suffix, {3 * H}));
    Copy(params["gru.bias_hh_l0" + suffix], a.Tensor(g + "bias_hh_l0" + suffix, {3 * H}));
  }
  // The critic reads the same rnn_Reader: one encoder, as ours.
  for (const auto& [name, t] : a.raw().tensors)
    if (name.rfind(R + ".", 0) == 0) {
      const std::string theirs = "v.rnn_reader." + name.substr(R.size() + 1);
      const auto it = a.raw().tensors.find(theirs);
      if (it == a.raw().tensors.end() || it->second.values != t.values)
        a.Fail(theirs, "differs from " + name + " (SwarmNav's actor and critic share one encoder, as theirs do)");
    }
  const ArchiveTensor& ln_w = a.Tensor(R + ".ln.weight", {F});
  const ArchiveTensor& ln_b = a.Tensor(R + ".ln.bias", {F});
  const ArchiveTensor& w1 = a.Tensor("pi.net_out.0.weight", {A, F});
  const ArchiveTensor& v1 = a.Tensor("v.v_net.0.weight", {C, F});
  torch::Tensor norm_w = params["norm.weight"], norm_b = params["norm.bias"];
  torch::Tensor a1 = params["a1.weight"], c1 = params["c1.weight"];
  for (int k = 0; k < F; ++k) {
    const int t = RlRvoFeatureIndex(k, H);
    norm_w[k] = ln_w.values[t];
    norm_b[k] = ln_b.values[t];
    for (int r = 0; r < A; ++r) a1[r][k] = w1.values[static_cast<size_t>(r) * F + t];
    for (int r = 0; r < C; ++r) c1[r][k] = v1.values[static_cast<size_t>(r) * F + t];
  }
  Copy(params["a1.bias"], a.Tensor("pi.net_out.0.bias", {A}));
  Copy(params["a2.weight"], a.Tensor("pi.net_out.2.weight", {A, A}));
  Copy(params["a2.bias"], a.Tensor("pi.net_out.2.bias", {A}));
  Copy(params["a3.weight"], a.Tensor("pi.net_out.4.weight", {2, A}));
  Copy(params["a3.bias"], a.Tensor("pi.net_out.4.bias", {2}));
  Copy(params["c1.bias"], a.Tensor("v.v_net.0.bias", {C}));
  Copy(params["c2.weight"], a.Tensor("v.v_net.2.weight", {C, C}));
  Copy(params["c2.bias"], a.Tensor("v.v_net.2.bias", {C}));
  Copy(params["c3.weight"], a.Tensor("v.v_net.4.weight", {1, C}));
  Copy(params["c3.bias"], a.Tensor("v.v_net.4.bias", {1}));
  Copy(params["log_std"], a.Tensor("pi.log_std", {2}));
  SaveCheckpoint(o.output, net, meta);
}

}  // namespace swarmnav
