#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <thread>

#include "plugin/engine_plugin.h"
#include "plugin/mujoco_host.h"
#include "sim/car_names.h"
#include "test_scenes.h"

namespace swarmnav {
namespace {

// A planner that always asks for the same world-frame velocity: isolates the controller + car.
class ConstantPlanner final : public Planner {
 public:
  explicit ConstantPlanner(Vec2 v) : v_(v) {}
  std::string name() const override { return "constant"; }
  void Plan(std::span<const LocalView> views, std::span<Vec2> out) override {
    for (size_t i = 0; i < views.size(); ++i) out[i] = v_;
  }

 private:
  Vec2 v_;
};

struct OneCar {
  MjModelPtr m;
  MjDataPtr d;
  MujocoHost* host = nullptr;  // the scene's engine plugin host of d
  double heading0 = 0.0;
  Vec2 start;
};

// One car of the circle layout, commanded `v` expressed in its initial heading frame (x forward).
OneCar MakeOneCar(Vec2 v_car_frame) {
  OneCar c;
  HostOptions o;
  o.source = "one_car.xml";
  o.options = "planner=orca";  // the generated scene names the policy; the planner below replaces it
  c.m = LoadEngineModelFromString(testing::GeneratedSceneXml("circle", 1), o);
  c.d = MakeEngineData(c.m.get(), o);  // a first data, only to read the start pose
  mj_kinematics(c.m.get(), c.d.get());
  // Initial heading from the chassis quaternion (yaw only).
  const int body = mj_name2id(c.m.get(), mjOBJ_BODY, "car0_chassis");
  const mjtNum* q = c.d->xquat + 4 * body;
  c.heading0 = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
  c.start = {c.d->xpos[3 * body], c.d->xpos[3 * body + 1]};
  const Vec2 world = Rotated(v_car_frame, c.heading0);
  o.planner_factory = [world](const PluginConfig&) { return std::make_unique<ConstantPlanner>(world); };
  c.d = MakeEngineData(c.m.get(), o);
  c.host = EnginePluginHost(c.m.get(), c.d.get());
  return c;
}

void RunFor(OneCar& c, double seconds) {
  const double end = c.d->time + seconds;
  while (c.d->time < end - 1e-9) mj_step(c.m.get(), c.d.get());
}

// 0.5 m/s straight ahead. The controller ramps 0.05 m/s per 0.1 s control step (a_max = 0.5 m/s²), so
// the command is 0.25 m/s during 0.5–0.6 s and 0.5 m/s from 1.0 s; the distance commanded in 3 s is
// Σ_{k=1..10} 0.05k·0.1 + 2·0.5 = 0.275 + 1.0 = 1.275 m. Checked: speed ≤ 0.25 + 0.03 at 0.5 s (the
// acceleration limit holds), 0.5 ± 0.05 m/s at 3 s, distance 1.275 ± 0.1 m, heading kept within 0.05 rad.
TEST(PluginHost, CarTracksAStraightVelocityCommand) {
  OneCar c = MakeOneCar({0.5, 0.0});
  RunFor(c, 0.5);
  EXPECT_LE(Norm(c.host->TrueVelocity(0)), 0.25 + 0.03);
  RunFor(c, 2.5);
  const Vec2 v = c.host->TrueVelocity(0);
  EXPECT_NEAR(Norm(v), 0.5, 0.05);
  const Pose2 p = c.host->TruePose(0);
  EXPECT_NEAR(Norm(p.position - c.start), 1.275, 0.1);
  EXPECT_LE(std::abs(WrapAngle(p.heading - c.heading0)), 0.05);
  EXPECT_FALSE(c.host->commands()[0].reversing);
}

// 0.4 m/s to the car's left (90°): the car turns at ≤ ω_max = 1.1 rad/s until it faces the command
// (π/2 needs ≥ 1.43 s), then drives straight. After 5 s it heads within 0.1 rad of heading0 + π/2 and
// moves along it at 0.4 ± 0.05 m/s; its speed never exceeds v_max = 0.6 (+0.03).
TEST(PluginHost, CarTurnsToACommandedDirection) {
  OneCar c = MakeOneCar({0.0, 0.4});
  double max_speed = 0.0;
  for (int k = 0; k < 50; ++k) {
    RunFor(c, 0.1);
    max_speed = std::max(max_speed, Norm(c.host->TrueVelocity(0)));
  }
  const Pose2 p = c.host->TruePose(0);
  EXPECT_LE(std::abs(WrapAngle(p.heading - (c.heading0 + M_PI / 2))), 0.1);
  const Vec2 v = c.host->TrueVelocity(0);
  EXPECT_NEAR(Norm(v), 0.4, 0.05);
  EXPECT_LE(max_speed, 0.6 + 0.03);
}

// The plugin acts on control steps only (every 0.1 s = 25 physics steps of 4 ms): between two control
// steps the car moves, but its measurement (the pose it was given) and its actuator commands keep the
// values of the last control step.
TEST(PluginHost, ActsAtTheControlRateOnly) {
  OneCar c = MakeOneCar({0.5, 0.0});
  RunFor(c, 1.0);
  mj_step(c.m.get(), c.d.get());  // at t = 1.0: a control step
  ASSERT_TRUE(c.host->controlled_last_step());
  const double sensed = c.host->measurements()[0].pose.position.x;
  const std::vector<mjtNum> ctrl(c.d->ctrl, c.d->ctrl + c.m->nu);
  for (int k = 0; k < 10; ++k) {
    mj_step(c.m.get(), c.d.get());
    EXPECT_FALSE(c.host->controlled_last_step());
  }
  // 10 steps = 40 ms at 0.5 m/s: the car moved ≈ 0.02 m, its measurement and commands did not.
  EXPECT_EQ(c.host->measurements()[0].pose.position.x, sensed);
  EXPECT_EQ(std::vector<mjtNum>(c.d->ctrl, c.d->ctrl + c.m->nu), ctrl);
  EXPECT_GT(Norm(c.host->TruePose(0).position - c.host->measurements()[0].pose.position), 0.01);
  mj_forward(c.m.get(), c.d.get());  // a host's extra mj_forward in the same instant is no extra control step
  EXPECT_EQ(c.host->measurements()[0].pose.position.x, sensed);
}

// Two scenes in one process: stepping two hosts interleaved gives exactly the trajectories each gives
// alone (no shared state), for the 4-car random scene with ORCA over 3 s.
TEST(PluginHost, TwoScenesInOneProcessDoNotInterfere) {
  const std::string scene = testing::kRoot + "/models/scenes/real_random.xml";
  const HostOptions options{scene, "planner=orca;seed=4"};
  auto run_alone = [&]() {
    MjModelPtr m = LoadEngineModel(scene, options);
    MjDataPtr d = MakeEngineData(m.get(), options);
    MujocoHost* h = EnginePluginHost(m.get(), d.get());
    std::vector<Pose2> out;
    for (int i = 0; i < h->brain().size(); ++i) out.push_back(h->TruePose(i));  // start
    while (d->time < 3.0) mj_step(m.get(), d.get());
    for (int i = 0; i < h->brain().size(); ++i) out.push_back(h->TruePose(i));  // after 3 s
    return out;
  };
  const std::vector<Pose2> alone = run_alone();
  MjModelPtr ma = LoadEngineModel(scene, options), mb = LoadEngineModel(scene, options);
  MjDataPtr da = MakeEngineData(ma.get(), options), db = MakeEngineData(mb.get(), options);
  while (da->time < 3.0) {
    mj_step(ma.get(), da.get());
    mj_step(mb.get(), db.get());
  }
  const MujocoHost* a = EnginePluginHost(ma.get(), da.get());
  const MujocoHost* b = EnginePluginHost(mb.get(), db.get());
  ASSERT_EQ(alone.size(), 8u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a->TruePose(i).position, alone[4 + i].position) << i;
    EXPECT_EQ(b->TruePose(i).position, alone[4 + i].position) << i;
    EXPECT_EQ(a->TruePose(i).heading, alone[4 + i].heading) << i;
    // The cars did move: a 1 s ramp to 0.6 m/s covers 0.33 m, so well over 0.3 m in 3 s.
    EXPECT_GT(Norm(alone[4 + i].position - alone[i].position), 0.3) << i;
  }
}

// Two mjData of one mjModel, each with its own plugin host (plugin_data), stepped on two threads at
// once: the same runs as one after the other; the run seed in plugin_state and mj_resetData start
// another seeded run, and the first seed again gives the first run.
TEST(PluginHost, TwoDataOfOneModelRunOnThreadsAndReseed) {
  const std::string scene = testing::kRoot + "/models/scenes/real_random.xml";
  MjModelPtr m = LoadEngineModel(scene, HostOptions{scene, "planner=orca"});
  auto run = [&](mjData* d, uint64_t seed) {
    ResetEngineRun(m.get(), d, seed);
    while (d->time < 2.0) mj_step(m.get(), d);
    std::vector<mjtNum> q(d->qpos, d->qpos + m->nq);
    return q;
  };
  MjDataPtr d1 = MakeEngineData(m.get(), HostOptions{scene, "planner=orca"});
  MjDataPtr d2 = MakeEngineData(m.get(), HostOptions{scene, "planner=orca"});
  const std::vector<mjtNum> a = run(d1.get(), 1), b = run(d1.get(), 2), a_again = run(d1.get(), 1);
  EXPECT_EQ(a, a_again);
  EXPECT_NE(a, b);
  std::vector<mjtNum> ta, tb;
  std::thread t1([&] { ta = run(d1.get(), 1); });
  std::thread t2([&] { tb = run(d2.get(), 2); });
  t1.join();
  t2.join();
  EXPECT_EQ(ta, a);
  EXPECT_EQ(tb, b);
}

// Start jitter (swarmnav/start/*, models/scenes/README.md): each reset puts every car at its start pose
// moved by N(0, σ) in x and y, turned by N(0, σ_h), clipped to 3 σ; the same seed the same poses, another
// seed other poses; σ = 0 leaves the scene's pose exactly.
TEST(PluginHost, StartJitterMovesEachCarWithinThreeSigmaPerSeed) {
  const std::string scene = testing::kRoot + "/models/scenes/real_random.xml";
  MjModelPtr m = LoadEngineModel(scene, HostOptions{scene, "planner=orca"});
  auto starts = [&](const std::string& options) {
    MjDataPtr d = MakeEngineData(m.get(), HostOptions{scene, "planner=orca;" + options});
    const MujocoHost* h = EnginePluginHost(m.get(), d.get());
    mj_forward(m.get(), d.get());  // the poses of the state the reset left
    std::vector<Pose2> out;
    for (int i = 0; i < h->brain().size(); ++i) out.push_back(h->TruePose(i));
    return out;
  };
  const auto exact = starts("seed=1;start/position_sigma=0;start/heading_sigma=0");
  const auto exact2 = starts("seed=2;start/position_sigma=0;start/heading_sigma=0");
  const auto a = starts("seed=1;start/position_sigma=0.03;start/heading_sigma=0.05");
  const auto a2 = starts("seed=1;start/position_sigma=0.03;start/heading_sigma=0.05");
  const auto b = starts("seed=2;start/position_sigma=0.03;start/heading_sigma=0.05");
  ASSERT_EQ(exact.size(), 4u);
  double moved = 0.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(exact[i].position, exact2[i].position);  // no jitter: the seed does not move the start
    EXPECT_EQ(a[i].position, a2[i].position);          // same seed, same start
    EXPECT_EQ(a[i].heading, a2[i].heading);
    EXPECT_NE(a[i].position, b[i].position);            // another seed, another start
    const Vec2 da = a[i].position - exact[i].position;
    EXPECT_LE(std::abs(da.x), 3 * 0.03 + 1e-9);
    EXPECT_LE(std::abs(da.y), 3 * 0.03 + 1e-9);
    EXPECT_LE(std::abs(WrapAngle(a[i].heading - exact[i].heading)), 3 * 0.05 + 1e-9);
    moved += Norm(da);
  }
  EXPECT_GT(moved, 0.0);
}

// A bad configuration fails when MuJoCo creates the plugin's host (already while it compiles the
// model: its compiler makes an mjData), with one message naming the key or attribute: for a C++ host
// (LoadEngineModel) as an InputError naming the scene; for any host through MuJoCo's own error channel,
// naming the plugin instance; an attribute the plugin does not declare is MuJoCo's compiler's error.
TEST(PluginHost, BadConfigurationNamesTheKeyOrAttribute) {
  const std::string xml = testing::GeneratedSceneXml("circle", 1);
  const std::string no_goal = std::regex_replace(xml, std::regex("<numeric name=\"swarmnav/goal/car0\"[^>]*/>"), "");
  ASSERT_NE(no_goal, xml);
  try {  // a C++ host: the InputError itself, naming its source
    LoadEngineModelFromString(no_goal, HostOptions{"no_goal.xml", "planner=orca"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_goal.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("swarmnav/goal/car0"), std::string::npos) << e.what();
  }
  try {  // as any host loads it: MuJoCo's compiler creates the plugin and reports its error
    LoadModelFromString(no_goal, "no_goal.xml");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("plugin swarmnav.swarm instance 'swarmnav'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("swarmnav/goal/car0"), std::string::npos) << e.what();
  }
  auto with_config = [&](const std::string& config) {
    return std::regex_replace(xml, std::regex("<instance name=\"swarmnav\"/>"),
                              "<instance name=\"swarmnav\">" + config + "</instance>");
  };
  try {
    LoadEngineModelFromString(with_config("<config key=\"lidar/rays\" value=\"0\"/>"), HostOptions{"rays.xml", "planner=orca"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lidar/rays"), std::string::npos) << e.what();
  }
  try {
    LoadEngineModelFromString(with_config("<config key=\"lidar/rayz\" value=\"8\"/>"), HostOptions{"typo.xml", "planner=orca"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lidar/rayz"), std::string::npos) << e.what();
  }
  // A scene without the plugin instance is refused by name.
  MjModelPtr car = LoadModel(testing::kRoot + "/models/cars/ackermann_car.xml");
  try {
    MakeEngineData(car.get(), HostOptions{"ackermann_car.xml", ""});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no swarmnav.swarm plugin instance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarmnav
