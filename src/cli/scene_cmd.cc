// swarmnav scene --layout circle|random|corridor --cars N ... -o scene.xml: a complete MJCF scene
// (models/scenes/README.md); --spec FILE.yaml -o scene.xml: the scene a user's YAML spec describes
// ("Writing a scene" there). --pedestrian-model writes the standalone pedestrian model instead. A scene
// is loaded by MuJoCo and read by the plugin (every key checked, as `swarmnav check` does) before it is
// written, so a bad scene writes no file.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/config.h"
#include "core/output_file.h"
#include "planners/registry.h"
#include "plugin/engine_plugin.h"
#include "sim/car_spec.h"
#include "sim/mj_model.h"
#include "sim/mjcf_text.h"
#include "sim/scene.h"
#include "sim/scene_spec_yaml.h"

namespace {

struct SceneArgs {
  swarmnav::SceneSpec spec;
  std::string urdf = std::string(SWARMNAV_SOURCE_DIR) + "/models/cars/ackermann_car.urdf";
  std::string output;
  std::string spec_file;  // --spec
  int rays = swarmnav::CarSpec{}.lidar_rays;
  double range = swarmnav::CarSpec{}.lidar_range, noise = swarmnav::CarSpec{}.lidar_noise;
  bool pedestrian_model = false;
};

// Options that set a scene key are named by the key's row (keys/scene_keys.cc).
std::function<int()> SetupScene(CLI::App& sub) {
  using swarmnav::KeyOf;
  using S = swarmnav::SceneSettings;
  using Localization = swarmnav::LocalizationParams;
  auto a = std::make_shared<SceneArgs>();
  sub.add_option(KeyOf(&S::layout).flag, a->spec.layout, "circle | random | corridor")->capture_default_str();
  sub.add_option("--cars", a->spec.cars, "number of cars")->capture_default_str();
  sub.add_option("--pedestrians", a->spec.pedestrians, "number of pedestrians")->capture_default_str();
  sub.add_option("--static-obstacles", a->spec.static_obstacles, "number of static obstacles")->capture_default_str();
  sub.add_option(KeyOf(&S::map_size).flag, a->spec.map_size, "arena side L [m]")->capture_default_str();
  sub.add_option(KeyOf(&S::layout_seed).flag, a->spec.seed, "layout seed")
      ->capture_default_str()
      ->transform(::swarmnav::cli::SeedDigits());
  sub.add_option("--walk", a->spec.walk, "pedestrian mode: random | waypoints")->capture_default_str();
  sub.add_option("--pedestrian-speed", a->spec.pedestrian_speed, "[m/s]")->capture_default_str();
  sub.add_option("--pedestrian-radius", a->spec.pedestrian_radius, "[m]")->capture_default_str();
  sub.add_option(KeyOf(&S::control_rate).flag, a->spec.control_rate, "policy/sensor rate [Hz]")->capture_default_str();
  sub.add_option(KeyOf(&S::localization, &Localization::position_sigma).flag, a->spec.localization_position_sigma,
                 "localisation position noise std [m]")
      ->capture_default_str();
  sub.add_option(KeyOf(&S::localization, &Localization::heading_sigma).flag, a->spec.localization_heading_sigma,
                 "localisation heading noise std [rad]")
      ->capture_default_str();
  sub.add_option(KeyOf(&S::start_position_sigma).flag, a->spec.start_position_sigma,
                 "start position jitter std per run [m]")
      ->capture_default_str();
  sub.add_option(KeyOf(&S::start_heading_sigma).flag, a->spec.start_heading_sigma,
                 "start heading jitter std per run [rad]")
      ->capture_default_str();
  sub.add_option(KeyOf(&swarmnav::PedestrianKeys::speed_spread).flag, a->spec.pedestrian_speed_spread,
                 "walking speed spread per run (relative std)")
      ->capture_default_str();
  sub.add_option(KeyOf(&S::planner).flag, a->spec.planner, "planner recorded in the scene: " + swarmnav::PlannerChoices())
      ->capture_default_str();
  sub.add_option(KeyOf(&S::policy).flag, a->spec.policy, "policy file recorded in the scene")->capture_default_str();
  sub.add_option("--car", a->urdf, "car URDF")->capture_default_str();
  sub.add_option(KeyOf(&S::lidar_rays).flag, a->rays, "LiDAR rays over 360 deg")->capture_default_str();
  sub.add_option(KeyOf(&S::lidar_range).flag, a->range, "LiDAR range r_max [m]")->capture_default_str();
  sub.add_option(KeyOf(&S::lidar_noise).flag, a->noise, "LiDAR range noise std [m]")->capture_default_str();
  sub.add_flag("--pedestrian-model", a->pedestrian_model, "write the standalone pedestrian model instead");
  sub.add_option("--spec", a->spec_file,
                 "YAML scene spec (map, cars, obstacles, pedestrians, keys: models/scenes/README.md, \"Writing a "
                 "scene\"); it sets the whole scene, so only -o and --car go with it");
  sub.add_option("-o,--output", a->output, "MJCF file to write")->required();
  return [a, &sub]() {
    swarmnav::RefuseInputAsOutput(a->output, "-o", {{"--spec", a->spec_file}, {"--car", a->urdf}});
    std::string xml, source = a->output;
    if (sub.count("--spec") > 0) {
      // The spec file is the scene's one source: an option that would also shape it is refused.
      for (const CLI::Option* opt : sub.get_options())
        if (opt->count() > 0 && opt->get_name() != "--spec" && opt->get_name() != "--output" &&
            opt->get_name() != "--car" && opt->get_name() != "--help")
          throw swarmnav::InputError("--spec and " + opt->get_name() +
                                     " cannot be combined: the spec file sets the whole scene (put the setting "
                                     "into the spec: models/scenes/README.md, \"Writing a scene\")");
      const swarmnav::SceneSpecFile f = swarmnav::ReadSceneSpecFile(a->spec_file, swarmnav::CarSpecFromUrdf(a->urdf));
      swarmnav::SceneSpec settings = f.settings;
      settings.command = "swarmnav scene --spec " + a->spec_file;
      xml = swarmnav::SceneXml(settings, f.layout, f.car);
      source = a->spec_file;
    } else if (a->pedestrian_model) {
      xml = swarmnav::PedestrianModelXml(a->spec.pedestrian_radius, a->spec.pedestrian_speed);
    } else {
      swarmnav::CarSpec car = swarmnav::CarSpecFromUrdf(a->urdf);
      car.lidar_rays = a->rays;
      car.lidar_range = a->range;
      car.lidar_noise = a->noise;
      swarmnav::ValidateCarSpec(car);
      // The header comment records the options that shape the scene (not -o or --car).
      std::string cmd = swarmnav::SceneCommand(a->spec);
      for (const std::string& opt :
           {std::string("--pedestrian-speed"), std::string("--pedestrian-radius"), KeyOf(&S::control_rate).flag,
            KeyOf(&S::planner).flag, KeyOf(&S::policy).flag, KeyOf(&S::lidar_rays).flag,
            KeyOf(&S::lidar_range).flag, KeyOf(&S::lidar_noise).flag,
            KeyOf(&S::localization, &Localization::position_sigma).flag,
            KeyOf(&S::localization, &Localization::heading_sigma).flag, KeyOf(&S::start_position_sigma).flag,
            KeyOf(&S::start_heading_sigma).flag, KeyOf(&swarmnav::PedestrianKeys::speed_spread).flag})
        if (sub.count(opt) > 0) cmd += " " + opt + " " + sub.get_option(opt)->as<std::string>();
      a->spec.command = cmd;
      xml = swarmnav::SceneXml(a->spec, car);
    }
    // Refuse to write a model MuJoCo rejects, or a scene the plugin rejects (a `keys:` entry of a spec,
    // e.g.): MuJoCo's compiler creates the plugin's host.
    swarmnav::HostOptions ho;
    ho.source = source;
    ho.options = "planner=orca";  // the scene's planner choice is checked; its checkpoint is rollout's
    auto model = a->pedestrian_model ? swarmnav::LoadModelFromString(xml, a->output)
                                     : swarmnav::LoadEngineModelFromString(xml, ho);
    swarmnav::WriteTextFileAtomically(a->output, xml);
    std::cout << "wrote " << a->output << " (nbody " << model->nbody << ", nsensor " << model->nsensor
              << ", nconmax " << model->nconmax << ", njmax " << model->njmax << ")\n";
    return 0;
  };
}

SWARMNAV_COMMAND("scene", "Generate an MJCF scene (cars, pedestrians, obstacles, goals)", SetupScene);

}  // namespace
