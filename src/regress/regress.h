// `swarmnav regress`: record golden metrics of seeded MuJoCo rollouts of a user's scenes, then check
// that a later build, controller setting or checkpoint still meets them.
//
//   GoldenFile g = Record(record_options);      WriteGolden(g, "golden.json");
//   CheckReport r = Check(ReadGolden("golden.json"), "golden.json", check_options);
//   r.failed() → exit 1; InputError (missing scene, changed scene or checkpoint) → exit 2.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "plugin/planner_factory.h"
#include "regress/compare.h"
#include "regress/golden.h"
#include "regress/junit.h"

namespace swarmnav::regress {

using Progress = std::function<void(int done, int total)>;

struct RecordOptions {
  std::vector<std::string> scenes;  // MJCF files as the user named them
  int seeds = 5;                    // seeds first_seed .. first_seed + seeds - 1 per scene
  uint64_t first_seed = 1;
  RunSettings settings;             // settings.policy as the user named it
  std::string out;                  // the golden file to be written (paths are stored relative to its folder)
  std::string command;              // the command line, stored in the file
  int threads = 2;
  PluginPlannerFactory planner_factory = MakeDefaultPlanner;
  Progress progress;
};

// Runs every scene × seed and returns the golden file (the caller writes it). InputError on a bad scene,
// option or checkpoint, before any long run starts.
GoldenFile Record(const RecordOptions& options);

struct CheckOptions {
  Tolerances tolerances;
  std::string set;      // plugin options added after the golden file's ("does this setting break a scene?")
  bool update = false;  // inputs may have changed: re-record instead of refusing
  // Inputs may have changed: compare the recorded runs against the scenes and checkpoints as they are
  // now ("what does my edit do to the goldens?"), each change named on stderr; the file is not rewritten.
  bool allow_changed = false;
  int threads = 2;
  PluginPlannerFactory planner_factory = MakeDefaultPlanner;
  Progress progress;
};

struct CheckReport {
  GoldenFile fresh;               // the same runs measured now (what --update writes)
  std::vector<CaseResult> cases;  // in the golden file's order
  int failed() const;             // runs with a finding
};

// Re-runs exactly the golden file's runs and compares them. Unless options.update, a scene or checkpoint
// whose content hash differs from the recorded one is an InputError ("changed since recording"), as is a
// scene that is no longer there.
CheckReport Check(const GoldenFile& golden, const std::string& golden_path, const CheckOptions& options);

}  // namespace swarmnav::regress
