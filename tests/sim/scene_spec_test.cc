// The YAML scene spec reader (sim/scene_spec_yaml.h): a tiny spec's exact layout and defaults, every
// field of a full spec, and one refusal per kind of bad input, each naming the file and the field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/config.h"
#include "sim/car_spec.h"
#include "sim/mj_model.h"
#include "sim/scene.h"
#include "sim/scene_config.h"
#include "sim/scene_spec_yaml.h"

namespace swarmnav {
namespace {

const std::string kRoot = SWARMNAV_SOURCE_DIR;

const CarSpec& Car() {
  static const CarSpec car = CarSpecFromUrdf(kRoot + "/models/cars/ackermann_car.urdf");
  return car;
}

SceneSpecFile Parse(const std::string& yaml) { return ParseSceneSpec(yaml, "my.yaml", Car()); }

// The message of the InputError ParseSceneSpec throws for `yaml` ("" when it accepts it).
std::string Refusal(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_REFUSED(yaml, message)                                      \
  do {                                                                     \
    const std::string got = Refusal(yaml);                                 \
    EXPECT_NE(got.find(std::string("my.yaml: ") + message), std::string::npos) \
        << "expected '" << message << "', got '" << got << "'";            \
  } while (0)

const char* kOneCar = "map: 4\ncars:\n  - {start: [-1, -1], goal: [1, 0]}\n";

TEST(SceneSpecYaml, TinySpecGivesTheExactLayoutAndTheGeneratorsDefaults) {
  const SceneSpecFile f = Parse(kOneCar);
  ASSERT_EQ(f.layout.cars.size(), 1u);
  const SceneCar& c = f.layout.cars[0];
  EXPECT_EQ(c.name, "car0");
  EXPECT_EQ(c.start, (Vec2{-1, -1}));
  EXPECT_EQ(c.goal, (Vec2{1, 0}));
  // Heading towards the goal: atan2(0 - (-1), 1 - (-1)) = atan(1/2).
  EXPECT_DOUBLE_EQ(c.yaw, 0.46364760900080611);
  EXPECT_TRUE(f.layout.obstacles.empty());
  EXPECT_TRUE(f.layout.pedestrians.empty());
  const SceneSpec& s = f.settings;
  EXPECT_EQ(s.layout, "custom");
  EXPECT_DOUBLE_EQ(s.map_size, 4.0);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_TRUE(s.keys.empty());
  EXPECT_TRUE(s.command.empty());
  EXPECT_DOUBLE_EQ(s.time_limit, 0.0);  // the default, computed by SceneXml
  // `swarmnav scene`'s defaults (SceneSpec, the CLI's --rays 72 --range 4 --noise 0.02).
  const SceneSpec d;
  EXPECT_DOUBLE_EQ(s.control_rate, 10.0);
  EXPECT_EQ(s.planner, "swarmnav");
  EXPECT_EQ(s.policy, "models/policies/swarmnav_statics.pt");
  EXPECT_EQ(s.policy, d.policy);
  EXPECT_DOUBLE_EQ(s.localization_position_sigma, 0.01);
  EXPECT_DOUBLE_EQ(s.localization_heading_sigma, 0.01);
  EXPECT_DOUBLE_EQ(s.start_position_sigma, 0.03);
  EXPECT_DOUBLE_EQ(s.start_heading_sigma, 0.05);
  EXPECT_DOUBLE_EQ(s.pedestrian_speed_spread, 0.15);
  EXPECT_DOUBLE_EQ(s.pedestrian_radius, 0.15);
  EXPECT_EQ(f.car.lidar_rays, 72);
  EXPECT_DOUBLE_EQ(f.car.lidar_range, 4.0);
  EXPECT_DOUBLE_EQ(f.car.lidar_noise, 0.02);
  // Default time limit: 4 x |(2, 1)| / 0.6 m/s + 10 s = 4 x 2.2360679775 / 0.6 + 10 = 24.9071198500 s.
  EXPECT_NEAR(DefaultTimeLimit(f.layout, f.car), 24.90711985, 1e-8);
  const std::string xml = SceneXml(s, f.layout, f.car);
  EXPECT_NE(xml.find("<numeric name=\"swarmnav/time_limit\" data=\"24.9071198\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<mujoco model=\"swarmnav_custom\">"), std::string::npos);
  EXPECT_NE(xml.find("Layout custom, 1 cars, 0 pedestrians, 0 static obstacles, 4 x 4 m arena, seed 0."), std::string::npos);
}

TEST(SceneSpecYaml, EveryFieldOfAFullSpec) {
  const SceneSpecFile f = Parse(R"(
map: 6
layout: random
seed: 12345678901234
control_rate: 20
time_limit: 30
planner: orca
policy: models/policies/swarmnav_stage6.pt
lidar: {rays: 36, range: 3, noise: 0}
noise: {position: 0.02, heading: 0.03, start_position: 0.04, start_heading: 0.06, pedestrian_speed_spread: 0.1}
pedestrian_radius: 0.2
cars:
  - {name: a_1, start: [-2, 0], goal: [2, 0], heading: 1.5}
  - {start: [2, 0], goal: [-2, 0]}
obstacles:
  - {box: {pos: [0, 2], size: [0.5, 0.1]}}
  - {cylinder: {pos: [0, -2], radius: 0.3}}
pedestrians:
  - {name: walker, start: [-1, 1], mode: waypoints, waypoints: [[-1, 1], [1, 1]], speed: 0.5}
  - {start: [1, -1]}
keys:
  safety/range: 1.0
  perception/robot_radius: [0.1, 0.3]
  sensing/self_velocity: measured
)");
  const SceneSpec& s = f.settings;
  EXPECT_EQ(s.layout, "random");
  EXPECT_DOUBLE_EQ(s.map_size, 6);
  EXPECT_EQ(s.seed, 12345678901234u);
  EXPECT_DOUBLE_EQ(s.control_rate, 20);
  EXPECT_DOUBLE_EQ(s.time_limit, 30);
  EXPECT_EQ(s.planner, "orca");
  EXPECT_EQ(s.policy, "models/policies/swarmnav_stage6.pt");
  EXPECT_EQ(f.car.lidar_rays, 36);
  EXPECT_DOUBLE_EQ(f.car.lidar_range, 3);
  EXPECT_DOUBLE_EQ(f.car.lidar_noise, 0);
  EXPECT_DOUBLE_EQ(s.localization_position_sigma, 0.02);
  EXPECT_DOUBLE_EQ(s.localization_heading_sigma, 0.03);
  EXPECT_DOUBLE_EQ(s.start_position_sigma, 0.04);
  EXPECT_DOUBLE_EQ(s.start_heading_sigma, 0.06);
  EXPECT_DOUBLE_EQ(s.pedestrian_speed_spread, 0.1);
  EXPECT_DOUBLE_EQ(s.pedestrian_radius, 0.2);
  ASSERT_EQ(f.layout.cars.size(), 2u);
  EXPECT_EQ(f.layout.cars[0].name, "a_1");
  EXPECT_DOUBLE_EQ(f.layout.cars[0].yaw, 1.5);
  EXPECT_EQ(f.layout.cars[1].name, "car1");  // the default name counts the entries
  EXPECT_DOUBLE_EQ(f.layout.cars[1].yaw, M_PI);
  ASSERT_EQ(f.layout.obstacles.size(), 2u);
  EXPECT_EQ(f.layout.obstacles[0].shape, SceneObstacle::Shape::kBox);
  EXPECT_EQ(f.layout.obstacles[0].center, (Vec2{0, 2}));
  EXPECT_EQ(f.layout.obstacles[0].half, (Vec2{0.5, 0.1}));
  EXPECT_EQ(f.layout.obstacles[1].shape, SceneObstacle::Shape::kCylinder);
  EXPECT_EQ(f.layout.obstacles[1].center, (Vec2{0, -2}));
  EXPECT_DOUBLE_EQ(f.layout.obstacles[1].radius, 0.3);
  ASSERT_EQ(f.layout.pedestrians.size(), 2u);
  const ScenePedestrian& w = f.layout.pedestrians[0];
  EXPECT_EQ(w.name, "walker");
  EXPECT_EQ(w.mode, "waypoints");
  EXPECT_EQ(w.waypoints, (std::vector<Vec2>{{-1, 1}, {1, 1}}));
  EXPECT_DOUBLE_EQ(w.speed, 0.5);
  const ScenePedestrian& r = f.layout.pedestrians[1];
  EXPECT_EQ(r.name, "ped1");
  EXPECT_EQ(r.mode, "random");  // --walk's default
  EXPECT_EQ(r.waypoints, (std::vector<Vec2>{{1, -1}}));  // its start
  EXPECT_DOUBLE_EQ(r.speed, 0.3);  // --pedestrian-speed's default
  ASSERT_EQ(s.keys.size(), 3u);
  EXPECT_EQ(s.keys[0].name, "safety/range");
  EXPECT_FALSE(s.keys[0].is_text);
  EXPECT_EQ(s.keys[0].numbers, (std::vector<double>{1.0}));
  EXPECT_EQ(s.keys[1].numbers, (std::vector<double>{0.1, 0.3}));
  EXPECT_TRUE(s.keys[2].is_text);
  EXPECT_EQ(s.keys[2].text, "measured");

  // The scene: MuJoCo compiles it and its <custom> keys are the spec's.
  const std::string xml = SceneXml(s, f.layout, f.car);
  MjModelPtr m = LoadModelFromString(xml, "full.xml");
  const SceneConfig cfg = SceneConfig::FromModel(m.get(), "full.xml");
  EXPECT_EQ(cfg.agents, (std::vector<std::string>{"a_1", "car1"}));
  EXPECT_EQ(cfg.pedestrians, (std::vector<std::string>{"walker", "ped1"}));
  EXPECT_EQ(cfg.static_obstacles, (std::vector<std::string>{"obstacle0", "obstacle1"}));
  EXPECT_DOUBLE_EQ(cfg.time_limit, 30);
  EXPECT_EQ(cfg.lidar_rays, 36);
  for (const char* line : {"<numeric name=\"swarmnav/safety/range\" data=\"1\"/>",
                           "<numeric name=\"swarmnav/perception/robot_radius\" data=\"0.1 0.3\"/>",
                           "<text name=\"swarmnav/sensing/self_velocity\" data=\"measured\"/>",
                           "<text name=\"swarmnav/ped/walker/mode\" data=\"waypoints\"/>",
                           "<numeric name=\"swarmnav/ped/walker/speed\" data=\"0.5\"/>",
                           "<numeric name=\"swarmnav/ped/walker/waypoints\" data=\"-1 1 1 1\"/>",
                           "<numeric name=\"swarmnav/ped/ped1/speed_spread\" data=\"0.1\"/>",
                           "<geom name=\"obstacle0\" class=\"swarmnav_obstacle\" type=\"box\" pos=\"0 2 0.25\" size=\"0.5 0.1 0.25\"/>",
                           "<geom name=\"obstacle1\" class=\"swarmnav_obstacle\" type=\"cylinder\" pos=\"0 -2 0.25\" size=\"0.3 0.25\"/>",
                           "<body name=\"a_1_chassis\" pos=\"-2 0 0\" euler=\"0 0 1.5\""})
    EXPECT_NE(xml.find(line), std::string::npos) << line;
}

TEST(SceneSpecYaml, RefusesSyntaxErrorsWithTheLine) {
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [1, 1]}\n", "line 3: ");
  EXPECT_REFUSED("", "(top level): expected a YAML mapping");
  EXPECT_REFUSED("- 1\n- 2\n", "(top level): expected a YAML mapping");
}

TEST(SceneSpecYaml, RefusesUnknownAndRepeatedFieldsAtEveryLevel) {
  EXPECT_REFUSED(std::string(kOneCar) + "cras: []\n", "cras: unknown field (known: map, layout,");
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [1, 1], gaol: [1, 1]}]\n",
                 "cars[0].gaol: unknown field (known in cars[0]: name, start, goal, heading)");
  EXPECT_REFUSED(std::string(kOneCar) + "lidar: {rays: 36, rangee: 3}\n", "lidar.rangee: unknown field");
  EXPECT_REFUSED(std::string(kOneCar) + "noise: {postion: 0.01}\n", "noise.postion: unknown field");
  EXPECT_REFUSED(std::string(kOneCar) + "obstacles: [{box: {pos: [0, 1], size: [0.1, 0.1], yaw: 1}}]\n",
                 "obstacles[0].box.yaw: unknown field");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [0, 1], mode: random, sped: 1}]\n",
                 "pedestrians[0].sped: unknown field");
  EXPECT_REFUSED(std::string(kOneCar) + "map: 5\n", "line 4: key 'map' appears twice (first on line 1)");
}

TEST(SceneSpecYaml, RefusesMissingRequiredFields) {
  EXPECT_REFUSED("cars: [{start: [0, 0], goal: [1, 1]}]\n", "map: required");
  EXPECT_REFUSED("map: 4\n", "cars: required");
  EXPECT_REFUSED("map: 4\ncars: []\n", "cars: must be a list of 1 to 1000 entries");
  EXPECT_REFUSED("map: 4\ncars: [{goal: [1, 1]}]\n", "cars[0].start: required");
  EXPECT_REFUSED("map: 4\ncars: [{start: [1, 1]}]\n", "cars[0].goal: required");
}

TEST(SceneSpecYaml, RefusesBadNumbers) {
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [1, 1]}, {start: [1, 1], goal: [0, 1]},"
                 " {start: [-1, -1], goal: [1]}]\n",
                 "cars[2].goal: must be a list of 2 finite numbers");
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, .nan], goal: [1, 1]}]\n", "cars[0].start: must be a list of 2 finite numbers");
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, x], goal: [1, 1]}]\n", "cars[0].start: must be a list of 2 finite numbers");
  EXPECT_REFUSED("map: .inf\ncars: [{start: [0, 0], goal: [1, 1]}]\n", "map: must be a finite number");
  EXPECT_REFUSED("map: five\ncars: [{start: [0, 0], goal: [1, 1]}]\n", "map: expected a number");
  EXPECT_REFUSED("map: 0\ncars: [{start: [0, 0], goal: [1, 1]}]\n", "map: must be a finite size in (0, 10000] m");
  EXPECT_REFUSED(std::string(kOneCar) + "control_rate: 0\n", "control_rate: must be in (0, 1000] Hz (got 0)");
  EXPECT_REFUSED(std::string(kOneCar) + "time_limit: -5\n", "time_limit: must be in (0, 1000000] s");
  EXPECT_REFUSED(std::string(kOneCar) + "seed: -1\n", "seed: must be a non-negative integer");
  EXPECT_REFUSED(std::string(kOneCar) + "seed: 1.5\n", "seed: must be a non-negative integer");
  EXPECT_REFUSED(std::string(kOneCar) + "lidar: {rays: 0}\n", "lidar.rays: must be in [1, 1000]");
  EXPECT_REFUSED(std::string(kOneCar) + "noise: {start_position: 0.5}\n", "noise.start_position: must be in [0, 0.2] m");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrian_radius: 1\n", "pedestrian_radius: must be in (0, 0.85) m");
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [1, 1], heading: 7}]\n", "cars[0].heading: must be in [-6.28318531, 6.28318531] rad");
}

TEST(SceneSpecYaml, RefusesUnknownNames) {
  EXPECT_REFUSED(std::string(kOneCar) + "layout: spiral\n", "layout: must be circle, random, corridor or custom, not 'spiral'");
  EXPECT_REFUSED(std::string(kOneCar) + "planner: orcaa\n", "planner: must be orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours, not 'orcaa'");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [0, 1], mode: dance}]\n",
                 "pedestrians[0].mode: must be random or waypoints, not 'dance'");
}

TEST(SceneSpecYaml, RefusesPointsOutsideTheArena) {
  EXPECT_REFUSED("map: 4\ncars: [{start: [2.5, 0], goal: [1, 1]}]\n",
                 "cars[0].start: (2.5 0) lies outside the 4 x 4 m arena: |x| and |y| must be <= 2 m");
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [1, -3]}]\n", "cars[0].goal: (1 -3) lies outside the 4 x 4 m arena");
  EXPECT_REFUSED(std::string(kOneCar) + "obstacles: [{box: {pos: [1.8, 0], size: [0.3, 0.1]}}]\n",
                 "obstacles[0].box: reaches outside the 4 x 4 m arena");
  EXPECT_REFUSED(std::string(kOneCar) + "obstacles: [{cylinder: {pos: [0, 1.9], radius: 0.2}}]\n",
                 "obstacles[0].cylinder: reaches outside the 4 x 4 m arena");
  // A pedestrian walks within the arena less its radius (sim/pedestrian_driver.h reflects there).
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [1.9, 1], mode: random}]\n",
                 "pedestrians[0].start: (1.9 1) lies outside the 4 x 4 m arena: |x| and |y| must be <= 1.85 m");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [0, 1], mode: waypoints, waypoints: [[0, 1], [0, 5]]}]\n",
                 "pedestrians[0].waypoints[1]: (0 5) lies outside");
}

TEST(SceneSpecYaml, RefusesBadObstacles) {
  EXPECT_REFUSED(std::string(kOneCar) + "obstacles: [{box: {pos: [0, 1], size: [0, 0.1]}}]\n",
                 "obstacles[0].box.size: half extents must be > 0");
  EXPECT_REFUSED(std::string(kOneCar) + "obstacles: [{cylinder: {pos: [0, 1], radius: 0}}]\n",
                 "obstacles[0].cylinder.radius: must be in (0, 2] m");
  EXPECT_REFUSED(std::string(kOneCar) + "obstacles: [{sphere: {pos: [0, 1], radius: 1}}]\n",
                 "obstacles[0].sphere: unknown field (known in obstacles[0]: box, cylinder)");
  EXPECT_REFUSED(std::string(kOneCar) + "obstacles: [{box: {pos: [0, 1], size: [1, 1]}, cylinder: {pos: [0, 1], radius: 1}}]\n",
                 "obstacles[0]: must be {box: {pos: [x, y], size: [half_x, half_y]}} or {cylinder:");
  EXPECT_REFUSED(std::string(kOneCar) + "obstacles: [{box: {pos: [0, 1]}}]\n", "obstacles[0].box: must be {box:");
}

TEST(SceneSpecYaml, RefusesOverlaps) {
  // Starts 0.1 m apart; a car needs its footprint, hypot(0.2 + 2 x 0.04, 0.17 + wheel width).
  const double footprint = CarFootprint(Car());
  EXPECT_GT(footprint, 0.3);
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [1, 1]}, {start: [0.1, 0], goal: [-1, 1]}]\n",
                 "cars[1].start: overlaps cars[0]: the starts are 0.1 m apart, a car needs");
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [1, 1]}]\nobstacles: [{cylinder: {pos: [0.3, 0], radius: 0.2}}]\n",
                 "cars[0].start: the car (a circle of radius");
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [1, 1]}]\nobstacles: [{box: {pos: [1, 1], size: [0.3, 0.3]}}]\n",
                 "cars[0].goal: lies inside obstacles[0]");
  EXPECT_REFUSED("map: 4\ncars: [{start: [0, 0], goal: [0.1, 0]}]\n", "cars[0].goal: lies within the goal radius (0.2 m) of the start");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [-1, -0.9], mode: random}]\n",
                 "pedestrians[0].start: overlaps cars[0]'s start");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [1, 1], mode: random}, {start: [1.2, 1], mode: random}]\n",
                 "pedestrians[1].start: overlaps pedestrians[0]");
}

TEST(SceneSpecYaml, RefusesBadOrRepeatedNames) {
  EXPECT_REFUSED("map: 4\ncars: [{name: car-1, start: [0, 0], goal: [1, 1]}]\n",
                 "cars[0].name: 'car-1' is not a valid name (1 to 64 letters, digits or _)");
  EXPECT_REFUSED("map: 4\ncars: [{name: a, start: [0, 0], goal: [1, 1]}, {name: a, start: [-1, 0], goal: [1, 0]}]\n",
                 "cars[1].name: 'a' is already the name of cars[0]");
  EXPECT_REFUSED("map: 4\ncars: [{name: car1, start: [0, 0], goal: [1, 1]}, {start: [-1, 0], goal: [1, 0]}]\n",
                 "cars[1]: its default name 'car1' is already the name of cars[0]");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{name: car0, start: [1, 1], mode: random}]\n",
                 "pedestrians[0].name: 'car0' is already the name of cars[0]");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{name: 'a b', start: [1, 1], mode: random}]\n",
                 "pedestrians[0].name: 'a b' is not a valid name");
}

TEST(SceneSpecYaml, RefusesWaypointsThatDoNotFitTheMode) {
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [1, 1], mode: waypoints}]\n",
                 "pedestrians[0].waypoints: required in mode waypoints");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [1, 1], waypoints: [[1, 1], [0, 1]]}]\n",
                 "pedestrians[0].waypoints: given, but mode is random (set mode: waypoints)");
  EXPECT_REFUSED(std::string(kOneCar) + "pedestrians: [{start: [1, 1], mode: waypoints, waypoints: []}]\n",
                 "pedestrians[0].waypoints: must be a list of 1 to 1000 entries");
}

TEST(SceneSpecYaml, RefusesKeysTheGeneratorWritesNamingTheSpecField) {
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {layout: circle}\n",
                 "keys.layout: the generator writes swarmnav/layout; set it with the spec field layout");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {map_size: 5}\n", "keys.map_size: the generator writes swarmnav/map_size; set it with the spec field map");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {agents: car0}\n", "keys.agents: the generator writes swarmnav/agents; set it with the spec field cars");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {goal/car0: [1, 1]}\n", "keys.goal/car0: the generator writes swarmnav/goal/car0; set it with the spec field cars[].goal");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {lidar/rays: 36}\n", "keys.lidar/rays: the generator writes swarmnav/lidar/rays; set it with the spec field lidar.rays");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {start/position_sigma: 0}\n",
                 "keys.start/position_sigma: the generator writes swarmnav/start/position_sigma; set it with the spec field noise.start_position");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {car/wheelbase: 0.3}\n",
                 "keys.car/wheelbase: the generator writes swarmnav/car/wheelbase; it is the car's, from its URDF (swarmnav scene --car)");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {goal_radius: 0.3}\n",
                 "keys.goal_radius: the generator writes swarmnav/goal_radius; every scene has R_goal = 0.2 m (Table I)");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {ped/ped0/speed: 1}\n",
                 "keys.ped/ped0/speed: the generator writes swarmnav/ped/ped0/speed; set it with the spec field pedestrians[].speed");
}

// The car's outline keys and limits are the URDF's unless the spec's `keys:` sets them: then the spec's
// value is the one element of that name, and MuJoCo and the plugin's reader see it.
TEST(SceneSpecYaml, KeysReplaceTheCarsOutlineAndLimits) {
  const SceneSpecFile f = Parse(std::string(kOneCar) + "keys: {safety/half_length: 0.2, car/limits: [0.4, 0.8, 0.3]}\n");
  const std::string xml = SceneXml(f.settings, f.layout, f.car);
  auto count = [&](const std::string& text) {
    size_t n = 0;
    for (size_t at = xml.find(text); at != std::string::npos; at = xml.find(text, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("swarmnav/safety/half_length\""), 1u);
  EXPECT_EQ(count("<numeric name=\"swarmnav/safety/half_length\" data=\"0.2\"/>"), 1u);
  EXPECT_EQ(count("swarmnav/car/limits\""), 1u);
  EXPECT_EQ(count("<numeric name=\"swarmnav/car/limits\" data=\"0.4 0.8 0.3\"/>"), 1u);
  EXPECT_EQ(count("<numeric name=\"swarmnav/safety/half_width\" data=\"0.1\"/>"), 1u);  // the URDF's
  MjModelPtr m = LoadModelFromString(xml, "keys.xml");
  EXPECT_DOUBLE_EQ(SceneConfig::FromModel(m.get(), "keys.xml").car.max_speed, 0.4);
}

TEST(SceneSpecYaml, RefusesMalformedKeys) {
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {swarmnav/safety/range: 1}\n", "keys.swarmnav/safety/range: write the key without the swarmnav/ prefix");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {safety range: 1}\n", "keys.safety range: not a plugin key name");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {safety/range: {a: 1}}\n", "keys.safety/range: must be a number, a list of numbers or text");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {safety/range: .inf}\n", "keys.safety/range: must be a finite number");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {perception/robot_radius: [0.1, x]}\n", "keys.perception/robot_radius[1]: must be a finite number");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: {safety/range: 1, safety/range: 2}\n", "line 4: key 'keys.safety/range' appears twice (first on line 4)");
  EXPECT_REFUSED(std::string(kOneCar) + "keys: [safety/range]\n", "keys: must be a mapping");
}

TEST(SceneSpecYaml, FileNotFoundNamesThePath) {
  try {
    ReadSceneSpecFile("/nonexistent/spec.yaml", Car());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/spec.yaml: scene spec file not found");
  }
  const std::string path = (std::filesystem::temp_directory_path() / "swarmnav_scene_spec_test.yaml").string();
  std::ofstream(path) << "map: 4\ncars: [{start: [0, 0], goal: [1]}]\n";
  try {
    ReadSceneSpecFile(path, Car());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cars[0].goal: must be a list of 2 finite numbers");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swarmnav
