// Loading MuJoCo models with clear errors: owning pointers for mjModel/mjData, a loader that turns
// MuJoCo's error buffer into an InputError naming the file, and an error handler that replaces
// MuJoCo's default one (which prints and waits for Enter on stdin) with a C++ exception.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

namespace swarmnav {

// A fatal error raised inside MuJoCo (mju_error), e.g. a memory allocation failure in mj_makeData.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Points mju_user_error at a handler that throws MujocoError and mju_user_warning at one that keeps
// the text for TakeMujocoWarningText() instead of printing it (warnings are also counted in
// mjData::warning; see sim/step_check.h). MuJoCo's handlers are process-wide function pointers, so this
// is idempotent and affects every model. The loaders below call it; call it yourself before using
// MuJoCo on a model you loaded another way. The exception unwinds through MuJoCo's C frames (built with
// unwind tables on Debian/x86-64); discard the mjData it was thrown for.
void InstallMujocoErrorHandlers();

// The last warning text MuJoCo passed to mju_user_warning on this thread (e.g. "Nan, Inf or huge value
// in QACC at DOF 3. The simulation is unstable."), then clears it; "" when there was none.
std::string TakeMujocoWarningText();

// Loads an MJCF (or URDF) file. Throws InputError "<path>: ..." when the file is missing or MuJoCo
// rejects it (the message carries MuJoCo's own text, which names the element and line), and when a
// number it compiled cannot be simulated: a timestep outside (0, 0.1] s or not finite, a body mass
// outside [0, 1e6] kg, a position, size, gravity or qpos0 that is not finite or beyond 1e5.
MjModelPtr LoadModel(const std::string& path);

// Compiles MJCF text held in memory; `name` stands for the file in messages. <include> is not
// resolved (the text must be self-contained).
MjModelPtr LoadModelFromString(const std::string& xml, const std::string& name);

// mj_makeData with the error handler installed; throws MujocoError when MuJoCo cannot allocate.
MjDataPtr MakeData(const mjModel* m);

}  // namespace swarmnav
