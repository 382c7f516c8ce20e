// The seam between SwarmNav and MuJoCo (implementation: mujoco_host.cc, the plugin file that calls the
// MuJoCo API): reads the scene's <custom> keys and the engine plugin's <config> (plugin/engine_plugin.h),
// finds each car's sites and actuators by name (models/cars/README.md), casts the LiDAR rings at the
// control rate, runs the SwarmBrain and writes d->ctrl. MuJoCo runs it through the engine plugin
// swarmnav.swarm: one MujocoHost per mjData (its plugin_data), called from inside mj_step. No
// process-wide state of its own. (MuJoCo's error/warning callbacks are process-wide by MuJoCo's design;
// sim/mj_model.h installs them idempotently.)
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

// Wall seconds spent in each part of the plugin's work since Reset (the brain's own split: brain().profile()).
struct HostProfile {
  double plugin = 0.0;       // all of Compute: the plugin's share of mj_step (the rest is MuJoCo's physics)
  double sensors = 0.0;      // casting the LiDAR rings (LidarCaster) at the control rate
  double measure = 0.0;      // poses, velocities and scans into measurements, LiDAR noise (LidarRing::Compute)
  double brain = 0.0;        // SwarmBrain::Perceive + Decide
  double pedestrians = 0.0;  // the pedestrian drivers
};

class MujocoHost {
 public:
  // The engine plugin's host for d: reads the configuration from m's <custom> keys plus options.options
  // (the plugin's <config> attributes, or a caller's overrides), binds the cars and builds the brain from
  // options.planner_factory. Not reset: MuJoCo calls the plugin's reset right after creating the mjData
  // (ConfigureEngineHost, which replaces a host, resets too). Never writes the model. `m` must outlive
  // the host. Throws InputError naming options.source and the missing key, site or actuator.
  static std::unique_ptr<MujocoHost> Attach(const mjModel* m, mjData* d, const HostOptions& options);

  // Reseeds noise, walks and planner, forgets tracks, and schedules a control step at d->time. The
  // plugin's reset calls it from mj_resetData. With start jitter configured (swarmnav/start/*), every
  // car is put at its start pose (the model's qpos0) moved by this seed's jitter, at rest, and
  // mj_forward runs.
  void Reset(uint64_t seed);
  // Domain randomisation, for the owner of the model (the MuJoCo training environment): every geom's
  // sliding friction and every car body's mass and inertia become the model's values at attach × these
  // factors (1, 1: the model as loaded). Takes effect from the next step.
  void ScaleDynamics(mjModel* m, double friction, double mass);

  // The plugin's step, called by MuJoCo in mj_passive (positions, contacts and body velocities of this
  // step are computed; the actuators have not yet read ctrl): if a control step is due, cast the LiDAR,
  // measure, perceive, decide and write ctrl; then drive the pedestrians. Does nothing while Reset runs
  // its own mj_forward, or a second time in the same instant (a host's mj_forward before mj_step).
  void Compute();
  // Split control, for a caller that acts between the brain's perception and its planning (the MuJoCo
  // training environment feeds the policy's sampled actions to its planner there): with it on, Compute
  // stops after SwarmBrain::Perceive on a control step; the caller steps with mj_step1, reads
  // brain().view(i), and calls FinishControl() (Decide, ctrl) before mj_step2.
  void SetSplitControl(bool on) { split_ = on; }
  bool control_pending() const { return pending_; }
  void FinishControl();

  const PluginConfig& config() const { return brain_->config(); }
  const SwarmBrain& brain() const { return *brain_; }
  bool controlled_last_step() const { return controlled_; }  // the last mj_step ran a control step
  double time() const { return d_->time; }  // the simulation time of the host's mjData [s]
  int control_steps() const { return control_steps_; }
  double last_control_seconds() const { return last_control_seconds_; }  // wall time of the last brain step
  const HostProfile& profile() const { return profile_; }
  const std::vector<AckermannCommand>& commands() const { return commands_; }
  const std::vector<CarMeasurement>& measurements() const { return measurements_; }

  // Ground truth for recorders (read from the current mjData, no sensors needed).
  Pose2 TruePose(int agent) const;  // the chassis' pose
  Pose2 ImuPose(int agent) const;   // the IMU site's, as the car measures it (before localisation noise)
  Vec2 TrueVelocity(int agent) const;
  int pedestrians() const;
  Vec2 PedestrianPosition(int k) const;
  const std::string& PedestrianName(int k) const;
  double PedestrianRadius(int k) const;  // its largest geom's radius [m]
  // Current contacts of cars with anything but the ground (and their own parts).
  void Contacts(std::vector<ContactRecord>& out) const;
  // Per agent: 1 once it has touched anything but the ground since the last Reset (checked at every Compute).
  const std::vector<char>& collided() const { return collided_; }

  ~MujocoHost();

 private:
  MujocoHost() = default;
  struct Bindings;
  void Measure();  // poses, velocities and scans → measurements_, then the brain's perception
  void Command();  // the brain's decision → d->ctrl
  void TruthNeighbors();  // measurements_[i].truth, for perception/source = truth
  void JitterStarts(uint64_t seed);
  const mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::unique_ptr<WorkerPool> pool_;  // HostOptions::threads; declared first, so destroyed last
  std::unique_ptr<SwarmBrain> brain_;
  std::unique_ptr<Bindings> b_;
  std::vector<CarMeasurement> measurements_;
  std::vector<AckermannCommand> commands_;
  double next_control_ = 0.0;
  double last_compute_time_ = -1.0;  // d->time of the last Compute that ran (one per instant)
  bool controlled_ = false;
  bool resetting_ = false;  // inside Reset (its mj_forward must not run a control step)
  bool split_ = false, pending_ = false;
  int control_steps_ = 0;
  double last_control_seconds_ = 0.0;
  HostProfile profile_;
  std::vector<char> collided_;
  // f(agent, other geom) for every contact of a car with anything but the ground and its own parts.
  template <class F>
  void ForEachCarContact(F&& f) const;
};

}  // namespace swarmnav
