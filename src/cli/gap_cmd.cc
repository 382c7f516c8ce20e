// swarmnav gap [--scenes A.xml,B.xml] --seeds N --first-seed S --out DIR: the dynamics-gap study
// (gap/gap_study.h) — the same episodes in the 2-D world and in MuJoCo, side by side, with ablations
// as flags. Writes DIR/gap.json, DIR/gap.md and DIR/<scene>_overlay.png; a summary on stdout.
#include <chrono>
#include <cstdio>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "keys/key_reader.h"
#include "keys/scene_settings.h"
#include "cli/planner_choice.h"
#include "cli/plugin_brain.h"
#include "cli/progress.h"
#include "core/config.h"
#include "core/data_path.h"
#include "gap/gap_study.h"

namespace swarmnav::cli {
namespace {

const char* kDefaultScenes =
    "models/scenes/real_random.xml,models/scenes/real_corridor.xml,models/scenes/real_circle_static.xml,"
    "models/scenes/real_circle_pedestrians.xml";
// The switches of the hand-written layers around the planner (--layers-off sets each to 0).
std::vector<std::string> LayerKeys() {
  using Stages = OnboardStages;
  return {KeyOf(&SceneSettings::stages, &Stages::stuck_escape).name, KeyOf(&SceneSettings::stages, &Stages::keep_right).name,
          KeyOf(&SceneSettings::stages, &Stages::goal_approach).name,
          KeyOf(&SceneSettings::stages, &Stages::safety_filter).name};
}

struct GapArgs {
  std::string scenes = kDefaultScenes;
  int seeds = 5;
  uint64_t first_seed = 1;
  std::string out, planner, policy, set;
  bool truth = false, holonomic = false, layers_off = false;
  double seconds = 0.0;
  int threads = 2;
};

std::string Command(const GapArgs& a) {
  std::string c = "swarmnav gap";
  if (a.scenes != kDefaultScenes) c += " --scenes " + a.scenes;
  c += " --seeds " + std::to_string(a.seeds) + " --first-seed " + std::to_string(a.first_seed);
  if (!a.planner.empty()) c += " --planner " + a.planner;
  if (!a.policy.empty()) c += " --policy " + a.policy;
  if (a.truth) c += " --truth-neighbors";
  if (a.holonomic) c += " --holonomic";
  if (a.layers_off) c += " --layers-off";
  if (!a.set.empty()) c += " --set \"" + a.set + "\"";
  if (a.seconds > 0.0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", a.seconds);
    c += std::string(" --seconds ") + buf;
  }
  return c + " --out " + a.out;
}

int Run(const GapArgs& a) {
  const auto lock = LockOutput(a.out, "--out", false);
  GapOptions o;
  for (const std::string& s : SplitList(a.scenes)) o.scenes.push_back(ResolveDataPath(s));
  o.seeds = a.seeds;
  o.first_seed = a.first_seed;
  o.planner = a.planner;
  o.policy = a.policy;
  o.extra = a.set;
  if (a.layers_off) {
    CustomKeys set;  // what --set holds, parsed as the host parses it
    ApplyOptions(a.set, set);
    for (const std::string& key : LayerKeys()) {
      if (set.Has(DeclaredKey(key).Full()))
        throw InputError("--layers-off and --set " + key + "=... cannot be combined (--layers-off sets " + key + "=0)");
      o.extra += (o.extra.empty() ? "" : ";") + key + "=0";
    }
  }
  o.truth_neighbors = a.truth;
  o.holonomic = a.holonomic;
  o.seconds = a.seconds;
  o.threads = a.threads;
  o.planner_factory = MakePluginBrain;
  const int total = static_cast<int>(o.scenes.size()) * o.seeds;
  std::fprintf(stderr, "[gap] %zu scene(s) x %d seed(s), each in MuJoCo and in 2-D, on %d thread(s)\n", o.scenes.size(),
               o.seeds, o.threads);
  std::atomic<int> finished{0};
  const auto started = std::chrono::steady_clock::now();
  GapStudy study;
  {
    const Heartbeat heartbeat([&] {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      return "[gap] " + std::to_string(finished.load()) + "/" + std::to_string(total) + " runs done, " +
             std::to_string(static_cast<int>(s)) + " s";
    });
    study = RunGapStudy(o, [&](const GapRun& r, int done, int all) {
      finished = done;
      std::fprintf(stderr, "[gap] %d/%d %s seed %llu: 2-D %s, MuJoCo %s\n", done, all, r.scene.c_str(),
                   static_cast<unsigned long long>(r.seed), r.two_d.success ? "success" : "failed",
                   r.mujoco.success ? "success" : "failed");
    });
  }
  WriteGapStudy(study, a.out, Command(a));
  for (const GapRun& r : study.runs)
    std::printf("%-26s seed %-4llu 2-D %s (%d/%d arrived, %d collided)  MuJoCo %s (%d/%d arrived, %d collided)\n",
                r.scene.c_str(), static_cast<unsigned long long>(r.seed), r.two_d.success ? "success" : "FAILED ",
                r.two_d.arrived, r.two_d.cars, r.two_d.collided, r.mujoco.success ? "success" : "FAILED ",
                r.mujoco.arrived, r.mujoco.cars, r.mujoco.collided);
  std::printf("wrote %s/gap.json, gap.md and the overlays\n", a.out.c_str());
  return 0;
}

SWARMNAV_COMMAND("gap", "Dynamics-gap study: the same episodes in the 2-D world and in MuJoCo, side by side",
                 [](CLI::App& sub) {
                   auto a = std::make_shared<GapArgs>();
                   sub.add_option("--scenes", a->scenes, "comma-separated MJCF scenes")->capture_default_str();
                   sub.add_option("--seeds", a->seeds, "seeds per scene")->capture_default_str();
                   sub.add_option("--first-seed", a->first_seed, "first seed")->capture_default_str()->transform(SeedDigits());
                   sub.add_option("--out", a->out, "output directory (gap.json, gap.md, overlays)")->required();
                   sub.add_option("--planner", a->planner, "planner for both worlds (default: each scene's)");
                   sub.add_option("--policy", a->policy, "policy checkpoint (default: each scene's)");
                   sub.add_option("--set", a->set, "plugin options for the MuJoCo runs, \"key=value;...\" (swarmnav keys)");
                   sub.add_flag("--truth-neighbors", a->truth, "MuJoCo: the planner sees the true objects, not LiDAR tracks");
                   sub.add_flag("--holonomic", a->holonomic, "2-D: holonomic robots instead of the car's kinematic bicycle");
                   sub.add_flag("--layers-off", a->layers_off,
                                "MuJoCo: stuck escape, keep-right, goal approach and safety filter off");
                   sub.add_option("--seconds", a->seconds, "run length [s] (0: each scene's time limit)")
                       ->capture_default_str()->check(::swarmnav::cli::SimulatedSeconds());
                   sub.add_option("--threads", a->threads, "runs in parallel (results do not depend on it)")
                       ->capture_default_str();
                   return [a] { return Run(*a); };
                 });

}  // namespace
}  // namespace swarmnav::cli
