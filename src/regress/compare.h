// Comparing a run with its golden record: hard failures (success lost, a new collision, fewer cars at
// their goal, an unhealthy simulation) and drifts beyond a tolerance (arrival time, path length, min
// separation, safety-filter interventions). Tolerances have defaults a user overrides per metric in a
// YAML file.
#pragma once

#include <string>
#include <vector>

#include "regress/golden.h"

namespace swarmnav::regress {

// A drift is allowed up to max(absolute, relative · |golden value|).
struct Tolerance {
  double relative = 0.0;
  double absolute = 0.0;
  double Allowed(double golden) const;
};

struct Tolerances {
  Tolerance arrival_time{0.05, 0.5};         // each car's arrival time [s], either way
  Tolerance path_length{0.05, 0.2};          // each car's path length [m], either way
  Tolerance min_separation{0.0, 0.05};       // smallest car-car distance [m], a decrease only
  Tolerance safety_interventions{0.5, 5.0};  // safety-filter control steps, an increase only
};

// Reads a tolerance file: top-level keys arrival_time, path_length, min_separation,
// safety_interventions, each a mapping with `relative` and/or `absolute` (finite, >= 0; relative <= 10);
// a metric left out keeps its default. Anything else is an InputError naming the file and key.
Tolerances LoadTolerances(const std::string& path);

struct Finding {
  std::string metric;   // e.g. "collisions", "arrival_time[car2]"
  bool hard = false;    // a hard failure (else a drift beyond its tolerance)
  std::string message;  // "2 -> 3 (a new collision)"
};

// What changed from `golden` to `now` beyond the tolerances (empty: the run holds).
std::vector<Finding> Compare(const RunMetrics& golden, const RunMetrics& now, const Tolerances& tol);

}  // namespace swarmnav::regress
