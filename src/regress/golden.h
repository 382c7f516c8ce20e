// The golden file of `swarmnav regress`: what a set of seeded MuJoCo rollouts measured, with everything
// needed to run them again (scenes, seeds, planner, checkpoint, plugin options) and the content hashes
// that tell a changed input from a regression. JSON, sorted keys, one field per line.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plugin/rollout.h"

namespace swarmnav::regress {

inline constexpr const char* kGoldenSchema = "swarmnav-regress-golden";
inline constexpr int kGoldenSchemaVersion = 1;

// How every run of a golden file is made (the options of `regress record`).
struct RunSettings {
  std::string planner;   // "" = each scene's swarmnav/planner
  std::string policy;    // "" = each scene's swarmnav/policy (else models/policies/<method>.pt); stored path
  std::string set;       // more plugin options "key=value;..."
  double seconds = 0.0;  // simulated seconds per run; 0 = each scene's swarmnav/time_limit
};

struct GoldenScene {
  std::string name;           // file stem, e.g. "real_random" (unique within a golden file)
  std::string path;           // stored path: relative to the golden file's folder, or a data path
  std::string sha256;         // of the scene file
  std::string policy;         // the checkpoint a learned planner loaded ("" for a geometric planner)
  std::string policy_sha256;  // of that .pt ("" when none)
};

// The metrics of one run that a check compares (plugin/rollout.h for their definitions).
struct RunMetrics {
  bool success = false;                  // every car at its goal, zero collisions
  int collisions = 0;                    // collision events
  int arrived = 0, agents = 0;           // cars at their goal / cars
  double last_arrival_s = -1.0;          // the last car's arrival time [s]; -1 unless all arrived
  double min_separation_m = -1.0;        // smallest car-car centre distance [m]; -1 with one car
  std::vector<std::string> cars;         // names, in the scene's order
  std::vector<double> arrival_time_s;    // per car [s]; -1 when it did not arrive
  std::vector<double> path_length_m;     // per car [m], up to its arrival
  int safety_interventions = 0;          // control steps in which a SafetyFilter changed a command
  std::string health;                    // "" when the simulation stayed healthy, else the first problem
};

struct GoldenRun {
  std::string scene;  // GoldenScene::name
  uint64_t seed = 0;
  RunMetrics metrics;
};

struct GoldenFile {
  std::string swarmnav_version;  // of the build that recorded it
  std::string command;           // the command line that recorded it
  RunSettings settings;
  std::vector<GoldenScene> scenes;
  std::vector<GoldenRun> runs;   // scene-major, seeds ascending
};

RunMetrics MetricsOf(const RolloutResult& result);

// Reads and validates a golden file: every field present with its type, finite numbers in range, runs
// naming listed scenes. Throws InputError naming the file and the field.
GoldenFile ReadGolden(const std::string& path);

// Writes the file atomically (temporary file + rename): pretty JSON, sorted keys, trailing newline.
void WriteGolden(const GoldenFile& golden, const std::string& path);

// Paths in a golden file. StorePath: a path that exists from the working directory becomes relative to
// `golden_dir` (so a golden file and its scenes can move together, e.g. in a repository); any other
// path (a data path such as models/scenes/real_random.xml, found by ResolveDataPath) is kept as given.
// LoadPath reverses it: relative to `golden_dir` when that exists, else ResolveDataPath.
std::string StorePath(const std::string& given, const std::string& golden_dir);
std::string LoadPath(const std::string& stored, const std::string& golden_dir);

}  // namespace swarmnav::regress
