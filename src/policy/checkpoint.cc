#include "policy/checkpoint.h"

#include "core/input_file.h"
#include "core/strict_json.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/file_hash.h"
#include "core/observation.h"
#include "eval/report.h"  // WriteFileAtomic

namespace swarmnav {

using nlohmann::json;

std::string SidecarPath(const std::string& checkpoint_path) { return checkpoint_path + ".json"; }

CheckpointMeta MetaFromConfig(const PolicyConfig& pc) {
  CheckpointMeta m;
  m.method = pc.training.method;
  m.self_dim = kSelfDim;
  m.sur_dim = kSurDim;
  m.m = pc.base.table.m;
  m.observation = pc.observation;
  m.network = pc.network;
  m.action_clip = pc.training.action_clip;
  m.mu = pc.base.table.mu;
  return m;
}

std::string ConfigJson(const PolicyConfig& pc) {
  const TableI& t = pc.base.table;
  const WorldParams& w = pc.base.world;
  json j;
  j["table_i"] = {{"a_1", t.a_1}, {"b", t.b}, {"a_2", t.a_2}, {"c_1", t.c_1}, {"c_2", t.c_2}, {"f", t.f},
                  {"g", t.g}, {"h", t.h}, {"D", t.D}, {"K", t.K}, {"R_c", t.R_c}, {"R_goal", t.R_goal},
                  {"r_max", t.r_max}, {"v_min", t.v_min}, {"v_max", t.v_max}, {"mu", t.mu}, {"m", t.m},
                  {"l_a", t.l_a}, {"l_v", t.l_v}, {"e_1", t.e_1}, {"e_2", t.e_2}, {"n_1", t.n_1},
                  {"n_2", t.n_2}, {"n_3", t.n_3}};
  j["world"] = {{"dt", w.dt}, {"robot_radius", w.robot_radius}, {"obstacle_radius", w.obstacle_radius},
                {"obstacle_speed_min", w.obstacle_speed_min}, {"obstacle_speed_max", w.obstacle_speed_max},
                {"obstacle_turn_mean", w.obstacle_turn_mean}, {"time_limit_factor", w.time_limit_factor},
                {"time_limit_slack", w.time_limit_slack}, {"dynamics", w.dynamics}};
  if (w.sensing_noise > 0) j["world"]["sensing_noise"] = w.sensing_noise;  // recorded only when set
  if (w.ackermann())
    j["world"].update({{"car_max_speed", w.car_max_speed}, {"car_max_yaw_rate", w.car_max_yaw_rate},
                       {"car_max_accel", w.car_max_accel}, {"car_wheelbase", w.car_wheelbase},
                       {"car_max_steer", w.car_max_steer}, {"car_max_steer_rate", w.car_max_steer_rate}});
  const TrainingParams& tr = pc.training;
  j["training"] = {{"method", tr.method}, {"envs", tr.envs}, {"rollout_steps", tr.rollout_steps},
                   {"gamma", tr.gamma}, {"gae_lambda", tr.gae_lambda}, {"update_epochs", tr.update_epochs},
                   {"minibatches", tr.minibatches}, {"clip_coef", tr.clip_coef}, {"vf_coef", tr.vf_coef},
                   {"ent_coef", tr.ent_coef}, {"max_grad_norm", tr.max_grad_norm}, {"target_kl", tr.target_kl},
                   {"lr_actor", pc.lr_actor()}, {"lr_critic", pc.lr_critic()}, {"action_clip", tr.action_clip},
                   {"norm_adv", tr.norm_adv}, {"anneal_lr", tr.anneal_lr}, {"reward_scale", tr.reward_scale},
                   {"collision_penalty", tr.collision_penalty > 0 ? tr.collision_penalty : t.g},
                   {"collision_margin", tr.collision_margin}};
  // RL-RVO's training semantics, recorded only when set (SwarmNav's sidecars are unchanged).
  if (tr.rl_rvo_reward()) j["training"]["reward"] = tr.reward;
  if (tr.restart_on_collision()) j["training"]["on_collision"] = tr.on_collision;
  if (tr.max_episode_steps > 0) j["training"]["max_episode_steps"] = tr.max_episode_steps;
  if (tr.stay_on_arrival()) j["training"]["on_arrival"] = tr.on_arrival;
  j["stages"] = json::array();
  for (const StageParams& s : pc.stages) {
    j["stages"].push_back({{"name", s.name}, {"epochs", s.epochs}, {"robots", {s.robots_min, s.robots_max}},
                           {"obstacles", {s.obstacles_min, s.obstacles_max}},
                           {"static_obstacles", {s.statics_min, s.statics_max}}, {"map_size", {s.map_min, s.map_max}},
                           {"layouts", s.layouts}, {"use_ap", s.use_ap}, {"lr_scale", s.lr_scale},
                           {"anneal_lr", s.anneal_lr.value_or(tr.anneal_lr)},
                           {"envs", pc.stage_envs(s)}, {"update_epochs", pc.stage_update_epochs(s)},
                           {"collision_penalty", pc.stage_collision_penalty(s) > 0 ? pc.stage_collision_penalty(s) : t.g},
                           {"collision_margin", pc.stage_collision_margin(s)}});
    if (s.obstacle_margin >= 0) j["stages"].back()["obstacle_margin"] = s.obstacle_margin;
    if (s.reset_optimizer) j["stages"].back()["reset_optimizer"] = true;
    if (s.log_std) j["stages"].back()["log_std"] = *s.log_std;
    // Training-world overrides, recorded only where a stage has them (older sidecars are unchanged).
    if (!s.reward.empty()) j["stages"].back()["reward"] = s.reward;
    if (s.obstacle_speed_min) j["stages"].back()["obstacle_speed"] = {*s.obstacle_speed_min, *s.obstacle_speed_max};
    if (s.obstacle_turn_mean) j["stages"].back()["obstacle_turn_mean"] = *s.obstacle_turn_mean;
    if (s.sensing_noise) j["stages"].back()["sensing_noise"] = *s.sensing_noise;
    if (s.mujoco())  // recorded only for MuJoCo stages (2-D sidecars are unchanged)
      j["stages"].back().update({{"backend", s.backend}, {"scenes", s.scenes}, {"scene_options", s.scene_options},
                                 {"friction", {s.friction_min, s.friction_max}}, {"mass", {s.mass_min, s.mass_max}}});
  }
  return j.dump();
}

void WriteSidecar(const std::string& checkpoint_path, const CheckpointMeta& m) {
  json j;
  j["format"] = kCheckpointFormat;
  j["method"] = m.method;
  j["layout"] = {{"self_dim", m.self_dim}, {"sur_dim", m.sur_dim}, {"m", m.m}};
  // Written only when they differ from SwarmNav's defaults, so SwarmNav sidecars stay as they were.
  if (m.observation.selection != NeighborSelection::kNearest)
    j["layout"]["selection"] = NeighborSelectionName(m.observation.selection);
  if (std::isfinite(m.observation.risk_horizon)) j["layout"]["risk_horizon"] = m.observation.risk_horizon;
  if (m.observation.features != ObservationFeatures::kSwarmNav)
    j["layout"]["features"] = ObservationFeaturesName(m.observation.features);
  j["network"] = {{"gru_hidden", m.network.gru_hidden}, {"actor_hidden", m.network.actor_hidden},
                  {"critic_hidden", m.network.critic_hidden}, {"log_std_init", m.network.log_std_init}};
  for (const NetworkChoice& c : kNetworkChoices)  // only where they differ from the default (older sidecars unchanged)
    if (m.network.*c.field != c.values[0]) j["network"][c.key] = m.network.*c.field;
  j["action"] = {{"clip", m.action_clip}, {"mu", m.mu}};
  if (m.action_decimals >= 0) j["action"]["decimals"] = m.action_decimals;
  j["seed"] = m.seed;
  j["commit"] = m.commit;
  j["config_source"] = m.config_source;
  if (!m.init_from.empty()) j["init_from"] = m.init_from;
  if (!m.imported_from.empty()) j["imported_from"] = m.imported_from;
  j["config"] = json::parse(m.config_json);
  j["trainer"] = {{"stage", m.stage}, {"stage_epoch", m.stage_epoch}, {"total_epochs", m.total_epochs},
                  {"env_steps", m.env_steps}, {"best_success", m.best_success}, {"rng_state", m.rng_state}};
  if (!m.weights_sha256.empty()) {
    j["files"] = {{"pt_sha256", m.weights_sha256}};
    if (!m.optimizer_sha256.empty()) j["files"]["opt_sha256"] = m.optimizer_sha256;
    if (!m.env_sha256.empty()) j["files"]["env_sha256"] = m.env_sha256;
  }
  if (!m.tensor_shapes.empty()) {
    j["tensors"] = json::object();
    for (const auto& [name, shape] : m.tensor_shapes) j["tensors"][name] = shape;
  }
  if (m.world_size > 1) j["trainer"]["world_size"] = m.world_size;
  if (!m.rank_rng_states.empty()) j["trainer"]["rank_rng_states"] = m.rank_rng_states;
  WriteFileAtomic(SidecarPath(checkpoint_path), j.dump(2) + "\n");
}

namespace {

// The trainer section: where a resume goes on (stage, epochs, steps, best success, RNG states), each
// count checked where it is read. `field` names what is being read (the caller's type-error message).
void ReadTrainer(const json& t, const std::string& path, std::string& field, CheckpointMeta& m) {
  m.stage = t.value("stage", 0);
  m.stage_epoch = t.value("stage_epoch", 0);
  m.total_epochs = t.value("total_epochs", 0);
  m.env_steps = t.value("env_steps", 0LL);
  m.best_success = t.value("best_success", -1.0);
  // Resume counters: a negative count or a success outside [0, 1] (-1: none yet) is a damaged sidecar,
  // which a resume would otherwise act on (e.g. cut train.csv back to a negative epoch).
  for (const auto& [name, value] : {std::pair<const char*, long long>{"stage", m.stage}, {"stage_epoch", m.stage_epoch},
                                    {"total_epochs", m.total_epochs}, {"env_steps", m.env_steps}})
    if (value < 0) throw InputError(path + ": trainer." + name + ": must be >= 0, got " + std::to_string(value));
  if (!(m.best_success == -1.0 || (m.best_success >= 0.0 && m.best_success <= 1.0)))
    throw InputError(path + ": trainer.best_success: must be -1 (none yet) or in [0, 1], got " + std::to_string(m.best_success));
  m.rng_state = t.value("rng_state", "");
  field = "trainer.world_size";
  m.world_size = t.value("world_size", 1);
  if (m.world_size < 1 || m.world_size > 1000000) throw InputError(path + ": trainer.world_size: must be in [1, 1000000]");
  field = "trainer.rank_rng_states";
  m.rank_rng_states = t.value("rank_rng_states", std::vector<std::string>{});
  if (!m.rank_rng_states.empty() && static_cast<int>(m.rank_rng_states.size()) != m.world_size)
    throw InputError(path + ": trainer.rank_rng_states: " + std::to_string(m.rank_rng_states.size()) +
                     " states for world_size " + std::to_string(m.world_size));
}

}  // namespace

CheckpointMeta ReadSidecar(const std::string& checkpoint_path) {
  CheckInputFile(checkpoint_path, "checkpoint file", std::size_t{1} << 30);  // not a FIFO, a directory, ...
  const std::string path = SidecarPath(checkpoint_path);
  const std::string text = ReadInputFile(path, "checkpoint sidecar");
  const json j = ParseStrictJson(text, path);  // no trailing data, no key twice
  CheckpointMeta m;
  std::string field;
  try {
    field = "format";
    if (j.at("format").get<std::string>() != kCheckpointFormat)
      throw InputError(path + ": format: expected " + std::string(kCheckpointFormat));
    field = "method";
    m.method = j.at("method").get<std::string>();
    if (m.method != "swarmnav" && m.method != "rl-rvo" && m.method != "rl-rvo-ours")
      throw InputError(path + ": method: expected swarmnav, rl-rvo or rl-rvo-ours, got '" + m.method + "'");
    field = "layout";
    m.self_dim = j.at("layout").at("self_dim").get<int>();
    m.sur_dim = j.at("layout").at("sur_dim").get<int>();
    m.m = j.at("layout").at("m").get<int>();
    field = "layout.selection";
    const std::string selection = j.at("layout").value("selection", std::string("nearest"));
    if (selection != "nearest" && selection != "highest_risk")
      throw InputError(path + ": layout.selection: expected nearest or highest_risk");
    m.observation.selection = selection == "highest_risk" ? NeighborSelection::kHighestRisk : NeighborSelection::kNearest;
    field = "layout.risk_horizon";
    if (j.at("layout").contains("risk_horizon")) {
      m.observation.risk_horizon = j.at("layout").at("risk_horizon").get<double>();
      if (!std::isfinite(m.observation.risk_horizon) || m.observation.risk_horizon <= 0)
        throw InputError(path + ": layout.risk_horizon: must be a finite number > 0");
    }
    field = "layout.features";
    if (!ParseObservationFeatures(j.at("layout").value("features", std::string("swarmnav")), &m.observation.features))
      throw InputError(path + ": layout.features: expected swarmnav or rl_rvo_code");
    for (const NetworkChoice& c : kNetworkChoices) {
      field = std::string("network.") + c.key;
      m.network.*c.field = j.at("network").value(c.key, std::string(c.values[0]));
      const std::string error = NetworkChoiceError(c, m.network.*c.field);
      if (!error.empty()) throw InputError(path + ": " + field + ": " + error);
    }
    field = "network";
    m.network.gru_hidden = j.at("network").at("gru_hidden").get<int>();
    m.network.actor_hidden = j.at("network").at("actor_hidden").get<int>();
    m.network.critic_hidden = j.at("network").at("critic_hidden").get<int>();
    m.network.log_std_init = j.at("network").at("log_std_init").get<double>();
    field = "action";
    m.action_clip = j.at("action").at("clip").get<double>();
    m.mu = j.at("action").at("mu").get<double>();
    if (!std::isfinite(m.action_clip) || m.action_clip <= 0 || m.action_clip > 100)
      throw InputError(path + ": action.clip: must be a finite number in (0, 100]");
    if (!std::isfinite(m.mu) || m.mu <= 0 || m.mu > 100) throw InputError(path + ": action.mu: must be a finite number in (0, 100]");
    field = "action.decimals";
    m.action_decimals = j.at("action").value("decimals", -1);
    if (m.action_decimals != -1 && m.action_decimals != 2)
      throw InputError(path + ": action.decimals: expected 2 (RL-RVO's authors' np.round(a, 2)), or leave it out");
    field = "seed";
    m.seed = j.at("seed").get<uint64_t>();
    field = "commit";
    m.commit = j.value("commit", "unknown");
    m.config_source = j.value("config_source", "");
    m.init_from = j.value("init_from", "");
    field = "imported_from";
    m.imported_from = j.value("imported_from", "");
    field = "config";
    m.config_json = j.value("config", json::object()).dump();
    field = "config.table_i.v_max";
    if (j.contains("config") && j["config"].contains("table_i") && j["config"]["table_i"].contains("v_max"))
      m.trained_v_max = j["config"]["table_i"]["v_max"].get<double>();
    field = "trainer";
    if (j.contains("trainer")) ReadTrainer(j["trainer"], path, field, m);
    field = "files";
    // The weights' SHA-256 ties the sidecar to its .pt: without it a sidecar would vouch for any file.
    if (!j.contains("files") || !j["files"].is_object() || !j["files"].contains("pt_sha256"))
      throw InputError(path + ": files.pt_sha256 is missing (the SHA-256 of " + checkpoint_path +
                       "; re-save the checkpoint, or add it: sha256sum)");
    {
      m.weights_sha256 = j["files"].at("pt_sha256").get<std::string>();
      m.optimizer_sha256 = j["files"].value("opt_sha256", std::string());
      m.env_sha256 = j["files"].value("env_sha256", std::string());
      if (m.weights_sha256.size() != 64 || (!m.optimizer_sha256.empty() && m.optimizer_sha256.size() != 64) ||
          (!m.env_sha256.empty() && m.env_sha256.size() != 64))
        throw InputError(path + ": files: expected SHA-256 digests of 64 hex digits");
    }
    field = "tensors";
    if (j.contains("tensors"))
      for (const auto& [name, shape] : j["tensors"].items()) {
        field = "tensors." + name;
        m.tensor_shapes.emplace_back(name, shape.get<std::vector<int64_t>>());
      }
  } catch (const json::exception& e) {
    throw InputError(path + ": " + field + ": missing or of the wrong type (" + e.what() + ")");
  }
  if (m.self_dim != kSelfDim || m.sur_dim != kSurDim)
    throw InputError(path + ": layout: observation layout self_dim=" + std::to_string(m.self_dim) +
                     ", sur_dim=" + std::to_string(m.sur_dim) + " does not match this build (kSelfDim=" +
                     std::to_string(kSelfDim) + ", kSurDim=" + std::to_string(kSurDim) + ")");
  if (m.m < 1) throw InputError(path + ": layout.m: must be >= 1");
  if (m.network.gru_hidden < 1 || m.network.actor_hidden < 1 || m.network.critic_hidden < 1)
    throw InputError(path + ": network: sizes must be >= 1");
  return m;
}

void CheckLayout(const CheckpointMeta& meta, const TableI& table, const std::string& checkpoint_path) {
  if (meta.m != table.m)
    throw InputError(SidecarPath(checkpoint_path) + ": layout.m: the policy was trained with m=" +
                     std::to_string(meta.m) + " neighbours but the config has table_i.m=" + std::to_string(table.m));
}

namespace {

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

}  // namespace

void CheckWeightsHash(const std::string& path, const CheckpointMeta& meta) {
  if (!meta.weights_sha256.empty() && Sha256File(path) != meta.weights_sha256)
    throw InputError(path + ": its content does not match files.pt_sha256 in " + SidecarPath(path) +
                     " (corrupted, or a checkpoint write was cut off)");
}

void CheckParameterShapes(const std::string& path, const CheckpointMeta& meta, const ParameterShapes& expected,
                          const ParameterShapes& loaded) {
  for (const auto& [name, shape] : expected) {
    const std::string& wanted = name;  // clang 14 cannot capture a structured binding
    const auto it = std::find_if(loaded.begin(), loaded.end(), [&](const auto& p) { return p.first == wanted; });
    if (it == loaded.end() || it->second != shape)
      throw InputError(path + ": parameter " + name + " has shape " +
                       (it == loaded.end() ? "(missing)" : ShapeText(it->second)) + ", but the network section of " +
                       SidecarPath(path) + " implies " + ShapeText(shape));
  }
  if (loaded.size() != expected.size())
    throw InputError(path + ": holds " + std::to_string(loaded.size()) + " tensors, but the network section of " +
                     SidecarPath(path) + " implies " + std::to_string(expected.size()));
  auto sorted = [](ParameterShapes v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  if (!meta.tensor_shapes.empty() && sorted(meta.tensor_shapes) != sorted(loaded))
    throw InputError(SidecarPath(path) + ": tensors: the recorded parameter shapes differ from " + path + "'s");
}

}  // namespace swarmnav
