// swarmnav render: draw a scene headless (no controller: the scene evolves passively, or the car poses
// of a rollout's trajectories.csv are replayed with --replay) to a PNG, an mp4 and/or numbered PNG frames. Useful to look at a scene and to time the renderer; rollouts with a
// policy record video through render::Recorder in `swarmnav rollout`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "core/config.h"
#include "plot/png.h"
#include "render/recorder.h"
#include "render/renderer.h"
#include "render/replay.h"
#include "render/scene_agents.h"
#include "sim/mj_model.h"

namespace swarmnav::cli {
namespace {

struct RenderArgs {
  std::string scene, png, video, frames, replay, camera = "top", size;
  double seconds = 0.0, fps = 30.0;
  bool shadows = false, reflections = false, rays = false, no_trails = false;
  int msaa = 0;
  int render_threads = 2;
};

int RunRender(const RenderArgs& a) {
  if (a.png.empty() && a.video.empty() && a.frames.empty())
    throw InputError("render: give -o FRAME.png, --video OUT.mp4 and/or --frames DIR");
  if (a.seconds < 0.0) throw InputError("render: --seconds must be >= 0");
  MjModelPtr m = LoadModel(a.scene);
  MjDataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());

  render::RenderOptions ro;
  ro.camera = render::ParseCameraSpec(a.camera);
  if (!a.size.empty()) render::ParseFrameSize(a.size, "--size", &ro.width, &ro.height);
  ro.shadows = a.shadows;
  ro.reflections = a.reflections;
  ro.msaa_samples = a.msaa;
  ro.show_rangefinder_rays = a.rays;

  if (!a.replay.empty() && a.video.empty() && a.frames.empty())
    throw InputError("render: --replay needs --video or --frames");
  const auto wall0 = std::chrono::steady_clock::now();
  int frames = 0;
  if (!a.video.empty() || !a.frames.empty()) {
    render::RecorderOptions o;
    o.render = ro;
    o.video_path = a.video;
    o.frames_dir = a.frames;
    o.fps = a.fps;
    o.render_threads = a.render_threads;
    o.trails = !a.no_trails;
    auto rec = render::Recorder::Create(m.get(), o, render::AgentTracksFromScene(m.get(), a.scene));
    if (!a.replay.empty()) {
      // Car poses from the CSV, one frame every 1/fps of recorded time.
      const render::Replay replay = render::Replay::FromCsv(m.get(), a.replay);
      const double t_end = a.seconds > 0.0 ? std::min(replay.end_time(), replay.start_time() + a.seconds)
                                           : replay.end_time();
      const long n = std::lround(std::floor((t_end - replay.start_time()) * a.fps + 1e-9)) + 1;
      for (long k = 0; k < n; ++k) {
        replay.Apply(replay.start_time() + k / a.fps, m.get(), d.get());
        rec->Observe(d.get());
        if ((k + 1) % std::max<long>(1, n / 10) == 0)
          std::fprintf(stderr, "[render] replay t=%.2f s, %d frames\n", d->time, rec->frames());
      }
    } else {
      // Passive simulation: the scene's own dynamics, no controller.
      rec->Observe(d.get());
      const long steps = std::lround(a.seconds / m->opt.timestep);
      for (long k = 0; k < steps; ++k) {
        mj_step(m.get(), d.get());
        rec->Observe(d.get());
        if ((k + 1) % std::max<long>(1, steps / 10) == 0)
          std::fprintf(stderr, "[render] t=%.2f s, %d frames\n", d->time, rec->frames());
      }
    }
    rec->Finish();
    frames = rec->frames();
  } else {
    const long steps = std::lround(a.seconds / m->opt.timestep);
    for (long k = 0; k < steps; ++k) mj_step(m.get(), d.get());
  }
  if (!a.png.empty()) {
    auto r = render::Renderer::Create(m.get(), ro);
    render::Overlays goals;
    goals.floor_z = render::FindArena(m.get()).center[2];
    const auto tracks = render::AgentTracksFromScene(m.get(), a.scene);
    for (size_t i = 0; i < tracks.size(); ++i)
      if (tracks[i].has_goal)
        goals.goals.push_back({tracks[i].goal, tracks[i].goal_radius, render::RobotRgba(static_cast<int>(i), 0.45f)});
    const render::Frame& f = r->Render(d.get(), goals);
    plot::WriteRgbPng(a.png, f.width, f.height, f.rgb.data());
    ++frames;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("scene=%s sim_seconds=%.3f frames=%d wall_seconds=%.3f frames_per_wall_second=%.2f", a.scene.c_str(),
              d->time, frames, wall, wall > 0 ? frames / wall : 0.0);
  if (!a.video.empty()) std::printf(" video=%s", a.video.c_str());
  if (!a.png.empty()) std::printf(" png=%s", a.png.c_str());
  if (!a.frames.empty()) std::printf(" frames_dir=%s", a.frames.c_str());
  std::printf("\n");
  return 0;
}

SWARMNAV_COMMAND("render", "Render a scene headless (OSMesa) to a PNG, an mp4 or PNG frames", [](CLI::App& sub) {
  auto a = std::make_shared<RenderArgs>();
  sub.add_option("scene", a->scene, "MJCF scene")->required();
  sub.add_option("-o,--output", a->png, "write the final state as a PNG");
  sub.add_option("--video", a->video, "write an H.264 mp4 of the run (needs ffmpeg)")->check(Mp4Path());
  sub.add_option("--frames", a->frames, "write numbered PNG frames into this directory");
  sub.add_option("--seconds", a->seconds, "simulated seconds (passive: no controller); with --replay: at most")
      ->capture_default_str()->check(::swarmnav::cli::SimulatedSeconds());
  sub.add_option("--replay", a->replay, "replay a rollout's trajectories.csv (car poses) instead of simulating");
  sub.add_option("--camera", a->camera, "top | track:BODY | an MJCF camera name")->capture_default_str();
  sub.add_option("--size", a->size, "WIDTHxHEIGHT (default: the scene's <visual><global offwidth offheight>)");
  sub.add_option("--fps", a->fps, "frames per simulated second")->capture_default_str();
  sub.add_option("--render-threads", a->render_threads,
                 "renderers drawing alternate frames of a video or --frames, each on its own thread (the frames do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  sub.add_flag("--shadows", a->shadows, "render shadows (slow in software)");
  sub.add_flag("--reflections", a->reflections, "render reflections (slow in software)");
  sub.add_option("--msaa", a->msaa, "offscreen multisamples (slow in software)")->capture_default_str();
  sub.add_flag("--rays", a->rays, "show the rangefinder rays");
  sub.add_flag("--no-trails", a->no_trails, "do not draw the cars' trails");
  return [a] { return RunRender(*a); };
});

}  // namespace
}  // namespace swarmnav::cli
