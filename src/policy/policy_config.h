// The policy layer's part of a config file: `network:`, `training:` (PPO) and `stages:` (the staged
// curriculum of Sec. IV-F). Torch-free, so the CLI and the tests can read it cheaply.
#pragma once

#include <cstdint>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/observation.h"

namespace swarmnav {

// Fig. 1: BiGRU over the m o_sur rows, [h_fwd, h_bwd, o_self] -> LayerNorm -> actor / critic MLPs.
struct NetworkParams {
  int gru_hidden = 32;        // hidden size of each GRU direction
  int actor_hidden = 64;      // width of both hidden actor layers (tanh)
  int critic_hidden = 64;     // width of both hidden critic layers (ReLU)
  double log_std_init = -0.7; // initial state-independent log-std of the Gaussian action
  // The actor's mean: "linear" (SwarmNav, CleanRL) or "tanh" (RL-RVO's authors' code: a mean in (−1, 1)).
  std::string mean_activation = "linear";
  // The actor's two hidden layers: "tanh" (SwarmNav) or "relu" (RL-RVO's authors' mlp(ReLU)).
  std::string actor_activation = "tanh";
  // How the BiGRU's two final states meet o_self: "concat" (SwarmNav: [h_fwd, h_bwd, o_self]) or "sum"
  // (RL-RVO's authors' rnn_Reader: torch.sum over the two directions; here [h_fwd + h_bwd, o_self]; their
  // order [o_self, h] is a fixed permutation that import-rl-rvo folds into the LayerNorm and first layers).
  std::string gru_merge = "concat";
  // Which o_sur rows the BiGRU reads: "padded" (all m, the zero padding rows first; SwarmNav) or
  // "packed" (RL-RVO's authors: only the real rows, i.e. the leading all-zero rows are skipped, and one
  // zero row when there is none, as their ir_gym.observation builds it).
  std::string sequence = "padded";
  bool tanh_mean() const { return mean_activation == "tanh"; }
  bool relu_actor() const { return actor_activation == "relu"; }
  bool sum_merge() const { return gru_merge == "sum"; }
  bool packed() const { return sequence == "packed"; }
  // Width of the LayerNorm'd feature the actor and critic read.
  int feature_width(int self_dim) const { return (sum_merge() ? 1 : 2) * gru_hidden + self_dim; }
};

// The network's named choices with their allowed values, the first the default (declared once: the
// config reader and the sidecar reader check through NetworkChoiceError, the sidecar writes only
// values that differ from the default).
struct NetworkChoice {
  const char* key;
  std::string NetworkParams::*field;
  std::array<const char*, 2> values;
  const char* doc;
};
inline const std::array<NetworkChoice, 4> kNetworkChoices = {{
    {"mean_activation", &NetworkParams::mean_activation, {"linear", "tanh"}, "the actor's mean: linear, or tanh (RL-RVO's code)"},
    {"actor_activation", &NetworkParams::actor_activation, {"tanh", "relu"}, "the actor's hidden layers: tanh, or relu (RL-RVO's code)"},
    {"gru_merge", &NetworkParams::gru_merge, {"concat", "sum"}, "the BiGRU's two final states: concatenated, or summed (RL-RVO's code)"},
    {"sequence", &NetworkParams::sequence, {"padded", "packed"}, "the BiGRU reads all m o_sur rows, or only the real ones (RL-RVO's code)"},
}};
// "" when `value` is one of `choice`'s values, else "expected A or B".
std::string NetworkChoiceError(const NetworkChoice& choice, const std::string& value);

// PPO hyperparameters, CleanRL names. Learning rates default to Table I (l_a, l_v).
struct TrainingParams {
  std::string method = "swarmnav";  // "swarmnav" | "rl-rvo" | "rl-rvo-ours": the name the trained planner reports
                                    // (our retrained RL-RVO reports rl-rvo-ours; rl-rvo is the authors' policy)
  int envs = 8;                     // parallel 2-D worlds
  int rollout_steps = 128;          // steps per world per epoch
  double gamma = 0.99;
  double gae_lambda = 0.95;
  int update_epochs = 4;
  int minibatches = 4;
  double clip_coef = 0.2;
  double vf_coef = 0.5;
  double ent_coef = 0.0;
  double max_grad_norm = 0.5;
  double target_kl = 0.03;          // stop the update epochs once approx-KL exceeds this; <= 0: never
  double lr_actor = -1.0;           // < 0: Table I l_a
  double lr_critic = -1.0;          // < 0: Table I l_v
  double action_clip = 1.5;         // each component of a = Δv is clipped to ±action_clip [m/s]
  bool norm_adv = true;
  bool anneal_lr = false;           // learning rates decay linearly to 0 over each stage
  double reward_scale = 1.0;        // rewards are multiplied by this before GAE (value-loss scale)
  // |r_c| of eq. (14) during training; < 0: Table I's g. With g = 6 a collision (−6, then the robot's
  // episode ends) is cheaper than a single step inside a neighbour's virtual disc (ξ = 0: eq. 10 gives
  // −c_2/f = −15), so PPO learns to collide; see src/policy/README.md.
  double collision_penalty = -1.0;
  // Surface gap [m] below which a training robot counts as collided (WorldParams::collision_margin);
  // evaluation always uses contact (0). A margin turns grazing passes into penalised collisions.
  double collision_margin = 0.0;
  // The training reward: "swarmnav" (eq. 15: r_rvo + r_ap + r_g + r_c, after the step) or "rl-rvo" (RL-RVO's
  // authors' code: their r_rvo only, before the step on the commanded velocity; core/reward.h RlRvoReward).
  std::string reward = "swarmnav";
  // What a collision does to the robot in training: "end" (its episode ends, it stays frozen in the world)
  // or "restart" (RL-RVO's code: it is put back on its start at rest and begins a new episode).
  std::string on_collision = "end";
  // > 0: a robot's episode is cut after this many steps and, under on_collision = restart, it is put back
  // on its start (RL-RVO's max_ep_len = 150). 0: no per-robot limit (the scenario's time limit only).
  int max_episode_steps = 0;
  // What reaching the goal does: "end" (the robot's episode ends; SwarmNav) or "stay" (RL-RVO's code: it
  // stays at its goal, at rest, and keeps acting and being rewarded until the world's episode ends, when
  // every robot is at its goal or at the time limit).
  std::string on_arrival = "end";
  bool stay_on_arrival() const { return on_arrival == "stay"; }
  bool rl_rvo_reward() const { return reward == "rl-rvo"; }
  bool restart_on_collision() const { return on_collision == "restart"; }
  int eval_every = 25;              // epochs between evaluations (0: never)
  int eval_trials = 20;
  int checkpoint_every = 50;        // epochs between periodic checkpoints
};

// One curriculum stage. Every world draws its scenario per episode from these ranges.
struct StageParams {
  std::string name;
  int epochs = 0;
  int robots_min = 4, robots_max = 4;
  int obstacles_min = 0, obstacles_max = 0;
  int statics_min = 0, statics_max = 0;  // static discs (radius 0.2–0.4 m, world/scenario.h)
  double map_min = 10.0, map_max = 10.0;
  std::vector<std::string> layouts = {"circle"};
  bool use_ap = false;  // adds r_ap of eq. (12) (goal-region amplification)
  double lr_scale = 1.0;            // both learning rates × this in this stage
  std::optional<bool> anneal_lr;    // overrides training.anneal_lr in this stage
  int envs = 0;                     // > 0: overrides training.envs in this stage
  int update_epochs = 0;            // > 0: overrides training.update_epochs in this stage
  double collision_penalty = -1.0;  // > 0: overrides training.collision_penalty in this stage
  double collision_margin = -1.0;   // >= 0: overrides training.collision_margin in this stage
  double obstacle_margin = -1.0;    // >= 0: the margin against obstacles in this stage (else collision_margin)
  // true: the stage starts with a fresh optimiser (Adam's moments and step counts cleared), so it depends
  // only on the parameters and the trainer's RNG at its start: `--resume` into it needs no `.pt.opt`, and
  // a shipped final checkpoint (weights + sidecar) can be continued exactly as one run of the longer file.
  bool reset_optimizer = false;
  // Set: the actor's state-independent log-std (both components) is put to this value at the stage's
  // start, so that a policy whose noise has collapsed explores again (it is learned from there on).
  std::optional<double> log_std;
  // The stage's training worlds only (its evaluation, and every table, keep the config's own table_i and
  // world): eq. (10)/(12)'s weights by their Table I names (`reward: {b: 0.5}`, kStageRewardKeys)
  // and the dynamic obstacles' speed range and mean time between turns.
  std::map<std::string, double> reward;
  std::optional<double> obstacle_speed_min, obstacle_speed_max, obstacle_turn_mean;
  std::optional<double> sensing_noise;  // world.sensing_noise in the stage's training worlds [m]
  // Where the stage's episodes run: "2d" (VecEnv: the ranges above) or "mujoco" (MujocoVecEnv: the
  // Ackermann cars, LiDAR perception and 10 Hz control of MuJoCo scenes through the plugin; the ranges
  // above are unused, world e runs scenes[e % scenes.size()] with a new seed per episode).
  std::string backend = "2d";
  bool mujoco() const { return backend == "mujoco"; }
  std::vector<std::string> scenes;  // mujoco: MJCF files (relative: core/data_path.h ResolveDataPath)
  std::string scene_options;        // mujoco: host options "key=value;..." for every scene (swarmnav keys)
  // mujoco, domain randomisation per episode: every geom's sliding friction and every car body's mass
  // scaled by a factor drawn uniformly from these ranges ([1, 1]: none).
  double friction_min = 1.0, friction_max = 1.0;
  double mass_min = 1.0, mass_max = 1.0;
  // The periodic evaluation of this stage (and the choice of the best checkpoint); a mujoco stage is
  // evaluated on its own scenes (training.eval_trials episodes, fixed seeds, the actor's mean action).
  std::string eval_layout = "circle";
  double eval_map = 10.0;
  int eval_robots = 4, eval_obstacles = 0, eval_static_obstacles = 0;
};

// The Table I constants a stage's `reward:` may override, by name: the weights of eq. (10) and eq. (12) and
// the goal reward g of eq. (13).
// Declared once: the parser reads these keys and stage_world writes these fields.
struct StageRewardKey {
  const char* name;
  double TableI::*field;
};
// g is eq. (13)'s goal reward here (a stage's collision_penalty, when set, replaces eq. (14)'s).
inline constexpr std::array<StageRewardKey, 8> kStageRewardKeys = {{{"a_1", &TableI::a_1}, {"b", &TableI::b},
                                                                     {"a_2", &TableI::a_2}, {"c_1", &TableI::c_1},
                                                                     {"c_2", &TableI::c_2}, {"f", &TableI::f},
                                                                     {"h", &TableI::h}, {"g", &TableI::g}}};

struct PolicyConfig {
  Config base;  // table_i + world, from core's LoadConfig
  ObservationParams observation;  // `observation:` section: which neighbours o_sur holds (core/observation.h)
  NetworkParams network;
  TrainingParams training;
  std::vector<StageParams> stages;
  double lr_actor() const { return training.lr_actor > 0 ? training.lr_actor : base.table.l_a; }
  double lr_critic() const { return training.lr_critic > 0 ? training.lr_critic : base.table.l_v; }
  // A stage's worlds and collision penalty: its own override, else the training section's (a penalty
  // <= 0 there means Table I's g).
  int stage_envs(const StageParams& s) const { return s.envs > 0 ? s.envs : training.envs; }
  int stage_update_epochs(const StageParams& s) const {
    return s.update_epochs > 0 ? s.update_epochs : training.update_epochs;
  }
  double stage_collision_penalty(const StageParams& s) const {
    return s.collision_penalty > 0 ? s.collision_penalty : training.collision_penalty;
  }
  double stage_collision_margin(const StageParams& s) const {
    return s.collision_margin >= 0 ? s.collision_margin : training.collision_margin;
  }
  // The config a stage's training worlds run: `base` with the stage's reward and obstacle overrides.
  Config stage_world(const StageParams& s) const;
};

// Reads `path` (core sections through LoadConfig, then network/training/stages). Unknown keys, wrong
// types and bad values raise InputError naming the file and the field. Without a `stages:` section the
// two stages of Sec. IV-F are built from Table I (e_1, n_1; e_2, n_2, n_3).
PolicyConfig LoadPolicyConfig(const std::string& path);

// The reference of every config key (Markdown: table_i and world, then observation, network, training
// and stages, each key with its default, allowed values and meaning, and the rules between keys), from
// the tables LoadPolicyConfig reads and checks with (`swarmnav config-keys`).
std::string PolicyConfigKeysMarkdown();

// The default two-stage curriculum of Sec. IV-F from Table I.
std::vector<StageParams> DefaultStages(const TableI& t);

}  // namespace swarmnav
