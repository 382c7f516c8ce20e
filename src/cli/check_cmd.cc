// swarmnav check FILE.xml: loads a model with the clear-error loader and steps it, reporting MuJoCo
// warnings (contact/constraint buffer overflow, bad accelerations), NaN and state resets.
#include <iostream>
#include <memory>

#include "cli/command.h"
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
  sub.add_option("--seconds", a->options.seconds, "simulated time per model [s]")->capture_default_str();
  sub.add_option("--drive", a->options.drive_speed, "drive every car straight at this speed [m/s]")
      ->capture_default_str();
  sub.add_option("--sensor-rate", a->options.sensor_rate, "sensor evaluation rate [Hz]")->capture_default_str();
  sub.add_option("--seed", a->options.seed, "pedestrian walk seed")->capture_default_str()->check(::swarmnav::cli::SeedDigits());
  return [a]() {
    int failed = 0;
    for (const std::string& f : a->files) {
      swarmnav::MjModelPtr m = swarmnav::LoadModel(f);
      const swarmnav::CheckReport r = swarmnav::CheckModel(m.get(), a->options, f);
      std::cout << f << ": " << (r.ok() ? "ok" : "PROBLEMS") << ", " << r.steps << " steps to t=" << r.sim_time
                << " s, max ncon " << r.max_ncon << "/" << r.nconmax << ", max nefc " << r.max_nefc << "/" << r.njmax
                << "\n";
      for (const std::string& p : r.problems) std::cout << "  " << p << "\n";
      if (r.problem_count > static_cast<int>(r.problems.size()))
        std::cout << "  ... " << r.problem_count << " steps with problems in all\n";
      if (!r.ok()) ++failed;
    }
    return failed == 0 ? 0 : 1;
  };
});

}  // namespace
