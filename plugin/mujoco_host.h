// The seam between SwarmNav and MuJoCo (implementation: mujoco_host.cc, the only plugin file that calls
// the MuJoCo API): reads the scene's <custom> keys, finds each car's sensors and actuators by name
// (models/cars/README.md), evaluates sensors only at the control/LiDAR rate (mjDSBL_SENSOR on the other
// steps), runs the SwarmBrain and writes d->ctrl. One MujocoHost per (mjModel, mjData): no process-wide
// state of its own, so two scenes in one process do not interfere. (MuJoCo's error/warning callbacks
// are process-wide by MuJoCo's design; sim/mj_model.h installs them idempotently.)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "plugin/planner_factory.h"
#include "plugin/plugin_config.h"
#include "plugin/swarm_brain.h"

namespace swarmnav {

struct HostOptions {
  std::string source = "<model>";  // the scene file, for messages
  std::string options;             // "key=value;..." overrides (plugin_config.h ApplyOptions)
  PluginPlannerFactory planner_factory = MakeDefaultPlanner;
  bool drive_pedestrians = true;   // drive swarmnav/pedestrians with sim/pedestrian_driver.h
  // Threads for each control step's per-car work (LiDAR rays, perception, control and safety; the
  // planner and the physics stay on the caller's): the same results on any count.
  int threads = 1;
};

// A contact between a car and something that is not the ground.
struct ContactRecord {
  int agent = -1;
  std::string other;  // another agent's name, a pedestrian's name or the static geom's name
};

// Wall seconds spent in each part of MujocoHost::Step since Reset (the brain's own split: brain().profile()).
struct HostProfile {
  double physics = 0.0;      // mj_step1 + mj_step2 with sensors off: collisions, constraint solver, integration
  double sensors = 0.0;      // mj_sensorPos (LiDAR rays by LidarCaster) + mj_sensorVel at the control rate: rangefinders, pose sensors
  double measure = 0.0;      // reading the sensors into measurements, LiDAR noise (LidarRing::Compute)
  double brain = 0.0;        // SwarmBrain::Step
  double pedestrians = 0.0;  // the pedestrian drivers
};

class MujocoHost {
 public:
  // Reads the configuration from m's <custom> keys plus options.options, builds the brain from
  // options.planner_factory, and resets (seed = the run seed). `m` must outlive the host; its
  // opt.disableflags are toggled during Step and restored after it. Throws InputError naming
  // options.source and the missing key, sensor or actuator.
  static std::unique_ptr<MujocoHost> Attach(mjModel* m, mjData* d, const HostOptions& options);

  // Reseeds noise, walks and planner, forgets tracks, and schedules a control step at d->time. Call it
  // after mj_resetData (or anything that moves d->time back). With start jitter configured
  // (swarmnav/start/*), every car is put at its start pose (the model's qpos0) moved by this seed's
  // jitter, at rest, and mj_forward runs.
  void Reset(uint64_t seed);
  // A new episode: mj_resetData, then Reset(seed).
  void Restart(uint64_t seed);
  // Domain randomisation: every geom's sliding friction and every car body's mass and inertia become the
  // model's values at attach × these factors (1, 1: the model as loaded). Takes effect from the next step.
  void ScaleDynamics(double friction, double mass);

  // One physics step with the plugin in the loop: mj_step1; if a control step is due (every
  // 1/control_rate s from the attach time) read sensors, run the brain, write ctrl; drive the
  // pedestrians; mj_step2. Sensors are evaluated only on control steps.
  void Step();
  // Step in two halves, for a caller that acts between the brain's perception and its planning (the
  // MuJoCo training environment feeds the policy's sampled actions to its planner there). BeginStep:
  // mj_step1 and, on a control step, the sensors, the measurements and SwarmBrain::Perceive; returns
  // whether this is a control step (brain().view(i) is then fresh). EndStep: on a control step
  // SwarmBrain::Decide and ctrl; the pedestrians; mj_step2. Step() = BeginStep(); EndStep().
  bool BeginStep();
  void EndStep();

  const PluginConfig& config() const { return brain_->config(); }
  const SwarmBrain& brain() const { return *brain_; }
  bool controlled_last_step() const { return controlled_; }
  double time() const { return d_->time; }  // the simulation time of the host's mjData [s]
  int control_steps() const { return control_steps_; }
  double last_control_seconds() const { return last_control_seconds_; }  // wall time of the last brain step
  const HostProfile& profile() const { return profile_; }
  const std::vector<AckermannCommand>& commands() const { return commands_; }
  const std::vector<CarMeasurement>& measurements() const { return measurements_; }

  // Ground truth for recorders (read from the current mjData, no sensors needed).
  Pose2 TruePose(int agent) const;
  Vec2 TrueVelocity(int agent) const;
  int pedestrians() const;
  Vec2 PedestrianPosition(int k) const;
  const std::string& PedestrianName(int k) const;
  double PedestrianRadius(int k) const;  // its largest geom's radius [m]
  // Current contacts of cars with anything but the ground (and their own parts).
  void Contacts(std::vector<ContactRecord>& out) const;

  ~MujocoHost();

 private:
  MujocoHost() = default;
  struct Bindings;
  void Measure();  // sensors → measurements_, then the brain's perception
  void Command();  // the brain's decision → d->ctrl
  void TruthNeighbors();  // measurements_[i].truth, for perception/source = truth
  void JitterStarts(uint64_t seed);
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::unique_ptr<WorkerPool> pool_;  // HostOptions::threads; declared first, so destroyed last
  std::unique_ptr<SwarmBrain> brain_;
  std::unique_ptr<Bindings> b_;
  std::vector<CarMeasurement> measurements_;
  std::vector<AckermannCommand> commands_;
  double next_control_ = 0.0;
  bool controlled_ = false;
  int saved_flags_ = 0;     // m_->opt.disableflags between BeginStep and EndStep
  bool in_step_ = false;    // between BeginStep and EndStep
  int control_steps_ = 0;
  double last_control_seconds_ = 0.0;
  HostProfile profile_;
};

}  // namespace swarmnav
