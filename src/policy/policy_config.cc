#include "core/strict_yaml.h"
#include "policy/policy_config.h"

#include "core/yaml_fields.h"

#include <cmath>
#include <functional>
#include <map>

namespace swarmnav {
namespace {

using yaml_fields::As;
using yaml_fields::Fail;
using yaml_fields::Fields;
using yaml_fields::ReadMap;

// `key: 4` or `key: [4, 10]` (inclusive range).
template <typename T>
void ReadRange(const YAML::Node& n, const std::string& file, const std::string& field, T& lo, T& hi) {
  if (n.IsSequence()) {
    if (n.size() != 2) Fail(file, field, "expected a value or a [min, max] pair");
    lo = As<T>(n[0], file, field);
    hi = As<T>(n[1], file, field);
  } else {
    lo = hi = As<T>(n, file, field);
  }
  if (lo > hi) Fail(file, field, "min exceeds max");
}

template <typename T>
std::function<void(const YAML::Node&, const std::string&)> Into(const std::string& file, T& out) {
  return [&file, &out](const YAML::Node& n, const std::string& f) { out = As<T>(n, file, f); };
}

void Check(bool ok, const std::string& file, const std::string& field, const std::string& what) {
  if (!ok) Fail(file, field, what);
}

}  // namespace

Config PolicyConfig::stage_world(const StageParams& s) const {
  Config c = base;
  for (const StageRewardKey& k : kStageRewardKeys)
    if (const auto it = s.reward.find(k.name); it != s.reward.end()) c.table.*k.field = it->second;
  if (s.obstacle_speed_min) c.world.obstacle_speed_min = *s.obstacle_speed_min;
  if (s.obstacle_speed_max) c.world.obstacle_speed_max = *s.obstacle_speed_max;
  if (s.obstacle_turn_mean) c.world.obstacle_turn_mean = *s.obstacle_turn_mean;
  if (s.sensing_noise) c.world.sensing_noise = *s.sensing_noise;
  return c;
}

std::string NetworkChoiceError(const NetworkChoice& choice, const std::string& value) {
  for (const char* v : choice.values)
    if (value == v) return "";
  return std::string("expected ") + choice.values[0] + " or " + choice.values[1];
}

std::vector<StageParams> DefaultStages(const TableI& t) {
  StageParams s1;
  s1.name = "stage1";
  s1.epochs = t.e_1;
  s1.robots_min = s1.robots_max = t.n_1;
  s1.eval_robots = t.n_1;
  StageParams s2 = s1;
  s2.name = "stage2";
  s2.epochs = t.e_2;
  s2.robots_min = s2.robots_max = t.n_2;
  s2.obstacles_min = s2.obstacles_max = t.n_3;
  s2.use_ap = true;
  s2.eval_robots = t.n_2;
  s2.eval_obstacles = t.n_3;
  return {s1, s2};
}

namespace {
PolicyConfig ReadPolicyConfig(const std::string& path);
}  // namespace

// Any YAML structure the field readers did not foresee (a non-scalar key, a sequence where a mapping
// belongs) is still refused naming the file, never an unhandled yaml-cpp exception.
PolicyConfig LoadPolicyConfig(const std::string& path) {
  try {
    return ReadPolicyConfig(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

namespace {
PolicyConfig ReadPolicyConfig(const std::string& path) {
  PolicyConfig pc;
  pc.base = LoadConfig(path);  // opens, parses and checks table_i / world
  const YAML::Node root = LoadStrictYamlFile(path);
  const std::string& file = path;

  ObservationParams& o = pc.observation;
  std::string selection = NeighborSelectionName(o.selection), features = ObservationFeaturesName(o.features);
  bool have_horizon = false;
  ReadMap(root["observation"], file, "observation",
          {{"selection", Into(file, selection)},
           {"features", Into(file, features)},
           {"risk_horizon", [&](const YAML::Node& v, const std::string& f) {
              o.risk_horizon = As<double>(v, file, f);
              have_horizon = true;
            }}});
  Check(selection == "nearest" || selection == "highest_risk", file, "observation.selection",
        "expected nearest or highest_risk");
  o.selection = selection == "highest_risk" ? NeighborSelection::kHighestRisk : NeighborSelection::kNearest;
  Check(ParseObservationFeatures(features, &o.features), file, "observation.features", "expected swarmnav or rl_rvo_code");
  if (have_horizon)
    Check(std::isfinite(o.risk_horizon) && o.risk_horizon > 0, file, "observation.risk_horizon",
          "must be a finite number > 0 [s] (leave it out for none)");

  NetworkParams& n = pc.network;
  ReadMap(root["network"], file, "network",
          {{"gru_hidden", Into(file, n.gru_hidden)},
           {"actor_hidden", Into(file, n.actor_hidden)},
           {"critic_hidden", Into(file, n.critic_hidden)},
           {"log_std_init", Into(file, n.log_std_init)},
           {"mean_activation", Into(file, n.mean_activation)},
           {"actor_activation", Into(file, n.actor_activation)},
           {"gru_merge", Into(file, n.gru_merge)},
           {"sequence", Into(file, n.sequence)}});
  for (const NetworkChoice& c : kNetworkChoices) {
    const std::string error = NetworkChoiceError(c, n.*c.field);
    Check(error.empty(), file, std::string("network.") + c.key, error);
  }
  Check(std::isfinite(n.log_std_init) && std::abs(n.log_std_init) <= 10, file, "network.log_std_init",
        "must be a finite number in [-10, 10]");
  Check(n.gru_hidden >= 1 && n.gru_hidden <= 1024, file, "network.gru_hidden", "must be in [1, 1024]");
  Check(n.actor_hidden >= 1 && n.actor_hidden <= 4096, file, "network.actor_hidden", "must be in [1, 4096]");
  Check(n.critic_hidden >= 1 && n.critic_hidden <= 4096, file, "network.critic_hidden", "must be in [1, 4096]");

  TrainingParams& t = pc.training;
  ReadMap(root["training"], file, "training",
          {{"method", Into(file, t.method)},
           {"envs", Into(file, t.envs)},
           {"rollout_steps", Into(file, t.rollout_steps)},
           {"gamma", Into(file, t.gamma)},
           {"gae_lambda", Into(file, t.gae_lambda)},
           {"update_epochs", Into(file, t.update_epochs)},
           {"minibatches", Into(file, t.minibatches)},
           {"clip_coef", Into(file, t.clip_coef)},
           {"vf_coef", Into(file, t.vf_coef)},
           {"ent_coef", Into(file, t.ent_coef)},
           {"max_grad_norm", Into(file, t.max_grad_norm)},
           {"target_kl", Into(file, t.target_kl)},
           {"lr_actor", [&](const YAML::Node& v, const std::string& f) {
              t.lr_actor = As<double>(v, file, f);
              Check(t.lr_actor > 0 && t.lr_actor <= 1, file, f, "must be in (0, 1] (leave it out for Table I's l_a)");
            }},
           {"lr_critic", [&](const YAML::Node& v, const std::string& f) {
              t.lr_critic = As<double>(v, file, f);
              Check(t.lr_critic > 0 && t.lr_critic <= 1, file, f, "must be in (0, 1] (leave it out for Table I's l_v)");
            }},
           {"action_clip", Into(file, t.action_clip)},
           {"norm_adv", Into(file, t.norm_adv)},
           {"anneal_lr", Into(file, t.anneal_lr)},
           {"reward_scale", Into(file, t.reward_scale)},
           {"collision_penalty", [&](const YAML::Node& v, const std::string& f) {
              t.collision_penalty = As<double>(v, file, f);
              Check(t.collision_penalty > 0 && t.collision_penalty <= 1e6, file, f,
                    "must be in (0, 1e6] (leave it out for Table I's g)");
            }},
           {"collision_margin", Into(file, t.collision_margin)},
           {"reward", Into(file, t.reward)},
           {"on_collision", Into(file, t.on_collision)},
           {"max_episode_steps", Into(file, t.max_episode_steps)},
           {"on_arrival", Into(file, t.on_arrival)},
           {"eval_every", Into(file, t.eval_every)},
           {"eval_trials", Into(file, t.eval_trials)},
           {"checkpoint_every", Into(file, t.checkpoint_every)}});
  Check(t.method == "swarmnav" || t.method == "rl-rvo" || t.method == "rl-rvo-ours", file, "training.method",
        "expected swarmnav, rl-rvo or rl-rvo-ours");
  Check(t.envs >= 1 && t.envs <= 256, file, "training.envs", "must be in [1, 256]");
  Check(t.rollout_steps >= 1 && t.rollout_steps <= 100000, file, "training.rollout_steps", "must be in [1, 100000]");
  Check(t.gamma > 0 && t.gamma <= 1, file, "training.gamma", "must be in (0, 1]");
  Check(t.gae_lambda >= 0 && t.gae_lambda <= 1, file, "training.gae_lambda", "must be in [0, 1]");
  Check(t.update_epochs >= 1 && t.update_epochs <= 1000, file, "training.update_epochs", "must be in [1, 1000]");
  Check(t.minibatches >= 1 && t.minibatches <= t.envs * t.rollout_steps, file, "training.minibatches",
        "must be in [1, envs × rollout_steps = " + std::to_string(t.envs * t.rollout_steps) + "]");
  Check(t.clip_coef > 0 && t.clip_coef <= 10, file, "training.clip_coef", "must be in (0, 10]");
  Check(t.vf_coef >= 0 && t.vf_coef <= 1000, file, "training.vf_coef", "must be in [0, 1000]");
  Check(t.ent_coef >= 0 && t.ent_coef <= 1000, file, "training.ent_coef", "must be in [0, 1000]");
  Check(t.max_grad_norm > 0 && t.max_grad_norm <= 1e6, file, "training.max_grad_norm", "must be in (0, 1e6]");
  Check(t.target_kl <= 1000, file, "training.target_kl", "must be <= 1000 (<= 0: no early stop)");
  Check(t.action_clip > 0 && t.action_clip <= 100, file, "training.action_clip", "must be in (0, 100]");
  Check(t.reward_scale > 0 && t.reward_scale <= 1000, file, "training.reward_scale", "must be in (0, 1000]");
  Check(t.collision_margin >= 0 && t.collision_margin <= 1.0, file, "training.collision_margin",
        "must be in [0, 1] m");
  Check(t.reward == "swarmnav" || t.reward == "rl-rvo", file, "training.reward", "expected swarmnav or rl-rvo");
  Check(t.on_collision == "end" || t.on_collision == "restart", file, "training.on_collision",
        "expected end or restart");
  Check(t.max_episode_steps >= 0 && t.max_episode_steps <= 1000000, file, "training.max_episode_steps",
        "must be in [0, 1000000] (0: no limit)");
  Check(t.on_arrival == "end" || t.on_arrival == "stay", file, "training.on_arrival", "expected end or stay");
  Check(t.max_episode_steps == 0 || t.restart_on_collision(), file, "training.max_episode_steps",
        "needs training.on_collision: restart (a cut robot is put back on its start)");
  Check(!t.rl_rvo_reward() || t.collision_penalty < 0, file, "training.collision_penalty",
        "RL-RVO's reward (training.reward: rl-rvo) has no collision term");
  Check(t.eval_every >= 0 && t.eval_every <= 1000000, file, "training.eval_every", "must be in [0, 1000000]");
  Check(t.eval_trials >= 1 && t.eval_trials <= 100000, file, "training.eval_trials", "must be in [1, 100000]");
  Check(t.checkpoint_every >= 1 && t.checkpoint_every <= 1000000, file, "training.checkpoint_every",
        "must be in [1, 1000000]");

  const YAML::Node stages = root["stages"];
  if (!stages) {
    pc.stages = DefaultStages(pc.base.table);
  } else {
    if (!stages.IsSequence() || stages.size() == 0) Fail(file, "stages", "expected a non-empty list of stages");
    for (size_t k = 0; k < stages.size(); ++k) {
      StageParams s;
      s.name = "stage" + std::to_string(k + 1);
      const std::string sec = "stages[" + std::to_string(k) + "]";
      bool have_eval_robots = false, have_eval_obstacles = false;
      ReadMap(stages[k], file, sec,
              {{"name", Into(file, s.name)},
               {"epochs", Into(file, s.epochs)},
               {"robots", [&](const YAML::Node& v, const std::string& f) { ReadRange(v, file, f, s.robots_min, s.robots_max); }},
               {"obstacles", [&](const YAML::Node& v, const std::string& f) { ReadRange(v, file, f, s.obstacles_min, s.obstacles_max); }},
               {"static_obstacles", [&](const YAML::Node& v, const std::string& f) { ReadRange(v, file, f, s.statics_min, s.statics_max); }},
               {"map_size", [&](const YAML::Node& v, const std::string& f) { ReadRange(v, file, f, s.map_min, s.map_max); }},
               {"layouts", [&](const YAML::Node& v, const std::string& f) {
                  if (!v.IsSequence() || v.size() == 0) Fail(file, f, "expected a non-empty list");
                  s.layouts.clear();
                  for (const auto& l : v) s.layouts.push_back(As<std::string>(l, file, f));
                }},
               {"use_ap", Into(file, s.use_ap)},
               {"lr_scale", Into(file, s.lr_scale)},
               {"envs", Into(file, s.envs)},
               {"update_epochs", Into(file, s.update_epochs)},
               {"collision_penalty", Into(file, s.collision_penalty)},
               {"collision_margin", Into(file, s.collision_margin)},
               {"obstacle_margin", Into(file, s.obstacle_margin)},
               {"reset_optimizer", Into(file, s.reset_optimizer)},
               {"log_std", [&](const YAML::Node& v, const std::string& f) {
                  const double x = As<double>(v, file, f);
                  Check(std::isfinite(x) && x >= -10 && x <= 2, file, f, "must be in [-10, 2] (a log-std)");
                  s.log_std = x;
                }},
               {"reward", [&](const YAML::Node& v, const std::string& f) {
                  Fields weights;
                  for (const StageRewardKey& k : kStageRewardKeys)
                    weights[k.name] = [&, key = std::string(k.name)](const YAML::Node& w, const std::string& wf) {
                      const double x = As<double>(w, file, wf);
                      // f divides in eq. (10) (1/(ξ + f)); the others are weights.
                      if (key == "f")
                        Check(std::isfinite(x) && x > 0 && x <= 100, file, wf, "must be in (0, 100]");
                      else
                        Check(std::isfinite(x) && std::abs(x) <= 1e6, file, wf, "must be a finite number with |value| <= 1e6");
                      s.reward[key] = x;
                    };
                  if (!v.IsMap()) Fail(file, f, "expected a mapping of Table I reward constants (a_1, b, a_2, c_1, c_2, f, h, g)");
                  ReadMap(v, file, f, weights);
                }},
               {"obstacle_speed", [&](const YAML::Node& v, const std::string& f) {
                  double lo = 0, hi = 0;
                  ReadRange(v, file, f, lo, hi);
                  Check(std::isfinite(lo) && std::isfinite(hi) && lo >= 0 && hi > 0 && hi <= 100, file, f,
                        "must be in [0, 100] m/s with a maximum > 0");
                  s.obstacle_speed_min = lo;
                  s.obstacle_speed_max = hi;
                }},
               {"obstacle_turn_mean", [&](const YAML::Node& v, const std::string& f) {
                  const double x = As<double>(v, file, f);
                  Check(std::isfinite(x) && x > 0 && x <= 1e4, file, f, "must be in (0, 1e4] s");
                  s.obstacle_turn_mean = x;
                }},
               {"sensing_noise", [&](const YAML::Node& v, const std::string& f) {
                  const double x = As<double>(v, file, f);
                  Check(std::isfinite(x) && x >= 0 && x <= 1, file, f, "must be in [0, 1] m");
                  s.sensing_noise = x;
                }},
               {"anneal_lr", [&](const YAML::Node& v, const std::string& f) { s.anneal_lr = As<bool>(v, file, f); }},
               {"eval_layout", Into(file, s.eval_layout)},
               {"eval_map", Into(file, s.eval_map)},
               {"eval_robots", [&](const YAML::Node& v, const std::string& f) { s.eval_robots = As<int>(v, file, f); have_eval_robots = true; }},
               {"eval_obstacles", [&](const YAML::Node& v, const std::string& f) { s.eval_obstacles = As<int>(v, file, f); have_eval_obstacles = true; }},
               {"eval_static_obstacles", Into(file, s.eval_static_obstacles)},
               {"backend", Into(file, s.backend)},
               {"scenes", [&](const YAML::Node& v, const std::string& f) {
                  if (!v.IsSequence() || v.size() == 0) Fail(file, f, "expected a non-empty list of MJCF files");
                  s.scenes.clear();
                  for (const auto& l : v) s.scenes.push_back(As<std::string>(l, file, f));
                }},
               {"scene_options", Into(file, s.scene_options)},
               {"friction", [&](const YAML::Node& v, const std::string& f) { ReadRange(v, file, f, s.friction_min, s.friction_max); }},
               {"mass", [&](const YAML::Node& v, const std::string& f) { ReadRange(v, file, f, s.mass_min, s.mass_max); }}});
      if (!have_eval_robots) s.eval_robots = s.robots_max;
      if (!have_eval_obstacles) s.eval_obstacles = s.obstacles_max;
      Check(s.epochs >= 1 && s.epochs <= 1000000, file, sec + ".epochs", "must be in [1, 1000000]");
      // The name becomes file names in --out (<name>.pt, best-<name>.pt): letters, digits, '_', '-', '.'.
      Check(!s.name.empty() && s.name.size() <= 64 && s.name.front() != '.' &&
                s.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") ==
                    std::string::npos,
            file, sec + ".name", "must be 1-64 letters, digits, '_', '-' or '.', not starting with '.' (got '" + s.name + "')");
      Check(s.lr_scale > 0 && s.lr_scale <= 100, file, sec + ".lr_scale", "must be in (0, 100]");
      Check(s.envs >= 0 && s.envs <= 256, file, sec + ".envs", "must be in [1, 256] (or absent)");
      Check(s.update_epochs >= 0 && s.update_epochs <= 1000, file, sec + ".update_epochs",
            "must be in [1, 1000] (or absent)");
      Check(s.collision_penalty == -1.0 || (s.collision_penalty > 0 && s.collision_penalty <= 1e6), file,
            sec + ".collision_penalty", "must be in (0, 1e6]");
      Check(s.collision_margin == -1.0 || (s.collision_margin >= 0 && s.collision_margin <= 1.0), file,
            sec + ".collision_margin", "must be in [0, 1] m");
      Check(s.obstacle_margin == -1.0 || (s.obstacle_margin >= 0 && s.obstacle_margin <= 1.0), file,
            sec + ".obstacle_margin", "must be in [0, 1] m");
      Check(s.robots_min >= 1 && s.robots_max <= 1000, file, sec + ".robots", "must be in [1, 1000]");
      Check(s.obstacles_min >= 0 && s.obstacles_max <= 1000, file, sec + ".obstacles", "must be in [0, 1000]");
      Check(s.statics_min >= 0 && s.statics_max <= 1000, file, sec + ".static_obstacles", "must be in [0, 1000]");
      Check(s.eval_static_obstacles >= 0 && s.eval_static_obstacles <= 1000, file, sec + ".eval_static_obstacles",
            "must be in [0, 1000]");
      Check(s.map_min > 0 && s.map_max <= 1000, file, sec + ".map_size", "must be in (0, 1000] m");
      // The rollout buffers hold envs × robots_max slots × rollout_steps steps of observations.
      const long long slots = static_cast<long long>(s.envs > 0 ? s.envs : t.envs) * s.robots_max;
      Check(slots * t.rollout_steps <= 20000000LL, file, sec + ".robots",
            "envs × robots × training.rollout_steps must be <= 2e7 robot-steps per epoch (the rollout buffers)");
      for (const std::string& l : s.layouts)
        Check(l == "circle" || l == "random" || l == "corridor", file, sec + ".layouts", "unknown layout '" + l + "'");
      Check(s.eval_layout == "circle" || s.eval_layout == "random" || s.eval_layout == "corridor", file, sec + ".eval_layout", "unknown layout");
      Check(s.eval_map > 0 && s.eval_map <= 1000, file, sec + ".eval_map", "must be in (0, 1000] m");
      Check(s.eval_robots >= 1 && s.eval_robots <= 1000, file, sec + ".eval_robots", "must be in [1, 1000]");
      Check(s.eval_obstacles >= 0 && s.eval_obstacles <= 1000, file, sec + ".eval_obstacles", "must be in [0, 1000]");
      Check(s.backend == "2d" || s.backend == "mujoco", file, sec + ".backend", "expected 2d or mujoco");
      Check(!s.mujoco() || !s.scenes.empty(), file, sec + ".scenes", "a mujoco stage needs a list of MJCF scenes");
      Check(s.mujoco() || (s.scenes.empty() && s.scene_options.empty()), file, sec + ".scenes",
            "scenes and scene_options belong to a stage with backend: mujoco");
      Check(s.friction_min >= 0.1 && s.friction_max <= 10, file, sec + ".friction", "must be in [0.1, 10] (a scale factor)");
      Check(s.mass_min >= 0.1 && s.mass_max <= 10, file, sec + ".mass", "must be in [0.1, 10] (a scale factor)");
      Check(s.mujoco() || (s.friction_min == 1 && s.friction_max == 1), file, sec + ".friction",
            "domain randomisation belongs to a stage with backend: mujoco");
      Check(s.mujoco() || (s.mass_min == 1 && s.mass_max == 1), file, sec + ".mass",
            "domain randomisation belongs to a stage with backend: mujoco");
      Check(!s.mujoco() || (s.reward.empty() && !s.obstacle_speed_min && !s.obstacle_turn_mean), file,
            sec + (s.reward.empty() ? ".obstacle_speed" : ".reward"),
            "reward and obstacle overrides belong to a 2-D stage (a mujoco stage runs its scenes)");
      if (t.method == "rl-rvo" || t.method == "rl-rvo-ours") Check(!s.use_ap, file, sec + ".use_ap", "RL-RVO has no goal-region amplification");
      if (t.rl_rvo_reward()) {
        Check(!s.use_ap, file, sec + ".use_ap", "RL-RVO's reward (training.reward: rl-rvo) has no r_ap");
        Check(s.collision_penalty < 0, file, sec + ".collision_penalty",
              "RL-RVO's reward (training.reward: rl-rvo) has no collision term");
      }
      pc.stages.push_back(s);
    }
  }
  return pc;
}
}  // namespace

}  // namespace swarmnav
