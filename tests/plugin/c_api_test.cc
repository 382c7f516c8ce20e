#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugin/swarmnav_mujoco.h"
#include "sim/mj_model.h"
#include "sim/scene_config.h"
#include "test_scenes.h"

namespace swarmnav {
namespace {

// The library's engine plugin drives the scene inside plain mj_step; the C ABI reads its state.
TEST(PluginCApi, AttachStepDetach) {
  const std::string scene = testing::kRoot + "/models/scenes/real_random.xml";
  MjModelPtr m = LoadModel(scene);
  MjDataPtr d = MakeData(m.get());
  char err[256] = "untouched";
  swarmnav_handle* h = swarmnav_attach(m.get(), d.get(), "planner=orca;seed=1", err, sizeof err);
  ASSERT_NE(h, nullptr) << err;
  EXPECT_STREQ(err, "");
  EXPECT_EQ(swarmnav_agents(h), 4);
  // 1 s of the scene's physics steps (4 ms: 250).
  const int second = static_cast<int>(std::lround(1.0 / m->opt.timestep));
  for (int k = 0; k < second; ++k) mj_step(m.get(), d.get());
  EXPECT_NEAR(d->time, 1.0, 1e-9);
  EXPECT_EQ(swarmnav_at_goal(h, 0), 0);  // goals are metres away
  EXPECT_EQ(swarmnav_at_goal(h, 99), 0);
  // swarmnav_reset (the run seed into plugin_state, then mj_resetData): control resumes at t = 0 and
  // drives the same as the first time (same seed, same state → same qpos after 1 s); a plain
  // mj_resetData keeps the seed, so it does the same.
  std::vector<double> qpos(d->qpos, d->qpos + m->nq);
  swarmnav_reset(h, 1);
  EXPECT_EQ(d->time, 0.0);
  for (int k = 0; k < second; ++k) mj_step(m.get(), d.get());
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(d->qpos[i], qpos[i]) << i;
  mj_resetData(m.get(), d.get());
  for (int k = 0; k < second; ++k) mj_step(m.get(), d.get());
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(d->qpos[i], qpos[i]) << i;
  swarmnav_detach(h);
}

TEST(PluginCApi, AttachFailureReportsTheError) {
  const std::string scene = testing::kRoot + "/models/scenes/real_random.xml";
  MjModelPtr m = LoadModel(scene);
  MjDataPtr d = MakeData(m.get());
  char err[256];
  EXPECT_EQ(swarmnav_attach(m.get(), d.get(), "perception/alpha=5", err, sizeof err), nullptr);
  EXPECT_NE(std::string(err).find("alpha"), std::string::npos) << err;
  // A number key given as text through the C ABI's options: refused naming the option (issue #18).
  EXPECT_EQ(swarmnav_attach(m.get(), d.get(), "perception/gate=abc", err, sizeof err), nullptr);
  EXPECT_NE(std::string(err).find("option \"perception/gate\" (--set or the host's options) must be a number, got 'abc'"),
            std::string::npos)
      << err;
  EXPECT_EQ(swarmnav_attach(m.get(), d.get(), "planner=nonsense", err, sizeof err), nullptr);
  EXPECT_NE(std::string(err).find("nonsense"), std::string::npos) << err;
  EXPECT_EQ(swarmnav_attach(nullptr, d.get(), "", err, sizeof err), nullptr);
  // A model without the plugin instance (the bare car) has nothing to attach to.
  MjModelPtr car = LoadModel(testing::kRoot + "/models/cars/ackermann_car.xml");
  MjDataPtr cd = MakeData(car.get());
  EXPECT_EQ(swarmnav_attach(car.get(), cd.get(), "", err, sizeof err), nullptr);
  EXPECT_NE(std::string(err).find("no swarmnav.swarm plugin instance"), std::string::npos) << err;
  swarmnav_handle* h = swarmnav_attach(m.get(), d.get(), "", nullptr, 0);  // a NULL error buffer is fine
  EXPECT_NE(h, nullptr);
  swarmnav_detach(h);
}

// Each agent's name, true pose, velocity and goal, its collided flag and the run's metrics as JSON.
TEST(PluginCApi, AgentStateCollisionsAndMetrics) {
  const std::string scene = testing::kRoot + "/models/scenes/real_random.xml";
  MjModelPtr m = LoadModel(scene);
  MjDataPtr d = MakeData(m.get());
  const SceneConfig cfg = SceneConfig::FromModel(m.get(), scene);
  char err[256];
  swarmnav_handle* h = swarmnav_attach(m.get(), d.get(), "planner=orca;seed=1", err, sizeof err);
  ASSERT_NE(h, nullptr) << err;
  double pose[3], vel[2], goal[2];
  for (int i = 0; i < 4; ++i) {
    EXPECT_STREQ(swarmnav_agent_name(h, i), ("car" + std::to_string(i)).c_str());
    ASSERT_EQ(swarmnav_agent_goal(h, i, goal), 0);
    EXPECT_EQ(goal[0], cfg.goals[i].x);  // the scene's swarmnav/goal/car<i>
    EXPECT_EQ(goal[1], cfg.goals[i].y);
  }
  EXPECT_EQ(swarmnav_agent_name(h, 4), nullptr);
  EXPECT_EQ(swarmnav_agent_pose(h, -1, pose), -1);
  EXPECT_EQ(swarmnav_agent_velocity(nullptr, 0, vel), -1);
  ASSERT_EQ(swarmnav_agent_pose(h, 0, pose), 0);
  const double x0 = pose[0], y0 = pose[1];
  for (int k = 0; k < static_cast<int>(std::lround(3.0 / m->opt.timestep)); ++k) mj_step(m.get(), d.get());  // 3 s
  ASSERT_EQ(swarmnav_agent_pose(h, 0, pose), 0);
  ASSERT_EQ(swarmnav_agent_velocity(h, 0, vel), 0);
  // Moving at up to the car's 0.6 m/s: it covered more than 0.3 m in 3 s (a 1 s ramp), less than 1.8 m.
  const double moved = std::hypot(pose[0] - x0, pose[1] - y0);
  EXPECT_GT(moved, 0.3);
  EXPECT_LT(moved, 1.8 + 1e-6);
  EXPECT_LE(std::hypot(vel[0], vel[1]), 0.6 + 0.02);
  EXPECT_GT(std::hypot(vel[0], vel[1]), 0.1);
  EXPECT_EQ(swarmnav_collided(h, 0), 0);  // ORCA seed 1 succeeds with no collision
  const nlohmann::json j = nlohmann::json::parse(swarmnav_metrics_json(h));
  EXPECT_EQ(j["schema"], "swarmnav.capi.metrics");
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_NEAR(j["time"].get<double>(), 3.0, 1e-9);
  EXPECT_EQ(j["control_steps"], 30);  // 10 Hz for 3 s
  ASSERT_EQ(j["agents"].size(), 4u);
  EXPECT_EQ(j["agents"][0]["name"], "car0");
  EXPECT_EQ(j["agents"][0]["x"].get<double>(), pose[0]);
  EXPECT_EQ(j["agents"][0]["goal"][0].get<double>(), cfg.goals[0].x);
  EXPECT_EQ(j["collided"], 0);
  swarmnav_detach(h);
}

// Cars that can no longer see each other (no safety filter, a 1 cm avoidance radius) collide in the
// circle with two pedestrians: their collided flags turn on and stay on until a reset.
TEST(PluginCApi, CollidedFlagsTurnOnAndAResetClearsThem) {
  const std::string scene = testing::kRoot + "/models/scenes/real_circle_pedestrians.xml";
  MjModelPtr m = LoadModel(scene);
  MjDataPtr d = MakeData(m.get());
  char err[256];
  swarmnav_handle* h =
      swarmnav_attach(m.get(), d.get(), "planner=orca;seed=3;safety/range=0;sensing/radius=0.01", err, sizeof err);
  ASSERT_NE(h, nullptr) << err;
  int collided = 0;
  for (int k = 0; k < 10000 && collided == 0; ++k) {  // up to 20 s
    mj_step(m.get(), d.get());
    for (int i = 0; i < 4; ++i) collided += swarmnav_collided(h, i);
  }
  EXPECT_GT(collided, 0);
  EXPECT_GT(nlohmann::json::parse(swarmnav_metrics_json(h))["collided"].get<int>(), 0);
  swarmnav_reset(h, 3);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(swarmnav_collided(h, i), 0);
  swarmnav_detach(h);
}

}  // namespace
}  // namespace swarmnav
