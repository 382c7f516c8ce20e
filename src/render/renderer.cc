#include "render/renderer.h"

#include <cstring>
#include <string>

#include "core/config.h"

namespace swarmnav::render {

namespace {

constexpr int kMaxSize = 8192;

std::string ListNames(const mjModel* m, int type, int count) {
  std::string s;
  for (int i = 0; i < count; ++i) {
    const char* n = mj_id2name(m, type, i);
    if (!n || !*n) continue;
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s.empty() ? "(none)" : s;
}

}  // namespace

std::unique_ptr<Renderer> Renderer::Create(const mjModel* m, const RenderOptions& o) {
  if (!m) throw InputError("render: no model");
  const int w = o.width > 0 ? o.width : m->vis.global.offwidth;
  const int h = o.height > 0 ? o.height : m->vis.global.offheight;
  if (o.width < 0 || o.height < 0 || w <= 0 || h <= 0 || w > kMaxSize || h > kMaxSize)
    throw InputError("render: size " + std::to_string(w) + "x" + std::to_string(h) +
                     " out of range (1.." + std::to_string(kMaxSize) + " per side)");
  if (o.msaa_samples < 0) throw InputError("render: msaa_samples must be >= 0");
  if (o.max_geoms < 0 || o.overlay_geoms < 0) throw InputError("render: max_geoms / overlay_geoms must be >= 0");

  std::unique_ptr<Renderer> r(new Renderer());
  r->m_ = m;

  mjv_defaultCamera(&r->cam_);
  switch (o.camera.kind) {
    case CameraSpec::Kind::kTop:
      r->cam_ = TopDownCamera(m, static_cast<double>(w) / h);
      break;
    case CameraSpec::Kind::kTrack: {
      // "track:car2" follows body car2, else the car's chassis car2_chassis (sim/car_names.h).
      int body = mj_name2id(m, mjOBJ_BODY, o.camera.name.c_str());
      if (body < 0) body = mj_name2id(m, mjOBJ_BODY, (o.camera.name + "_chassis").c_str());
      if (body < 0)
        throw InputError("--camera track:" + o.camera.name + ": no body named '" + o.camera.name + "' or '" +
                         o.camera.name + "_chassis' in the model (bodies: " + ListNames(m, mjOBJ_BODY, m->nbody) + ")");
      r->cam_.type = mjCAMERA_TRACKING;
      r->cam_.trackbodyid = body;
      r->cam_.distance = o.camera.track_distance;
      r->cam_.elevation = o.camera.track_elevation;
      r->cam_.azimuth = o.camera.track_azimuth;
      break;
    }
    case CameraSpec::Kind::kNamed: {
      const int cam = mj_name2id(m, mjOBJ_CAMERA, o.camera.name.c_str());
      if (cam < 0)
        throw InputError("--camera " + o.camera.name + ": no camera named '" + o.camera.name +
                         "' in the model (use top, track:BODY or one of: " + ListNames(m, mjOBJ_CAMERA, m->ncam) +
                         ")");
      r->cam_.type = mjCAMERA_FIXED;
      r->cam_.fixedcamid = cam;
      break;
    }
  }

  r->gl_ = OsMesaContext::Create(w, h);

  mjv_defaultOption(&r->opt_);
  r->opt_.flags[mjVIS_RANGEFINDER] = o.show_rangefinder_rays ? 1 : 0;

  const int maxgeom = o.max_geoms > 0 ? o.max_geoms : m->ngeom + m->nsite + m->nbody + o.overlay_geoms;
  mjv_defaultScene(&r->scn_);
  mjv_makeScene(m, &r->scn_, maxgeom);
  r->scn_.flags[mjRND_SHADOW] = o.shadows ? 1 : 0;
  r->scn_.flags[mjRND_REFLECTION] = o.reflections ? 1 : 0;

  // mjr_makeContext sizes the offscreen framebuffer from m->vis; apply our size and samples to a
  // shallow copy (same arrays, read only) instead of the caller's model.
  mjModel view = *m;
  view.vis.global.offwidth = w;
  view.vis.global.offheight = h;
  view.vis.quality.offsamples = o.msaa_samples;
  mjr_defaultContext(&r->con_);
  mjr_makeContext(&view, &r->con_, mjFONTSCALE_150);
  r->made_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &r->con_);
  if (r->con_.currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("render: the OpenGL context has no offscreen framebuffer");
  if (r->con_.offWidth < w || r->con_.offHeight < h)
    throw std::runtime_error("render: offscreen buffer is " + std::to_string(r->con_.offWidth) + "x" +
                             std::to_string(r->con_.offHeight) + ", smaller than the requested " +
                             std::to_string(w) + "x" + std::to_string(h));

  r->frame_.width = w;
  r->frame_.height = h;
  r->frame_.rgb.assign(static_cast<size_t>(w) * h * 3, 0);
  r->raw_.assign(r->frame_.rgb.size(), 0);
  return r;
}

Renderer::~Renderer() {
  if (made_) {
    gl_->MakeCurrent();
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
  }
}

const Frame& Renderer::Render(mjData* d, const Overlays& overlays) {
  Prepare(d, overlays);
  return Draw();
}

void Renderer::Prepare(mjData* d, const Overlays& overlays) {
  if (cam_.type == mjCAMERA_TRACKING && !tracking_started_) {
    // MuJoCo's tracking camera eases its lookat towards the body; start it on the body instead of
    // swooping in from the origin.
    for (int k = 0; k < 3; ++k) cam_.lookat[k] = d->subtree_com[3 * cam_.trackbodyid + k];
    tracking_started_ = true;
  }
  mjv_updateScene(m_, d, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  dropped_ = AddOverlays(overlays, &scn_);
}

const Frame& Renderer::Draw() {
  gl_->MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  const mjrRect viewport{0, 0, frame_.width, frame_.height};
  mjr_render(viewport, &scn_, &con_);
  mjr_readPixels(raw_.data(), nullptr, viewport, &con_);
  // OpenGL rows run bottom-up; frames run top-down.
  const size_t row = static_cast<size_t>(frame_.width) * 3;
  for (int y = 0; y < frame_.height; ++y)
    std::memcpy(&frame_.rgb[y * row], &raw_[(frame_.height - 1 - y) * row], row);
  return frame_;
}

}  // namespace swarmnav::render
