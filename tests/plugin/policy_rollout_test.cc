// Scene regression with the scenes' policy (their swarmnav/policy key: models/policies/swarmnav.pt) in
// the loop: headless rollouts of the real-world scenes with LiDAR-only perception and the sensor noise
// of media/realworld_swarmnav.md, asserting success (every car at its goal), zero collisions, a healthy
// simulation and no car faster on average than its v_max, for fixed seeds. The seeds are ones for
// which the run succeeds today; the success rate over seeds 1..20 per scene is
// media/realworld_swarmnav.md (not 100%: see issue #5).
#include <gtest/gtest.h>

#include "plugin/rollout.h"
#include "policy/policy_planner.h"
#include "test_scenes.h"

namespace swarmnav {
namespace {

const char* kNoise = "lidar/noise=0.01;localization/position_sigma=0.01;localization/heading_sigma=0.01";

RolloutResult RunPolicy(const std::string& scene, uint64_t seed) {
  RolloutOptions o;
  o.scene = testing::kRoot + "/models/scenes/" + scene + ".xml";
  o.planner = "swarmnav";
  o.seed = seed;
  o.seconds = 30.0;
  o.extra_options = kNoise;
  // The policy the scene names in its swarmnav/policy key (relative to the repository root).
  o.planner_factory = [](const PluginConfig& pc) {
    return LoadPolicyPlanner(testing::kRoot + "/" + pc.policy, pc.planner_config);
  };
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
TEST(PolicySceneRollout, RealCircleStatic) { for (uint64_t s : {1, 4}) ExpectSuccess("real_circle_static", s); }
TEST(PolicySceneRollout, RealCirclePedestrians) {
  for (uint64_t s : {1, 2}) ExpectSuccess("real_circle_pedestrians", s);
}
// real_corridor: no seed of 1..20 succeeds with the policy today (media/realworld_swarmnav.md, issue #5),
// so there is no fixed seed to hold it to; the ORCA test holds the corridor scene to one that does.

}  // namespace
}  // namespace swarmnav
