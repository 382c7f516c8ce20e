// swarmnav urdf2mjcf CAR.urdf -o car.xml: the MuJoCo car model from its URDF (models/cars/README.md).
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/output_file.h"
#include "sim/car_mjcf.h"
#include "sim/car_spec.h"
#include "sim/mj_model.h"
#include "sim/mjcf_text.h"

namespace {

struct Urdf2MjcfArgs {
  std::string urdf, output;
  int rays = swarmnav::CarSpec{}.lidar_rays;
  double range = swarmnav::CarSpec{}.lidar_range, noise = swarmnav::CarSpec{}.lidar_noise;
};

SWARMNAV_COMMAND("urdf2mjcf", "Generate the MJCF Ackermann car from its URDF", [](CLI::App& sub) {
  auto args = std::make_shared<Urdf2MjcfArgs>();
  sub.add_option("urdf", args->urdf, "car URDF (e.g. models/cars/ackermann_car.urdf)")->required();
  sub.add_option("-o,--output", args->output, "MJCF file to write")->required();
  using S = swarmnav::SceneSettings;
  const swarmnav::SceneKey& noise = swarmnav::KeyOf(&S::lidar_noise);
  sub.add_option(swarmnav::KeyOf(&S::lidar_rays).flag, args->rays, "LiDAR rays over 360 deg")->capture_default_str();
  sub.add_option(swarmnav::KeyOf(&S::lidar_range).flag, args->range, "LiDAR range r_max [m]")->capture_default_str();
  sub.add_option(noise.flag, args->noise, "LiDAR range noise std [m] (" + noise.Full() + ")")->capture_default_str();
  return [args]() {
    swarmnav::RefuseInputAsOutput(args->output, "-o", {{"urdf", args->urdf}});
    swarmnav::CarSpec spec = swarmnav::CarSpecFromUrdf(args->urdf);
    spec.lidar_rays = args->rays;
    spec.lidar_range = args->range;
    spec.lidar_noise = args->noise;
    swarmnav::ValidateCarSpec(spec);
    const std::string name = std::filesystem::path(args->urdf).filename().string();
    const std::string xml = swarmnav::CarModelXml(spec, name);
    swarmnav::LoadModelFromString(xml, args->output);  // refuse to write a model MuJoCo rejects
    swarmnav::WriteTextFileAtomically(args->output, xml);
    std::cout << "wrote " << args->output << " (wheelbase " << spec.wheelbase << " m, track " << spec.track
              << " m, " << spec.lidar_rays << " rays)\n";
    return 0;
  };
});

}  // namespace
