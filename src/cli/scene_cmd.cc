// swarmnav scene --layout circle|random|corridor --cars N ... -o scene.xml: a complete MJCF scene
// (models/scenes/README.md). --pedestrian-model writes the standalone pedestrian model instead.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "sim/car_spec.h"
#include "sim/mj_model.h"
#include "sim/mjcf_text.h"
#include "sim/scene.h"

namespace {

struct SceneArgs {
  swarmnav::SceneSpec spec;
  std::string urdf = std::string(SWARMNAV_SOURCE_DIR) + "/models/cars/ackermann_car.urdf";
  std::string output;
  int rays = 72;
  double range = 4.0, noise = swarmnav::CarSpec{}.lidar_noise;
  bool pedestrian_model = false;
};

std::function<int()> SetupScene(CLI::App& sub) {
  auto a = std::make_shared<SceneArgs>();
  sub.add_option("--layout", a->spec.layout, "circle | random | corridor")->capture_default_str();
  sub.add_option("--cars", a->spec.cars, "number of cars")->capture_default_str();
  sub.add_option("--pedestrians", a->spec.pedestrians, "number of pedestrians")->capture_default_str();
  sub.add_option("--static-obstacles", a->spec.static_obstacles, "number of static obstacles")->capture_default_str();
  sub.add_option("--map", a->spec.map_size, "arena side L [m]")->capture_default_str();
  sub.add_option("--seed", a->spec.seed, "layout seed")->capture_default_str()->check(::swarmnav::cli::SeedDigits());
  sub.add_option("--walk", a->spec.walk, "pedestrian mode: random | waypoints")->capture_default_str();
  sub.add_option("--pedestrian-speed", a->spec.pedestrian_speed, "[m/s]")->capture_default_str();
  sub.add_option("--pedestrian-radius", a->spec.pedestrian_radius, "[m]")->capture_default_str();
  sub.add_option("--control-rate", a->spec.control_rate, "policy/sensor rate [Hz]")->capture_default_str();
  sub.add_option("--position-noise", a->spec.localization_position_sigma, "localisation position noise std [m]")
      ->capture_default_str();
  sub.add_option("--heading-noise", a->spec.localization_heading_sigma, "localisation heading noise std [rad]")
      ->capture_default_str();
  sub.add_option("--start-jitter", a->spec.start_position_sigma, "start position jitter std per run [m]")
      ->capture_default_str();
  sub.add_option("--start-heading-jitter", a->spec.start_heading_sigma, "start heading jitter std per run [rad]")
      ->capture_default_str();
  sub.add_option("--pedestrian-speed-spread", a->spec.pedestrian_speed_spread,
                 "walking speed spread per run (relative std)")
      ->capture_default_str();
  sub.add_option("--planner", a->spec.planner, "planner recorded in the scene (swarmnav, rl-rvo, orca, rvo, pca)")->capture_default_str();
  sub.add_option("--policy", a->spec.policy, "policy file recorded in the scene")->capture_default_str();
  sub.add_option("--car", a->urdf, "car URDF")->capture_default_str();
  sub.add_option("--rays", a->rays, "LiDAR rays over 360 deg")->capture_default_str();
  sub.add_option("--range", a->range, "LiDAR range r_max [m]")->capture_default_str();
  sub.add_option("--noise", a->noise, "LiDAR range noise std [m]")->capture_default_str();
  sub.add_flag("--pedestrian-model", a->pedestrian_model, "write the standalone pedestrian model instead");
  sub.add_option("-o,--output", a->output, "MJCF file to write")->required();
  return [a, &sub]() {
    std::string xml;
    if (a->pedestrian_model) {
      xml = swarmnav::PedestrianModelXml(a->spec.pedestrian_radius, a->spec.pedestrian_speed);
    } else {
      swarmnav::CarSpec car = swarmnav::CarSpecFromUrdf(a->urdf);
      car.lidar_rays = a->rays;
      car.lidar_range = a->range;
      car.lidar_noise = a->noise;
      swarmnav::ValidateCarSpec(car);
      // The header comment records the options that shape the scene (not -o or --car).
      std::string cmd = swarmnav::SceneCommand(a->spec);
      for (const char* opt : {"--pedestrian-speed", "--pedestrian-radius", "--control-rate", "--planner", "--policy", "--rays",
                              "--range", "--noise", "--position-noise", "--heading-noise", "--start-jitter",
                              "--start-heading-jitter", "--pedestrian-speed-spread"})
        if (sub.count(opt) > 0) cmd += std::string(" ") + opt + " " + sub.get_option(opt)->as<std::string>();
      a->spec.command = cmd;
      xml = swarmnav::SceneXml(a->spec, car);
    }
    auto model = swarmnav::LoadModelFromString(xml, a->output);  // refuse to write a model MuJoCo rejects
    swarmnav::WriteTextFileAtomically(a->output, xml);
    std::cout << "wrote " << a->output << " (nbody " << model->nbody << ", nsensor " << model->nsensor
              << ", nconmax " << model->nconmax << ", njmax " << model->njmax << ")\n";
    return 0;
  };
}

SWARMNAV_COMMAND("scene", "Generate an MJCF scene (cars, pedestrians, obstacles, goals)", SetupScene);

}  // namespace
