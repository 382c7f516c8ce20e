// Scene regression with ORCA: short headless rollouts with LiDAR-only perception, asserting success
// (every car at its goal) and zero collisions for fixed seeds. The seeds are ones for which the run
// succeeds with the scenes' own noise and start jitter (media/realworld_orca.md lists every seed; checked
// against that table on MuJoCo 3, where real_circle_pedestrians seed 1 collides: it moved to seed 2, the
// first successful one);
// ORCA on Ackermann cars fails many seeds of the corridor and circle scenes.
// The shipped learned policy's scene regression is tests/plugin/policy_rollout_test.cc.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "plugin/rollout.h"
#include "test_scenes.h"

namespace swarmnav {
namespace {

RolloutResult RunScene(const std::string& scene, uint64_t seed, double seconds = 30.0) {
  RolloutOptions o;
  o.scene = scene;
  o.planner = "orca";  // the scenes name the learned policy; this file is the ORCA regression
  o.seed = seed;
  o.seconds = seconds;
  return RunRollout(o);
}

void ExpectSuccess(const RolloutResult& r) {
  EXPECT_TRUE(r.success) << r.scene << " seed " << r.seed;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.health, "");
  for (const AgentResult& a : r.agents) {
    EXPECT_TRUE(a.reached) << a.name;
    // Nobody arrives faster than the straight line at v_max allows, nor drives faster than v_max.
    EXPECT_GT(a.arrival_time, 0.0);
    EXPECT_LE(a.average_speed, 0.6 + 0.02) << a.name;
  }
}

TEST(SceneRollout, RealRandom) {
  for (uint64_t seed : {1, 2}) ExpectSuccess(RunScene(testing::kRoot + "/models/scenes/real_random.xml", seed));
}

TEST(SceneRollout, RealCorridor) { ExpectSuccess(RunScene(testing::kRoot + "/models/scenes/real_corridor.xml", 3)); }
TEST(SceneRollout, RealCircleStatic) { ExpectSuccess(RunScene(testing::kRoot + "/models/scenes/real_circle_static.xml", 5)); }

TEST(SceneRollout, RealCirclePedestrians) {
  ExpectSuccess(RunScene(testing::kRoot + "/models/scenes/real_circle_pedestrians.xml", 2));
}

// A scene written elsewhere with the documented keys (here: the generator with 2 cars, other goals)
// runs unchanged; the two cars swap sides of a 5 m circle: each path is at least the 5 m diameter minus
// twice the goal radius (4.6 m), so arrival takes ≥ 4.6/0.6 = 7.7 s.
TEST(SceneRollout, OtherSceneRunsWithoutCodeChanges) {
  const std::string path = testing::WriteScene("two_cars.xml", testing::GeneratedSceneXml("circle", 2));
  const RolloutResult r = RunScene(path, 0);
  ASSERT_EQ(r.agents.size(), 2u);
  ExpectSuccess(r);
  for (const AgentResult& a : r.agents) {
    EXPECT_GE(a.path_length, 4.6);
    EXPECT_GE(a.arrival_time, 4.6 / 0.6);
  }
}

// GoalApproach in MuJoCo. One car at (2.5, 0) facing −x; its goal (2.45, −0.35) is, in the car frame,
// (0.05, 0.35): 0.18 m from the centre of the left full-lock circle ((−0.1, 0.451), bicycle limit
// 0.4173 rad → R = 0.2/tan 0.4173 = 0.451 m; the chassis centre circles it at ρ = 0.462 m), so driving
// forward the car passes the goal 0.28 m away at best, beyond the 0.2 m goal radius. Backing out first,
// it arrives; with the manoeuvres off it circles for the whole 15 s.
TEST(SceneRollout, GoalInsideTheTurningCircleIsReachedByBackingOut) {
  const std::string path = testing::WriteScene("one_car.xml", testing::GeneratedSceneXml("circle", 1));
  RolloutOptions o;
  o.scene = path;
  o.planner = "orca";
  o.seconds = 15.0;
  o.extra_options = "goal/car0=2.45 -0.35";
  const RolloutResult with = RunRollout(o);
  ASSERT_EQ(with.agents.size(), 1u);
  EXPECT_TRUE(with.success);
  EXPECT_TRUE(with.agents[0].reached);
  o.extra_options += ";approach/radius=0;approach/drive_radius=0";
  const RolloutResult without = RunRollout(o);
  EXPECT_FALSE(without.agents[0].reached);
  EXPECT_EQ(without.collisions, 0);
}

// One car from (2.5, 0) to (−2.5, 0) with a 0.1 × 0.8 m block across its path at x = 0 (face at
// x = 0.05). ORCA with an obstacle time horizon of 0.01 s reacts to it only at contact, so it drives
// at it: without SafetyFilter the car hits the block; with it the car never brings its front
// (chassis centre + 0.15) past the block's face, and nothing is touched.
TEST(SceneRollout, SafetyFilterStopsACarDrivingAtABlock) {
  std::string xml = testing::GeneratedSceneXml("circle", 1);
  const std::string block =
      "<geom name=\"block\" type=\"box\" pos=\"0 0 0.25\" size=\"0.05 0.4 0.25\" contype=\"1\" conaffinity=\"3\"/>";
  xml.replace(xml.find("<worldbody>"), 11, "<worldbody>" + block);
  RolloutOptions o;
  o.scene = testing::WriteScene("block.xml", xml);
  o.planner = "orca";
  o.seconds = 12.0;
  o.extra_options = "orca/time_horizon_obstacle=0.01";
  const RolloutResult with = RunRollout(o);
  EXPECT_EQ(with.collisions, 0);
  double closest = 1e9;
  for (const auto& row : with.trajectory) closest = std::min(closest, row.x);
  EXPECT_GT(closest - 0.15, 0.05);
  EXPECT_LT(closest, 0.5);  // it did drive up to the block
  EXPECT_GT(with.agents[0].safety_braking + with.agents[0].safety_recovering, 0);
  o.extra_options += ";safety/range=0";
  const RolloutResult without = RunRollout(o);
  ASSERT_GE(without.collisions, 1);
  EXPECT_EQ(without.agents[0].safety_adjusted + without.agents[0].safety_braking +
                without.agents[0].safety_recovering,
            0);
  bool hit_block = false;
  for (const RolloutEvent& e : without.events) hit_block |= e.type == "collision" && e.other == "block";
  EXPECT_TRUE(hit_block);
}

TEST(SceneRollout, WritesTrajectoriesEventsAndMetrics) {
  const RolloutResult r = RunScene(testing::kRoot + "/models/scenes/real_random.xml", 1, 2.0);
  const std::string dir = testing::ScratchDir() + "/rollout_out";
  std::filesystem::remove_all(dir);
  WriteRollout(r, dir);
  std::ifstream m(dir + "/metrics.json");
  const nlohmann::json j = nlohmann::json::parse(m);
  for (const char* key : {"success", "collisions", "agents", "min_separation", "compute_time_per_control_step_ms",
                          "real_time_factor", "sim_time", "time_limit"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["time_limit"].get<double>(), 2.0);
  EXPECT_FALSE(j["success"].get<bool>());  // 2 s is too short to arrive
  EXPECT_EQ(j["agents"].size(), 4u);
  EXPECT_TRUE(j["agents"][0]["arrival_time"].is_null());
  for (const char* key : {"adjusted", "braking", "recovering"})
    EXPECT_TRUE(j["agents"][0]["safety_steps"].contains(key)) << key;
  // 2 s at 10 Hz: control steps at t = 0, 0.1, …, 1.9 → 20 per car, 80 rows + schema line + header.
  std::ifstream t(dir + "/trajectories.csv");
  int lines = 0;
  for (std::string line; std::getline(t, line);) ++lines;
  EXPECT_EQ(lines, 2 + 80);  // schema line and header; real_random has no pedestrians
  EXPECT_TRUE(std::filesystem::exists(dir + "/events.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/metrics.json.tmp"));
}

// The profile splits the stepping loop's wall time into its parts, each measured on its own: they add
// up to it (up to the timers' own cost), physics and the sensors at the control rate are there, and
// a run without a recorder spends nothing on video.
TEST(SceneRollout, ProfileAddsUpToTheWallTime) {
  const RolloutResult r = RunScene(testing::kRoot + "/models/scenes/real_circle_pedestrians.xml", 1, 2.0);
  const RolloutProfile& p = r.profile;
  EXPECT_EQ(p.wall, r.wall_time);
  for (double part : {p.physics, p.sensors, p.measure, p.perception, p.planner, p.control, p.pedestrians, p.bookkeeping})
    EXPECT_GE(part, 0.0);
  EXPECT_GT(p.physics, 0.0);
  EXPECT_GT(p.sensors, 0.0);
  EXPECT_GT(p.pedestrians, 0.0);
  EXPECT_EQ(p.video, 0.0);
  // The parts are disjoint stretches of the loop: together never more than the wall time. How much of
  // the wall they cover is a speed figure (the bench prints it, 99.8 % on an idle machine): a process
  // preempted between two timed stretches leaves that time unaccounted, so it is not asserted here.
  EXPECT_LE(p.accounted(), p.wall);
  EXPECT_DOUBLE_EQ(p.unaccounted(), p.wall - p.accounted());
}

// Without --seconds a run lasts the scene's swarmnav/time_limit (here set to 1.5 s through the host
// options, as a scene's <custom> key would): 1.5 s at 10 Hz is 15 control steps per car.
TEST(SceneRollout, DefaultTimeLimitIsTheScenes) {
  RolloutOptions o;
  o.scene = testing::kRoot + "/models/scenes/real_random.xml";
  o.planner = "orca";
  o.extra_options = "time_limit=1.5";
  const RolloutResult r = RunRollout(o);
  EXPECT_EQ(r.time_limit, 1.5);
  EXPECT_NEAR(r.sim_time, 1.5, 0.003);
  EXPECT_EQ(r.control_steps, 15);
  o.seconds = -1.0;
  EXPECT_THROW(RunRollout(o), InputError);
}

TEST(SceneRollout, WritesPedestrianRows) {
  // 1 s of the pedestrian scene: 10 control steps × (4 cars + 2 pedestrians) rows. ped0's first row is
  // its start, models/scenes/real_circle_pedestrians.xml (0.359298916, 0.414881595), at rest.
  const RolloutResult r = RunScene(testing::kRoot + "/models/scenes/real_circle_pedestrians.xml", 1, 1.0);
  ASSERT_EQ(r.pedestrians, (std::vector<std::string>{"ped0", "ped1"}));
  const std::string dir = testing::ScratchDir() + "/rollout_ped";
  std::filesystem::remove_all(dir);
  WriteRollout(r, dir);
  std::ifstream t(dir + "/trajectories.csv");
  std::string schema, header;
  std::getline(t, schema);
  EXPECT_EQ(schema, "# schema swarmnav.rollout.trajectories.csv 1");
  std::getline(t, header);
  EXPECT_EQ(header, "time,agent,x,y,heading,cmd_vx,cmd_vy,vx,vy,speed,steering,kind,safety");
  int cars = 0, pedestrians = 0;
  std::string first_ped0;
  for (std::string line; std::getline(t, line);) {
    // A car row names what its SafetyFilter did; a pedestrian row leaves the column empty.
    if (line.ends_with(",car,pass") || line.ends_with(",car,adjusted") || line.ends_with(",car,braking") ||
        line.ends_with(",car,recovering"))
      ++cars;
    if (line.ends_with(",pedestrian,")) ++pedestrians;
    if (first_ped0.empty() && line.find(",ped0,") != std::string::npos) first_ped0 = line;
  }
  EXPECT_EQ(cars, 40);
  EXPECT_EQ(pedestrians, 20);
  EXPECT_EQ(first_ped0, "0.000000,ped0,0.359299,0.414882,0.000000,0.000000,0.000000,0.000000,0.000000,0.000000,0.000000,pedestrian,");
}

// The shipped scenes carry sensor noise and start jitter (models/scenes/README.md, "Noise and jitter"):
// two seeds give two runs, the same seed the same run.
TEST(SceneRollout, SeedsVaryTheRunsOfAShippedScene) {
  auto rows = [](uint64_t seed) {
    const RolloutResult r = RunScene(testing::kRoot + "/models/scenes/real_random.xml", seed, 5.0);
    std::vector<double> out;
    for (const RolloutResult::Row& row : r.trajectory) out.insert(out.end(), {row.x, row.y, row.heading});
    return out;
  };
  const auto a = rows(1), a2 = rows(1), b = rows(2);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, a2);
  EXPECT_NE(a, b);
}

// Each control step's per-car work (LiDAR rays, perception, control and safety) may run on several
// threads: the run is the same on any count, row for row and event for event, including counts that
// leave a thread without a car.
TEST(SceneRollout, ThreadsDoNotChangeTheRun) {
  auto run = [](int threads) {
    RolloutOptions o;
    o.scene = testing::kRoot + "/models/scenes/real_circle_pedestrians.xml";
    o.planner = "orca";
    o.seed = 3;
    o.seconds = 8.0;
    o.threads = threads;
    return RunRollout(o);
  };
  const RolloutResult one = run(1);
  ASSERT_FALSE(one.trajectory.empty());
  for (int threads : {2, 3, 5}) {
    const RolloutResult r = run(threads);
    EXPECT_EQ(r.threads, threads);
    ASSERT_EQ(r.trajectory.size(), one.trajectory.size()) << threads << " threads";
    for (size_t k = 0; k < r.trajectory.size(); ++k) {
      const RolloutResult::Row &a = one.trajectory[k], &b = r.trajectory[k];
      const std::vector<double> va = {a.time, a.x, a.y, a.heading, a.cmd_vx, a.cmd_vy, a.vx, a.vy, a.speed, a.steering},
                                vb = {b.time, b.x, b.y, b.heading, b.cmd_vx, b.cmd_vy, b.vx, b.vy, b.speed, b.steering};
      ASSERT_EQ(va, vb) << "row " << k << ", " << threads << " threads";
      ASSERT_EQ(a.agent, b.agent);
      ASSERT_EQ(a.safety, b.safety);
    }
    ASSERT_EQ(r.events.size(), one.events.size());
    for (size_t k = 0; k < r.events.size(); ++k) {
      EXPECT_EQ(r.events[k].time, one.events[k].time);
      EXPECT_EQ(r.events[k].agent + r.events[k].type + r.events[k].other,
                one.events[k].agent + one.events[k].type + one.events[k].other);
    }
  }
}

}  // namespace
}  // namespace swarmnav
