// The scene generator: a complete MJCF scene (arena, static obstacles, cars, pedestrians, goals and the
// <custom> run configuration) for the paper's layouts. Deterministic in the seed; the output uses only
// standard MJCF, so every scene opens unchanged in MuJoCo's own viewer.
#pragma once

#include <cstdint>
#include <string>

#include "sim/car_spec.h"

namespace swarmnav {

struct SceneSpec {
  std::string layout = "circle";  // "circle" | "random" | "corridor"
  int cars = 4;
  int pedestrians = 0;
  int static_obstacles = 0;
  double map_size = 5.0;          // arena side L [m]; the arena is [-L/2, L/2]^2
  uint64_t seed = 0;
  std::string walk = "random";    // pedestrian mode: "random" (omnidirectional walk) | "waypoints"
  double pedestrian_speed = 0.3;  // [m/s] (Sec. V-C)
  double pedestrian_radius = 0.15;  // [m]
  double control_rate = 10.0;     // [Hz] policy/sensor rate (the real cars' 10 Hz localisation)
  std::string planner = "swarmnav";  // swarmnav/planner: what the plugin runs unless the host says otherwise
  std::string policy = "models/policies/swarmnav_statics.pt";  // the MuJoCo scenes' policy (src/policy/README.md)
  // Run-to-run variation, so that seeds vary a scene's runs (values and sources: models/scenes/README.md,
  // "Noise and jitter"). The LiDAR's range noise is the car's (CarSpec::lidar_noise, --noise).
  double localization_position_sigma = 0.01;  // swarmnav/localization/position_sigma [m]
  double localization_heading_sigma = 0.01;   // swarmnav/localization/heading_sigma [rad]
  double start_position_sigma = 0.03;         // swarmnav/start/position_sigma [m]
  double start_heading_sigma = 0.05;          // swarmnav/start/heading_sigma [rad]
  double pedestrian_speed_spread = 0.15;      // swarmnav/ped/<name>/speed_spread (relative)
  std::string command;            // the command line that generated the scene, for the header comment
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
std::string SceneXml(const SceneSpec& spec, const CarSpec& car);

// The canonical command line for `spec` ("swarmnav scene --layout circle --cars 4 --pedestrians 0
// --static-obstacles 0 --map 5 --seed 1", plus "--walk MODE" when there are pedestrians); the CLI puts it
// (with any other options given) into spec.command, which the scene's header comment records.
std::string SceneCommand(const SceneSpec& spec);

// A standalone pedestrian model "ped0" at the origin (models/obstacles/pedestrian.xml).
std::string PedestrianModelXml(double radius = 0.15, double speed = 0.3);

}  // namespace swarmnav
