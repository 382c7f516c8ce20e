// Headless MuJoCo renderer: OSMesa context + mjrContext offscreen buffer + one camera, producing RGB
// frames of an mjData state with optional overlays.
//
//   auto r = render::Renderer::Create(m, {.width = 640, .height = 480});
//   const render::Frame& f = r->Render(d);          // after mj_step / mj_forward
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

#include "render/camera.h"
#include "render/frame.h"
#include "render/osmesa_context.h"
#include "render/overlays.h"

namespace swarmnav::render {

struct RenderOptions {
  int width = 0;   // 0: the model's <visual><global offwidth>
  int height = 0;  // 0: the model's <visual><global offheight>
  CameraSpec camera;
  // Quality: off by default (software rendering is ~5–9 fps with them, ~50–65 fps without at 640×480).
  bool shadows = false;
  bool reflections = false;
  int msaa_samples = 0;  // offscreen multisampling (m->vis.quality.offsamples)
  bool show_rangefinder_rays = false;
  // Capacity of the abstract scene; 0: the model's geoms and sites plus `overlay_geoms`.
  int max_geoms = 0;
  int overlay_geoms = 6000;
};

class Renderer {
 public:
  // Refuses bad options with InputError: non-positive or too large size (> 8192), negative samples,
  // unknown tracked body or MJCF camera (the message names it). `m` must outlive the renderer; it is not
  // modified (the offscreen size and samples are applied to a shallow copy for mjr_makeContext).
  static std::unique_ptr<Renderer> Create(const mjModel* m, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the state `d` (positions must be current: call after mj_step or mj_forward). The frame is
  // owned by the renderer and overwritten by the next call. Render = Prepare, then Draw.
  const Frame& Render(mjData* d, const Overlays& overlays = {});
  // The abstract scene of `d` with the overlays (mjv_updateScene; no OpenGL: any thread, while no Draw
  // runs), then the frame of the last prepared scene (OpenGL: on the thread that created the renderer
  // or that calls it alone).
  void Prepare(mjData* d, const Overlays& overlays = {});
  const Frame& Draw();
  const Frame& frame() const { return frame_; }  // the last one drawn
  // Continues another renderer's camera (a tracking camera eases towards its body frame by frame), so
  // that renderers taking turns draw what one would.
  void ContinueCamera(const Renderer& from) {
    cam_ = from.cam_;
    tracking_started_ = from.tracking_started_;
  }

  // Overlay geoms dropped in the last Render because the scene was full (raise max_geoms if > 0).
  int dropped_overlay_geoms() const { return dropped_; }
  int width() const { return frame_.width; }
  int height() const { return frame_.height; }
  const mjvCamera& camera() const { return cam_; }

 private:
  Renderer() = default;

  const mjModel* m_ = nullptr;
  std::unique_ptr<OsMesaContext> gl_;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjrContext con_;
  bool made_ = false;
  std::vector<unsigned char> raw_;  // bottom-up rows from glReadPixels
  Frame frame_;
  int dropped_ = 0;
  bool tracking_started_ = false;
};

}  // namespace swarmnav::render
