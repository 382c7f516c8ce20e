// Headless rollouts of a scene with the plugin in the loop: trajectories, events and metrics.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "onboard/safety_filter.h"
#include "plugin/planner_factory.h"

namespace swarmnav {
class MujocoHost;
}

namespace swarmnav {

inline constexpr double kDefaultRolloutSeconds = 30.0;

struct RolloutOptions {
  std::string scene;             // MJCF file
  std::string planner;           // "" = the scene's swarmnav/planner (default orca)
  std::string policy;            // "" = the scene's swarmnav/policy
  std::string extra_options;     // more "key=value;..." host options
  // Simulated time limit [s]; 0: the scene's swarmnav/time_limit (the 2-D world's rule, 4 × the longest
  // start-goal time at v_max + 10 s), or kDefaultRolloutSeconds when the scene has none.
  double seconds = 0.0;
  uint64_t seed = 0;
  bool stop_when_done = true;    // stop early once every car is at its goal
  // Threads for each control step's per-car work (HostOptions::threads): the same results on any count.
  int threads = 1;
  PluginPlannerFactory planner_factory = MakeDefaultPlanner;
  // Called once after attaching (t = t0) and after every physics step, e.g. to record video frames.
  std::function<void(const mjModel*, mjData*)> on_step;
  // Called after every control step with the simulated time since the start [s] (e.g. progress lines).
  std::function<void(double sim_time)> on_control;
  // Called after every control step with the host (e.g. a gap study comparing perception with the truth).
  std::function<void(const MujocoHost& host)> observe;
};

struct RolloutEvent {
  double time = 0.0;
  std::string agent;
  std::string type;   // "goal_reached" | "collision"
  std::string other;  // what it collided with ("" for goal_reached)
};

struct AgentResult {
  std::string name;
  bool reached = false;
  double arrival_time = -1.0;  // [s], < 0 when not reached
  double path_length = 0.0;    // [m] of the chassis centre up to its arrival (ground truth, control rate)
  double average_speed = 0.0;  // path length / (arrival time, or the run's duration)
  int collisions = 0;
  // Control steps in which its SafetyFilter changed the command: adjusted, braking, recovering.
  int safety_adjusted = 0, safety_braking = 0, safety_recovering = 0;
};

// Where a rollout's wall time went [s]: the parts of each physics step and control step, measured on
// their own (steady clock), and what is left (setup, the timers themselves) as unaccounted().
struct RolloutProfile {
  double wall = 0.0;         // RolloutResult::wall_time: the stepping loop, attach excluded
  double physics = 0.0;      // mj_step1 + mj_step2, sensors off (collision detection, solver, integration)
  double sensors = 0.0;      // rangefinders and pose sensors, at the control rate
  double measure = 0.0;      // sensor readout into measurements, LiDAR noise
  double perception = 0.0;   // localisation, LiDAR perception, goal modifiers, the planner's view
  double planner = 0.0;      // the planner or policy
  double control = 0.0;      // goal approach, Ackermann controller, safety filter
  double pedestrians = 0.0;  // pedestrian drivers
  double bookkeeping = 0.0;  // health checks, trajectory rows, arrivals, contacts and collision events
  double video = 0.0;        // RolloutOptions::on_step: rendering and encoding when recording
  double accounted() const {
    return physics + sensors + measure + perception + planner + control + pedestrians + bookkeeping + video;
  }
  double unaccounted() const { return wall - accounted(); }
};

struct RolloutResult {
  std::string scene, planner;
  std::string policy;              // the checkpoint a learned planner loaded, as named (swarmnav/policy,
                                   // policy=, or the planner's default_checkpoint); "" for the others
  uint64_t seed = 0;
  double time_limit = 0.0;         // the limit the run had [s] (RolloutOptions::seconds resolved)
  double sim_time = 0.0;
  double wall_time = 0.0;
  double real_time_factor = 0.0;   // sim_time / wall_time
  bool success = false;            // every car reached its goal with no collision
  int collisions = 0;              // collision events (a new car-object contact pair)
  double min_separation = 0.0;     // smallest car-car centre distance [m] (+inf with one car)
  double min_pedestrian_separation = 0.0;  // smallest car-pedestrian centre distance [m]
  double compute_ms_mean = 0.0, compute_ms_max = 0.0;  // brain (perception+planner+controller) per control step
  int control_steps = 0;
  std::string health;              // first StepMonitor problem ("" when healthy)
  int threads = 1;                 // RolloutOptions::threads (wall times only)
  RolloutProfile profile;
  double plugin_seconds = 0.0;     // the engine plugin's work inside mj_step (HostProfile::plugin)
  std::vector<AgentResult> agents;
  std::vector<RolloutEvent> events;
  // Trajectory rows at every control step: time, agent, x, y, heading, commanded (planner) vx vy,
  // achieved vx vy, Ackermann speed and steering. Pedestrian rows (pedestrian = true, agent indexes
  // `pedestrians`) have the true position, the velocity over the last control period, its direction as
  // heading, and zeros for the command, speed and steering.
  struct Row {
    double time;
    int agent;
    double x, y, heading, cmd_vx, cmd_vy, vx, vy, speed, steering;
    bool pedestrian = false;
    SafetyAction safety = SafetyAction::kPass;  // what the car's SafetyFilter did this step
  };
  std::vector<Row> trajectory;
  std::vector<std::string> pedestrians;  // names, in the order of swarmnav/pedestrians
};

// Loads the scene, attaches the plugin, steps until `seconds` (or all arrived) and measures. A collision
// is counted when a car starts touching something that is not the ground; arrival when the true chassis
// centre first comes within swarmnav/goal_radius of the goal. Throws InputError for a bad scene.
RolloutResult RunRollout(const RolloutOptions& options);

// Runs `runs` on `threads` threads (each its own mjModel/mjData), results in the order of `runs`;
// `progress(done, total)` is called under a lock after each. The first error is rethrown after the
// running rollouts end, the rest are skipped. In an MPI job (dist/job.h) rank r runs runs r, r + K, ...
// and every rank returns all of them (gathered).
std::vector<RolloutResult> RunRollouts(const std::vector<RolloutOptions>& runs, int threads,
                                       const std::function<void(int done, int total)>& progress = {});

// Writes trajectories.csv, events.csv and metrics.json into `dir` (created if missing) as one unit
// (WriteFilesAtomic, eval/report.h).
void WriteRollout(const RolloutResult& result, const std::string& dir);

}  // namespace swarmnav
