// The trial runner: many independent trials of one method on one scenario family, in parallel,
// deterministic for a seed whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planners/planner.h"
#include "world/scenario.h"
#include "world/world.h"

namespace swarmnav {

// Creates one planner per worker thread.
using PlannerFactory = std::function<std::unique_ptr<Planner>()>;

// Positions of every robot and dynamic obstacle at every step of one trial (for plots).
struct TrialTrace {
  double dt = 0.1;
  double map_size = 0.0;
  std::vector<Vec2> starts, goals;
  std::vector<std::vector<Vec2>> robots;     // [robot][step]
  std::vector<std::vector<Vec2>> velocities; // [robot][step]
  std::vector<std::vector<Vec2>> obstacles;  // [obstacle][step]
  std::vector<StaticObstacle> statics;
};

struct TrialResult {
  uint64_t seed = 0;
  TrialStatus status = TrialStatus::kRunning;
  double time = 0.0;                // simulated seconds until the trial ended
  int steps = 0;
  double avg_speed = 0.0;           // mean over robots of path length / arrival time (arrived robots)
  double avg_distance = 0.0;        // mean path length over robots
  double plan_seconds = 0.0;        // wall time inside Planner::Plan, all steps
  double min_separation = kInfinity;
  int robots = 0;
  int arrived = 0;
  int collided = 0;                 // robots that collided (the trial ends at the first collision step)
  // Why the trial failed: "robot", "dynamic_obstacle" or "static_obstacle" (what the first colliding
  // robot hit), "timeout", or "" for a success.
  std::string failure;
  std::vector<CollisionRecord> collisions;  // the collisions of the step that ended the trial
};

struct EvalSpec {
  ScenarioSpec scenario;
  int trials = 100;
  uint64_t seed = 0;   // trial k uses TrialSeed(seed, k)
  int threads = 2;
  bool trace_first = false;  // keep the TrialTrace of trial 0
};

struct EvalResult {
  std::string method;
  EvalSpec spec;
  std::vector<TrialResult> trials;
  TrialTrace first_trace;
  // Aggregates. Speed and distance over successful trials only, as in the paper (NaN when none).
  double success_rate = 0.0, collision_rate = 0.0, timeout_rate = 0.0;
  double avg_speed = 0.0, avg_distance = 0.0;
  double avg_compute_ms = 0.0;        // per step, for all robots together
  double compute_us_per_robot = 0.0;  // per step and robot
  double min_separation = kInfinity;  // over all trials
  // Robot-level rates over all trials: collided robots / robots, arrived robots / robots.
  double robot_collision_rate = 0.0, robot_arrival_rate = 0.0;
  // Failed trials by reason (TrialResult::failure): robot, dynamic_obstacle, static_obstacle, timeout.
  int failures_robot = 0, failures_dynamic = 0, failures_static = 0, failures_timeout = 0;
};

uint64_t TrialSeed(uint64_t seed, int trial);

// One control step of a whole swarm — every active robot senses (World::Perceive → MakeLocalView), the
// planner plans once for all of them, the world integrates — with buffers reused across steps. The
// trial runner and the benchmarks share it.
class SwarmStepper {
 public:
  // kNearest (default): World::PerceiveNearest hands each view its nearest few. kGatherAndSort: the
  // earlier path, World::Perceive's every candidate in range, MakeLocalView keeping the nearest; same
  // neighbours in the same order (tested), kept as the benchmark's baseline.
  enum class SensingPath { kNearest, kGatherAndSort };
  SensingPath sensing_path = SensingPath::kNearest;
  // With measure_cpu set, each Step adds this thread's CPU time in sensing (perception and views),
  // planning and the world step to `cpu` [s] (for `swarmnav bench`).
  struct PhaseTimes {
    double sense = 0.0, plan = 0.0, world = 0.0;
  };
  bool measure_cpu = false;
  PhaseTimes cpu;
  // Called on each robot's view before planning (e.g. a benchmark's own preferred-velocity rule).
  std::function<void(int robot, LocalView& view)> adjust;
  // When set, replaces the sensing above (World::PerceiveNearest / Perceive, then MakeLocalView), e.g. a
  // benchmark's baseline: Prepare once per step, then View for each active robot, in index order. Not owned.
  struct CustomSensing {
    virtual ~CustomSensing() = default;
    virtual void Prepare(const World& world) = 0;
    virtual void View(const World& world, int robot, const SensingParams& sensing, LocalView& view) = 0;
  };
  CustomSensing* custom_sensing = nullptr;
  // Returns the wall time spent inside Planner::Plan [s].
  double Step(World& world, Planner& planner);

 private:
  std::vector<LocalView> views_;  // views_[k] belongs to robot index_[k]; only the first `count` are live
  std::vector<int> index_;
  std::vector<Vec2> planned_, commands_;
  std::vector<Neighbor> candidates_;
};

// Runs one trial to its end: sense → plan → step until success, collision or timeout.
TrialResult RunTrial(const ScenarioSpec& spec, const Config& config, uint64_t trial_seed, Planner& planner,
                     TrialTrace* trace = nullptr);

// `progress(done, total)` is called from worker threads (serialised) after each trial; may be empty.
EvalResult RunEvaluation(const std::string& method, const EvalSpec& spec, const Config& config,
                         const PlannerFactory& factory, const std::function<void(int, int)>& progress = {});

// The JSON record of an evaluation (keys: method, map, robots, obstacles, trials, seed, success_rate,
// avg_speed, avg_distance, avg_compute_ms, compute_us_per_robot, collision_rate, timeout_rate,
// min_separation, robot_collision_rate, robot_arrival_rate, failures {robot, dynamic_obstacle,
// static_obstacle, timeout}, config, per-trial results with each trial's failure reason and collisions).
std::string EvalResultJson(const EvalResult& result, const Config& config);

}  // namespace swarmnav
