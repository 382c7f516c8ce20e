// swarmnav rollout SCENE.xml: runs a MuJoCo scene headless with the SwarmNav plugin in the loop
// (LiDAR perception → planner or learned policy → Ackermann controller per car) and writes
// trajectories.csv, events.csv and metrics.json, optionally an mp4 and PNG frames. Exit code 0 also
// when the cars did not all arrive: metrics.json says so.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/planner_choice.h"
#include "cli/plugin_brain.h"
#include "planners/registry.h"
#include "plugin/rollout.h"
#include "sim/mjcf_text.h"
#ifdef SWARMNAV_RENDER_LAYER
#include "render/recorder.h"
#include "render/scene_agents.h"
#endif

namespace swarmnav::cli {
namespace {

struct RolloutArgs {
  RolloutOptions options;
  std::string out;
  bool full_time = false;
  std::string video, frames, camera = "top", size = "640x480";
  double fps = 30.0;
  int render_threads = 2;
};


int RunRolloutCommand(const RolloutArgs& a) {
  const auto lock = LockOutput(a.out, "--out", false);
  RolloutOptions o = a.options;
  if (!o.policy.empty() && o.planner.empty()) o.planner = "swarmnav";
  if (!o.policy.empty()) RefusePolicyUnlessLearned(o.planner, "--planner", "planners");
  o.stop_when_done = !a.full_time && a.video.empty() && a.frames.empty();
  o.planner_factory = MakePluginBrain;
#ifdef SWARMNAV_RENDER_LAYER
  render::RecorderOptions ro;
  ro.video_path = a.video;
  ro.frames_dir = a.frames;
  ro.fps = a.fps;
  ro.render_threads = a.render_threads;
  ro.render.camera = render::ParseCameraSpec(a.camera);
  render::ParseFrameSize(a.size, "--size", &ro.render.width, &ro.render.height);
  if (!(a.fps > 0.0 && a.fps <= 240.0)) throw InputError("--fps: must be in (0, 240] frames per simulated second");
  std::unique_ptr<render::Recorder> recorder;
  int frames = 0;
  if (!a.video.empty() || !a.frames.empty()) {
    // The video's folder may be the --out folder, which WriteRollout creates only at the end.
    const std::filesystem::path parent = std::filesystem::path(a.video).parent_path();
    std::error_code ec;
    if (!a.video.empty() && !parent.empty()) std::filesystem::create_directories(parent, ec);
    o.on_step = [&](const mjModel* m, mjData* d) {
      if (!recorder) recorder = render::Recorder::Create(m, ro, render::AgentTracksFromScene(m, o.scene));
      const int before = frames;
      frames += recorder->Observe(d);
      if (frames / 300 != before / 300)  // every 300 frames (10 s of video at 30 fps)
        std::cerr << "rollout: t = " << d->time << " s, " << frames << " frames\n";
    };
  }
#else
  if (!a.video.empty() || !a.frames.empty())
    throw InputError("--video/--frames: this build has no renderer (OSMesa/cairo missing)");
#endif
  // Progress on stderr while it runs: after 2 s of wall time, then every 5 s.
  auto next = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  o.on_control = [&next](double sim_time) {
    const auto now = std::chrono::steady_clock::now();
    if (now < next) return;
    next = now + std::chrono::seconds(5);
    std::cerr << "rollout: t = " << Num(sim_time) << " s simulated" << std::endl;
  };
  std::cerr << "rollout: " << o.scene << " seed " << o.seed << ", up to "
            << (o.seconds > 0.0 ? Num(o.seconds) + " s\n" : "the scene's swarmnav/time_limit\n");
  const RolloutResult r = RunRollout(o);
#ifdef SWARMNAV_RENDER_LAYER
  if (recorder) recorder->Finish();
#endif
  WriteRollout(r, a.out);
  int arrived = 0;
  for (const auto& ag : r.agents) arrived += ag.reached ? 1 : 0;
  std::cout << r.scene << " [" << r.planner << ", seed " << r.seed << "]: " << (r.success ? "success" : "FAILED")
            << ", " << arrived << "/" << r.agents.size() << " arrived, " << r.collisions << " collisions, "
            << "min separation " << r.min_separation << " m, " << r.sim_time << " of " << r.time_limit
            << " s simulated at "
            << r.real_time_factor << "x real time; " << a.out << "/metrics.json";
  if (!a.video.empty()) std::cout << ", " << a.video;
  if (!r.health.empty()) std::cout << "; UNHEALTHY simulation: " << r.health;
  std::cout << "\n";
  // An unhealthy simulation (contact buffer overflow, NaN, a silent reset: sim/step_check.h) is not a
  // result to trust: exit 1, as `swarmnav check` does.
  return r.health.empty() ? 0 : 1;
}

SWARMNAV_COMMAND("rollout", "Run a MuJoCo scene headless with the plugin; trajectories, metrics, video",
                 [](CLI::App& sub) {
  auto a = std::make_shared<RolloutArgs>();
  sub.add_option("scene", a->options.scene, "MJCF scene (models/scenes/*.xml)")->required();
  sub.add_option("--planner", a->options.planner,
                 PlannerChoices() + " (default: the scene's swarmnav/planner; listed below)");
  sub.add_option("--policy", a->options.policy, "learned policy checkpoint (implies --planner swarmnav)");
  sub.add_option("--seconds", a->options.seconds,
                 "simulated time limit [s] (default: the scene's swarmnav/time_limit, 30 s if it has none)")->check(::swarmnav::cli::SimulatedSeconds());
  sub.add_option("--seed", a->options.seed, "run seed: sensor noise, pedestrian walks")->capture_default_str()->transform(::swarmnav::cli::SeedDigits());
  sub.add_option("--set", a->options.extra_options,
                 "extra plugin options key=value;... (e.g. \"perception/gate=0.5;localization/latency=0.1\")");
  sub.add_flag("--full-time", a->full_time, "keep stepping after every car has arrived");
  a->options.threads = 2;
  sub.add_option("--threads", a->options.threads,
                 "threads for each control step's per-car work: LiDAR rays, perception, control (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub.add_option("--out", a->out, "output directory")->required();
  sub.add_option("--video", a->video, "record an H.264 mp4 here (runs the full time limit)")->check(Mp4Path());
  sub.add_option("--frames", a->frames, "write PNG frames into this directory");
  sub.add_option("--camera", a->camera, "top | track:car2 | a camera name in the MJCF")->capture_default_str();
  sub.add_option("--size", a->size, "frame size WxH")->capture_default_str();
  sub.add_option("--fps", a->fps, "video frames per simulated second")->capture_default_str();
  sub.add_option("--render-threads", a->render_threads,
                 "renderers drawing alternate frames, each on its own thread (the frames do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  sub.footer("Planners:\n" + PlannerHelp());
  return [a] { return RunRolloutCommand(*a); };
});

}  // namespace
}  // namespace swarmnav::cli
