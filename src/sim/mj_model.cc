#include "sim/mj_model.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/config.h"

namespace swarmnav {
namespace {

thread_local std::string last_warning;

void ThrowingErrorHandler(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }
void RecordingWarningHandler(const char* msg) { last_warning = msg ? msg : ""; }

std::string Named(const mjModel* m, int type, int id, const char* kind) {
  const char* n = mj_id2name(m, type, id);
  return std::string("<") + kind + (n && *n ? std::string(" name=\"") + n + "\"" : " #" + std::to_string(id)) + ">";
}

// MuJoCo compiles numbers it cannot simulate (a zero or NaN timestep hangs or poisons a run; an
// infinite position or a 1e300 mass ends in NaN): refused here, before any step, naming the element.
void CheckNumbers(const mjModel* m, const std::string& name) {
  auto bad = [](double v, double limit) { return !std::isfinite(v) || std::fabs(v) > limit; };
  auto fail = [&](const std::string& where, const std::string& what) {
    throw InputError(name + ": " + where + ": " + what);
  };
  // A positive minimum, not just > 0: 1e-9 s would take 1e10 steps for ten simulated seconds.
  if (!std::isfinite(m->opt.timestep) || m->opt.timestep < 1e-5 || m->opt.timestep > 0.1)
    fail("<option timestep>", "must be a finite number in [1e-5, 0.1] s (got " + std::to_string(m->opt.timestep) + ")");
  for (int k = 0; k < 3; ++k)
    if (bad(m->opt.gravity[k], 1e3)) fail("<option gravity>", "must be finite, |g| <= 1000 m/s^2");
  for (int b = 0; b < m->nbody; ++b) {
    if (!std::isfinite(m->body_mass[b]) || m->body_mass[b] < 0 || m->body_mass[b] > 1e6)
      fail(Named(m, mjOBJ_BODY, b, "body"), "mass must be a finite number in [0, 1e6] kg");
    for (int k = 0; k < 3; ++k)
      if (bad(m->body_pos[3 * b + k], 1e5)) fail(Named(m, mjOBJ_BODY, b, "body"), "pos must be finite, within 1e5 m");
  }
  for (int g = 0; g < m->ngeom; ++g)
    for (int k = 0; k < 3; ++k)
      if (bad(m->geom_size[3 * g + k], 1e5)) fail(Named(m, mjOBJ_GEOM, g, "geom"), "size must be finite, within 1e5 m");
  for (int q = 0; q < m->nq; ++q)
    if (bad(m->qpos0[q], 1e5)) fail("qpos0[" + std::to_string(q) + "]", "must be finite, within 1e5");
}

MjModelPtr Checked(mjModel* m, const std::string& name, const char* err) {
  if (!m) {
    // One line: MuJoCo's text spans lines ("XML Error: ...\nElement 'geom', line 3").
    std::string text;
    for (char c : std::string(err)) {
      if (c == '\n') {
        if (!text.empty() && text.back() != ' ') text += "; ";
      } else {
        text += c;
      }
    }
    while (!text.empty() && (text.back() == ' ' || text.back() == ';')) text.pop_back();
    throw InputError(name + ": MuJoCo could not load the model: " + (text.empty() ? "unknown error" : text));
  }
  MjModelPtr model(m);
  CheckNumbers(model.get(), name);
  return model;
}

}  // namespace

void InstallMujocoErrorHandlers() {
  mju_user_error = ThrowingErrorHandler;
  mju_user_warning = RecordingWarningHandler;
}

std::string TakeMujocoWarningText() {
  std::string text;
  text.swap(last_warning);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

MjModelPtr LoadModel(const std::string& path) {
  InstallMujocoErrorHandlers();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such model file");
  char err[1024] = "";
  return Checked(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)), path, err);
}

MjModelPtr LoadModelFromString(const std::string& xml, const std::string& name) {
  InstallMujocoErrorHandlers();
  // mjVFS holds fixed-size name tables (about 2 MB): keep it on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file = "swarmnav_inline.xml";
  if (mj_addBufferVFS(vfs.get(), file.c_str(), xml.data(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw InputError(name + ": could not create MuJoCo's in-memory file");
  }
  char err[1024] = "";
  mjModel* m = mj_loadXML(file.c_str(), vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  return Checked(m, name, err);
}

MjDataPtr MakeData(const mjModel* m) {
  InstallMujocoErrorHandlers();
  mjData* d = mj_makeData(m);
  if (!d) throw MujocoError("mj_makeData failed");
  return MjDataPtr(d);
}

}  // namespace swarmnav
