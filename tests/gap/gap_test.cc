// The gap study builds the same episode in both worlds and is deterministic in its seeds.
#include "gap/gap_study.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../plugin/test_scenes.h"
#include "plugin/plugin_config.h"
#include "sim/custom_section.h"
#include "sim/mj_model.h"
#include "sim/scene_config.h"

namespace swarmnav {
namespace {

PluginConfig ConfigOf(const std::string& scene, uint64_t seed) {
  MjModelPtr m = LoadModel(scene);
  CustomKeys k = ReadCustomKeys(m.get(), scene);
  ApplyOptions("planner=orca;seed=" + std::to_string(seed), k);
  return PluginConfigFromKeys(k);
}

RolloutResult RunOrca(const std::string& scene, uint64_t seed) {
  RolloutOptions o;
  o.scene = scene;
  o.planner = "orca";
  o.seed = seed;
  o.seconds = 2.0;
  return RunRollout(o);
}

// real_circle_pedestrians, seed 3, 2 s at 10 Hz: the 2-D episode has the 4 cars at the MuJoCo run's
// first control-step poses (the start jitter of seed 3 included), the scene's goals, and the 2
// pedestrians walking their recorded tracks, 20 entries each; the world steps at the 0.1 s control
// period with the car's limits, the cars discs of the safety rectangle's half-length 0.15 m.
TEST(GapStudy, TwoDEpisodeIsTheMujocoRunsEpisode) {
  const std::string scene = testing::kRoot + "/models/scenes/real_circle_pedestrians.xml";
  const RolloutResult r = RunOrca(scene, 3);
  const PluginConfig pc = ConfigOf(scene, 3);
  const TwoDEpisode e = MakeTwoDEpisode(r, pc, scene, false);
  MjModelPtr m = LoadModel(scene);
  const SceneConfig sc = SceneConfig::FromModel(m.get(), scene);
  ASSERT_EQ(e.scenario.robots.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const RolloutResult::Row& first = r.trajectory[i];  // the first control step's car rows come first
    ASSERT_FALSE(first.pedestrian);
    ASSERT_EQ(first.agent, i);
    EXPECT_EQ(e.scenario.robots[i].start, (Vec2{first.x, first.y}));
    EXPECT_EQ(e.scenario.robots[i].heading, first.heading);
    EXPECT_EQ(e.scenario.robots[i].goal, sc.goals[i]);
    EXPECT_EQ(e.scenario.robots[i].radius, 0.15);
  }
  ASSERT_EQ(e.scenario.dynamic_obstacles.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    std::vector<Vec2> track;
    for (const RolloutResult::Row& row : r.trajectory)
      if (row.pedestrian && row.agent == k) track.push_back({row.x, row.y});
    EXPECT_EQ(track.size(), 20u);
    EXPECT_EQ(e.scenario.dynamic_obstacles[k].track, track);
    EXPECT_EQ(e.scenario.dynamic_obstacles[k].radius, 0.15);  // the pedestrian capsule's radius
  }
  EXPECT_TRUE(e.scenario.static_obstacles.empty());
  EXPECT_EQ(e.scenario.time_limit, 2.0);
  EXPECT_DOUBLE_EQ(e.config.world.dt, 0.1);
  EXPECT_TRUE(e.config.world.ackermann());
  EXPECT_EQ(e.config.world.car_max_speed, 0.6);
  EXPECT_FALSE(MakeTwoDEpisode(r, pc, scene, true).config.world.ackermann());
  // The static scene's 4 obstacle cylinders become 4 discs of their radii.
  const std::string statics = testing::kRoot + "/models/scenes/real_circle_static.xml";
  const TwoDEpisode es = MakeTwoDEpisode(RunOrca(statics, 3), ConfigOf(statics, 3), statics, false);
  MjModelPtr ms = LoadModel(statics);
  ASSERT_EQ(es.scenario.static_obstacles.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const int g = mj_name2id(ms.get(), mjOBJ_GEOM, ("obstacle" + std::to_string(k)).c_str());
    ASSERT_GE(g, 0);
    EXPECT_EQ(es.scenario.static_obstacles[k].shape, StaticObstacle::Shape::kDisc);
    EXPECT_EQ(es.scenario.static_obstacles[k].radius, ms->geom_size[3 * g]);
  }
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The same seeds give the same gap.json whatever the thread count; other seeds another one (the scenes
// carry noise and jitter).
TEST(GapStudy, JsonIsDeterministicInTheSeed) {
  GapOptions o;
  o.scenes = {testing::kRoot + "/models/scenes/real_random.xml"};
  o.seeds = 1;
  o.planner = "orca";
  o.seconds = 3.0;
  const std::string dir = testing::ScratchDir() + "/gap_det";
  std::filesystem::remove_all(dir);
  o.seeds = 2;
  o.threads = 2;
  WriteGapStudy(RunGapStudy(o), dir + "/a", "test a");
  o.threads = 1;  // the runs in another order: the same file
  WriteGapStudy(RunGapStudy(o), dir + "/b", "test a");
  o.first_seed = 2;
  WriteGapStudy(RunGapStudy(o), dir + "/c", "test a");
  const std::string a = Slurp(dir + "/a/gap.json");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, Slurp(dir + "/b/gap.json"));
  EXPECT_NE(a, Slurp(dir + "/c/gap.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/a/real_random_overlay.png"));
  EXPECT_NE(Slurp(dir + "/a/gap.md").find("| Success rate |"), std::string::npos);
}

TEST(GapStudy, RefusesBadOptions) {
  GapOptions o;
  EXPECT_THROW(RunGapStudy(o), InputError);  // no scene
  o.scenes = {testing::kRoot + "/models/scenes/real_random.xml"};
  o.seeds = 0;
  EXPECT_THROW(RunGapStudy(o), InputError);
  o.seeds = 1;
  o.threads = 0;
  EXPECT_THROW(RunGapStudy(o), InputError);
}

}  // namespace
}  // namespace swarmnav
