// Health checks while stepping a MuJoCo model. MuJoCo 2.2.2 does not stop on trouble: a full contact or
// constraint buffer drops contacts, a bad acceleration resets the state to qpos0 and t = 0 and only
// bumps a counter in mjData::warning. StepMonitor turns those into messages; CheckModel steps a model
// for a while (pedestrians driven, cars optionally driven straight) and reports.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace swarmnav {

class StepMonitor {
 public:
  // Remembers the warning counters and time of `d` (call after mj_resetData / mj_makeData).
  void Reset(const mjData* d);
  // Call after each mj_step. Returns "" when healthy, else a message: new warnings (by name, e.g.
  // "contact buffer full (nconmax)", "bad qacc (NaN/inf, state reset)"), NaN in qpos/qvel, or time that
  // did not advance.
  std::string Check(const mjModel* m, const mjData* d);

 private:
  int last_count_[mjNWARNING] = {};
  double last_time_ = 0.0;
};

// The name of warning `w` (mjtWarning) in words.
std::string WarningName(int w);

struct CheckOptions {
  double seconds = 10.0;       // simulated time
  double sensor_rate = 10.0;   // [Hz] sensors are evaluated at this rate only (mjDSBL_SENSOR otherwise)
  double drive_speed = 0.0;    // [m/s] rear wheels of every car "<agent>" driven at this speed, steering 0
  uint64_t seed = 0;           // pedestrian walk seed
  // Drive the cars (drive_speed) and the pedestrians here; off when the model's own engine plugin
  // (swarmnav.swarm) drives them.
  bool drive = true;
};

struct CheckReport {
  int steps = 0;
  double sim_time = 0.0;
  int max_ncon = 0, max_nefc = 0;
  int nconmax = 0, njmax = 0;
  std::vector<std::string> problems;  // the first few problems, each with the time it occurred
  int problem_count = 0;
  bool ok() const { return problem_count == 0; }
};

// Steps a fresh mjData of `m` (m->opt.disableflags is toggled for the sensor rate and restored). Pedestrians listed in swarmnav/pedestrians are driven by
// PedestrianDriver; cars listed in swarmnav/agents get `drive_speed` on their drive actuators.
// Throws InputError (naming `source`) for bad <custom> keys; MujocoError for a MuJoCo fatal error.
CheckReport CheckModel(mjModel* m, const CheckOptions& options, const std::string& source);

}  // namespace swarmnav
