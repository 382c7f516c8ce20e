// The dynamics-gap study: the same episode — same cars, starts (the MuJoCo run's, start jitter
// included), goals, static obstacles and pedestrian walks (the MuJoCo pedestrians' recorded tracks) —
// in MuJoCo through the plugin and in the 2-D world the policy was trained in, with the same planner
// or policy, over seeds; per-run metrics side by side, plus what only MuJoCo has: how well the cars
// track their commands and how far the LiDAR perception is from the truth. Ablations are options:
// ground-truth neighbours in MuJoCo (perception/source = truth), holonomic instead of Ackermann
// dynamics in 2-D, and the hand-written layers off (the plugin's stage switches, through `extra`).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/vec2.h"
#include "plugin/planner_factory.h"
#include "plugin/rollout.h"
#include "world/entities.h"

namespace swarmnav {

struct GapOptions {
  std::vector<std::string> scenes;  // MJCF files
  int seeds = 5;
  uint64_t first_seed = 1;
  std::string planner;        // "" = each scene's swarmnav/planner
  std::string policy;         // "" = each scene's swarmnav/policy
  std::string extra;          // more plugin options for the MuJoCo runs ("safety/enabled=0;...")
  bool truth_neighbors = false;  // MuJoCo: the planner sees the true objects instead of LiDAR tracks
  bool holonomic = false;        // 2-D: holonomic robots instead of the car's kinematic bicycle
  double seconds = 0.0;          // 0: each scene's time limit
  int threads = 2;               // runs in parallel, each with its own model, data and planners; same results for any count
  PluginPlannerFactory planner_factory = MakeDefaultPlanner;  // builds both worlds' planner
};

// What a run achieved, measured the same way in both worlds.
struct GapRunMetrics {
  bool success = false;        // every car arrived, none collided
  int cars = 0;
  int arrived = 0;
  int collided = 0;            // cars with at least one collision
  double arrival_time = 0.0;   // mean over the arrived cars [s] (NaN: none)
  double path_length = 0.0;    // mean over the arrived cars [m] (NaN: none)
  double avg_speed = 0.0;      // mean over the arrived cars of path length / arrival time [m/s] (NaN: none)
  double min_separation = 0.0; // smallest car-car centre distance [m] (NaN: one car)
  std::vector<std::vector<Vec2>> paths;  // each car's positions at the control steps (for the overlay)
};

struct GapRun {
  std::string scene;       // file stem
  std::string scene_path;  // the MJCF file
  std::vector<Vec2> goals; // the cars' goals
  uint64_t seed = 0;
  GapRunMetrics two_d, mujoco;
  // MuJoCo only.
  double velocity_tracking_error = 0.0;  // mean |commanded − achieved velocity| of driving cars [m/s]
  double perception_position_error = 0.0;  // mean distance of a tracked mover to the true one [m] (NaN: none matched)
  double perception_velocity_error = 0.0;  // mean |tracked − true velocity| of those [m/s] (NaN: none matched)
  double perception_miss_rate = 0.0;       // true movers within 3 m of a car with no track within 0.3 m
  double localization_latency = 0.0;       // swarmnav/localization/latency [s]
  double control_period = 0.0;             // 1 / swarmnav/control_rate [s]
  double brain_ms = 0.0;                   // brain time per control step [ms] (timing: not in the JSON)
  std::vector<std::vector<Vec2>> pedestrian_paths;
};

struct GapStudy {
  GapOptions options;
  std::vector<GapRun> runs;  // scene-major, seeds in order
};

// The 2-D side of a MuJoCo run's episode: the run's starts and headings (its first control step), the
// scene's goals and static obstacles (its geoms), each pedestrian walking its recorded track (one entry
// per control step), the 2-D world at the control period with the car's limits (kinematic bicycle, or
// holonomic), the cars as discs of their half-length.
struct TwoDEpisode {
  Scenario scenario;
  Config config;
};
TwoDEpisode MakeTwoDEpisode(const RolloutResult& run, const PluginConfig& config, const std::string& scene,
                            bool holonomic);

// Runs every scene × seed in both worlds, `threads` runs at a time. `progress(run, done, total)` is called
// (serialised) as each run ends. Throws InputError for a bad scene or option.
GapStudy RunGapStudy(const GapOptions& options,
                     const std::function<void(const GapRun& run, int done, int total)>& progress = {});

// gap.json (schema swarmnav.gap; no timings: the same seed gives the same file), gap.md (per scene, the
// metrics averaged over seeds side by side, and the command) and <scene>_overlay.png (2-D and MuJoCo
// paths of the first seed), written together into `dir`.
void WriteGapStudy(const GapStudy& study, const std::string& dir, const std::string& command);

}  // namespace swarmnav
