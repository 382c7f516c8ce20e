#include "core/strict_yaml.h"
#include "policy/policy_config.h"

#include "core/config_table.h"
#include "core/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace swarmnav {
namespace {

using config_table::Field;
using config_table::Key;
using config_table::Span;
using yaml_fields::As;
using yaml_fields::Fail;
using yaml_fields::ReadMap;

// ---- the keys of the policy sections, each declared once (core/config_table.h) ----

// `observation:` as written; ReadPolicyConfig turns the names into ObservationParams.
struct ObservationKeys {
  std::string selection = NeighborSelectionName(ObservationParams{}.selection);
  std::string features = ObservationFeaturesName(ObservationParams{}.features);
  std::optional<double> risk_horizon;
};

const std::vector<Field<ObservationKeys>>& ObservationFields() {
  using O = ObservationKeys;
  static const std::vector<Field<O>> fields = {
      Key("selection", &O::selection, "which m neighbours o_sur holds: the nearest (eq. 4) or those of highest risk")
          .OneOf({NeighborSelectionName(NeighborSelection::kNearest), NeighborSelectionName(NeighborSelection::kHighestRisk)}),
      Key("features", &O::features, "how o_sur's features are computed: eq. (4)-(5), or as RL-RVO's authors' code does")
          .OneOf({ObservationFeaturesName(ObservationFeatures::kSwarmNav),
                  ObservationFeaturesName(ObservationFeatures::kRlRvoCode)}),
      Key("risk_horizon", &O::risk_horizon, "a neighbour whose time to collision is at least this has risk 0 [s]")
          .In("> 0")
          .What("must be a finite number > 0 [s] (leave it out for none)")
          .Default("none"),
  };
  return fields;
}

// The choices first (kNetworkChoices), then the sizes.
const std::vector<Field<NetworkParams>>& NetworkFields() {
  using N = NetworkParams;
  static const std::vector<Field<N>> fields = [] {
    std::vector<Field<N>> f;
    for (const NetworkChoice& c : kNetworkChoices)
      f.push_back(Key(c.key, c.field, c.doc).OneOf(std::vector<std::string>(c.values.begin(), c.values.end())));
    f.push_back(Key("log_std_init", &N::log_std_init, "initial state-independent log-std of the Gaussian action")
                    .In("[-10, 10]")
                    .What("must be a finite number in [-10, 10]"));
    f.push_back(Key("gru_hidden", &N::gru_hidden, "hidden size of each GRU direction").In("[1, 1024]"));
    f.push_back(Key("actor_hidden", &N::actor_hidden, "width of both hidden actor layers").In("[1, 4096]"));
    f.push_back(Key("critic_hidden", &N::critic_hidden, "width of both hidden critic layers (ReLU)").In("[1, 4096]"));
    return f;
  }();
  return fields;
}

std::string MinibatchesFit(const TrainingParams& t) {
  if (t.minibatches >= 1 && t.minibatches <= t.envs * t.rollout_steps) return "";
  return "must be in [1, envs × rollout_steps = " + std::to_string(t.envs * t.rollout_steps) + "]";
}

const std::vector<Field<TrainingParams>>& TrainingFields() {
  using T = TrainingParams;
  static const std::vector<Field<T>> fields = {
      Key("method", &T::method, "the name the trained planner reports (rl-rvo-ours: our retrained RL-RVO)")
          .OneOf({"swarmnav", "rl-rvo", "rl-rvo-ours"}),
      Key("envs", &T::envs, "parallel worlds").In("[1, 256]"),
      Key("rollout_steps", &T::rollout_steps, "steps per world per epoch").In("[1, 100000]"),
      Key("gamma", &T::gamma, "discount factor").In("(0, 1]"),
      Key("gae_lambda", &T::gae_lambda, "GAE's lambda").In("[0, 1]"),
      Key("update_epochs", &T::update_epochs, "passes over each batch").In("[1, 1000]"),
      Key("minibatches", &T::minibatches, "minibatches per pass")
          .In("[1, envs × rollout_steps]")
          .Checked(MinibatchesFit),
      Key("clip_coef", &T::clip_coef, "PPO's ratio clip").In("(0, 10]"),
      Key("vf_coef", &T::vf_coef, "weight of the value loss").In("[0, 1000]"),
      Key("ent_coef", &T::ent_coef, "weight of the entropy bonus").In("[0, 1000]"),
      Key("max_grad_norm", &T::max_grad_norm, "gradient norm clip (actor and critic each)").In("(0, 1e6]"),
      Key("target_kl", &T::target_kl, "the update epochs stop once approx-KL exceeds this")
          .In("<= 1000")
          .Note("<= 0: no early stop"),
      Key("lr_actor", &T::lr_actor, "learning rate of encoder and actor")
          .In("(0, 1]")
          .Note("leave it out for Table I's l_a")
          .WhenGiven()
          .Default("Table I's l_a"),
      Key("lr_critic", &T::lr_critic, "learning rate of the critic")
          .In("(0, 1]")
          .Note("leave it out for Table I's l_v")
          .WhenGiven()
          .Default("Table I's l_v"),
      Key("action_clip", &T::action_clip, "each component of a = Δv is clipped to ±this [m/s]").In("(0, 100]"),
      Key("norm_adv", &T::norm_adv, "advantages normalised per minibatch"),
      Key("anneal_lr", &T::anneal_lr, "learning rates decay linearly to 0 over each stage"),
      Key("reward_scale", &T::reward_scale, "rewards are multiplied by this before GAE").In("(0, 1000]"),
      Key("collision_penalty", &T::collision_penalty, "|r_c| of eq. (14) in training")
          .In("(0, 1e6]")
          .Note("leave it out for Table I's g")
          .WhenGiven()
          .Default("Table I's g"),
      Key("collision_margin", &T::collision_margin, "surface gap below which a training robot counts as collided")
          .In("[0, 1]")
          .Unit("m"),
      Key("reward", &T::reward, "the training reward: eq. (15), or RL-RVO's authors' r_rvo (core/reward.h)")
          .OneOf({"swarmnav", "rl-rvo"}),
      Key("on_collision", &T::on_collision, "a collided robot's episode ends, or it restarts from its start")
          .OneOf({"end", "restart"}),
      Key("max_episode_steps", &T::max_episode_steps, "a robot's episode is cut after this many steps")
          .In("[0, 1000000]")
          .Note("0: no limit"),
      Key("on_arrival", &T::on_arrival, "an arrived robot's episode ends, or it stays at its goal, acting")
          .OneOf({"end", "stay"}),
      Key("eval_every", &T::eval_every, "epochs between evaluations (0: at each stage's end only)").In("[0, 1000000]"),
      Key("eval_trials", &T::eval_trials, "trials of each evaluation").In("[1, 100000]"),
      Key("checkpoint_every", &T::checkpoint_every, "epochs between periodic checkpoints (last.pt)").In("[1, 1000000]"),
  };
  return fields;
}

// Rules between keys of the training section, checked after its keys.
struct TrainingRule {
  const char* key;
  bool (*ok)(const TrainingParams&);
  const char* what;
};
const TrainingRule kTrainingRules[] = {
    {"max_episode_steps", [](const TrainingParams& t) { return t.max_episode_steps == 0 || t.restart_on_collision(); },
     "needs training.on_collision: restart (a cut robot is put back on its start)"},
    {"collision_penalty", [](const TrainingParams& t) { return !t.rl_rvo_reward() || t.collision_penalty < 0; },
     "RL-RVO's reward (training.reward: rl-rvo) has no collision term"},
};

const std::array<std::string, 3> kLayouts = {"circle", "random", "corridor"};

// The name becomes file names in --out (<name>.pt, best-<name>.pt): letters, digits, '_', '-', '.'.
std::string NameFits(const StageParams& s) {
  if (!s.name.empty() && s.name.size() <= 64 && s.name.front() != '.' &&
      s.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") == std::string::npos)
    return "";
  return "must be 1-64 letters, digits, '_', '-' or '.', not starting with '.' (got '" + s.name + "')";
}

std::string LayoutsKnown(const StageParams& s) {
  for (const std::string& l : s.layouts)
    if (std::find(kLayouts.begin(), kLayouts.end(), l) == kLayouts.end()) return "unknown layout '" + l + "'";
  return "";
}

// reward: {b: 0.5, ...}: Table I's reward constants in the stage's training worlds (kStageRewardKeys).
void ReadStageReward(const YAML::Node& v, const std::string& file, const std::string& f, StageParams& s) {
  yaml_fields::Fields weights;
  for (const StageRewardKey& k : kStageRewardKeys)
    weights[k.name] = [&, key = std::string(k.name)](const YAML::Node& w, const std::string& wf) {
      const double x = As<double>(w, file, wf);
      // f divides in eq. (10) (1/(ξ + f)); the others are weights.
      if (key == "f" && !(x > 0 && x <= 100)) Fail(file, wf, "must be in (0, 100]");
      if (key != "f" && !(std::abs(x) <= 1e6)) Fail(file, wf, "must be a finite number with |value| <= 1e6");
      s.reward[key] = x;
    };
  if (!v.IsMap()) Fail(file, f, "expected a mapping of Table I reward constants (a_1, b, a_2, c_1, c_2, f, h, g)");
  ReadMap(v, file, f, weights);
}

// obstacle_speed: v or [min, max], the dynamic obstacles' speed range in the stage's training worlds.
void ReadObstacleSpeed(const YAML::Node& v, const std::string& file, const std::string& f, StageParams& s) {
  double lo = 0, hi = 0;
  config_table::ReadRange(v, file, f, lo, hi);
  if (!(lo >= 0 && hi > 0 && hi <= 100)) Fail(file, f, "must be in [0, 100] m/s with a maximum > 0");
  s.obstacle_speed_min = lo;
  s.obstacle_speed_max = hi;
}

// In the order they are checked.
const std::vector<Field<StageParams>>& StageFields() {
  using S = StageParams;
  static const std::vector<Field<S>> fields = {
      Key("epochs", &S::epochs, "the stage's epochs").In("[1, 1000000]").Default("required"),
      Key("name", &S::name, "names its checkpoints: <name>.pt, best-<name>.pt")
          .Checked(NameFits)
          .What("must be 1-64 letters, digits, '_', '-' or '.', not starting with '.'")
          .Default("stage<k>"),
      Key("lr_scale", &S::lr_scale, "both learning rates × this in this stage").In("(0, 100]"),
      Key("envs", &S::envs, "overrides training.envs").In("[1, 256]").Unset(0).Note("or absent").Default("training.envs"),
      Key("update_epochs", &S::update_epochs, "overrides training.update_epochs")
          .In("[1, 1000]")
          .Unset(0)
          .Note("or absent")
          .Default("training.update_epochs"),
      Key("collision_penalty", &S::collision_penalty, "overrides training.collision_penalty")
          .In("(0, 1e6]")
          .Unset(-1)
          .Default("training's"),
      Key("collision_margin", &S::collision_margin, "overrides training.collision_margin")
          .In("[0, 1]")
          .Unit("m")
          .Unset(-1)
          .Default("training's"),
      Key("obstacle_margin", &S::obstacle_margin, "the margin against obstacles (else collision_margin)")
          .In("[0, 1]")
          .Unit("m")
          .Unset(-1)
          .Default("collision_margin"),
      Key("robots", Span<S, int>{&S::robots_min, &S::robots_max}, "robots per world: n or [min, max]").In("[1, 1000]"),
      Key("obstacles", Span<S, int>{&S::obstacles_min, &S::obstacles_max}, "dynamic obstacles per world").In("[0, 1000]"),
      Key("static_obstacles", Span<S, int>{&S::statics_min, &S::statics_max}, "static discs (radius 0.2-0.4 m)")
          .In("[0, 1000]"),
      Key("eval_static_obstacles", &S::eval_static_obstacles, "static obstacles of the evaluation").In("[0, 1000]"),
      Key("map_size", Span<S, double>{&S::map_min, &S::map_max}, "arena side").In("(0, 1000]").Unit("m"),
      Key("layouts", &S::layouts, "each episode's layout, drawn from this list")
          .Checked(LayoutsKnown)
          .What("each one of " + kLayouts[0] + ", " + kLayouts[1] + " or " + kLayouts[2]),
      Key("eval_layout", &S::eval_layout, "layout of the evaluation").OneOf({kLayouts.begin(), kLayouts.end()}).What("unknown layout"),
      Key("eval_map", &S::eval_map, "arena side of the evaluation").In("(0, 1000]").Unit("m"),
      Key("eval_robots", &S::eval_robots, "robots of the evaluation")
          .In("[1, 1000]")
          .IfAbsent([](S& s) { s.eval_robots = s.robots_max; })
          .Default("robots' max"),
      Key("eval_obstacles", &S::eval_obstacles, "dynamic obstacles of the evaluation")
          .In("[0, 1000]")
          .IfAbsent([](S& s) { s.eval_obstacles = s.obstacles_max; })
          .Default("obstacles' max"),
      Key("backend", &S::backend, "2-D worlds, or MuJoCo scenes through the plugin").OneOf({"2d", "mujoco"}),
      Key("scenes", &S::scenes, "mujoco: MJCF files, world e runs scenes[e % count]").ListOf("MJCF files"),
      Key("scene_options", &S::scene_options, "mujoco: host options \"key=value;...\" for every scene"),
      Key("friction", Span<S, double>{&S::friction_min, &S::friction_max}, "mujoco: sliding friction scaled by a factor drawn from this")
          .In("[0.1, 10]")
          .Note("a scale factor"),
      Key("mass", Span<S, double>{&S::mass_min, &S::mass_max}, "mujoco: car masses scaled by a factor drawn from this")
          .In("[0.1, 10]")
          .Note("a scale factor"),
      Key("use_ap", &S::use_ap, "adds r_ap of eq. (12) (goal-region amplification)"),
      Key("anneal_lr", &S::anneal_lr, "overrides training.anneal_lr").Default("training.anneal_lr"),
      Key("reset_optimizer", &S::reset_optimizer, "the stage starts with a fresh optimiser"),
      Key("log_std", &S::log_std, "the actor's log-std is put to this at the stage's start")
          .In("[-10, 2]")
          .Note("a log-std")
          .WhenGiven()
          .Default("unchanged"),
      Key<S>("reward", &ReadStageReward, "Table I reward constants in the training worlds: {b: 0.5, ...}"),
      Key<S>("obstacle_speed", &ReadObstacleSpeed, "dynamic obstacles' speed range in the training worlds [m/s]")
          .Default("world's"),
      Key("obstacle_turn_mean", &S::obstacle_turn_mean, "their mean time between turns in the training worlds")
          .In("(0, 1e4]")
          .Unit("s")
          .WhenGiven()
          .Default("world's"),
      Key("sensing_noise", &S::sensing_noise, "world.sensing_noise in the training worlds")
          .In("[0, 1]")
          .Unit("m")
          .WhenGiven()
          .Default("world's"),
  };
  return fields;
}

// Rules between a stage's keys (and the training section's), checked after its keys.
struct StageRule {
  const char* key;
  bool (*ok)(const StageParams&, const TrainingParams&);
  const char* what;
};
const StageRule kStageRules[] = {
    // The rollout buffers hold envs × robots_max slots × rollout_steps steps of observations.
    {"robots",
     [](const StageParams& s, const TrainingParams& t) {
       return static_cast<long long>(s.envs > 0 ? s.envs : t.envs) * s.robots_max * t.rollout_steps <= 20000000LL;
     },
     "envs × robots × training.rollout_steps must be <= 2e7 robot-steps per epoch (the rollout buffers)"},
    {"scenes", [](const StageParams& s, const TrainingParams&) { return !s.mujoco() || !s.scenes.empty(); },
     "a mujoco stage needs a list of MJCF scenes"},
    {"scenes",
     [](const StageParams& s, const TrainingParams&) { return s.mujoco() || (s.scenes.empty() && s.scene_options.empty()); },
     "scenes and scene_options belong to a stage with backend: mujoco"},
    {"friction",
     [](const StageParams& s, const TrainingParams&) { return s.mujoco() || (s.friction_min == 1 && s.friction_max == 1); },
     "domain randomisation belongs to a stage with backend: mujoco"},
    {"mass", [](const StageParams& s, const TrainingParams&) { return s.mujoco() || (s.mass_min == 1 && s.mass_max == 1); },
     "domain randomisation belongs to a stage with backend: mujoco"},
    {"reward", [](const StageParams& s, const TrainingParams&) { return !s.mujoco() || s.reward.empty(); },
     "reward and obstacle overrides belong to a 2-D stage (a mujoco stage runs its scenes)"},
    {"obstacle_speed",
     [](const StageParams& s, const TrainingParams&) { return !s.mujoco() || (!s.obstacle_speed_min && !s.obstacle_turn_mean); },
     "reward and obstacle overrides belong to a 2-D stage (a mujoco stage runs its scenes)"},
    {"use_ap",
     [](const StageParams& s, const TrainingParams& t) { return !s.use_ap || (t.method != "rl-rvo" && t.method != "rl-rvo-ours"); },
     "RL-RVO has no goal-region amplification"},
    {"use_ap", [](const StageParams& s, const TrainingParams& t) { return !s.use_ap || !t.rl_rvo_reward(); },
     "RL-RVO's reward (training.reward: rl-rvo) has no r_ap"},
    {"collision_penalty",
     [](const StageParams& s, const TrainingParams& t) { return !t.rl_rvo_reward() || s.collision_penalty < 0; },
     "RL-RVO's reward (training.reward: rl-rvo) has no collision term"},
};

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

std::string PolicyConfigKeysMarkdown() {
  std::string md = ConfigKeysMarkdown();
  md += "\n### `observation`\n\n" + config_table::Markdown(ObservationFields(), ObservationKeys{});
  md += "\n### `network`\n\n" + config_table::Markdown(NetworkFields(), NetworkParams{});
  md += "\n### `training`\n\n" + config_table::Markdown(TrainingFields(), TrainingParams{});
  md += "\nBetween keys:\n\n";
  for (const TrainingRule& r : kTrainingRules) md += std::string("- `training.") + r.key + "`: " + r.what + "\n";
  md += "\n### `stages` (a list; each stage a mapping)\n\n" + config_table::Markdown(StageFields(), StageParams{});
  md += "\nA stage's `reward` keys: ";
  for (const StageRewardKey& k : kStageRewardKeys) md += std::string(k.name == kStageRewardKeys[0].name ? "`" : ", `") + k.name + "`";
  md += ". Between keys:\n\n";
  for (const StageRule& r : kStageRules) md += std::string("- `") + r.key + "`: " + r.what + "\n";
  return md;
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

  ObservationKeys o;
  config_table::Read(root["observation"], file, "observation", ObservationFields(), o);
  config_table::Validate(o, file, "observation", ObservationFields());
  pc.observation.selection = o.selection == NeighborSelectionName(NeighborSelection::kHighestRisk)
                                 ? NeighborSelection::kHighestRisk
                                 : NeighborSelection::kNearest;
  ParseObservationFeatures(o.features, &pc.observation.features);
  if (o.risk_horizon) pc.observation.risk_horizon = *o.risk_horizon;

  config_table::Read(root["network"], file, "network", NetworkFields(), pc.network);
  config_table::Validate(pc.network, file, "network", NetworkFields());

  TrainingParams& t = pc.training;
  config_table::Read(root["training"], file, "training", TrainingFields(), t);
  config_table::Validate(t, file, "training", TrainingFields());
  for (const TrainingRule& r : kTrainingRules)
    if (!r.ok(t)) Fail(file, std::string("training.") + r.key, r.what);

  const YAML::Node stages = root["stages"];
  if (!stages) {
    pc.stages = DefaultStages(pc.base.table);
    return pc;
  }
  if (!stages.IsSequence() || stages.size() == 0) Fail(file, "stages", "expected a non-empty list of stages");
  for (size_t k = 0; k < stages.size(); ++k) {
    StageParams s;
    s.name = "stage" + std::to_string(k + 1);
    const std::string sec = "stages[" + std::to_string(k) + "]";
    config_table::Read(stages[k], file, sec, StageFields(), s);
    config_table::Validate(s, file, sec, StageFields());
    for (const StageRule& r : kStageRules)
      if (!r.ok(s, t)) Fail(file, sec + "." + r.key, r.what);
    pc.stages.push_back(s);
  }
  return pc;
}
}  // namespace

}  // namespace swarmnav
