// The planner registry with the built-in planners: names and their order, the learned ones and their
// checkpoints, the messages that list names, ORCA's scene keys, the 2-D world's factory.
#include "planners/registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "planners/factory.h"
#include "planners/orca_planner.h"

namespace swarmnav {
namespace {

using Names = std::vector<std::string>;

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PlannerRegistry, BuiltinsInTheirOrder) {
  EXPECT_EQ(PlannerNames(), (Names{"orca", "rvo", "pca", "swarmnav", "rl-rvo", "rl-rvo-ours"}));
  EXPECT_EQ(PlannerNames(true), (Names{"swarmnav", "rl-rvo", "rl-rvo-ours"}));
  EXPECT_EQ(PlannerNames(false), (Names{"orca", "rvo", "pca"}));
  EXPECT_EQ(PlannerChoices(), "orca | rvo | pca | swarmnav | rl-rvo | rl-rvo-ours");
  EXPECT_EQ(PlannerChoices(","), "orca,rvo,pca,swarmnav,rl-rvo,rl-rvo-ours");
}

TEST(PlannerRegistry, LearnedPlannersAndTheirCheckpoints) {
  const PlannerInfo* s = FindPlanner("swarmnav");
  const PlannerInfo* a = FindPlanner("rl-rvo");
  const PlannerInfo* o = FindPlanner("rl-rvo-ours");
  ASSERT_TRUE(s && a && o);
  EXPECT_TRUE(s->learned && a->learned && o->learned);
  EXPECT_EQ(s->default_checkpoint, "models/policies/swarmnav.pt");
  EXPECT_EQ(a->default_checkpoint, "models/policies/rl_rvo_authors.pt");
  EXPECT_EQ(o->default_checkpoint, "models/policies/rl_rvo.pt");
  EXPECT_EQ(o->title, "RL-RVO (ours)");
  const PlannerInfo* orca = FindPlanner("orca");
  ASSERT_NE(orca, nullptr);
  EXPECT_FALSE(orca->learned);
  EXPECT_EQ(orca->default_checkpoint, "");
  EXPECT_EQ(orca->keys, (Names{"orca/time_horizon", "orca/time_horizon_obstacle"}));
  EXPECT_TRUE(IsLearnedMethod("rl-rvo"));
  EXPECT_FALSE(IsLearnedMethod("pca"));
  EXPECT_FALSE(IsLearnedMethod("nope"));
  EXPECT_EQ(FindPlanner("ORCA"), nullptr);  // names are exact
  EXPECT_EQ(FindPlanner(""), nullptr);
}

TEST(PlannerRegistry, JoinNames) {
  EXPECT_EQ(JoinNames({}), "");
  EXPECT_EQ(JoinNames({"a"}), "a");
  EXPECT_EQ(JoinNames({"a", "b"}), "a or b");
  EXPECT_EQ(JoinNames({"a", "b", "c"}), "a, b or c");
  EXPECT_EQ(JoinNames({"a", "b", "c"}, ", ", ", "), "a, b, c");
}

TEST(PlannerRegistry, MessagesListTheRegisteredNames) {
  EXPECT_EQ(Message([] { RequirePlanner("orcaa", "--method", "method"); }),
            "--method: unknown method 'orcaa' (expected orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours)");
  EXPECT_EQ(RequirePlanner("pca", "--planner").name, "pca");
  EXPECT_EQ(Message([] { RefusePolicyUnlessLearned("orca", "--method", "methods"); }),
            "--policy and --method orca cannot be combined: a checkpoint is for the learned methods (swarmnav, "
            "rl-rvo, rl-rvo-ours)");
  EXPECT_EQ(Message([] { RefusePolicyUnlessLearned("swarmnav", "--planner", "planners"); }), "accepted");
  EXPECT_EQ(Message([] { MakeGeometricPlanner("swarmnav", Config{}); }),
            "--method: unknown method 'swarmnav' (expected orca, rvo or pca)");
}

TEST(PlannerRegistry, HelpHasALinePerPlannerInOneColumn) {
  const std::string help = PlannerHelp();
  // "  " + the longest name (rl-rvo-ours, 11 characters) + "  ": descriptions start at column 15.
  EXPECT_EQ(help.find("  orca         optimal reciprocal collision avoidance"), 0u);
  EXPECT_NE(help.find("\n  rl-rvo-ours  RL-RVO retrained"), std::string::npos);
  EXPECT_NE(help.find("; default checkpoint models/policies/rl_rvo_authors.pt\n"), std::string::npos);
  EXPECT_EQ(std::count(help.begin(), help.end(), '\n'), 6);
}

// A MuJoCo scene's swarmnav/orca/* keys set ORCA's horizons; <= 0 keeps OrcaParams' own (2 s).
TEST(PlannerRegistry, OrcaReadsItsSceneKeys) {
  PlannerArgs args;
  args.config.world.dt = 0.05;
  args.keys = {{"orca/time_horizon", 3.0}, {"orca/time_horizon_obstacle", 0.0}};
  const auto planner = FindPlanner("orca")->make(args);
  const auto* orca = dynamic_cast<const OrcaPlanner*>(planner.get());
  ASSERT_NE(orca, nullptr);
  EXPECT_EQ(orca->params().time_horizon, 3.0);
  EXPECT_EQ(orca->params().time_horizon_obstacle, 2.0);
  EXPECT_EQ(orca->params().time_step, 0.05);
  args.keys.clear();  // the 2-D world gives none
  const auto plain = FindPlanner("orca")->make(args);
  EXPECT_EQ(dynamic_cast<const OrcaPlanner*>(plain.get())->params().time_horizon, 2.0);
}

// A planner that reports the checkpoint it was loaded from, for the loader below.
class Recorded final : public Planner {
 public:
  explicit Recorded(std::string path) : path_(std::move(path)) {}
  std::string name() const override { return path_; }
  void Plan(std::span<const LocalView>, std::span<Vec2>) override {}

 private:
  std::string path_;
};

TEST(PlannerRegistry, WorldFactoryLoadsALearnedPlannersCheckpointWithTheHostsLoader) {
  int loads = 0;
  const CheckpointLoader loader = [&loads](const std::string& path, const Config& config) {
    ++loads;
    EXPECT_EQ(config.world.dt, 0.2);
    return std::make_unique<Recorded>(path);
  };
  Config config;
  config.world.dt = 0.2;
  const auto factory = MakeWorldPlannerFactory("rl-rvo", "/no/such/file.pt", config, "--method", loader);
  EXPECT_EQ(loads, 1);  // once when made: a bad checkpoint surfaces before any trial
  EXPECT_EQ(factory()->name(), "/no/such/file.pt");  // absolute: ResolveDataPath keeps it
  EXPECT_EQ(loads, 2);
  const auto by_default = MakeWorldPlannerFactory("rl-rvo", "", config, "--method", loader);
  const std::string path = by_default()->name();
  const std::string tail = "models/policies/rl_rvo_authors.pt";
  ASSERT_GE(path.size(), tail.size());
  EXPECT_EQ(path.substr(path.size() - tail.size()), tail);
}

TEST(PlannerRegistry, WorldFactoryRefusals) {
  EXPECT_EQ(Message([] { MakeWorldPlannerFactory("swarmnav", "", Config{}, "--methods", {}); }),
            "--methods: 'swarmnav' needs the learned policy, but this build has no libtorch");
  EXPECT_EQ(Message([] { MakeWorldPlannerFactory("rvo", "x.pt", Config{}, "--method", {}); }),
            "--policy and --method rvo cannot be combined: a checkpoint is for the learned methods (swarmnav, "
            "rl-rvo, rl-rvo-ours)");
  EXPECT_EQ(Message([] { MakeWorldPlannerFactory("foo", "", Config{}, "--methods", {}); }),
            "--methods: unknown method 'foo' (expected orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours)");
  EXPECT_EQ(MakeWorldPlannerFactory("pca", "", Config{}, "--method", {})()->name(), "pca");
}

// Tables made from the registry copy it once, so a registration after a read is refused.
TEST(PlannerRegistry, RegisteringAfterAReadIsRefused) {
  PlannerNames();
  PlannerInfo late;
  late.name = "late";
  late.make = [](const PlannerArgs&) -> std::unique_ptr<Planner> { return nullptr; };
  const std::string m = Message([&] { RegisterPlanner(late); });
  EXPECT_NE(m.find("RegisterPlanner('late'): the planner registry was read already"), std::string::npos) << m;
  EXPECT_EQ(FindPlanner("late"), nullptr);
}

}  // namespace
}  // namespace swarmnav
