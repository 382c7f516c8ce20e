// The scene generator: a complete MJCF scene (arena, static obstacles, cars, pedestrians, goals and the
// <custom> run configuration) from a SceneLayout: the paper's layouts (MakeLayout, deterministic in the
// seed) or a user's YAML spec (sim/scene_spec_yaml.h). The output uses only standard MJCF, so every scene
// opens unchanged in MuJoCo's own viewer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/vec2.h"
#include "sim/car_spec.h"

namespace swarmnav {

inline constexpr double kSceneGoalRadius = TableI{}.R_goal;  // swarmnav/goal_radius of every scene [m]

// One extra <custom> key of a scene (a YAML spec's `keys:`), written after the generator's own keys as
// <numeric name="swarmnav/<name>"> (numbers) or <text name="swarmnav/<name>"> (text).
struct ExtraKey {
  std::string name;             // without the swarmnav/ prefix, e.g. "safety/range"
  bool is_text = false;
  std::vector<double> numbers;  // when !is_text
  std::string text;             // when is_text
};

struct SceneSpec {
  std::string layout = "circle";  // "circle" | "random" | "corridor" (MakeLayout); a YAML spec also "custom"
  int cars = 4;
  int pedestrians = 0;
  int static_obstacles = 0;
  double map_size = 5.0;          // arena side L [m]; the arena is [-L/2, L/2]^2
  uint64_t seed = 0;
  std::string walk = "random";    // pedestrian mode: "random" (omnidirectional walk) | "waypoints"
  double pedestrian_speed = 0.3;  // [m/s] (Sec. V-C)
  double pedestrian_radius = 0.15;  // [m]
  double control_rate = SettingsProbe().control_rate;  // [Hz] policy/sensor rate (the real cars' 10 Hz localisation)
  std::string planner = "swarmnav";  // swarmnav/planner: what the plugin runs unless the host says otherwise
  std::string policy = "models/policies/swarmnav_statics.pt";  // the MuJoCo scenes' policy (src/policy/README.md)
  // Run-to-run variation, so that seeds vary a scene's runs (values and sources: models/scenes/README.md,
  // "Noise and jitter"). The LiDAR's range noise is the car's (CarSpec::lidar_noise, --noise).
  double localization_position_sigma = 0.01;  // swarmnav/localization/position_sigma [m]
  double localization_heading_sigma = 0.01;   // swarmnav/localization/heading_sigma [rad]
  double start_position_sigma = 0.03;         // swarmnav/start/position_sigma [m]
  double start_heading_sigma = 0.05;          // swarmnav/start/heading_sigma [rad]
  double pedestrian_speed_spread = 0.15;      // swarmnav/ped/<name>/speed_spread (relative)
  // swarmnav/time_limit [s]; 0: the default, time_limit_factor x the longest start-goal distance / the car's
  // v_max + time_limit_slack (core/config.h WorldParams). Only a YAML spec sets it (sim/scene_spec_yaml.h).
  double time_limit = 0.0;
  std::vector<ExtraKey> keys;     // extra <custom> keys (a YAML spec's `keys:`), in order
  std::string command;            // the command line that generated the scene, for the header comment
};

// What a scene holds, placed: the value both the paper's layouts (MakeLayout) and a user's YAML spec
// (sim/scene_spec_yaml.h) produce, and the one SceneXml writes.
struct SceneCar {
  std::string name;  // the car's name prefix (sim/car_names.h), e.g. "car0"
  Vec2 start;        // [m]
  double yaw = 0.0;  // start heading [rad] from +x, CCW
  Vec2 goal;         // [m]
};

// A static obstacle, 0.5 m tall, standing on the floor: an axis-aligned box or a vertical cylinder.
struct SceneObstacle {
  enum class Shape { kBox, kCylinder };
  Shape shape = Shape::kCylinder;
  Vec2 center;        // [m]
  Vec2 half;          // box: half extents along x and y [m]
  double radius = 0;  // cylinder: radius [m]
};

struct ScenePedestrian {
  std::string name;              // body name, e.g. "ped0"
  Vec2 start;                    // [m]
  std::string mode = "random";   // "random" | "waypoints" (sim/pedestrian_driver.h)
  std::vector<Vec2> waypoints;   // visited cyclically in "waypoints" mode; at least one point
  double speed = 0.3;            // [m/s]
};

struct SceneLayout {
  std::vector<SceneCar> cars;
  std::vector<SceneObstacle> obstacles;   // written as geoms obstacle0, obstacle1, ...
  std::vector<ScenePedestrian> pedestrians;
};

// Throws InputError (naming the CLI option) for cars < 1, negative counts, map_size <= 0, an unknown
// layout or walk mode, pedestrian_speed/radius <= 0 or control_rate <= 0.
void ValidateSceneSpec(const SceneSpec& spec);

// Layouts (start heading = towards the goal):
//  circle:   cars evenly on the circle of radius L/2, goals diametrically opposite (world/scenario.h);
//            static obstacles are discs (r 0.2-0.4 m) placed in the disc of radius 0.6 L/2.
//  random:   starts and goals uniform in the arena (world/scenario.h), static discs placed clear of them.
//  corridor: a corridor along x, 1.2 m wide, walled by the static obstacles (boxes, half on each side);
//            even cars start at the left end and odd cars at the right end, each heading for the other end
//            in the same lane.
// Pedestrians start where world/scenario.h puts dynamic obstacles (corridor: inside the corridor). In
// "waypoints" mode each walks back and forth between its start and the start mirrored through the arena
// centre (corridor: mirrored in x); in "random" mode it walks at constant speed on headings re-drawn at
// exponential intervals, reflecting at the arena edge (sim/pedestrian_driver.h).
// Checks `spec` (ValidateSceneSpec) and returns its layout: cars car0..., pedestrians ped0... walking in
// spec.walk mode at spec.pedestrian_speed.
SceneLayout MakeLayout(const SceneSpec& spec);
// The scene of MakeLayout(spec); throws InputError (naming --cars) when two car starts overlap.
std::string SceneXml(const SceneSpec& spec, const CarSpec& car);

// Writes the MJCF of `layout` with the header comment, <custom> settings and extra keys of `spec`
// (spec.layout is only the swarmnav/layout label; spec.cars, pedestrians, static_obstacles, walk and
// pedestrian_speed are not used: the layout holds them). Expects a checked layout (MakeLayout, or
// sim/scene_spec_yaml.h's reader): names valid and unique, starts apart, sizes > 0. Throws InputError
// for a layout without cars.
std::string SceneXml(const SceneSpec& spec, const SceneLayout& layout, const CarSpec& car);

// The diameter of the circle around a car's wheels [m]: two car starts closer than this overlap.
double CarFootprint(const CarSpec& car);

// The swarmnav/time_limit SceneXml writes when spec.time_limit is 0 [s].
double DefaultTimeLimit(const SceneLayout& layout, const CarSpec& car);

// The canonical command line for `spec` ("swarmnav scene --layout circle --cars 4 --pedestrians 0
// --static-obstacles 0 --map 5 --seed 1", plus "--walk MODE" when there are pedestrians); the CLI puts it
// (with any other options given) into spec.command, which the scene's header comment records.
std::string SceneCommand(const SceneSpec& spec);

// A standalone pedestrian model "ped0" at the origin (models/obstacles/pedestrian.xml).
std::string PedestrianModelXml(double radius = 0.15, double speed = 0.3);

}  // namespace swarmnav
