// The MuJoCo back-end of the trainer (plugin/mujoco_vec_env.h): it runs the episode the plugin's own policy
// planner runs, its results do not depend on the thread count, seeds vary its episodes, and a few PPO
// epochs of fine-tuning in MuJoCo run end to end and change the parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <fstream>
#include <torch/torch.h>

#include "plugin/engine_plugin.h"
#include "plugin/mujoco_host.h"
#include "plugin/mujoco_vec_env.h"
#include "policy/checkpoint.h"
#include "policy/fast_policy.h"
#include "policy/network.h"
#include "policy/policy_planner.h"
#include "policy/trainer.h"
#include "sim/mj_model.h"
#include "test_scenes.h"

namespace swarmnav {
namespace {

namespace fs = std::filesystem;

const std::string kPolicy = "models/policies/swarmnav_statics.pt";
const char* kLayersOff = "safety/enabled=0;keep_right/enabled=0;escape/enabled=0;approach/enabled=0";

std::string Scene(const std::string& name) { return testing::kRoot + "/models/scenes/" + name + ".xml"; }

PolicyConfig MujocoConfig(const std::vector<std::string>& scenes) {
  PolicyConfig pc = LoadPolicyConfig(testing::kRoot + "/models/configs/swarmnav_mujoco.yaml");
  pc.stages.resize(1);
  pc.stages[0].scenes = scenes;
  return pc;
}

// The positions of every car of world 0 after each of `steps` steps with the actor's mean action.
std::vector<Vec2> MeanActionRun(MujocoVecEnv& env, FastPolicy& policy, int steps) {
  std::vector<float> actions(static_cast<size_t>(env.slots()) * 2), rewards;
  std::vector<uint8_t> dones;
  std::vector<Vec2> positions;
  const int cars = static_cast<int>(env.host(0).config().agents.size());
  for (int t = 0; t < steps; ++t) {
    policy.Mean(env.obs(), env.slots(), actions);
    env.Step(actions, rewards, dones);
    for (int i = 0; i < cars; ++i) positions.push_back(env.host(0).TruePose(i).position);
  }
  return positions;
}

// The back-end's observation and action path is PolicyPlanner's: stepped with the actor's mean action it
// drives the cars exactly as the plugin hosting the same checkpoint does (same seed, same options), up
// to the first arrival (after which the back-end parks a car and the planner does not).
TEST(MujocoVecEnv, MeanActionsReplayThePolicyPlannersEpisode) {
  const PolicyConfig pc = MujocoConfig({Scene("real_random")});
  StageParams stage = pc.stages[0];
  stage.scene_options = kLayersOff;
  stage.friction_min = stage.friction_max = stage.mass_min = stage.mass_max = 1.0;
  MujocoVecEnv env(pc, stage, {1, 42, 1, 0});
  FastPolicy policy(LoadPolicyWeights(testing::kRoot + "/" + kPolicy));
  const int steps = 25;  // 2.5 s: every car still driving
  const std::vector<Vec2> trained = MeanActionRun(env, policy, steps);

  MjModelPtr m = LoadModel(Scene("real_random"));
  HostOptions ho;
  ho.options = std::string(kLayersOff) + ";planner=swarmnav";
  const Config base = pc.base;
  ho.planner_factory = [&](const PluginConfig&) { return LoadPolicyPlanner(testing::kRoot + "/" + kPolicy, base); };
  MjDataPtr d = MakeEngineData(m.get(), ho);
  MujocoHost* host = EnginePluginHost(m.get(), d.get());
  host->SetSplitControl(true);
  ResetEngineRun(m.get(), d.get(), env.episode_seed(0));  // as the back-end starts its episode
  const int cars = static_cast<int>(host->config().agents.size());
  std::vector<Vec2> planned;
  auto end_step = [&] {
    if (host->control_pending()) host->FinishControl();
    mj_step2(m.get(), d.get());
  };
  for (int t = 0; t < steps; ++t) {
    // Up to the perception of control step t + 1, where the back-end's Step returns.
    for (;;) {
      mj_step1(m.get(), d.get());
      const bool due = host->control_pending();
      if (due && host->control_steps() == t + 1) {
        for (int i = 0; i < cars; ++i) planned.push_back(host->TruePose(i).position);
        end_step();
        break;
      }
      end_step();
    }
  }
  ASSERT_EQ(planned.size(), trained.size());
  double moved = 0.0;
  for (size_t k = 0; k < planned.size(); ++k) {
    EXPECT_EQ(planned[k].x, trained[k].x) << "sample " << k;
    EXPECT_EQ(planned[k].y, trained[k].y) << "sample " << k;
    if (k >= static_cast<size_t>(cars)) moved = std::max(moved, Norm(trained[k] - trained[k % cars]));
  }
  EXPECT_GT(moved, 0.3);  // the cars drove (not a comparison of two parked swarms)
}


// Everything a run of `steps` steps with fixed pseudo-random actions produces: observations, rewards, dones.
std::vector<float> Trace(const PolicyConfig& pc, const StageParams& stage, const EnvRequest& request, int steps) {
  MujocoVecEnv env(pc, stage, request);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<float> actions(static_cast<size_t>(env.slots()) * 2), rewards, trace;
  std::vector<uint8_t> dones;
  for (int t = 0; t < steps; ++t) {
    for (float& a : actions) a = u(rng);
    env.Step(actions, rewards, dones);
    trace.insert(trace.end(), env.obs().begin(), env.obs().end());
    trace.insert(trace.end(), rewards.begin(), rewards.end());
    for (uint8_t dn : dones) trace.push_back(dn);
  }
  const EpisodeStats st = env.TakeStats();
  trace.push_back(static_cast<float>(st.robots));
  return trace;
}

TEST(MujocoVecEnv, SameSeedSameRunForEveryThreadCountOtherSeedOtherRun) {
  const PolicyConfig pc = MujocoConfig({Scene("real_circle_pedestrians"), Scene("real_corridor")});
  const StageParams& stage = pc.stages[0];  // the shipped options: layers off, friction and mass randomised
  const std::vector<float> one = Trace(pc, stage, {4, 9, 1, 0}, 20);
  EXPECT_EQ(one, Trace(pc, stage, {4, 9, 2, 0}, 20));
  EXPECT_NE(one, Trace(pc, stage, {4, 10, 2, 0}, 20));
}

// Domain randomisation draws a friction and mass factor per episode from the stage's ranges.
TEST(MujocoVecEnv, RandomisedEpisodesDifferFromTheNominalOnes) {
  PolicyConfig pc = MujocoConfig({Scene("real_random")});
  StageParams nominal = pc.stages[0];
  nominal.friction_min = nominal.friction_max = nominal.mass_min = nominal.mass_max = 1.0;
  StageParams heavy = nominal;
  heavy.mass_min = heavy.mass_max = 2.0;
  EXPECT_NE(Trace(pc, nominal, {1, 3, 1, 0}, 15), Trace(pc, heavy, {1, 3, 1, 0}, 15));
}

// A world stops after EnvRequest::episodes_per_world episodes: every episode ends (time limit at the
// latest) and the statistics count each world's once.
TEST(MujocoVecEnv, EvaluationWorldsStopAfterTheirEpisodes) {
  const PolicyConfig pc = MujocoConfig({Scene("real_random")});
  MujocoVecEnv env(pc, pc.stages[0], {2, 1, 2, 1});
  std::vector<float> actions(static_cast<size_t>(env.slots()) * 2, 0.0f), rewards;  // Δv = 0: the cars stay put
  std::vector<uint8_t> dones;
  EpisodeStats total;
  const int limit = static_cast<int>(std::ceil(env.host(0).config().time_limit * 10.0)) + 2;
  for (int t = 0; t < limit; ++t) {
    env.Step(actions, rewards, dones);
    const EpisodeStats s = env.TakeStats();
    total.episodes += s.episodes;
    total.successes += s.successes;
    total.robots += s.robots;
  }
  EXPECT_EQ(total.episodes, 2);
  EXPECT_EQ(total.successes, 0);  // nobody moved, nobody arrived
  EXPECT_EQ(total.robots, 8);     // 2 worlds × 4 cars, each ended by the time limit
  for (uint8_t a : env.active()) EXPECT_EQ(a, 0);
}

// Fine-tuning in MuJoCo end to end: two PPO epochs from the shipped checkpoint in two worlds, then the
// stage-end evaluation on the scenes; the parameters move and the log has both epochs.
TEST(MujocoFineTune, AFewEpochsRunAndChangeTheParameters) {
  const fs::path dir = fs::temp_directory_path() / ("swarmnav_mujoco_finetune_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(testing::kRoot + "/models/configs/swarmnav_mujoco.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto set = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  set("rollout_steps: 64", "rollout_steps: 8");
  set("minibatches: 8", "minibatches: 2");
  set("update_epochs: 10", "update_epochs: 2");
  set("eval_trials: 20", "eval_trials: 2");
  set("epochs: 600", "epochs: 2");
  set("envs: 10 ", "envs: 2 ");
  set("lr_scale: 0.3", "lr_scale: 10");
  const std::string config = (dir / "tiny_mujoco.yaml").string();
  std::ofstream(config) << text;
  TrainOptions opt;
  opt.config_path = config;
  opt.out_dir = (dir / "run").string();
  opt.init_checkpoint = testing::kRoot + "/" + kPolicy;
  opt.seed = 3;
  opt.threads = 2;
  opt.quiet = true;
  opt.mujoco_env = MakeMujocoVecEnv;
  const TrainResult r = RunTraining(opt);
  ASSERT_EQ(r.epochs.size(), 2u);
  EXPECT_GT(r.epochs[0].env_steps, 0);
  EXPECT_GE(r.epochs[1].eval_success, 0.0);  // the stage end evaluates in MuJoCo
  EXPECT_LE(r.epochs[1].eval_success, 1.0);
  ActorCritic init = LoadCheckpoint(opt.init_checkpoint), tuned = LoadCheckpoint(r.final_checkpoint);
  bool changed = false;
  for (const auto& kv : init->named_parameters())
    changed = changed || !torch::equal(kv.value(), tuned->named_parameters()[kv.key()]);
  EXPECT_TRUE(changed);
  EXPECT_EQ(ReadSidecar(r.final_checkpoint).init_from, opt.init_checkpoint);

  // A scene that does not load is refused before anything is written.
  set("models/scenes/real_random.xml", "models/scenes/no_such_scene.xml");
  std::ofstream(config) << text;
  opt.out_dir = (dir / "refused").string();
  try {
    RunTraining(opt);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_scene.xml"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "refused"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarmnav
