// Every committed model compiles; committed generated files equal the generators' output (the layout
// generator's; for real_corridor and examples/warehouse their YAML spec's, sim/scene_spec_yaml.h); every
// scene steps 10 s (pedestrians walking, cars driven straight at 0.3 m/s into one another) without MuJoCo
// warnings, NaN, state resets or contact/constraint buffer overflow; scene <custom> keys are consistent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/config.h"
#include "sim/car_mjcf.h"
#include "sim/car_names.h"
#include "sim/car_spec.h"
#include "sim/mj_model.h"
#include "sim/scene.h"
#include "sim/scene_config.h"
#include "sim/scene_spec_yaml.h"
#include "sim/step_check.h"

namespace swarmnav {
namespace {

const std::string kRoot = SWARMNAV_SOURCE_DIR;
const std::string kUrdf = kRoot + "/models/cars/ackermann_car.urdf";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Models, EveryModelFileCompiles) {
  int count = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kRoot + "/models")) {
    if (e.path().extension() != ".xml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(LoadModel(e.path().string()));
    ++count;
  }
  // ackermann_car.xml, pedestrian.xml, 4 real-world scenes, 12 Table II scenes.
  EXPECT_GE(count, 18);
}

TEST(Models, CarXmlIsTheGeneratorsOutput) {
  const std::string committed = ReadFile(kRoot + "/models/cars/ackermann_car.xml");
  EXPECT_EQ(committed, CarModelXml(CarSpecFromUrdf(kUrdf), "ackermann_car.urdf"))
      << "regenerate: models/scenes/regenerate.sh";
}

TEST(Models, PedestrianXmlIsTheGeneratorsOutput) {
  EXPECT_EQ(ReadFile(kRoot + "/models/obstacles/pedestrian.xml"), PedestrianModelXml())
      << "regenerate: models/scenes/regenerate.sh";
}

TEST(Models, UrdfNumbers) {
  const CarSpec s = CarSpecFromUrdf(kUrdf);
  // The paper's cars are 0.3 m x 0.2 m.
  EXPECT_DOUBLE_EQ(s.shell_size[0], 0.30);
  EXPECT_DOUBLE_EQ(s.shell_size[1], 0.20);
  EXPECT_DOUBLE_EQ(s.wheelbase, 0.20);  // 0.10 - (-0.10)
  EXPECT_DOUBLE_EQ(s.track, 0.17);      // 0.085 - (-0.085)
  EXPECT_DOUBLE_EQ(s.wheel_radius, 0.04);
  EXPECT_DOUBLE_EQ(s.steer_limit, 0.5);
  // Scan plane above the wheel tops (0.04 + 0.04 = 0.08) and inside the shell (0.085 .. 0.185).
  EXPECT_GT(s.lidar_height, s.axle_height + s.wheel_radius);
  EXPECT_GT(s.lidar_height, s.shell_center[2] - s.shell_size[2] / 2);
  EXPECT_LT(s.lidar_height, s.shell_center[2] + s.shell_size[2] / 2);
  // 0.6 m/s needs 0.6 / 0.04 = 15 rad/s at the rear wheels, within the 20 rad/s limit.
  EXPECT_GE(s.wheel_speed_limit * s.wheel_radius, s.v_max);
}

// The shipped car's outline and limits are the onboard layers' defaults, so writing them changes no run.
TEST(Models, ShippedCarsOutlineIsTheOnboardDefaults) {
  const CarSpec s = CarSpecFromUrdf(kUrdf);
  const CarOutline o = OutlineOf(s);
  const SafetyFilterParams safety;
  const GoalApproachParams approach;
  EXPECT_DOUBLE_EQ(o.half_length, safety.half_length);  // the 0.3 m shell; the wheels reach 0.1 + 0.04
  EXPECT_DOUBLE_EQ(o.half_width, safety.half_width);    // the 0.2 m shell; the wheels 0.085 + 0.015
  EXPECT_DOUBLE_EQ(o.wheel_half_width, safety.wheel_half_width);
  EXPECT_DOUBLE_EQ(o.half_length, approach.half_length);
  EXPECT_DOUBLE_EQ(AvoidanceRadius(o), TableI{}.R_c);
  // 20 rad/s x 0.04 m = 0.8 m/s and 0.6 / (0.2 / tan 0.5 + 0.085) = 1.33 rad/s: the paper's limits stand.
  EXPECT_DOUBLE_EQ(s.v_max, 0.6);
  EXPECT_DOUBLE_EQ(s.omega_max, 1.1);
  EXPECT_NEAR(MinTurnRadius(s), 0.2 / std::tan(0.5) + 0.085, 1e-12);
}

// Another URDF's car (tests/sim/data/long_car.urdf) gets its own outline and limits in the scene.
TEST(Models, AnotherCarsOutlineAndLimitsAreItsOwn) {
  const CarSpec s = CarSpecFromUrdf(kRoot + "/tests/sim/data/long_car.urdf");
  const CarOutline o = OutlineOf(s);
  EXPECT_DOUBLE_EQ(o.half_length, 0.35);  // the 0.7 m shell (the wheels reach 0.25 + 0.08 = 0.33)
  EXPECT_DOUBLE_EQ(o.half_width, 0.21);   // the wheels: 0.36 / 2 + 0.06 / 2 (the shell 0.2)
  EXPECT_DOUBLE_EQ(o.wheel_half_width, 0.03);
  // R_c + hypot(0.35, 0.21) - hypot(0.15, 0.10) = 0.3 + 0.408167 - 0.180278.
  EXPECT_NEAR(AvoidanceRadius(o), 0.527889, 1e-6);
  // v_max = min(0.6, 12 x 0.08 = 0.96); omega_max = min(1.1, 0.6 / (0.5 / tan 0.5 + 0.18) = 0.547823).
  EXPECT_DOUBLE_EQ(s.v_max, 0.6);
  EXPECT_NEAR(s.omega_max, 0.547823, 1e-6);
  EXPECT_DOUBLE_EQ(s.a_max, 0.5);
  SceneSpec spec;
  spec.layout = "circle";
  spec.cars = 4;
  spec.map_size = 8;
  const std::string xml = SceneXml(spec, s);
  for (const char* line : {"<numeric name=\"swarmnav/safety/half_length\" data=\"0.35\"/>",
                           "<numeric name=\"swarmnav/safety/half_width\" data=\"0.21\"/>",
                           "<numeric name=\"swarmnav/safety/wheel_half_width\" data=\"0.03\"/>",
                           "<numeric name=\"swarmnav/approach/half_length\" data=\"0.35\"/>",
                           "<numeric name=\"swarmnav/sensing/radius\" data=\"0.527889",
                           "<numeric name=\"swarmnav/car/limits\" data=\"0.6 0.547823"})
    EXPECT_NE(xml.find(line), std::string::npos) << line;
}

struct SceneCase {
  const char* file;
  const char* layout;
  int cars, pedestrians, static_obstacles;
  double map;
  const char* walk;
  const char* policy = nullptr;  // --policy, when not SceneSpec's default
  const char* spec = nullptr;    // the YAML spec regenerate.sh generates the file from, if any
};

// The committed scenes and the options models/scenes/regenerate.sh gives them (all seed 1).
const SceneCase kScenes[] = {
    {"real_random", "random", 4, 0, 4, 5, "random"},
    {"real_corridor", "corridor", 4, 0, 4, 5, "random", "models/policies/swarmnav_stage6.pt",
     "models/scenes/real_corridor.yaml"},
    {"real_circle_static", "circle", 4, 0, 4, 5, "random"},
    {"real_circle_pedestrians", "circle", 4, 2, 0, 5, "waypoints"},
    {"circle_5x5_r5_o0", "circle", 5, 0, 0, 5, "random"},
    {"circle_5x5_r10_o0", "circle", 10, 0, 0, 5, "random"},
    {"circle_5x5_r10_o2", "circle", 10, 2, 0, 5, "random"},
    {"circle_10x10_r10_o0", "circle", 10, 0, 0, 10, "random"},
    {"circle_10x10_r10_o5", "circle", 10, 5, 0, 10, "random"},
    {"circle_10x10_r10_o10", "circle", 10, 10, 0, 10, "random"},
    {"circle_10x10_r20_o5", "circle", 20, 5, 0, 10, "random"},
    {"circle_20x20_r20_o0", "circle", 20, 0, 0, 20, "random"},
    {"circle_20x20_r20_o5", "circle", 20, 5, 0, 20, "random"},
    {"circle_20x20_r20_o10", "circle", 20, 10, 0, 20, "random"},
    {"circle_20x20_r20_o20", "circle", 20, 20, 0, 20, "random"},
    {"circle_20x20_r30_o10", "circle", 30, 10, 0, 20, "random"},
};

SceneSpec Spec(const SceneCase& c) {
  SceneSpec s;
  s.layout = c.layout;
  s.cars = c.cars;
  s.pedestrians = c.pedestrians;
  s.static_obstacles = c.static_obstacles;
  s.map_size = c.map;
  s.seed = 1;
  s.walk = c.walk;
  s.command = SceneCommand(s);
  if (c.policy) {  // `swarmnav scene` appends the options given on its command line
    s.policy = c.policy;
    s.command += std::string(" --policy ") + c.policy;
  }
  return s;
}

class Scene : public ::testing::TestWithParam<SceneCase> {
 protected:
  std::string Path() const { return kRoot + "/models/scenes/" + GetParam().file + ".xml"; }
};

// What `swarmnav scene --spec <rel> -o ...` writes (rel: the spec's path from the repository root).
std::string SpecSceneXml(const std::string& rel) {
  SceneSpecFile f = ReadSceneSpecFile(kRoot + "/" + rel, CarSpecFromUrdf(kUrdf));
  f.settings.command = "swarmnav scene --spec " + rel;
  return SceneXml(f.settings, f.layout, f.car);
}

// The scene without its header comment (everything up to the first "-->\n").
std::string WithoutHeader(const std::string& xml) {
  const size_t end = xml.find("-->\n");
  return end == std::string::npos ? xml : xml.substr(end + 4);
}

TEST_P(Scene, IsTheGeneratorsOutput) {
  const SceneCase& c = GetParam();
  EXPECT_EQ(ReadFile(Path()), c.spec ? SpecSceneXml(c.spec) : SceneXml(Spec(c), CarSpecFromUrdf(kUrdf)))
      << "regenerate: models/scenes/regenerate.sh";
}

TEST_P(Scene, CustomKeysDescribeTheRun) {
  const SceneCase& c = GetParam();
  MjModelPtr m = LoadModel(Path());
  const SceneConfig cfg = SceneConfig::FromModel(m.get(), Path());
  EXPECT_EQ(cfg.layout, c.layout);
  EXPECT_DOUBLE_EQ(cfg.map_size, c.map);
  ASSERT_EQ(static_cast<int>(cfg.agents.size()), c.cars);
  EXPECT_EQ(static_cast<int>(cfg.pedestrians.size()), c.pedestrians);
  EXPECT_EQ(static_cast<int>(cfg.static_obstacles.size()), c.static_obstacles);
  EXPECT_EQ(cfg.lidar_rays, 72);
  EXPECT_DOUBLE_EQ(cfg.lidar_range, 4.0);
  EXPECT_DOUBLE_EQ(cfg.control_rate, 10.0);
  // pos, quat, vel, gyro + 2 steer jointpos + 2 wheel jointvel per car (the LiDAR's 72 rays are sites
  // the plugin casts, no rangefinders); 2 per pedestrian.
  EXPECT_EQ(m->nsensor, c.cars * 8 + 2 * c.pedestrians);
  for (int k = 0; k < 72; ++k) {
    char ray[32];
    std::snprintf(ray, sizeof ray, "car0_lidar_%02d", k);
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, ray), 0) << ray;
  }
  MjDataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  for (size_t i = 0; i < cfg.agents.size(); ++i) {
    const CarNames n{cfg.agents[i]};
    // The goal site sits at the goal key.
    const int site = mj_name2id(m.get(), mjOBJ_SITE, (cfg.agents[i] + "_goal").c_str());
    ASSERT_GE(site, 0);
    EXPECT_NEAR(d->site_xpos[3 * site], cfg.goals[i].x, 1e-9);
    EXPECT_NEAR(d->site_xpos[3 * site + 1], cfg.goals[i].y, 1e-9);
    // The car starts facing its goal: chassis x axis (column 0 of xmat) along goal - start.
    const int body = mj_name2id(m.get(), mjOBJ_BODY, n.Chassis().c_str());
    const double* x = d->xpos + 3 * body;
    const double* R = d->xmat + 9 * body;
    const double gx = cfg.goals[i].x - x[0], gy = cfg.goals[i].y - x[1], len = std::hypot(gx, gy);
    EXPECT_NEAR(R[0] * gx / len + R[3] * gy / len, 1.0, 1e-6) << n.prefix;
    for (const std::string& act : {n.ActSteerFL(), n.ActSteerFR(), n.ActDriveRL(), n.ActDriveRR()})
      EXPECT_GE(mj_name2id(m.get(), mjOBJ_ACTUATOR, act.c_str()), 0) << act;
  }
}

TEST_P(Scene, Steps10sWithoutWarnings) {
  MjModelPtr m = LoadModel(Path());
  CheckOptions opt;
  opt.seconds = 10.0;
  opt.drive_speed = 0.3;  // 5 x 5 circles: the cars meet in the centre after ~8 s and push
  const CheckReport r = CheckModel(m.get(), opt, Path());
  EXPECT_EQ(r.steps, 2500);  // 10 s / 4 ms (sim/car_mjcf.h kSimTimestep)
  EXPECT_NEAR(r.sim_time, 10.0, 1e-6);
  EXPECT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems[0]);
  EXPECT_LT(r.max_ncon, r.nconmax);
  EXPECT_LT(r.max_nefc, r.njmax);
}

INSTANTIATE_TEST_SUITE_P(Committed, Scene, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<SceneCase>& info) { return std::string(info.param.file); });

// The corridor's spec describes the corridor layout: its scene is the layout generator's byte for byte,
// but for the header comment, which names the command.
TEST(SceneSpecFile, RealCorridorSpecIsTheCorridorLayout) {
  const SceneCase& corridor = kScenes[1];
  ASSERT_STREQ(corridor.file, "real_corridor");
  const std::string from_spec = SpecSceneXml(corridor.spec);
  const std::string from_layout = SceneXml(Spec(corridor), CarSpecFromUrdf(kUrdf));
  EXPECT_EQ(WithoutHeader(from_spec), WithoutHeader(from_layout));
  EXPECT_EQ(from_spec.rfind("<!-- SwarmNav scene, generated by `swarmnav scene --spec models/scenes/real_corridor.yaml`.\n", 0), 0u);
  EXPECT_EQ(from_layout.rfind("<!-- SwarmNav scene, generated by `swarmnav scene --layout corridor --cars 4 --pedestrians 0 "
                              "--static-obstacles 4 --map 5 --seed 1 --policy models/policies/swarmnav_stage6.pt`.\n", 0),
            0u);
  EXPECT_GT(WithoutHeader(from_spec).size(), 10000u);  // the header is all that was cut
}

// The user-style example: the committed scene is its spec's output, it carries the spec's names and key,
// and it steps 10 s with the cars driven into one another without MuJoCo warnings.
TEST(SceneSpecFile, WarehouseExample) {
  const std::string path = kRoot + "/models/scenes/examples/warehouse.xml";
  EXPECT_EQ(ReadFile(path), SpecSceneXml("models/scenes/examples/warehouse.yaml"))
      << "regenerate: models/scenes/regenerate.sh";
  MjModelPtr m = LoadModel(path);
  const SceneConfig cfg = SceneConfig::FromModel(m.get(), path);
  EXPECT_EQ(cfg.layout, "custom");
  EXPECT_EQ(cfg.agents, (std::vector<std::string>{"picker_a", "picker_b", "car2", "car3"}));
  EXPECT_EQ(cfg.pedestrians, (std::vector<std::string>{"worker", "visitor"}));
  EXPECT_EQ(cfg.static_obstacles.size(), 3u);
  const std::string xml = ReadFile(path);
  EXPECT_NE(xml.find("<numeric name=\"swarmnav/sensing/max_neighbors\" data=\"6\"/>"), std::string::npos);
  CheckOptions opt;
  opt.seconds = 10.0;
  opt.drive_speed = 0.3;
  const CheckReport r = CheckModel(m.get(), opt, path);
  EXPECT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems[0]);
  EXPECT_EQ(r.steps, 2500);  // 10 s / 4 ms
}

TEST(SceneGenerator, SameSeedSameSceneOtherSeedOtherScene) {
  const CarSpec car = CarSpecFromUrdf(kUrdf);
  SceneSpec s;
  s.layout = "random";
  s.cars = 6;
  s.pedestrians = 2;
  s.static_obstacles = 3;
  s.seed = 7;
  const std::string a = SceneXml(s, car);
  EXPECT_EQ(a, SceneXml(s, car));
  s.seed = 8;
  EXPECT_NE(a, SceneXml(s, car));
}

TEST(SceneGenerator, RefusesBadSpecs) {
  const CarSpec car = CarSpecFromUrdf(kUrdf);
  SceneSpec s;
  s.layout = "spiral";
  EXPECT_THROW(SceneXml(s, car), InputError);
  s = SceneSpec{};
  s.cars = 0;
  EXPECT_THROW(SceneXml(s, car), InputError);
  s = SceneSpec{};
  s.walk = "dance";
  EXPECT_THROW(SceneXml(s, car), InputError);
}

}  // namespace
}  // namespace swarmnav
