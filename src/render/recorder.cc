#include "render/recorder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/config.h"
#include "core/crash_point.h"
#include "plot/png.h"

namespace swarmnav::render {

void ParseFrameSize(const std::string& text, const std::string& field, int* width, int* height) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w <= 0 || h <= 0)
    throw InputError(field + ": '" + text + "' is not a size like 640x480");
  *width = w;
  *height = h;
}

std::unique_ptr<Recorder> Recorder::Create(const mjModel* m, const RecorderOptions& o,
                                           std::vector<AgentTrack> agents) {
  if (o.video_path.empty() && o.frames_dir.empty())
    throw InputError("recorder: neither a video path nor a frames directory was given");
  if (!(o.fps > 0.0) || !std::isfinite(o.fps)) throw InputError("recorder: --fps must be > 0");
  if (!(o.trail_spacing >= 0.0)) throw InputError("recorder: trail_spacing must be >= 0");
  if (o.render_threads < 1 || o.render_threads > 8) throw InputError("recorder: render_threads must be in [1, 8]");
  std::unique_ptr<Recorder> r(new Recorder());
  r->m_ = m;
  r->options_ = o;
  for (size_t i = 0; i < agents.size(); ++i) {
    const int id = mj_name2id(m, mjOBJ_BODY, agents[i].body.c_str());
    if (id < 0) throw InputError("recorder: no body named '" + agents[i].body + "' in the model");
    r->body_ids_.push_back(id);
    Trail t;
    t.color = RobotRgba(static_cast<int>(i), 0.9f);
    t.line_width = o.trail_line_width;
    t.width = 0.015;
    r->trails_.push_back(std::move(t));
  }
  r->agents_ = std::move(agents);
  r->floor_z_ = FindArena(m).center[2];
  // Slot 0 here (it refuses bad render options with their message); the others on their threads, each
  // creating its renderer there (an OSMesa context stays on the thread that made it current).
  r->slots_.push_back(std::make_unique<Slot>());
  r->slots_[0]->renderer = Renderer::Create(m, o.render);
  for (int k = 1; k < o.render_threads; ++k) {
    r->slots_.push_back(std::make_unique<Slot>());
    Slot& slot = *r->slots_.back();
    slot.busy = true;  // until its renderer exists
    slot.thread = std::thread([&slot, m, ro = o.render] { SlotLoop(slot, m, ro); });
    std::unique_lock<std::mutex> lock(slot.mu);
    slot.cv.wait(lock, [&] { return !slot.busy; });
    if (slot.error) std::rethrow_exception(slot.error);  // ~Recorder joins the threads
  }
  if (!o.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.frames_dir, ec);
    if (ec) throw InputError("--frames " + o.frames_dir + ": cannot create the directory: " + ec.message());
  }
  if (!o.video_path.empty()) {
    VideoOptions vo = o.video;
    vo.width = r->slots_[0]->renderer->width();
    vo.height = r->slots_[0]->renderer->height();
    vo.fps = o.fps;
    r->video_ = VideoWriter::Open(o.video_path, vo);
  }
  return r;
}

// A slot's thread: creates its renderer (its OSMesa context is current on this thread from then on),
// then draws whenever Submit asks, until ~Recorder says quit.
void Recorder::SlotLoop(Slot& slot, const mjModel* m, const RenderOptions& ro) {
  std::unique_lock<std::mutex> lock(slot.mu);
  try {
    slot.renderer = Renderer::Create(m, ro);
  } catch (...) {
    slot.error = std::current_exception();
  }
  slot.busy = false;
  slot.cv.notify_all();
  while (slot.renderer) {
    slot.cv.wait(lock, [&] { return slot.busy || slot.quit; });
    if (slot.quit) break;
    lock.unlock();
    std::exception_ptr error;
    try {
      slot.renderer->Draw();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    slot.error = error;
    slot.busy = false;
    slot.cv.notify_all();
  }
  slot.renderer.reset();  // its OpenGL context is current here
}

int Recorder::Observe(mjData* d, const Overlays& extra) {
  if (!started_) {
    started_ = true;
    t0_ = d->time;
  }
  if (options_.trails) {
    for (size_t i = 0; i < body_ids_.size(); ++i) {
      const mjtNum* p = d->xpos + 3 * body_ids_[i];
      auto& pts = trails_[i].points;
      const double z = floor_z_ + 0.01;
      if (pts.empty() || std::hypot(p[0] - pts.back()[0], p[1] - pts.back()[1]) >= options_.trail_spacing)
        pts.push_back({p[0], p[1], z});
    }
  }
  int written = 0;
  // Frame k is due at t0 + k / fps; the small tolerance absorbs the rounding of summed timesteps.
  while (d->time + 1e-9 >= t0_ + submitted_ / options_.fps) {
    Overlays o = extra;
    o.floor_z = floor_z_;
    for (size_t i = 0; i < agents_.size(); ++i)
      if (agents_[i].has_goal)
        o.goals.push_back({agents_[i].goal, agents_[i].goal_radius, RobotRgba(static_cast<int>(i), 0.45f)});
    if (options_.trails) o.trails.insert(o.trails.end(), trails_.begin(), trails_.end());
    const int before = frames_;
    Submit(d, o);
    written += frames_ - before;
  }
  return written;
}

void Recorder::Submit(mjData* d, const Overlays& o) {
  const int n = static_cast<int>(slots_.size());
  Slot& slot = *slots_[submitted_ % n];
  // Its previous frame, submitted n frames ago, is the oldest one not yet written.
  if (slot.frame >= 0) Collect(slot);
  if (submitted_ > 0) slot.renderer->ContinueCamera(*slots_[(submitted_ - 1) % n]->renderer);
  slot.renderer->Prepare(d, o);
  slot.frame = submitted_++;
  if (&slot == slots_[0].get()) {
    slot.renderer->Draw();
  } else {
    std::lock_guard<std::mutex> lock(slot.mu);
    slot.busy = true;
    slot.cv.notify_all();
  }
  if (n == 1) Collect(slot);
}

void Recorder::Collect(Slot& slot) {
  if (slot.thread.joinable()) {
    std::unique_lock<std::mutex> lock(slot.mu);
    slot.cv.wait(lock, [&] { return !slot.busy; });
    if (slot.error) {
      std::exception_ptr e = slot.error;
      slot.error = nullptr;
      std::rethrow_exception(e);
    }
  }
  if (slot.frame != frames_) throw std::logic_error("recorder: frames out of order");
  slot.frame = -1;
  WriteFrame(slot.renderer->frame());
}

Recorder::~Recorder() {
  for (size_t k = 1; k < slots_.size(); ++k) {
    Slot& slot = *slots_[k];
    {
      std::lock_guard<std::mutex> lock(slot.mu);
      slot.quit = true;
    }
    slot.cv.notify_all();
    if (slot.thread.joinable()) slot.thread.join();
  }
}

void Recorder::WriteFrame(const Frame& f) {
  if (video_) video_->Write(f);
  if (!options_.frames_dir.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", frames_);
    plot::WriteRgbPng((std::filesystem::path(options_.frames_dir) / name).string(), f.width, f.height,
                      f.rgb.data());
  }
  ++frames_;
  CrashPoint("video.frame");  // a kill test's instant: one more frame written
}

void Recorder::Finish() {
  const int n = static_cast<int>(slots_.size());
  while (frames_ < submitted_) Collect(*slots_[frames_ % n]);
  if (video_) video_->Close();
}

}  // namespace swarmnav::render
