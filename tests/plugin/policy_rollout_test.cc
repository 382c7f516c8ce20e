// Scene regression with the scenes' policy (their swarmnav/policy key: models/policies/swarmnav_stage6.pt for
// the corridor, swarmnav_statics.pt for the others) in the loop: headless rollouts of the real-world scenes with
// LiDAR-only perception and the scenes' own sensor noise and start jitter (media/realworld_swarmnav.md), asserting success (every
// car at its goal), zero collisions, a healthy simulation and no car faster on average than its v_max,
// for fixed seeds. The seeds are ones for which the run succeeds today; the success rate over seeds
// 1..20 per scene is media/realworld_swarmnav.md (not 100%: see issue #5).
#include <gtest/gtest.h>

#include <string>

#include "plugin/rollout.h"
#include "plugin/swarmnav_mujoco.h"
#include "plugin/policy_factory.h"
#include "sim/mj_model.h"
#include "test_scenes.h"

namespace swarmnav {
namespace {

RolloutResult RunPolicy(const std::string& scene, uint64_t seed) {
  RolloutOptions o;
  o.scene = testing::kRoot + "/models/scenes/" + scene + ".xml";
  o.planner = "swarmnav";
  o.seed = seed;
  o.seconds = 30.0;
  o.planner_factory = MakePolicyOrDefaultPlanner;  // the policy the scene names in swarmnav/policy
  return RunRollout(o);
}

void ExpectSuccess(const std::string& scene, uint64_t seed) {
  const RolloutResult r = RunPolicy(scene, seed);
  EXPECT_EQ(r.planner, "swarmnav");
  EXPECT_TRUE(r.success) << scene << " seed " << seed;
  EXPECT_EQ(r.collisions, 0) << scene << " seed " << seed;
  EXPECT_EQ(r.health, "");
  for (const AgentResult& a : r.agents) {
    EXPECT_TRUE(a.reached) << scene << " " << a.name;
    EXPECT_LE(a.average_speed, 0.6 + 0.02) << a.name;  // never faster than the car's v_max
  }
}

TEST(PolicySceneRollout, RealRandom) { for (uint64_t s : {1, 2}) ExpectSuccess("real_random", s); }
TEST(PolicySceneRollout, RealCorridor) { for (uint64_t s : {2, 13}) ExpectSuccess("real_corridor", s); }
TEST(PolicySceneRollout, RealCircleStatic) { for (uint64_t s : {7, 8}) ExpectSuccess("real_circle_static", s); }
TEST(PolicySceneRollout, RealCirclePedestrians) {
  for (uint64_t s : {1, 2}) ExpectSuccess("real_circle_pedestrians", s);
}

// Any MuJoCo host gets the policy through the engine plugin: libswarmnav_mujoco.so loads the checkpoint
// the scene names. Stepping the circle with two pedestrians for 30 s with plain mj_step, seed 1, brings
// every car to its goal, as RunRollout does for that seed.
TEST(PluginCApiPolicy, TheSceneCheckpointDrivesTheCarsToTheirGoals) {
  MjModelPtr m = LoadModel(testing::kRoot + "/models/scenes/real_circle_pedestrians.xml");
  MjDataPtr d = MakeData(m.get());
  char err[512] = "untouched";
  const std::string options = "planner=swarmnav;seed=1";
  swarmnav_handle* h = swarmnav_attach(m.get(), d.get(), options.c_str(), err, sizeof err);
  ASSERT_NE(h, nullptr) << err;
  while (d->time < 30.0) mj_step(m.get(), d.get());
  for (int i = 0; i < swarmnav_agents(h); ++i) EXPECT_EQ(swarmnav_at_goal(h, i), 1) << "car " << i;
  swarmnav_detach(h);
}

TEST(PluginCApiPolicy, AMissingCheckpointIsRefusedNamingTheFile) {
  MjModelPtr m = LoadModel(testing::kRoot + "/models/scenes/real_random.xml");
  MjDataPtr d = MakeData(m.get());
  char err[512] = "";
  EXPECT_EQ(swarmnav_attach(m.get(), d.get(), "planner=swarmnav;policy=/nonexistent/p.pt", err, sizeof err), nullptr);
  EXPECT_NE(std::string(err).find("/nonexistent/p"), std::string::npos) << err;
}

}  // namespace
}  // namespace swarmnav
