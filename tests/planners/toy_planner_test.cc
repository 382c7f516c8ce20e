// Adding a planner is one registration: main() below registers "toy-straight" (it drives straight at the
// goal) as a program that brings its own planner would, and every list of planner names shows it — the
// CLI's --method / --planner choices and help, the unknown-name messages, the scene-key table — and the
// 2-D world runs it through the same factory the CLI uses (the plugin and the scene generator too, where
// the build has MuJoCo). Its own binary: the registration must come before anything reads the registry.
#include <gtest/gtest.h>

#include <stdexcept>

#include "eval/evaluation.h"
#include "keys/key_reader.h"
#include "keys/scene_keys.h"
#include "planners/factory.h"
#include "planners/registry.h"
#ifdef SWARMNAV_TEST_PLUGIN
#include "plugin/planner_factory.h"
#include "plugin/plugin_config.h"
#include "sim/scene.h"
#endif

namespace swarmnav {
namespace {

class ToyStraight final : public Planner {
 public:
  std::string name() const override { return "toy-straight"; }
  void Plan(std::span<const LocalView> views, std::span<Vec2> v) override {
    for (size_t i = 0; i < views.size(); ++i) v[i] = views[i].pref_velocity;
  }
};

PlannerInfo Toy() {
  PlannerInfo p;
  p.name = "toy-straight";
  p.title = "Toy";
  p.description = "drives straight at the goal";
  p.make = [](const PlannerArgs&) { return std::make_unique<ToyStraight>(); };
  return p;
}

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "accepted";
}

// First in this file: registrations refused before anything has read the registry (a refused one
// neither adds an entry nor freezes the registry).
TEST(ToyPlanner, InvalidRegistrationsAreRefused) {
  auto refused = [](PlannerInfo p, const std::string& why) {
    const std::string m = Message([&] { RegisterPlanner(p); });
    EXPECT_NE(m.find(why), std::string::npos) << m;
  };
  refused(Toy(), "RegisterPlanner('toy-straight'): a planner of that name is registered already");
  PlannerInfo p = Toy();
  p.name = "orca";
  refused(p, "RegisterPlanner('orca'): a planner of that name is registered already");
  for (const char* bad : {"", "toy straight", "toy,straight"}) {
    p.name = bad;
    refused(p, "a name is one or more of A-Z a-z 0-9 _ . -");
  }
  p = Toy();
  p.name = "toy-2";
  p.make = nullptr;
  refused(p, "RegisterPlanner('toy-2'): no factory");
  p = Toy();
  p.name = "toy-2";
  p.learned = true;
  refused(p, "a learned planner needs a default checkpoint");
  p.learned = false;
  p.default_checkpoint = "toy.pt";
  refused(p, "a default checkpoint is for a learned planner");
}

TEST(ToyPlanner, InTheCliChoicesAndHelp) {
  EXPECT_EQ(PlannerChoices(), "orca | rvo | pca | swarmnav | rl-rvo | rl-rvo-ours | toy-straight");
  EXPECT_EQ(PlannerNames(false), (std::vector<std::string>{"orca", "rvo", "pca", "toy-straight"}));
  // The longest name is now toy-straight (12 characters): descriptions start at column 16.
  EXPECT_NE(PlannerHelp().find("\n  toy-straight  drives straight at the goal\n"), std::string::npos);
  EXPECT_NE(PlannerHelp().find("  orca          optimal"), std::string::npos);
  EXPECT_EQ(FindPlanner("toy-2"), nullptr);  // the refused registrations above added nothing
}

TEST(ToyPlanner, InTheUnknownNameMessages) {
  EXPECT_EQ(Message([] { MakeWorldPlannerFactory("toy-strait", "", Config{}, "--method", {}); }),
            "--method: unknown method 'toy-strait' (expected orca, rvo, pca, swarmnav, rl-rvo, rl-rvo-ours or "
            "toy-straight)");
  EXPECT_EQ(Message([] { RequirePlanner("x", "--planner"); }),
            "--planner: unknown planner 'x' (expected orca, rvo, pca, swarmnav, rl-rvo, rl-rvo-ours or toy-straight)");
  EXPECT_EQ(Message([] { MakeGeometricPlanner("x", Config{}); }),
            "--method: unknown method 'x' (expected orca, rvo, pca or toy-straight)");
  // Not learned: a checkpoint does not go with it.
  EXPECT_EQ(Message([] { MakeWorldPlannerFactory("toy-straight", "p.pt", Config{}, "--method", {}); }),
            "--policy and --method toy-straight cannot be combined: a checkpoint is for the learned methods "
            "(swarmnav, rl-rvo, rl-rvo-ours)");
}

CustomKeys SceneWithPlanner(const std::string& planner) {
  CustomKeys k;
  k.source = "scene.xml";
  k.text["swarmnav/agents"] = "car0";
  k.numeric["swarmnav/goal/car0"] = {1.0, 2.0};
  k.numeric["swarmnav/car/wheelbase"] = {0.2};
  k.numeric["swarmnav/car/track"] = {0.17};
  k.numeric["swarmnav/car/wheel_radius"] = {0.04};
  k.numeric["swarmnav/car/steer_limit"] = {0.5};
  k.text["swarmnav/planner"] = planner;
  return k;
}

TEST(ToyPlanner, InTheSceneKeyTable) {
  const SceneKey* key = FindSceneKey("planner");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->choices,
            (std::vector<std::string>{"orca", "rvo", "pca", "swarmnav", "rl-rvo", "rl-rvo-ours", "toy-straight"}));
  const CustomKeys k = SceneWithPlanner("toy-straight");
  EXPECT_EQ(KeyReader(k).Text("planner"), "toy-straight");
  EXPECT_EQ(Message([] { ValidateKeys(SceneWithPlanner("toy-strait")); }),
            "scene.xml: <custom> key \"swarmnav/planner\" must be orca, rvo, pca, swarmnav, rl-rvo, rl-rvo-ours or "
            "toy-straight, not 'toy-strait'");
  EXPECT_NE(SceneKeysMarkdown().find("`toy-straight`"), std::string::npos);
}

// Every planner's own keys (PlannerInfo::keys) are declared in the scene-key table.
TEST(ToyPlanner, EveryPlannersKeysAreDeclared) {
  for (const std::string& name : PlannerNames())
    for (const std::string& key : FindPlanner(name)->keys) EXPECT_NO_THROW(DeclaredKey(key)) << name << ": " << key;
}

// The 2-D world through the CLI's factory path. One robot from (5, 0) to (-5, 0) at v_max = 1.5 m/s,
// 0.15 m per step, is within R_goal = 0.2 m after ceil((10 - 0.2) / 0.15) = 66 steps: 9.9 m. Four robots
// on the circle all drive at the centre and collide there.
TEST(ToyPlanner, DrivesA2DEpisode) {
  const Config config;
  const auto factory = MakeWorldPlannerFactory("toy-straight", "", config, "--method", {});
  EXPECT_EQ(factory()->name(), "toy-straight");
  EvalSpec spec;
  spec.scenario = {"circle", 10.0, 1, 0, 0};
  spec.trials = 2;
  spec.threads = 1;
  const EvalResult one = RunEvaluation("toy-straight", spec, config, factory);
  EXPECT_EQ(one.success_rate, 1.0);
  EXPECT_NEAR(one.avg_distance, 9.9, 1e-9);
  EXPECT_NEAR(one.avg_speed, 1.5, 1e-9);
  ASSERT_EQ(one.trials.size(), 2u);
  EXPECT_EQ(one.trials[0].steps, 66);
  spec.scenario.robots = 4;
  const EvalResult four = RunEvaluation("toy-straight", spec, config, factory);
  EXPECT_EQ(four.collision_rate, 1.0);
  EXPECT_EQ(four.trials[0].failure, "robot");
}

#ifdef SWARMNAV_TEST_PLUGIN
// The MuJoCo side: the scene's planner key selects it, the plugin's default factory makes it, and it is
// not learned (so the planner is told the measured velocity); the scene generator accepts it.
TEST(ToyPlanner, InThePluginAndTheSceneGenerator) {
  const PluginConfig pc = PluginConfigFromKeys(SceneWithPlanner("toy-straight"));
  EXPECT_EQ(pc.planner, "toy-straight");
  EXPECT_FALSE(pc.self_velocity_command);
  EXPECT_EQ(MakeDefaultPlanner(pc)->name(), "toy-straight");
  SceneSpec s;
  s.planner = "toy-straight";
  EXPECT_NO_THROW(ValidateSceneSpec(s));
  s.planner = "toy";
  EXPECT_EQ(Message([&] { ValidateSceneSpec(s); }),
            "--planner: unknown planner 'toy' (expected orca, rvo, pca, swarmnav, rl-rvo, rl-rvo-ours or toy-straight)");
}
#endif

}  // namespace
}  // namespace swarmnav

int main(int argc, char** argv) {
  swarmnav::RegisterPlanner(swarmnav::Toy());  // before anything reads the registry
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
