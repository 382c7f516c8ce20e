// swarmnav check FILE.xml: loads a model with the clear-error loader and steps it, reporting MuJoCo
// warnings (contact/constraint buffer overflow, bad accelerations), NaN and state resets. A scene with
// swarmnav/ keys is first read as the plugin reads it (every key checked, the cars' sensors and
// actuators bound), so a bad key is exit 2 here as in rollout.
#include <iostream>
#include <memory>

#include <cmath>

#include "cli/command.h"
#include "core/config.h"
#include "cli/plugin_brain.h"
#include "plugin/engine_plugin.h"
#include "sim/custom_section.h"
#include "sim/mj_model.h"
#include "sim/step_check.h"

namespace {

struct CheckArgs {
  std::vector<std::string> files;
  swarmnav::CheckOptions options;
};

SWARMNAV_COMMAND("check", "Load MJCF models and step them, reporting MuJoCo warnings", [](CLI::App& sub) {
  auto a = std::make_shared<CheckArgs>();
  sub.add_option("files", a->files, "MJCF files")->required();
  sub.add_option("--seconds", a->options.seconds, "simulated time per model [s]")->capture_default_str()->check(::swarmnav::cli::SimulatedSeconds());
  sub.add_option("--drive", a->options.drive_speed, "drive every car straight at this speed [m/s]")
      ->capture_default_str();
  sub.add_option("--sensor-rate", a->options.sensor_rate, "sensor evaluation rate [Hz]")->capture_default_str();
  sub.add_option("--seed", a->options.seed, "pedestrian walk seed")->capture_default_str()->transform(::swarmnav::cli::SeedDigits());
  return [a]() {
    const swarmnav::CheckOptions& o = a->options;
    if (!std::isfinite(o.seconds) || o.seconds <= 0 || o.seconds > 1e5)
      throw swarmnav::InputError("--seconds: must be a finite number in (0, 1e5] s");
    if (!std::isfinite(o.drive_speed) || std::fabs(o.drive_speed) > 100)
      throw swarmnav::InputError("--drive: must be a finite speed within ±100 m/s");
    if (!std::isfinite(o.sensor_rate) || o.sensor_rate <= 0 || o.sensor_rate > 1e5)
      throw swarmnav::InputError("--sensor-rate: must be a finite rate in (0, 1e5] Hz");
    int failed = 0;
    for (const std::string& f : a->files) {
      // A SwarmNav scene's plugin is created as any host creates it (keys, <config>, its planner and
      // checkpoint: already while MuJoCo compiles the model), and drives the cars and pedestrians while
      // the model steps.
      swarmnav::HostOptions ho;
      ho.source = f;
      ho.planner_factory = swarmnav::cli::MakePluginBrain;
      swarmnav::MjModelPtr m = swarmnav::LoadEngineModel(f, ho);
      swarmnav::CheckOptions options = a->options;
      if (swarmnav::EnginePluginInstance(m.get()) >= 0) options.drive = false;
      const swarmnav::CheckReport r = swarmnav::CheckModel(m.get(), options, f);
      // MuJoCo 3 sizes contacts and constraints by its arena; nconmax / njmax are legacy hints (-1: unset).
      auto of = [](int hint) { return hint > 0 ? "/" + std::to_string(hint) : std::string(); };
      std::cout << f << ": " << (r.ok() ? "ok" : "PROBLEMS") << ", " << r.steps << " steps to t=" << r.sim_time
                << " s, max ncon " << r.max_ncon << of(r.nconmax) << ", max nefc " << r.max_nefc << of(r.njmax) << "\n";
      for (const std::string& p : r.problems) std::cout << "  " << p << "\n";
      if (r.problem_count > static_cast<int>(r.problems.size()))
        std::cout << "  ... " << r.problem_count << " steps with problems in all\n";
      if (!r.ok()) ++failed;
    }
    return failed == 0 ? 0 : 1;
  };
});

}  // namespace
