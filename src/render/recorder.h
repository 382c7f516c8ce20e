// Records a rollout: renders a frame every 1/fps of simulated time, feeds the video (ffmpeg) and/or
// numbered PNG frames, and keeps each car's trail and goal marker in the car's colour.
//
// The rollout loop calls it once after reset and after every mj_step:
//   auto rec = render::Recorder::Create(m, opts, {{"car0", true, {2, 0}}, {"car1", true, {-2, 0}}});
//   rec->Observe(d);  for (...) { mj_step(m, d); rec->Observe(d); }  rec->Finish();
#pragma once

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "render/renderer.h"
#include "render/video_writer.h"

namespace swarmnav::render {

// A car to follow: its trail is drawn from the body's world position, its goal as a disc.
struct AgentTrack {
  std::string body;
  bool has_goal = false;
  Vec2 goal;
  double goal_radius = 0.2;  // R_goal
};

struct RecorderOptions {
  RenderOptions render;
  std::string video_path;  // empty: no video
  std::string frames_dir;  // empty: no PNG frames (created when missing; frame_000000.png, …)
  double fps = 30.0;       // frames per second of simulated time (and of the video)
  bool trails = true;
  double trail_spacing = 0.02;  // a trail point is stored when the car has moved this far [m]
  double trail_line_width = 3.0;  // [pixels]; 0: capsules of radius 0.015 m (slow)
  VideoOptions video;           // ffmpeg / codec settings; size and fps are taken from above
  // Renderers drawing alternate frames, the first on the caller's thread, each other on its own with
  // its own OSMesa context (software rasterising is mostly one thread's work per frame, so two draw
  // about 1.3-1.7x the frames); the frames and the video are the same on any count. 1..8.
  int render_threads = 2;
};

class Recorder {
 public:
  // Refuses bad options with InputError: no output at all, fps ≤ 0, unknown agent body, and whatever
  // Renderer::Create and VideoWriter::Open refuse.
  static std::unique_ptr<Recorder> Create(const mjModel* m, const RecorderOptions& options,
                                          std::vector<AgentTrack> agents);

  // Updates the trails and renders every frame due by d->time (frame k is due at t0 + k / fps, t0 the
  // time of the first call). `extra` overlays (LiDAR hits, tracks) are drawn on these frames. Returns
  // how many frames were written by this call.
  int Observe(mjData* d, const Overlays& extra = {});

  // Finishes the video (renames it into place). Throws std::runtime_error when ffmpeg failed.
  void Finish();

  int frames() const { return frames_; }  // written so far
  const Renderer& renderer() const { return *slots_[0]->renderer; }

  ~Recorder();

 private:
  Recorder() = default;
  // One renderer; slot 0 draws on the caller's thread, the others on their own.
  struct Slot {
    std::unique_ptr<Renderer> renderer;
    std::thread thread;
    std::mutex mu;
    std::condition_variable cv;
    bool busy = false;   // Draw asked for and not finished
    bool quit = false;
    int frame = -1;      // the frame it holds, not yet written (-1: none)
    std::exception_ptr error;
  };
  static void SlotLoop(Slot& slot, const mjModel* m, const RenderOptions& ro);  // slots 1.. on their threads
  void Submit(mjData* d, const Overlays& o);  // prepares the next frame and has its slot draw it
  void Collect(Slot& slot);                   // waits for the slot's frame and writes it
  void WriteFrame(const Frame& f);

  const mjModel* m_ = nullptr;
  RecorderOptions options_;
  std::vector<AgentTrack> agents_;
  std::vector<int> body_ids_;
  std::vector<Trail> trails_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::unique_ptr<VideoWriter> video_;
  double floor_z_ = 0.0;
  bool started_ = false;
  double t0_ = 0.0;
  int frames_ = 0;     // written
  int submitted_ = 0;  // prepared and handed to a slot
};

// Parses "WIDTHxHEIGHT" (e.g. "640x480"); throws InputError naming `field`.
void ParseFrameSize(const std::string& text, const std::string& field, int* width, int* height);

}  // namespace swarmnav::render
