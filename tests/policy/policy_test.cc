// The policy layer: config parsing, the fast forward pass against torch, checkpoints, the planner, and a
// tiny end-to-end training run (loss moves, determinism).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <nlohmann/json.hpp>

#include "eval/evaluation.h"
#include "core/file_hash.h"
#include "policy/checkpoint.h"
#include "policy/import_rl_rvo.h"
#include "policy/network.h"
#include "policy/policy_config.h"
#include "policy/policy_planner.h"
#include "policy/trainer.h"
#include "policy/vec_env.h"

namespace swarmnav {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("swarmnav_policy_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = (fs::path(dir) / name).string();
  std::ofstream(path) << text;
  return path;
}

// Each (config text, field) is refused by LoadPolicyConfig with an InputError naming the field and the file.
void ExpectEachRefused(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& bad) {
  int k = 0;
  for (const auto& [text, field] : bad) {
    const std::string f = WriteFile(dir, "bad" + std::to_string(k++) + ".yaml", text);
    try {
      LoadPolicyConfig(f);
      FAIL() << "expected InputError for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
}

// 2 worlds × 2 robots on a 4 m circle, 16 steps per epoch, 3 epochs: a few seconds on one thread.
const char* kTinyConfig = R"(
training:
  envs: 2
  rollout_steps: 16
  update_epochs: 2
  minibatches: 2
  lr_actor: 1.0e-3
  lr_critic: 1.0e-3
  reward_scale: 0.1
  eval_every: 0
  eval_trials: 2
  checkpoint_every: 1
network:
  gru_hidden: 8
  actor_hidden: 16
  critic_hidden: 16
stages:
  - name: tiny
    epochs: 3
    robots: 2
    map_size: 4
    eval_map: 4
)";

TEST(PolicyConfig, ShippedConfigHasTheTwoStagesOfSecIVF) {
  const PolicyConfig pc = LoadPolicyConfig(std::string(SWARMNAV_SOURCE_DIR) + "/models/configs/swarmnav.yaml");
  ASSERT_GE(pc.stages.size(), 2u);  // the paper's two stages (+ our obstacle fine-tuning stage)
  // Stage 1: from n_1 = 4 robots, no obstacles, no r_ap; stage 2: up to n_2 = 10 robots and n_3 = 5
  // obstacles, with r_ap, evaluated on exactly 10 robots / 5 obstacles.
  EXPECT_EQ(pc.stages[0].robots_min, pc.base.table.n_1);
  EXPECT_EQ(pc.stages[0].obstacles_max, 0);
  EXPECT_FALSE(pc.stages[0].use_ap);
  EXPECT_EQ(pc.stages[1].robots_max, pc.base.table.n_2);
  EXPECT_EQ(pc.stages[1].obstacles_max, pc.base.table.n_3);
  EXPECT_TRUE(pc.stages[1].use_ap);
  EXPECT_EQ(pc.stages[1].eval_robots, pc.base.table.n_2);
  EXPECT_EQ(pc.stages[1].eval_obstacles, pc.base.table.n_3);
  for (size_t k = 2; k < pc.stages.size(); ++k) EXPECT_TRUE(pc.stages[k].use_ap);
  EXPECT_EQ(pc.training.method, "swarmnav");
  // The density curriculum (stages 7-17): up to 40, then 60 robots with up to 10 obstacles in 10-20 m
  // maps, then nine rounds of 15-30 robots among 3-10 obstacles in 8-12 m maps (200, then 300 epochs
  // each; the last two 150 epochs of 16 worlds, the same robot-steps), the last six with eq. (10)'s b
  // halved in training; a 5 cm training collision margin, 4 update epochs; the first six stages train at
  // contact.
  ASSERT_EQ(pc.stages.size(), 17u);
  for (size_t k = 8; k < 17; ++k) {
    EXPECT_EQ(pc.stages[k].robots_min, 15);
    EXPECT_EQ(pc.stages[k].robots_max, 30);
    EXPECT_EQ(pc.stages[k].obstacles_min, 3);
    EXPECT_EQ(pc.stages[k].map_max, 12.0);
    EXPECT_EQ(pc.stage_collision_margin(pc.stages[k]), 0.05);
    EXPECT_EQ(pc.stages[k].obstacle_margin, -1.0);  // obstacles at the same 5 cm (run j5 tried 15 cm)
  }
  for (size_t k = 9; k < 15; ++k) {
    EXPECT_EQ(pc.stages[k].epochs, 300);
    EXPECT_EQ(pc.stage_envs(pc.stages[k]), 8);
  }
  // Stages 16-17: half the epochs with twice the worlds, 150 x 16 = 300 x 8 world-rollouts.
  for (size_t k = 15; k < 17; ++k) {
    EXPECT_EQ(pc.stages[k].epochs, 150);
    EXPECT_EQ(pc.stage_envs(pc.stages[k]), 16);
  }
  // Only stage 17 starts with a fresh optimiser and puts the actor's log-std back (to -1.5: std 0.22 m/s).
  for (size_t k = 0; k < 16; ++k) {
    EXPECT_FALSE(pc.stages[k].reset_optimizer);
    EXPECT_FALSE(pc.stages[k].log_std.has_value());
  }
  EXPECT_TRUE(pc.stages[16].reset_optimizer);
  ASSERT_TRUE(pc.stages[16].log_std.has_value());
  EXPECT_EQ(*pc.stages[16].log_std, -1.5);
  // Only stages 12-17 change the training reward, and only b; every table evaluates with Table I's.
  for (size_t k = 0; k < 11; ++k) EXPECT_TRUE(pc.stages[k].reward.empty());
  for (size_t k = 11; k < 17; ++k) {
    ASSERT_EQ(pc.stages[k].reward.size(), 1u);
    EXPECT_EQ(pc.stages[k].reward.at("b"), 0.5);
    EXPECT_EQ(pc.stage_world(pc.stages[k]).table.b, 0.5);
  }
  EXPECT_EQ(pc.base.table.b, 1.0);
  for (size_t k = 0; k < 6; ++k) EXPECT_EQ(pc.stage_collision_margin(pc.stages[k]), 0.0);
  const StageParams& s7 = pc.stages[6];
  const StageParams& s8 = pc.stages[7];
  EXPECT_EQ(s7.robots_max, 40);
  EXPECT_EQ(s8.robots_min, 20);
  EXPECT_EQ(s8.robots_max, 60);
  EXPECT_EQ(s8.obstacles_max, 10);
  EXPECT_EQ(s7.map_max, 20.0);
  EXPECT_EQ(pc.stage_collision_margin(s7), 0.05);
  EXPECT_EQ(pc.stage_collision_margin(s8), 0.05);
  EXPECT_EQ(pc.stage_update_epochs(s7), 4);
  EXPECT_EQ(pc.stage_update_epochs(pc.stages[5]), 10);
  EXPECT_EQ(s8.eval_robots, 20);
  EXPECT_EQ(s8.eval_obstacles, 5);
}

// The shipped RL-RVO config trains as its authors' code: their reward, restarts, step limit, observation,
// tanh mean, μ = 0.5, λ = 0.97, and their fixed 4-robot then 10-robot circle of radius 4 m.
// The config that describes RL-RVO's authors' published policy (import-rl-rvo checks their file against it).
TEST(PolicyConfig, RlRvoAuthorsConfigIsTheirNetworkAndObservation) {
  const PolicyConfig pc = LoadPolicyConfig(std::string(SWARMNAV_SOURCE_DIR) + "/models/configs/rl_rvo_authors.yaml");
  EXPECT_EQ(pc.network.gru_hidden, 256);
  EXPECT_EQ(pc.network.actor_hidden, 256);
  EXPECT_EQ(pc.network.critic_hidden, 256);
  EXPECT_TRUE(pc.network.relu_actor());
  EXPECT_TRUE(pc.network.sum_merge());
  EXPECT_TRUE(pc.network.packed());
  EXPECT_TRUE(pc.network.tanh_mean());
  EXPECT_EQ(pc.network.feature_width(kSelfDim), 262);  // their LayerNorm(state_dim + hidden_dim)
  EXPECT_EQ(pc.observation.features, ObservationFeatures::kRlRvoCode);
  EXPECT_EQ(pc.observation.selection, NeighborSelection::kHighestRisk);
  EXPECT_EQ(pc.base.table.mu, 1.0);   // their test scripts' acceler_vel
  EXPECT_EQ(pc.base.table.R_c, 0.3);  // their training radius_collision
}

TEST(PolicyConfig, RlRvoConfigIsTheAuthorsRecipe) {
  const PolicyConfig pc = LoadPolicyConfig(std::string(SWARMNAV_SOURCE_DIR) + "/models/configs/rl_rvo.yaml");
  EXPECT_EQ(pc.training.method, "rl-rvo-ours");  // our retrained one; "rl-rvo" is the authors' policy
  EXPECT_TRUE(pc.training.rl_rvo_reward());
  EXPECT_TRUE(pc.training.restart_on_collision());
  EXPECT_EQ(pc.training.max_episode_steps, 150);
  EXPECT_TRUE(pc.training.stay_on_arrival());
  EXPECT_EQ(pc.training.collision_margin, 0.1);  // collision at centre distance 0.5 m
  EXPECT_EQ(pc.training.gae_lambda, 0.97);
  EXPECT_EQ(pc.base.table.mu, 0.5);
  EXPECT_EQ(pc.observation.selection, NeighborSelection::kHighestRisk);
  EXPECT_EQ(pc.observation.risk_horizon, 5.0);
  EXPECT_TRUE(pc.network.tanh_mean());
  ASSERT_EQ(pc.stages.size(), 3u);  // stage 3: more of stage 2, for compute at least SwarmNav's
  EXPECT_EQ(pc.stages[0].robots_max, 4);
  EXPECT_EQ(pc.stages[1].robots_max, 10);
  EXPECT_EQ(pc.stages[2].robots_max, 10);
  EXPECT_TRUE(pc.stages[2].reset_optimizer);
  for (const StageParams& s : pc.stages) {
    EXPECT_FALSE(s.use_ap);
    EXPECT_EQ(s.obstacles_max, 0);
    EXPECT_EQ(s.layouts, std::vector<std::string>{"circle"});
    EXPECT_EQ(s.map_min, 8.0);  // circle radius L/2 = 4 m
    EXPECT_EQ(s.map_max, 8.0);
  }
}

TEST(PolicyConfig, CarCorridorConfigTrainsAndEvaluatesOnTheCorridor) {
  const PolicyConfig pc =
      LoadPolicyConfig(std::string(SWARMNAV_SOURCE_DIR) + "/models/configs/swarmnav_car_corridor.yaml");
  ASSERT_EQ(pc.stages.size(), 1u);
  EXPECT_EQ(pc.stages[0].layouts, (std::vector<std::string>{"corridor", "corridor", "circle", "random"}));
  EXPECT_EQ(pc.stages[0].eval_layout, "corridor");
  EXPECT_EQ(pc.base.world.robot_radius, 0.15);
  EXPECT_TRUE(pc.base.world.ackermann());
}

TEST(PolicyConfig, UnknownKeyNamesFileAndField) {
  const std::string dir = TempDir("cfg");
  const std::string path = WriteFile(dir, "bad.yaml", "training:\n  envs: 2\n  bogus: 1\n");
  try {
    LoadPolicyConfig(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("training.bogus"), std::string::npos) << e.what();
  }
  const std::string path2 = WriteFile(dir, "bad2.yaml", "stages:\n  - epochs: 3\n    robots: [5, 2]\n");
  EXPECT_THROW(LoadPolicyConfig(path2), InputError);  // min > max
  const std::string path3 = WriteFile(dir, "bad3.yaml", "network:\n  gru_hidden: many\n");
  EXPECT_THROW(LoadPolicyConfig(path3), InputError);
}

TEST(PolicyConfig, RlRvoOptionsParseAndBadValuesNameTheField) {
  const std::string dir = TempDir("cfg_rlrvo");
  const PolicyConfig pc = LoadPolicyConfig(WriteFile(dir, "ok.yaml",
      "observation:\n  selection: highest_risk\n  risk_horizon: 5\nnetwork:\n  mean_activation: tanh\n"
      "training:\n  reward: rl-rvo\n  on_collision: restart\n  max_episode_steps: 150\n  on_arrival: stay\n"));
  EXPECT_EQ(pc.observation.selection, NeighborSelection::kHighestRisk);
  EXPECT_EQ(pc.observation.risk_horizon, 5.0);
  EXPECT_TRUE(pc.network.tanh_mean());
  EXPECT_TRUE(pc.training.rl_rvo_reward());
  EXPECT_TRUE(pc.training.restart_on_collision());
  EXPECT_EQ(pc.training.max_episode_steps, 150);
  EXPECT_TRUE(pc.training.stay_on_arrival());
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"training:\n  on_arrival: leave\n", "training.on_arrival"},
      {"stages:\n  - epochs: 2\n    obstacle_margin: 2\n", "stages[0].obstacle_margin"},
      {"stages:\n  - epochs: 2\n    log_std: 3\n", "stages[0].log_std"},
      {"stages:\n  - epochs: 2\n    log_std: .nan\n", "stages[0].log_std"},
      {"stages:\n  - epochs: 2\n    reset_optimizer: sometimes\n", "stages[0].reset_optimizer"},
      {"observation:\n  selection: loudest\n", "observation.selection"},
      {"observation:\n  risk_horizon: -1\n", "observation.risk_horizon"},
      {"observation:\n  risk_horizon: .inf\n", "observation.risk_horizon"},
      {"observation:\n  radius: 3\n", "observation.radius"},
      {"network:\n  mean_activation: relu\n", "network.mean_activation"},
      {"network:\n  actor_activation: gelu\n", "network.actor_activation"},
      {"network:\n  gru_merge: mean\n", "network.gru_merge"},
      {"network:\n  sequence: masked\n", "network.sequence"},
      {"observation:\n  features: theirs\n", "observation.features"},
      {"network:\n  log_std_init: .nan\n", "network.log_std_init"},
      {"training:\n  reward: ours\n", "training.reward"},
      {"training:\n  on_collision: bounce\n", "training.on_collision"},
      {"training:\n  max_episode_steps: 150\n", "training.max_episode_steps"},  // needs restart
      {"training:\n  reward: rl-rvo\n  collision_penalty: 20\n", "training.collision_penalty"},
      {"training:\n  reward: rl-rvo\nstages:\n  - epochs: 2\n    use_ap: true\n", "stages[0].use_ap"},
      {"reward:\n  g: 3\n", "reward"},  // no such section (it was accepted and ignored)
      {"stages:\n  - epochs: 2\n    backend: gazebo\n", "stages[0].backend"},
      {"stages:\n  - epochs: 2\n    backend: mujoco\n", "stages[0].scenes"},
      {"stages:\n  - epochs: 2\n    scenes: [a.xml]\n", "stages[0].scenes"},  // scenes without backend: mujoco
      {"stages:\n  - epochs: 2\n    backend: mujoco\n    scenes: []\n", "stages[0].scenes"},
      {"stages:\n  - epochs: 2\n    backend: mujoco\n    scenes: [a.xml]\n    friction: [0, 2]\n", "stages[0].friction"},
      {"stages:\n  - epochs: 2\n    backend: mujoco\n    scenes: [a.xml]\n    mass: .nan\n", "stages[0].mass"},
      {"stages:\n  - epochs: 2\n    mass: [0.9, 1.1]\n", "stages[0].mass"},  // randomisation without MuJoCo
  };
  ExpectEachRefused(dir, bad);
}

// Every key of the tables given once, each with a value inside its range (so every declared range
// is read and checked), lands in its member; the reference shows each key with its default and range.
TEST(PolicyConfig, EveryDeclaredKeyReadsAndIsDocumented) {
  const std::string dir = TempDir("every_key");
  const PolicyConfig pc = LoadPolicyConfig(WriteFile(dir, "all.yaml",
      "observation:\n  selection: highest_risk\n  features: rl_rvo_code\n  risk_horizon: 5\n"
      "network:\n  gru_hidden: 4\n  actor_hidden: 5\n  critic_hidden: 6\n  log_std_init: -2\n"
      "  mean_activation: tanh\n  actor_activation: relu\n  gru_merge: sum\n  sequence: packed\n"
      "training:\n  method: rl-rvo-ours\n  envs: 3\n  rollout_steps: 7\n  gamma: 0.9\n  gae_lambda: 0.8\n"
      "  update_epochs: 2\n  minibatches: 21\n  clip_coef: 0.1\n  vf_coef: 2\n  ent_coef: 0.01\n  max_grad_norm: 1\n"
      "  target_kl: -1\n  lr_actor: 0.001\n  lr_critic: 0.002\n  action_clip: 1\n  norm_adv: false\n  anneal_lr: true\n"
      "  reward_scale: 0.5\n  collision_penalty: 20\n  collision_margin: 0.1\n  reward: swarmnav\n"
      "  on_collision: restart\n  max_episode_steps: 150\n  on_arrival: stay\n  eval_every: 3\n  eval_trials: 4\n"
      "  checkpoint_every: 5\n"
      "stages:\n  - epochs: 2\n    name: s.1\n    lr_scale: 0.5\n    envs: 2\n    update_epochs: 3\n"
      "    collision_penalty: 30\n    collision_margin: 0.2\n    obstacle_margin: 0.3\n    robots: [2, 3]\n"
      "    obstacles: [0, 1]\n    static_obstacles: 2\n    eval_static_obstacles: 1\n    map_size: [4, 5]\n"
      "    layouts: [random, corridor]\n    eval_layout: random\n    eval_map: 6\n    eval_robots: 5\n"
      "    eval_obstacles: 2\n    backend: 2d\n    use_ap: false\n    anneal_lr: false\n    reset_optimizer: true\n"
      "    log_std: -1.5\n    reward: {b: 0.5, f: 0.3}\n    obstacle_speed: [0.2, 0.4]\n    obstacle_turn_mean: 3\n"
      "    sensing_noise: 0.01\n"));
  EXPECT_EQ(pc.observation.selection, NeighborSelection::kHighestRisk);
  EXPECT_EQ(pc.observation.features, ObservationFeatures::kRlRvoCode);
  EXPECT_EQ(pc.observation.risk_horizon, 5.0);
  EXPECT_EQ(pc.network.critic_hidden, 6);
  EXPECT_EQ(pc.network.sequence, "packed");
  const TrainingParams& t = pc.training;
  EXPECT_EQ(t.method, "rl-rvo-ours");
  EXPECT_EQ(t.minibatches, 21);  // envs × rollout_steps = 21, the largest allowed
  EXPECT_EQ(t.target_kl, -1.0);
  EXPECT_EQ(t.lr_critic, 0.002);
  EXPECT_FALSE(t.norm_adv);
  EXPECT_EQ(t.max_episode_steps, 150);
  EXPECT_EQ(t.checkpoint_every, 5);
  ASSERT_EQ(pc.stages.size(), 1u);
  const StageParams& s = pc.stages[0];
  EXPECT_EQ(s.name, "s.1");
  EXPECT_EQ(s.obstacle_margin, 0.3);
  EXPECT_EQ(s.statics_min, 2);
  EXPECT_EQ(s.statics_max, 2);
  EXPECT_EQ(s.map_max, 5.0);
  EXPECT_EQ(s.layouts, (std::vector<std::string>{"random", "corridor"}));
  EXPECT_EQ(s.eval_robots, 5);
  EXPECT_EQ(s.anneal_lr, std::optional<bool>(false));
  EXPECT_EQ(s.log_std, std::optional<double>(-1.5));
  EXPECT_EQ(s.reward.at("f"), 0.3);
  EXPECT_EQ(s.obstacle_speed_max, std::optional<double>(0.4));
  EXPECT_EQ(s.sensing_noise, std::optional<double>(0.01));

  const std::string md = PolicyConfigKeysMarkdown();
  for (const char* row : {"| `envs` | `8` | must be in [1, 256] | parallel worlds |",
                          "| `envs` | `training.envs` | must be in [1, 256] (or absent) | overrides training.envs |",
                          "| `target_kl` | `0.03` | must be <= 1000 (<= 0: no early stop) |",
                          "| `lr_actor` | `Table I's l_a` | must be in (0, 1] (leave it out for Table I's l_a) |",
                          "| `method` | `swarmnav` | expected swarmnav, rl-rvo or rl-rvo-ours |",
                          "| `mean_activation` | `linear` | expected linear or tanh |",
                          "| `robots` | `4` | must be in [1, 1000] |",
                          "| `map_size` | `10` | must be in (0, 1000] m |",
                          "| `layouts` | `[circle]` | each one of circle, random or corridor |",
                          "| `eval_layout` | `circle` | expected circle, random or corridor |",
                          "| `R_c` | `0.3` | must be in (0, 10] | virtual radius [m] |",
                          "- `training.max_episode_steps`: needs training.on_collision: restart",
                          "- `scenes`: a mujoco stage needs a list of MJCF scenes"})
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
}

TEST(PolicyConfig, RangesParse) {
  const std::string dir = TempDir("range");
  const std::string path =
      WriteFile(dir, "r.yaml", "stages:\n  - epochs: 3\n    robots: [2, 6]\n    map_size: [5, 20]\n    layouts: [circle, random]\n");
  const PolicyConfig pc = LoadPolicyConfig(path);
  ASSERT_EQ(pc.stages.size(), 1u);
  EXPECT_EQ(pc.stages[0].robots_min, 2);
  EXPECT_EQ(pc.stages[0].robots_max, 6);
  EXPECT_EQ(pc.stages[0].map_min, 5.0);
  EXPECT_EQ(pc.stages[0].map_max, 20.0);
  EXPECT_EQ(pc.stages[0].layouts.size(), 2u);
  EXPECT_EQ(pc.stages[0].eval_robots, 6);  // defaults to the stage's largest count
  EXPECT_EQ(pc.stages[0].lr_scale, 1.0);
  EXPECT_FALSE(pc.stages[0].anneal_lr.has_value());
  EXPECT_EQ(pc.stages[0].statics_max, 0);
  EXPECT_EQ(pc.stages[0].envs, 0);                  // absent: training.envs
  EXPECT_EQ(pc.stages[0].collision_penalty, -1.0);  // absent: training.collision_penalty
}

TEST(PolicyConfig, StageOverridesParse) {
  const std::string dir = TempDir("over");
  const std::string path = WriteFile(dir, "o.yaml",
                                     "stages:\n  - epochs: 3\n    static_obstacles: [1, 4]\n    envs: 16\n"
                                     "    collision_penalty: 100\n    lr_scale: 0.3\n    anneal_lr: true\n"
                                     "    eval_static_obstacles: 2\n");
  const PolicyConfig pc = LoadPolicyConfig(path);
  ASSERT_EQ(pc.stages.size(), 1u);
  const StageParams& s = pc.stages[0];
  EXPECT_EQ(s.statics_min, 1);
  EXPECT_EQ(s.statics_max, 4);
  EXPECT_EQ(s.envs, 16);
  EXPECT_EQ(s.collision_penalty, 100.0);
  EXPECT_EQ(s.lr_scale, 0.3);
  ASSERT_TRUE(s.anneal_lr.has_value());
  EXPECT_TRUE(*s.anneal_lr);
  EXPECT_EQ(s.eval_static_obstacles, 2);
  EXPECT_EQ(pc.stage_collision_margin(s), 0.0);  // absent everywhere: contact
  EXPECT_EQ(pc.stage_update_epochs(s), pc.training.update_epochs);
  {
    const PolicyConfig m = LoadPolicyConfig(WriteFile(
        dir, "m.yaml", "training:\n  collision_margin: 0.05\n  update_epochs: 10\nstages:\n  - epochs: 3\n  - epochs: 2\n"
                 "    collision_margin: 0.1\n    update_epochs: 4\n"));
    EXPECT_EQ(m.stage_collision_margin(m.stages[0]), 0.05);
    EXPECT_EQ(m.stage_collision_margin(m.stages[1]), 0.1);
    EXPECT_EQ(m.stage_update_epochs(m.stages[0]), 10);
    EXPECT_EQ(m.stage_update_epochs(m.stages[1]), 4);
  }
  for (const std::string& text : {std::string("training:\n  collision_margin: -0.1\n"),
                                  std::string("stages:\n  - epochs: 3\n    collision_margin: 2\n"),
                                  std::string("stages:\n  - epochs: 3\n    collision_margin: .nan\n"),
                                  std::string("stages:\n  - epochs: 3\n    update_epochs: -2\n")}) {
    const std::string f = WriteFile(dir, "margin.yaml", text);
    try {
      LoadPolicyConfig(f);
      FAIL() << "expected InputError for " << text;
    } catch (const InputError& e) {
      const std::string field = text.find("update_epochs") != std::string::npos ? "update_epochs" : "collision_margin";
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
  const std::string bad = WriteFile(dir, "b.yaml", "stages:\n  - epochs: 3\n    collision_penalty: -5\n");
  try {
    LoadPolicyConfig(bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("collision_penalty"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadPolicyConfig(WriteFile(dir, "c.yaml", "stages:\n  - epochs: 3\n    static_obstacles: [3, 1]\n")),
               InputError);
}

// A stage's `reward:` and obstacle-motion keys change its training worlds only: stage_world applies
// them on top of the config's table_i / world, a stage without them runs the config's own, and bad
// values are refused naming the stage's field.
TEST(PolicyConfig, StageTrainingWorldOverrides) {
  const std::string dir = TempDir("world_over");
  const PolicyConfig pc = LoadPolicyConfig(WriteFile(
      dir, "w.yaml",
      "table_i:\n  b: 1.0\n  c_2: 3.0\nworld:\n  obstacle_speed_min: 0.1\n  obstacle_speed_max: 0.3\n"
      "  obstacle_turn_mean: 2.0\nstages:\n  - epochs: 3\n  - epochs: 2\n    reward: {b: 0.5, c_2: 4, g: 30}\n"
      "    obstacle_speed: [0.2, 0.6]\n    obstacle_turn_mean: 1\n    sensing_noise: 0.05\n"));
  const Config plain = pc.stage_world(pc.stages[0]);
  EXPECT_EQ(plain.table.b, 1.0);
  EXPECT_EQ(plain.world.obstacle_speed_max, 0.3);
  const Config over = pc.stage_world(pc.stages[1]);
  EXPECT_EQ(over.table.b, 0.5);
  EXPECT_EQ(over.table.c_2, 4.0);
  EXPECT_EQ(over.table.g, 30.0);  // eq. (13)'s goal reward in this stage's worlds
  EXPECT_EQ(over.world.sensing_noise, 0.05);
  EXPECT_EQ(plain.world.sensing_noise, 0.0);
  EXPECT_EQ(over.table.a_1, pc.base.table.a_1);  // keys not named stay the config's
  EXPECT_EQ(over.world.obstacle_speed_min, 0.2);
  EXPECT_EQ(over.world.obstacle_speed_max, 0.6);
  EXPECT_EQ(over.world.obstacle_turn_mean, 1.0);
  EXPECT_EQ(pc.base.table.b, 1.0);  // evaluation keeps the config's world
  // One robot at rest with no neighbour, a zero action: eq. (10) outside every cone gives
  // a_1 − b·|v − v_des| with |v − v_des| = v_max = 1.5, so b = 0.5 instead of 1 adds 0.75.
  StageParams one;
  one.robots_min = one.robots_max = 1;
  one.map_min = one.map_max = 10.0;
  std::vector<float> actions(2, 0.0f), r_plain, r_over;
  std::vector<uint8_t> dones;
  VecEnv(plain, one, 1, 3, VecEnvOptions{}).Step(actions, r_plain, dones);
  VecEnv(over, one, 1, 3, VecEnvOptions{}).Step(actions, r_over, dones);
  EXPECT_NEAR(r_over[0] - r_plain[0], 0.75, 1e-6);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"stages:\n  - epochs: 2\n    reward: {D: 3}\n", "stages[0].reward.D"},  // eq. (5)'s distance, not a reward
      {"stages:\n  - epochs: 2\n    reward: {b: .nan}\n", "stages[0].reward.b"},
      {"stages:\n  - epochs: 2\n    reward: {f: 0}\n", "stages[0].reward.f"},
      {"stages:\n  - epochs: 2\n    reward: 0.5\n", "stages[0].reward"},
      {"stages:\n  - epochs: 2\n    obstacle_speed: [0.5, 0.1]\n", "stages[0].obstacle_speed"},
      {"stages:\n  - epochs: 2\n    obstacle_speed: [-1, 1]\n", "stages[0].obstacle_speed"},
      {"stages:\n  - epochs: 2\n    obstacle_speed: .inf\n", "stages[0].obstacle_speed"},
      {"stages:\n  - epochs: 2\n    obstacle_turn_mean: 0\n", "stages[0].obstacle_turn_mean"},
      {"stages:\n  - epochs: 2\n    backend: mujoco\n    scenes: [a.xml]\n    reward: {b: 0.5}\n", "stages[0].reward"},
  };
  ExpectEachRefused(dir, bad);
}

TEST(Action, Eq6IncrementWithClip) {
  // v = (1, 0), a = (2, −0.5), μ = 1, clip ±1.5: a → (1.5, −0.5); v' = (1 + 1.5, 0 − 0.5) = (2.5, −0.5).
  const Vec2 v = ApplyAction({1.0, 0.0}, 2.0f, -0.5f, 1.0, 1.5);
  EXPECT_DOUBLE_EQ(v.x, 2.5);
  EXPECT_DOUBLE_EQ(v.y, -0.5);
  // μ = 0.5 halves the (clipped) increment: (1 + 0.75, −0.25).
  const Vec2 w = ApplyAction({1.0, 0.0}, 2.0f, -0.5f, 0.5, 1.5);
  EXPECT_DOUBLE_EQ(w.x, 1.75);
  EXPECT_DOUBLE_EQ(w.y, -0.25);
}

// A random network and observation batch whose sur rows are partly zero padding (padding first).
torch::Tensor RandomObs(int batch, int m) {
  torch::Tensor obs = torch::randn({batch, kSelfDim + m * kSurDim});
  for (int b = 0; b < batch; ++b) {
    const int padding = b % (m + 1);  // 0..m padding rows
    obs[b].slice(0, kSelfDim, kSelfDim + padding * kSurDim).zero_();
  }
  return obs;
}

NetworkParams SmallNetwork(int gru, int actor, int critic) {
  NetworkParams p;
  p.gru_hidden = gru;
  p.actor_hidden = actor;
  p.critic_hidden = critic;
  return p;
}

TEST(FastPolicy, MatchesTorchForward) {
 // SwarmNav's network with a linear and a tanh mean, then RL-RVO's authors' options (ReLU actor, the GRU
 // directions summed, packed rows), each alone and all together.
 struct Variant {
  const char* mean;
  const char* actor;
  const char* merge;
  const char* sequence;
 };
 for (const Variant v : {Variant{"linear", "tanh", "concat", "padded"}, Variant{"tanh", "tanh", "concat", "padded"},
                         Variant{"linear", "relu", "concat", "padded"}, Variant{"linear", "tanh", "sum", "padded"},
                         Variant{"linear", "tanh", "concat", "packed"}, Variant{"tanh", "relu", "sum", "packed"}}) {
  SCOPED_TRACE(std::string(v.mean) + " " + v.actor + " " + v.merge + " " + v.sequence);
  torch::manual_seed(3);
  NetworkParams p = SmallNetwork(12, 20, 10);
  p.mean_activation = v.mean;
  p.actor_activation = v.actor;
  p.gru_merge = v.merge;
  p.sequence = v.sequence;
  const int m = 5;
  ActorCritic net(p, kSelfDim, kSurDim, m);
  // Move the LayerNorm and biases off their defaults so every weight matters.
  {
    torch::NoGradGuard ng;
    for (auto& q : net->parameters()) q.add_(torch::randn_like(q) * 0.1);
  }
  const int batch = 9;
  const torch::Tensor obs = RandomObs(batch, m);
  torch::Tensor mean;
  {
    torch::NoGradGuard ng;
    mean = net->Forward(obs).first.contiguous();
  }
  FastPolicy fast(ExportWeights(net));
  std::vector<float> o(obs.data_ptr<float>(), obs.data_ptr<float>() + obs.numel()), out(batch * 2);
  fast.Mean(o, batch, out);
  for (int b = 0; b < batch; ++b)
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(out[2 * b + c], mean[b][c].item<float>(), 1e-5) << b << "," << c;
  // Batch 1 gives the same as row 0 of the batch.
  std::vector<float> one(2);
  fast.Mean(std::span<const float>(o.data(), kSelfDim + m * kSurDim), 1, one);
  EXPECT_NEAR(one[0], out[0], 1e-6);
  EXPECT_NEAR(one[1], out[1], 1e-6);
  if (p.tanh_mean()) {
    for (float x : out) EXPECT_LT(std::abs(x), 1.0f);
  }
 }
}

// sequence: packed reads only the real rows: a robot whose first 2 of 5 rows are padding gets what the
// same weights give for its 3 rows alone (m = 3), and a robot that sees nothing what one zero row gives
// (m = 1); padded (SwarmNav) reads the padding too, so its output differs.
TEST(FastPolicy, PackedSequenceSkipsThePaddingRows) {
  torch::manual_seed(5);
  NetworkParams p = SmallNetwork(6, 8, 4);
  p.sequence = "packed";
  ActorCritic net(p, kSelfDim, kSurDim, 5);
  {
    torch::NoGradGuard ng;
    for (auto& q : net->parameters()) q.add_(torch::randn_like(q) * 0.3);
  }
  PolicyWeights w5 = ExportWeights(net);
  PolicyWeights w3 = w5, w1 = w5;
  w3.m = 3;
  w1.m = 1;
  const torch::Tensor full = RandomObs(1, 5);  // batch row 0: no padding
  std::vector<float> o5(full.data_ptr<float>(), full.data_ptr<float>() + full.numel());
  std::fill(o5.begin() + kSelfDim, o5.begin() + kSelfDim + 2 * kSurDim, 0.0f);  // 2 padding rows
  std::vector<float> o3(o5.begin(), o5.begin() + kSelfDim);
  o3.insert(o3.end(), o5.begin() + kSelfDim + 2 * kSurDim, o5.end());
  std::vector<float> a5(2), a3(2), a1(2);
  FastPolicy(w5).Mean(o5, 1, a5);
  FastPolicy(w3).Mean(o3, 1, a3);
  EXPECT_NEAR(a5[0], a3[0], 1e-6);
  EXPECT_NEAR(a5[1], a3[1], 1e-6);
  std::vector<float> none5(o5.begin(), o5.begin() + kSelfDim), none1 = none5;
  none5.resize(kSelfDim + 5 * kSurDim, 0.0f);
  none1.resize(kSelfDim + kSurDim, 0.0f);
  FastPolicy(w5).Mean(none5, 1, a5);
  FastPolicy(w1).Mean(none1, 1, a1);
  EXPECT_NEAR(a5[0], a1[0], 1e-6);
  EXPECT_NEAR(a5[1], a1[1], 1e-6);
  PolicyWeights padded = w5;
  padded.packed = false;
  std::vector<float> b5(2);
  FastPolicy(padded).Mean(none5, 1, b5);
  EXPECT_GT(std::abs(b5[0] - a1[0]) + std::abs(b5[1] - a1[1]), 1e-4);
}

// Their feature order [v_x, v_y, v_des_x, v_des_y, θ, r, h] against ours [h, v_x, v_y, θ, v_des_x, v_des_y, R_c].
TEST(RlRvoAuthors, FeaturePermutation) {
  EXPECT_EQ(RlRvoFeatureIndex(0, 256), 6);
  EXPECT_EQ(RlRvoFeatureIndex(255, 256), 261);
  const std::vector<int> self = {0, 1, 4, 2, 3, 5};
  for (int k = 0; k < kSelfDim; ++k) EXPECT_EQ(RlRvoFeatureIndex(256 + k, 256), self[k]) << k;
}

// The shipped conversion of the authors' policy (models/policies/rl_rvo_authors.pt, swarmnav
// import-rl-rvo) gives on fixed observations the mean actions of their network definition. The expected
// values are printed by tests/policy/rl_rvo_authors_oracle.py: their rnn_Reader.obs_rnn + GaussianActor
// written in NumPy (float64) on the raw tensors of THEIR pre_train.pt, read with Python's pickle (not our
// reader): `python3 tests/policy/rl_rvo_authors_oracle.py pre_train.pt` (hanruihua/rl_rvo_nav @ 8e4bed3,
// rl_rvo_nav/pre_trained_model/pre_trained/pre_train.pt). The observations are the script's OBSERVATIONS,
// here moved into our layout (o_self reordered, their rows after zero padding rows).
TEST(RlRvoAuthors, ConvertedPolicyGivesTheActionsOfTheirNetwork) {
  const std::string path = std::string(SWARMNAV_SOURCE_DIR) + "/models/policies/rl_rvo_authors.pt";
  CheckpointMeta meta;
  const PolicyWeights w = LoadPolicyWeights(path, &meta);
  EXPECT_EQ(meta.method, "rl-rvo");
  EXPECT_EQ(meta.network.gru_hidden, 256);
  EXPECT_EQ(meta.network.actor_hidden, 256);
  EXPECT_TRUE(meta.network.relu_actor() && meta.network.sum_merge() && meta.network.packed() && meta.network.tanh_mean());
  EXPECT_EQ(meta.observation.features, ObservationFeatures::kRlRvoCode);
  EXPECT_EQ(meta.action_decimals, 2);
  EXPECT_EQ(meta.mu, 1.0);
  // Theirs: [v_x, v_y, v_des_x, v_des_y, θ, r, rows...].
  const std::vector<std::vector<float>> theirs = {
      {0.0, 0.0, 1.5, 0.0, 0.0, 0.3, 0, 0, 0, 0, 0, 0, 0, 0},
      {1.0, 0.0, 1.5, 0.0, 0.0, 0.3, 0.0, 0.0, 0.97, 0.25, 0.97, -0.25, 1.8, 1.25},
      {0.5, 0.5, 1.06, 1.06, 0.79, 0.3, 0.2, 0.6, -0.31, 0.95, -0.8, 0.6, 2.5, 0.0, 0.6, 0.1, 0.92, 0.39, 0.6, -0.8, 0.9, 2.0},
      {-0.3, 1.2, 0.0, 1.5, 1.82, 0.3,  0.0, 0.0, 0.5, 0.87, -0.5, 0.87, 3.1, 0.0,
       0.1, -0.2, 0.71, 0.71, 0.97, -0.26, 2.2, 0.0,  -0.4, 0.6, -0.99, 0.14, -0.6, 0.8, 1.4, 0.38,
       0.3, 0.3, 0.26, 0.97, 0.87, 0.5, 0.8, 1.02,  -0.1, 0.9, 0.0, 1.0, 0.6, 0.8, 0.35, 2.86}};
  const std::vector<std::array<double, 2>> expected = {{0.9999788, 0.1715833}, {0.1006812, -0.2343808},
                                                       {-0.5011056, -0.0299741}, {0.5409647, -0.7274272}};
  ActorCritic net = LoadCheckpoint(path);  // the libtorch path reads the same file
  for (size_t i = 0; i < theirs.size(); ++i) {
    const std::vector<float>& t = theirs[i];
    std::vector<float> ours = {t[0], t[1], t[4], t[2], t[3], t[5]};
    const int rows = static_cast<int>((t.size() - kSelfDim) / kSurDim);
    ours.resize(kSelfDim + (meta.m - rows) * kSurDim, 0.0f);
    ours.insert(ours.end(), t.begin() + kSelfDim, t.end());
    ASSERT_EQ(ours.size(), static_cast<size_t>(kSelfDim + meta.m * kSurDim));
    std::vector<float> a(2);
    FastPolicy(w).Mean(ours, 1, a);
    EXPECT_NEAR(a[0], expected[i][0], 2e-5) << "observation " << i;
    EXPECT_NEAR(a[1], expected[i][1], 2e-5) << "observation " << i;
    torch::NoGradGuard ng;
    const torch::Tensor mean = net->Forward(torch::tensor(ours).reshape({1, -1})).first;
    EXPECT_NEAR(mean[0][0].item<float>(), expected[i][0], 2e-5) << "observation " << i << " (libtorch)";
    EXPECT_NEAR(mean[0][1].item<float>(), expected[i][1], 2e-5) << "observation " << i << " (libtorch)";
  }
}

CheckpointMeta TestMeta(const NetworkParams& p, int m) {
  CheckpointMeta meta;
  meta.method = "rl-rvo";
  meta.self_dim = kSelfDim;
  meta.sur_dim = kSurDim;
  meta.m = m;
  meta.network = p;
  meta.action_clip = 1.25;
  meta.seed = 42;
  meta.stage = 1;
  meta.stage_epoch = 7;
  return meta;
}

TEST(Checkpoint, RoundTripsBitExactly) {
  const std::string dir = TempDir("ckpt");
  torch::manual_seed(5);
  const NetworkParams p = SmallNetwork(6, 7, 5);
  ActorCritic net(p, kSelfDim, kSurDim, 5);
  const std::string path = dir + "/a.pt";
  SaveCheckpoint(path, net, TestMeta(p, 5));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_FALSE(fs::exists(SidecarPath(path) + ".tmp"));
  CheckpointMeta meta;
  ActorCritic back = LoadCheckpoint(path, &meta);
  EXPECT_EQ(meta.method, "rl-rvo");
  EXPECT_EQ(meta.m, 5);
  EXPECT_EQ(meta.network.gru_hidden, 6);
  EXPECT_EQ(meta.action_clip, 1.25);
  EXPECT_EQ(meta.seed, 42u);
  EXPECT_EQ(meta.stage_epoch, 7);
  const auto a = net->named_parameters(), b = back->named_parameters();
  ASSERT_EQ(a.size(), b.size());
  for (const auto& kv : a) {
    ASSERT_TRUE(b.contains(kv.key())) << kv.key();
    EXPECT_TRUE(torch::equal(kv.value(), b[kv.key()])) << kv.key();
  }
  // The planner loads it and reports the checkpoint's method.
  Config config;
  EXPECT_EQ(LoadPolicyPlanner(path, config)->name(), "rl-rvo");
}

// RL-RVO's observation and action options survive the sidecar; SwarmNav's defaults are not written.
TEST(Checkpoint, SidecarKeepsTheObservationSelectionAndTanhMean) {
  const std::string dir = TempDir("ckpt_rlrvo");
  NetworkParams p = SmallNetwork(6, 7, 5);
  p.mean_activation = "tanh";
  ActorCritic net(p, kSelfDim, kSurDim, 5);
  CheckpointMeta meta = TestMeta(p, 5);
  meta.observation.selection = NeighborSelection::kHighestRisk;
  meta.observation.risk_horizon = 5.0;
  meta.mu = 0.5;
  SaveCheckpoint(dir + "/r.pt", net, meta);
  const CheckpointMeta back = ReadSidecar(dir + "/r.pt");
  EXPECT_EQ(back.observation.selection, NeighborSelection::kHighestRisk);
  EXPECT_EQ(back.observation.risk_horizon, 5.0);
  EXPECT_TRUE(back.network.tanh_mean());
  EXPECT_EQ(back.mu, 0.5);
  const NetworkParams plain = SmallNetwork(6, 7, 5);
  ActorCritic net2(plain, kSelfDim, kSurDim, 5);
  SaveCheckpoint(dir + "/s.pt", net2, TestMeta(plain, 5));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir + "/s.pt.json"));
  EXPECT_FALSE(j["layout"].contains("selection"));
  EXPECT_FALSE(j["layout"].contains("risk_horizon"));
  EXPECT_FALSE(j["network"].contains("mean_activation"));
  EXPECT_EQ(ReadSidecar(dir + "/s.pt").observation.selection, NeighborSelection::kNearest);
  // A sidecar with an unknown selection is refused, naming the field.
  nlohmann::json bad = nlohmann::json::parse(std::ifstream(dir + "/r.pt.json"));
  bad["layout"]["selection"] = "loudest";
  std::ofstream(dir + "/r.pt.json") << bad.dump();
  try {
    ReadSidecar(dir + "/r.pt");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("layout.selection"), std::string::npos) << e.what();
  }
}

// The policy reads velocities in its training frame (the sidecar's table_i.v_max = 1.5 m/s). A caller
// whose config says v_max = 0.6 (the MuJoCo cars) gets the speed frame k = 1.5 / 0.6 = 2.5: a robot at
// rest with no neighbours sees exactly the observation it would see at 1.5 m/s (v = 0·k, v_des of
// length 1.5), so the network's answer a is the same and the command is a / 2.5.
TEST(Checkpoint, SidecarVmaxSetsTheSpeedFrame) {
  const std::string dir = TempDir("frame");
  torch::manual_seed(3);
  const NetworkParams p = SmallNetwork(6, 8, 4);
  ActorCritic net(p, kSelfDim, kSurDim, 5);
  CheckpointMeta meta = TestMeta(p, 5);
  meta.config_json = R"({"table_i": {"v_max": 1.5}})";
  const std::string path = dir + "/f.pt";
  SaveCheckpoint(path, net, meta);
  EXPECT_EQ(ReadSidecar(path).trained_v_max, 1.5);
  LocalView view;
  view.self.goal = {4.0, 1.0};
  Config fast, slow;
  slow.table.v_max = 0.6;
  slow.table.v_min = -0.6;
  Vec2 a, b;
  view.max_speed = 1.5;
  LoadPolicyPlanner(path, fast)->Plan(std::span<const LocalView>(&view, 1), std::span<Vec2>(&a, 1));
  view.max_speed = 0.6;
  LoadPolicyPlanner(path, slow)->Plan(std::span<const LocalView>(&view, 1), std::span<Vec2>(&b, 1));
  ASSERT_GT(Norm(a), 1e-3);
  EXPECT_NEAR(b.x, a.x / 2.5, 1e-9);
  EXPECT_NEAR(b.y, a.y / 2.5, 1e-9);
}

// A sidecar's resume counters are checked where they are read: a negative count or a success outside
// [0, 1] names the field (a resume would act on them: cut train.csv back, skip or repeat epochs).
TEST(Checkpoint, DamagedResumeCountersAreRefused) {
  const std::string dir = TempDir("counters");
  const NetworkParams p = SmallNetwork(4, 4, 4);
  ActorCritic net(p, kSelfDim, kSurDim, 5);
  const std::string path = dir + "/c.pt";
  SaveCheckpoint(path, net, TestMeta(p, 5));
  std::ifstream in(SidecarPath(path));
  const nlohmann::json good = nlohmann::json::parse(in);
  for (const auto& [field, value, message] :
       {std::tuple<const char*, double, const char*>{"stage_epoch", -5, "trainer.stage_epoch: must be >= 0, got -5"},
        {"stage", -1, "trainer.stage: must be >= 0, got -1"},
        {"env_steps", -100, "trainer.env_steps: must be >= 0, got -100"},
        {"best_success", 1.5, "trainer.best_success: must be -1 (none yet) or in [0, 1]"}}) {
    nlohmann::json bad = good;
    if (std::string(field) == "best_success")
      bad["trainer"][field] = value;
    else
      bad["trainer"][field] = static_cast<long long>(value);
    std::ofstream(SidecarPath(path), std::ios::trunc) << bad.dump(2);
    try {
      ReadSidecar(path);
      ADD_FAILURE() << "accepted " << field << " = " << value;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(Checkpoint, LayoutMismatchIsRejected) {
  const std::string dir = TempDir("layout");
  const NetworkParams p = SmallNetwork(4, 4, 4);
  ActorCritic net(p, kSelfDim, kSurDim, 5);
  const std::string path = dir + "/b.pt";
  SaveCheckpoint(path, net, TestMeta(p, 5));
  Config config;
  config.table.m = 4;  // trained with m = 5
  try {
    LoadPolicyPlanner(path, config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("layout.m"), std::string::npos) << e.what();
  }
  // A sidecar claiming another per-neighbour width than this build's kSurDim.
  nlohmann::json j;
  std::ifstream(SidecarPath(path)) >> j;
  j["layout"]["sur_dim"] = kSurDim + 1;
  std::ofstream(SidecarPath(path)) << j.dump();
  EXPECT_THROW(ReadSidecar(path), InputError);
  // A missing checkpoint.
  EXPECT_THROW(LoadPolicyPlanner(dir + "/missing.pt", Config{}), InputError);
}

TEST(VecEnv, InactiveSlotsGetNothing) {
  Config config;
  StageParams s;
  s.robots_min = 2;
  s.robots_max = 3;
  s.map_min = s.map_max = 6.0;
  VecEnv env(config, s, 4, 11, VecEnvOptions{});
  ASSERT_EQ(env.slots(), 12);
  std::vector<float> actions(24, 0.0f), rewards;
  std::vector<uint8_t> dones;
  const std::vector<uint8_t> before = env.active();
  env.Step(actions, rewards, dones);
  for (int k = 0; k < env.slots(); ++k)
    if (!before[k]) {
      EXPECT_EQ(rewards[k], 0.0f);
      EXPECT_EQ(dones[k], 0);
      // An inactive slot's observation is all zeros.
      for (int c = 0; c < env.obs_dim(); ++c) EXPECT_EQ(env.obs()[k * env.obs_dim() + c], 0.0f);
    }
}

// Two robots on a 2 m circle driven at each other at 1.5 m/s: the centres close 0.3 m per step from 2 m,
// so at step 6 they are 0.2 m apart (< 0.4): a collision. Under on_collision = restart both slots are
// done at that step and stay active, back on their starts at rest (o_self's velocity is 0); with a
// step limit of 3 and no collision, the episodes are cut at step 3 the same way.
TEST(VecEnv, RestartOnCollisionPutsTheRobotsBackOnTheirStarts) {
  Config config;
  StageParams s;
  s.robots_min = s.robots_max = 2;
  s.map_min = s.map_max = 2.0;
  for (int limit : {0, 3}) {
    SCOPED_TRACE(limit);
    VecEnvOptions o;
    o.restart_on_collision = true;
    o.max_episode_steps = limit;
    VecEnv env(config, s, 1, 5, o);
    // Robot 0 starts at (1, 0) and heads −x, robot 1 at (−1, 0) heads +x.
    const std::vector<float> actions = {-1.5f, 0.0f, 1.5f, 0.0f};
    std::vector<float> rewards;
    std::vector<uint8_t> dones;
    const int expected = limit > 0 ? 3 : 6;
    for (int step = 1; step <= expected; ++step) {
      env.Step(actions, rewards, dones);
      const bool end = step == expected;
      EXPECT_EQ(dones[0], end) << step;
      EXPECT_EQ(dones[1], end) << step;
      EXPECT_EQ(env.active()[0], 1);
      EXPECT_EQ(env.active()[1], 1);
      EXPECT_NEAR(env.obs()[0], end ? 0.0f : -1.5f, 1e-6) << step;  // o_self v_x of robot 0
    }
    EXPECT_EQ(env.TakeStats().collided, limit > 0 ? 0 : 2);
  }
}

// RL-RVO's reward is taken before the step on the command: the first step of robot 0 above commands
// (−1.5, 0) straight at robot 1 (at rest, so its VO: apex 0, combined radius 0.5): ξ = (2 − 0.5) / 1.5
// = 1 s → 0.3 − 1.2 / 1.2 = −0.7, although after the step they are still 1.7 m apart.
TEST(VecEnv, RlRvoRewardIsTakenBeforeTheStep) {
  Config config;
  StageParams s;
  s.robots_min = s.robots_max = 2;
  s.map_min = s.map_max = 2.0;
  VecEnvOptions o;
  o.rl_rvo_reward = true;
  VecEnv env(config, s, 1, 5, o);
  std::vector<float> rewards;
  std::vector<uint8_t> dones;
  const std::vector<float> actions = {-1.5f, 0.0f, 1.5f, 0.0f};
  env.Step(actions, rewards, dones);
  EXPECT_NEAR(rewards[0], 0.3 - 1.2 / 1.2, 1e-6);
  EXPECT_NEAR(rewards[1], 0.3 - 1.2 / 1.2, 1e-6);
}

// on_arrival = stay (RL-RVO's code): robot 0 drives from (3.5, 0) to its goal (−3.5, 0) at 1.5 m/s and
// arrives at step 46 (0.1 m left); robot 1 drives off upwards and never arrives. With stay, robot 0's slot
// is not done at its arrival and at step 47, at rest at its goal with Δv = 0, it earns RL-RVO's
// 0.3 − |v′ − v_des| = 0.3 (v′ = v_des = 0, nobody within r_max). With end, the slot is done at step 46.
TEST(VecEnv, StayOnArrivalKeepsTheRobotRewardedAtItsGoal) {
  Config config;
  StageParams s;
  s.robots_min = s.robots_max = 2;
  s.map_min = s.map_max = 7.0;
  for (bool stay : {false, true}) {
    SCOPED_TRACE(stay);
    VecEnvOptions o;
    o.rl_rvo_reward = true;
    o.stay_on_arrival = stay;
    VecEnv env(config, s, 1, 5, o);
    std::vector<float> actions = {-1.5f, 0.0f, 0.0f, 1.5f}, rewards;
    std::vector<uint8_t> dones;
    for (int step = 1; step <= 46; ++step) {
      env.Step(actions, rewards, dones);
      EXPECT_EQ(dones[0], !stay && step == 46) << step;
      EXPECT_EQ(dones[1], 0) << step;
    }
    EXPECT_EQ(env.active()[0], stay);
    actions[0] = 0.0f;
    env.Step(actions, rewards, dones);
    EXPECT_EQ(dones[0], 0);
    EXPECT_NEAR(rewards[0], stay ? 0.3f : 0.0f, 1e-6);
  }
}

TEST(VecEnv, ParallelCollectorGivesTheSameResultsForEveryThreadCount) {
  // 6 worlds of 3-8 robots with obstacles, stepped 150 times with the same pseudo-random actions on 1, 2
  // and 3 threads: observations, rewards, dones and episode statistics are bit-identical (worlds own
  // their RNGs; resets draw from the scenario RNG in world order after each step). A short time limit
  // (L/1.5 + 1 s, at most 63 steps) makes episodes finish and restart on the way, so resets are covered.
  Config config;
  config.world.time_limit_factor = 1.0;
  config.world.time_limit_slack = 1.0;
  StageParams s;
  s.robots_min = 3;
  s.robots_max = 8;
  s.obstacles_min = 0;
  s.obstacles_max = 4;
  s.map_min = 4.0;
  s.map_max = 8.0;
  s.layouts = {"circle", "random"};
  s.use_ap = true;
  auto run = [&](int threads) {
    VecEnvOptions o;
    o.collision_penalty = 100.0;
    o.collision_margin = 0.05;
    o.threads = threads;
    VecEnv env(config, s, 6, 21, o);
    std::mt19937_64 rng(5);
    std::normal_distribution<float> normal(0.0f, 0.5f);
    std::vector<float> actions(static_cast<size_t>(env.slots()) * 2), rewards, trace;
    std::vector<uint8_t> dones;
    int finished = 0;
    for (int t = 0; t < 150; ++t) {
      for (float& a : actions) a = normal(rng);
      env.Step(actions, rewards, dones);
      trace.insert(trace.end(), rewards.begin(), rewards.end());
      trace.insert(trace.end(), env.obs().begin(), env.obs().end());
      for (uint8_t d : dones) trace.push_back(d);
      const EpisodeStats st = env.TakeStats();
      finished += st.episodes;
      trace.push_back(static_cast<float>(st.episodes));
      trace.push_back(static_cast<float>(st.collided));
      trace.push_back(static_cast<float>(st.return_sum));
    }
    return std::make_pair(trace, finished);
  };
  const auto one = run(1), two = run(2), three = run(3);
  EXPECT_GE(one.second, 12);  // every world finished at least two episodes
  ASSERT_EQ(one.first.size(), two.first.size());
  EXPECT_TRUE(one.first == two.first);
  EXPECT_TRUE(one.first == three.first);
}

// kTinyConfig with a second stage of `epochs` epochs (2-3 robots, an obstacle, a 5 cm margin).
std::string TwoStageConfig(int epochs) {
  return std::string(kTinyConfig) + "  - name: second\n    epochs: " + std::to_string(epochs) +
         "\n    robots: [2, 3]\n    obstacles: 1\n    map_size: 4\n    eval_map: 4\n    collision_margin: 0.05\n"
         "    update_epochs: 1\n";
}

// Both checkpoints hold the same parameters, bit for bit.
void ExpectSameParameters(const std::string& path_a, const std::string& path_b) {
  ActorCritic a = LoadCheckpoint(path_a), b = LoadCheckpoint(path_b);
  for (const auto& kv : a->named_parameters())
    EXPECT_TRUE(torch::equal(kv.value(), b->named_parameters()[kv.key()])) << kv.key();
}

// One thread, quiet: the options every training test here starts from.
TrainOptions QuietTrainOptions(uint64_t seed) {
  TrainOptions opt;
  opt.seed = seed;
  opt.threads = 1;
  opt.quiet = true;
  return opt;
}

TEST(Training, ResumeAtAStageBoundaryAfterAppendingAStageEqualsOneRun) {
  // How a curriculum grows: train stage 1, append stage 2 to the config, --resume. The result must be
  // the parameters of one uninterrupted two-stage run (weights, optimiser, counters and RNG restored;
  // the new stage draws new worlds from the restored RNG).
  const std::string dir = TempDir("resume_stage");
  const std::string two = TwoStageConfig(2);
  TrainOptions opt = QuietTrainOptions(3);
  opt.config_path = WriteFile(dir, "two.yaml", two);
  opt.out_dir = dir + "/whole";
  const TrainResult whole = RunTraining(opt);
  opt.config_path = WriteFile(dir, "grow.yaml", kTinyConfig);  // stage 1 only
  opt.out_dir = dir + "/grown";
  RunTraining(opt);
  WriteFile(dir, "grow.yaml", two);  // the same file, now with stage 2
  opt.resume = true;
  const TrainResult grown = RunTraining(opt);
  ASSERT_EQ(grown.epochs.size(), 2u);  // only stage 2 ran after the resume
  EXPECT_EQ(grown.epochs.back().env_steps, whole.epochs.back().env_steps);
  ExpectSameParameters(whole.final_checkpoint, grown.final_checkpoint);
}

// A shipped run leaves final.pt and its sidecar, not the optimiser state. A stage appended with
// `reset_optimizer: true` continues it exactly: --resume from a directory holding only final.pt (as
// last.pt) and its sidecar gives the parameters of one uninterrupted run of the longer file. Without the
// reset the same resume is refused (it needs last.pt.opt), and the reset changes the run (Adam's moments
// from stage 1 are not what it starts stage 2 with).
TEST(Training, ResetOptimizerStageContinuesAFinalCheckpointExactly) {
  const std::string dir = TempDir("resume_reset");
  const std::string two = TwoStageConfig(2), two_reset = two + "    reset_optimizer: true\n";
  TrainOptions opt = QuietTrainOptions(5);
  opt.config_path = WriteFile(dir, "two_reset.yaml", two_reset);
  opt.out_dir = dir + "/whole";
  const TrainResult whole = RunTraining(opt);
  opt.config_path = WriteFile(dir, "two.yaml", two);
  opt.out_dir = dir + "/whole_no_reset";
  const TrainResult no_reset = RunTraining(opt);
  opt.config_path = WriteFile(dir, "tiny.yaml", kTinyConfig);
  opt.out_dir = dir + "/shipped";
  const TrainResult shipped = RunTraining(opt);
  for (const char* name : {"reset", "no_reset"}) {
    const std::string cont = dir + "/continued_" + name;
    fs::create_directories(cont);
    fs::copy_file(shipped.final_checkpoint, cont + "/last.pt");
    fs::copy_file(shipped.final_checkpoint + ".json", cont + "/last.pt.json");
  }
  opt.resume = true;
  opt.config_path = dir + "/two_reset.yaml";
  opt.out_dir = dir + "/continued_reset";
  const TrainResult continued = RunTraining(opt);
  ASSERT_EQ(continued.epochs.size(), 2u);  // stage 2 only
  EXPECT_EQ(continued.epochs.back().env_steps, whole.epochs.back().env_steps);
  ExpectSameParameters(whole.final_checkpoint, continued.final_checkpoint);
  opt.config_path = dir + "/two.yaml";
  opt.out_dir = dir + "/continued_no_reset";
  EXPECT_THROW(RunTraining(opt), InputError);
  ActorCritic a = LoadCheckpoint(whole.final_checkpoint), b = LoadCheckpoint(no_reset.final_checkpoint);
  bool differ = false;
  for (const auto& kv : a->named_parameters()) differ = differ || !torch::equal(kv.value(), b->named_parameters()[kv.key()]);
  EXPECT_TRUE(differ);
}

// A stage's log_std puts the actor's noise back at its start. Stage 2 below runs 1 epoch of 2 update
// epochs × 2 minibatches at lr 1e-3 × 0.001: 4 Adam steps, each moving a parameter by at most about
// lr = 1e-6, so the final log-std is −0.5 to within 1e-4; without the key it stays where stage 1 left it,
// within 3 epochs × 4 steps × 1e-3 of log_std_init (−0.7 by default: |Δ| ≤ 0.012).
TEST(Training, StageLogStdResetsTheActorNoise) {
  const std::string dir = TempDir("log_std");
  const std::string second = "  - name: second\n    epochs: 1\n    robots: 2\n    map_size: 4\n    eval_map: 4\n"
                             "    lr_scale: 0.001\n";
  TrainOptions opt = QuietTrainOptions(2);
  for (bool with : {true, false}) {
    opt.config_path = WriteFile(dir, with ? "with.yaml" : "without.yaml",
                                std::string(kTinyConfig) + second + (with ? "    log_std: -0.5\n" : ""));
    opt.out_dir = dir + (with ? "/with" : "/without");
    const TrainResult r = RunTraining(opt);
    const ActorCritic net = LoadCheckpoint(r.final_checkpoint);
    for (int i = 0; i < 2; ++i) {
      const double ls = net->log_std[i].item<double>();
      if (with)
        EXPECT_NEAR(ls, -0.5, 1e-4);
      else
        EXPECT_NEAR(ls, -0.7, 0.012);
    }
  }
}

// A run in pieces, stopped mid-stage and at a stage boundary (--stop-after) and resumed each time,
// equals one uninterrupted run: the worlds (mid-episode), their RNGs and the slots' bookkeeping go
// with last.pt mid-stage (.env), so nothing restarts. The log's rows equal too (wall times aside).
TEST(Training, StoppedMidStageAndResumedEqualsOneRun) {
  const std::string dir = TempDir("resume_mid");
  const std::string two = TwoStageConfig(3);
  TrainOptions opt;
  opt.seed = 4;
  opt.threads = 1;
  opt.quiet = true;
  opt.config_path = WriteFile(dir, "two.yaml", two);
  opt.out_dir = dir + "/whole";
  const TrainResult whole = RunTraining(opt);
  opt.out_dir = dir + "/pieces";
  int runs = 0;
  for (int piece : {1, 2, 1, 2}) {  // tiny: 1 | 2 (its end) | second: 1 | 2 (the end)
    opt.stop_after_epochs = piece;
    opt.resume = runs++ > 0;
    const TrainResult r = RunTraining(opt);
    EXPECT_EQ(static_cast<int>(r.epochs.size()), piece);
    if (runs == 1 || runs == 3) {  // stopped mid-stage: the worlds were saved with last.pt
      EXPECT_TRUE(r.stopped_early);
      EXPECT_TRUE(fs::exists(opt.out_dir + "/last.pt.env")) << "piece " << runs;
    }
    if (runs == 2) {
      EXPECT_FALSE(fs::exists(opt.out_dir + "/last.pt.env"));  // a stage boundary: none
    }
    if (runs == 4) {
      EXPECT_FALSE(r.stopped_early);
    }
  }
  ExpectSameParameters(whole.final_checkpoint, opt.out_dir + "/final.pt");
  auto rows = [](const std::string& path) {  // train.csv without its wall-time columns
    std::ifstream f(path);
    std::vector<std::string> out;
    for (std::string line; std::getline(f, line);) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      if (cells.size() > 19) cells[5] = cells[18] = cells[19] = "";  // wall_s, rollout_s, update_s
      std::string joined;
      for (const std::string& c : cells) joined += c + ",";
      out.push_back(joined);
    }
    return out;
  };
  const auto ra = rows(dir + "/whole/train.csv"), rb = rows(opt.out_dir + "/train.csv");
  EXPECT_EQ(ra.size(), 8u);  // schema line, header, 6 epochs
  EXPECT_EQ(ra[0], "# schema swarmnav.train.csv 1,");
  EXPECT_EQ(ra, rb);
}

// The RL-RVO variant (authors' reward before the step, restart on collision, step limit, highest-risk
// selection, tanh mean, μ = 0.5) trains, is deterministic and its planner carries the options.
TEST(PolicyConfig, ShippedMujocoFineTuneConfig) {
  const PolicyConfig pc = LoadPolicyConfig(std::string(SWARMNAV_SOURCE_DIR) + "/models/configs/swarmnav_mujoco.yaml");
  ASSERT_EQ(pc.stages.size(), 1u);
  const StageParams& s = pc.stages[0];
  EXPECT_TRUE(s.mujoco());
  EXPECT_EQ(s.scenes.size(), 5u);
  EXPECT_EQ(s.scenes[0], "models/scenes/real_random.xml");
  EXPECT_NE(s.scene_options.find("safety/enabled=0"), std::string::npos);
  EXPECT_EQ(s.friction_min, 0.8);
  EXPECT_EQ(s.friction_max, 1.2);
  EXPECT_EQ(s.mass_min, 0.9);
  EXPECT_EQ(s.mass_max, 1.1);
}

// The policy layer alone has no MuJoCo back-end: a mujoco stage is refused, naming the field, before any
// file is written.
TEST(Training, MujocoStageWithoutTheBackEndIsRefusedBeforeWriting) {
  const std::string dir = TempDir("no_mujoco");
  TrainOptions opt;
  opt.config_path = WriteFile(dir, "m.yaml", "stages:\n  - epochs: 1\n    backend: mujoco\n    scenes: [a.xml]\n");
  opt.out_dir = dir + "/run";
  opt.quiet = true;
  try {
    RunTraining(opt);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stages[0].backend"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/run"));
}

TEST(Training, TinyRlRvoRunTrainsWithItsOwnOptions) {
  const std::string dir = TempDir("train_rlrvo");
  std::string text = std::string(kTinyConfig) +
                     "observation:\n  selection: highest_risk\n  risk_horizon: 5\ntable_i:\n  mu: 0.5\n";
  text.replace(text.find("training:\n"), 10,
               "training:\n  method: rl-rvo\n  reward: rl-rvo\n  on_collision: restart\n  max_episode_steps: 30\n"
               "  on_arrival: stay\n");
  text.replace(text.find("network:\n"), 9, "network:\n  mean_activation: tanh\n");
  TrainOptions opt;
  opt.config_path = WriteFile(dir, "rl.yaml", text);
  opt.seed = 4;
  opt.threads = 1;
  opt.quiet = true;
  opt.out_dir = dir + "/a";
  const TrainResult a = RunTraining(opt);
  opt.out_dir = dir + "/b";
  const TrainResult b = RunTraining(opt);
  ASSERT_EQ(a.epochs.size(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(a.epochs[k].v_loss, b.epochs[k].v_loss);
  EXPECT_NE(a.epochs[0].v_loss, a.epochs[2].v_loss);
  const CheckpointMeta meta = ReadSidecar(a.final_checkpoint);
  EXPECT_EQ(meta.method, "rl-rvo");
  EXPECT_EQ(meta.mu, 0.5);
  EXPECT_EQ(meta.observation.selection, NeighborSelection::kHighestRisk);
  EXPECT_TRUE(meta.network.tanh_mean());
  EXPECT_EQ(LoadPolicyPlanner(a.final_checkpoint, Config{})->name(), "rl-rvo");
}

TEST(Training, TinyRunMovesTheLossAndIsDeterministic) {
  const std::string dir = TempDir("train");
  const std::string config = WriteFile(dir, "tiny.yaml", kTinyConfig);
  TrainOptions opt;
  opt.config_path = config;
  opt.seed = 7;
  opt.threads = 1;
  opt.quiet = true;
  opt.out_dir = dir + "/a";
  const TrainResult a = RunTraining(opt);
  opt.out_dir = dir + "/b";
  const TrainResult b = RunTraining(opt);
  ASSERT_EQ(a.epochs.size(), 3u);
  ASSERT_EQ(b.epochs.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a.epochs[k].v_loss, b.epochs[k].v_loss);  // same seed, threads and BLAS: bit-identical
    EXPECT_EQ(a.epochs[k].pg_loss, b.epochs[k].pg_loss);
    EXPECT_EQ(a.epochs[k].mean_reward, b.epochs[k].mean_reward);
    EXPECT_GT(a.epochs[k].v_loss, 0.0);
  }
  // The loss moves: the value loss changes from epoch to epoch.
  EXPECT_NE(a.epochs[0].v_loss, a.epochs[2].v_loss);
  // The trained parameters differ from a fresh network of the same seed.
  ActorCritic trained = LoadCheckpoint(a.final_checkpoint);
  torch::manual_seed(7);
  const PolicyConfig pc = LoadPolicyConfig(config);
  ActorCritic fresh(pc.network, kSelfDim, kSurDim, pc.base.table.m);
  bool changed = false;
  for (const auto& kv : fresh->named_parameters())
    changed = changed || !torch::equal(kv.value(), trained->named_parameters()[kv.key()]);
  EXPECT_TRUE(changed);
  // Both runs wrote identical final parameters.
  ActorCritic other = LoadCheckpoint(b.final_checkpoint);
  for (const auto& kv : trained->named_parameters())
    EXPECT_TRUE(torch::equal(kv.value(), other->named_parameters()[kv.key()])) << kv.key();
  EXPECT_TRUE(fs::exists(dir + "/a/train.csv"));
  EXPECT_TRUE(fs::exists(dir + "/a/last.pt.opt"));

  // Evaluation with the trained planner is deterministic for a fixed seed.
  EvalSpec spec;
  spec.scenario.map_size = 4.0;
  spec.scenario.robots = 3;
  spec.trials = 3;
  spec.seed = 99;
  spec.threads = 2;
  const std::string ckpt = a.final_checkpoint;
  const PlannerFactory factory = [&] { return LoadPolicyPlanner(ckpt, pc.base); };
  const EvalResult e1 = RunEvaluation("swarmnav", spec, pc.base, factory);
  const EvalResult e2 = RunEvaluation("swarmnav", spec, pc.base, factory);
  ASSERT_EQ(e1.trials.size(), 3u);
  for (size_t k = 0; k < e1.trials.size(); ++k) {
    EXPECT_EQ(e1.trials[k].status, e2.trials[k].status);
    EXPECT_EQ(e1.trials[k].steps, e2.trials[k].steps);
    EXPECT_EQ(e1.trials[k].avg_distance, e2.trials[k].avg_distance);
  }

  // --resume continues from last.pt, which was written at the end of the (only) stage and so points at
  // stage index 1: even with that stage lengthened to 4 epochs there is nothing left to train.
  const std::string longer = std::string(kTinyConfig).replace(std::string(kTinyConfig).find("epochs: 3"), 9, "epochs: 4");
  opt.config_path = WriteFile(dir, "tiny4.yaml", longer);
  opt.out_dir = dir + "/a";
  opt.resume = true;
  const TrainResult r = RunTraining(opt);
  EXPECT_EQ(r.epochs.size(), 0u);

  // --init starts from a checkpoint's weights: with a vanishing learning rate the fine-tuned network
  // stays where the checkpoint left it (Adam moves a weight by at most ~lr per step), far from a fresh one.
  const std::string frozen =
      std::string(kTinyConfig).replace(std::string(kTinyConfig).find("epochs: 3"), 9, "epochs: 1\n    lr_scale: 1.0e-12");
  TrainOptions init = opt;
  init.config_path = WriteFile(dir, "frozen.yaml", frozen);
  init.out_dir = dir + "/init";
  init.resume = false;
  init.init_checkpoint = a.final_checkpoint;
  const TrainResult ri = RunTraining(init);
  ASSERT_EQ(ri.epochs.size(), 1u);
  ActorCritic tuned = LoadCheckpoint(ri.final_checkpoint);
  for (const auto& kv : trained->named_parameters())
    EXPECT_TRUE(torch::allclose(kv.value(), tuned->named_parameters()[kv.key()], 0.0, 1e-8)) << kv.key();
  EXPECT_NE(ReadSidecar(ri.final_checkpoint).init_from, "");
  // --init with --resume, or with a checkpoint of other network sizes, is refused before anything is written.
  init.out_dir = dir + "/refused";
  init.resume = true;
  EXPECT_THROW(RunTraining(init), InputError);
  init.resume = false;
  init.config_path = WriteFile(dir, "wider.yaml",
                               std::string(kTinyConfig).replace(std::string(kTinyConfig).find("gru_hidden: 8"), 13, "gru_hidden: 12"));
  try {
    RunTraining(init);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("network"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/refused"));
}

}  // namespace
}  // namespace swarmnav

namespace swarmnav {
namespace {

void ExpectSameWeights(const PolicyWeights& a, const PolicyWeights& b, const std::string& what) {
  EXPECT_EQ(a.self_dim, b.self_dim) << what;
  EXPECT_EQ(a.sur_dim, b.sur_dim) << what;
  EXPECT_EQ(a.m, b.m) << what;
  EXPECT_EQ(a.gru_hidden, b.gru_hidden) << what;
  EXPECT_EQ(a.actor_hidden, b.actor_hidden) << what;
  EXPECT_EQ(a.tanh_mean, b.tanh_mean) << what;
  EXPECT_EQ(a.relu_actor, b.relu_actor) << what;
  EXPECT_EQ(a.sum_merge, b.sum_merge) << what;
  EXPECT_EQ(a.packed, b.packed) << what;
  auto same = [&](const auto& x, const auto& y, const char* name) {
    ASSERT_EQ(x.rows(), y.rows()) << what << " " << name;
    ASSERT_EQ(x.cols(), y.cols()) << what << " " << name;
    EXPECT_TRUE((x.array() == y.array()).all()) << what << " " << name;  // bit for bit (no NaN in weights)
  };
  for (const auto* g : {&a.forward, &a.backward}) {
    const GruWeights& h = g == &a.forward ? b.forward : b.backward;
    same(g->w_ih, h.w_ih, "w_ih");
    same(g->w_hh, h.w_hh, "w_hh");
    same(g->b_ih, h.b_ih, "b_ih");
    same(g->b_hh, h.b_hh, "b_hh");
  }
  same(a.ln_weight, b.ln_weight, "ln_weight");
  same(a.ln_bias, b.ln_bias, "ln_bias");
  same(a.w1, b.w1, "w1");
  same(a.b1, b.b1, "b1");
  same(a.w2, b.w2, "w2");
  same(a.b2, b.b2, "b2");
  same(a.w3, b.w3, "w3");
  same(a.b3, b.b3, "b3");
  same(a.log_std, b.log_std, "log_std");
}

// LoadPolicyWeights reads a torch::save archive without libtorch (policy/torch_archive.h): every
// shipped checkpoint gives bit for bit the weights torch::load gives.
TEST(TorchArchive, EveryShippedCheckpointReadsAsTorchLoadsIt) {
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SWARMNAV_SOURCE_DIR) + "/models/policies")) {
    if (e.path().extension() != ".pt") continue;
    const std::string path = e.path().string();
    ActorCritic net = LoadCheckpoint(path);
    ExpectSameWeights(LoadPolicyWeights(path), ExportWeights(net), path);
    ++checked;
  }
  EXPECT_EQ(checked, 9);  // swarmnav, its stages 6, 11, 14 and 16, statics, mujoco, rl_rvo, rl_rvo_authors
}

// `zip` with every entry's CRC-32 (central directory and local header) recomputed from its bytes, so a
// test can change an entry's content and still hand the reader a consistent archive.
std::string WithRecomputedCrcs(std::string zip) {
  auto u16 = [&](size_t at) { uint16_t v; std::memcpy(&v, zip.data() + at, 2); return static_cast<size_t>(v); };
  auto u32 = [&](size_t at) { uint32_t v; std::memcpy(&v, zip.data() + at, 4); return static_cast<size_t>(v); };
  const size_t eocd = zip.rfind("PK\x05\x06");
  size_t at = u32(eocd + 16);
  for (size_t k = 0, n = u16(eocd + 10); k < n; ++k) {
    const size_t size = u32(at + 24), local = u32(at + 42);
    const size_t data = local + 30 + u16(local + 26) + u16(local + 28);
    const uint32_t crc = Crc32(std::string_view(zip).substr(data, size));
    std::memcpy(zip.data() + at + 16, &crc, 4);
    std::memcpy(zip.data() + local + 14, &crc, 4);
    at += 46 + u16(at + 28) + u16(at + 30) + u16(at + 32);
  }
  return zip;
}

// Checkpoints follow the output rules: a symlinked .pt (and sidecar) has its target replaced and stays a
// link; a device is refused before anything is written; no temporary is left.
TEST(Checkpoint, SymlinkedFilesKeepTheirLinksAndDevicesAreRefused) {
  const std::string dir = TempDir("ckpt_links");
  const NetworkParams p = SmallNetwork(6, 7, 5);
  ActorCritic net(p, kSelfDim, kSurDim, 5);
  fs::create_directories(dir + "/store");
  std::ofstream(dir + "/store/real.pt") << "old";
  std::ofstream(dir + "/store/real.pt.json") << "{}";
  fs::create_symlink("store/real.pt", dir + "/a.pt");
  fs::create_symlink("store/real.pt.json", dir + "/a.pt.json");
  SaveCheckpoint(dir + "/a.pt", net, TestMeta(p, 5));
  EXPECT_TRUE(fs::is_symlink(dir + "/a.pt"));
  EXPECT_TRUE(fs::is_symlink(dir + "/a.pt.json"));
  EXPECT_EQ(ReadSidecar(dir + "/a.pt").weights_sha256, Sha256File(dir + "/store/real.pt"));
  EXPECT_GT(fs::file_size(dir + "/store/real.pt"), 3u);  // the target holds the new archive
  ExpectSameWeights(LoadPolicyWeights(dir + "/a.pt"), ExportWeights(net), "a.pt");
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  try {
    SaveCheckpoint("/dev/null", net, TestMeta(p, 5));
    ADD_FAILURE() << "a checkpoint into /dev/null was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/null: a checkpoint is written as a regular file"), std::string::npos)
        << e.what();
  }
}

// A fresh network saved by SaveCheckpoint with odd sizes (GRU 5, actor 7, critic 3, tanh mean) reads
// back the same, and damaged archives are refused by name.
TEST(TorchArchive, ReadsWhatSaveCheckpointWritesAndRefusesDamagedArchives) {
  const std::string dir = ::testing::TempDir() + "/torch_archive";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  NetworkParams p;
  p.gru_hidden = 5;
  p.actor_hidden = 7;
  p.critic_hidden = 3;
  p.mean_activation = "tanh";
  CheckpointMeta meta;
  meta.self_dim = kSelfDim;
  meta.sur_dim = kSurDim;
  meta.m = 5;
  meta.network = p;
  ActorCritic net(p, kSelfDim, kSurDim, 5);
  {
    torch::NoGradGuard ng;
    for (auto& q : net->parameters()) q.add_(torch::randn_like(q) * 0.1);
  }
  const std::string path = dir + "/odd.pt";
  SaveCheckpoint(path, net, meta);
  ExpectSameWeights(LoadPolicyWeights(path), ExportWeights(net), path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto refused = [&](const std::string& content, const std::string& message) {
    const std::string bad = dir + "/bad.pt";
    std::ofstream(bad, std::ios::binary) << content;
    CheckpointMeta m = ReadSidecar(path);
    m.weights_sha256 = Sha256File(bad);  // the damaged file's own hash: the reader itself meets the damage
    WriteSidecar(bad, m);
    try {
      LoadPolicyWeights(bad);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.pt: cannot load the parameters"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  refused("not a zip", "not a zip archive");
  refused(bytes.substr(0, bytes.size() / 2), "not a zip archive (no end-of-central-directory record)");
  std::string other_op = bytes;
  // The pickle's first opcode after PROTO (GLOBAL 'c') replaced by an opcode the reader does not run.
  const size_t data_at = bytes.find("\x80\x02" "c__torch__");
  ASSERT_NE(data_at, std::string::npos);
  other_op[data_at + 2] = 'I';  // INT (text), never written by torch::save
  refused(other_op, "fails its CRC-32 check (the file is damaged)");  // the entry no longer matches its check value
  refused(WithRecomputedCrcs(other_op), "pickle: unsupported opcode 0x49");  // a consistent archive reaches the pickle
  // One bit of a parameter storage flipped: the CRC-32 of that entry catches it (the pickle is intact).
  std::string flipped = bytes;
  const size_t storage = bytes.find("/data/0");
  ASSERT_NE(storage, std::string::npos);
  const size_t local = bytes.rfind("PK\x03\x04", storage);
  ASSERT_NE(local, std::string::npos);
  uint16_t name_len, extra_len;
  std::memcpy(&name_len, bytes.data() + local + 26, 2);
  std::memcpy(&extra_len, bytes.data() + local + 28, 2);
  flipped[local + 30 + name_len + extra_len] ^= 0x01;
  refused(flipped, "/data/0 fails its CRC-32 check (the file is damaged)");
}

}  // namespace
}  // namespace swarmnav
