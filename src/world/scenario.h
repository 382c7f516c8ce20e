// Scenario generators: the paper's circle (Table II / III) and random start/goal layouts.
#pragma once

#include <cstdint>
#include <string>

#include "core/config.h"
#include "world/entities.h"

namespace swarmnav {

struct ScenarioSpec {
  std::string layout = "circle";  // "circle" | "random" | "corridor"
  double map_size = 10.0;         // L [m]
  int robots = 10;
  int dynamic_obstacles = 0;
  int static_obstacles = 0;  // discs of radius 0.2–0.4 m placed away from starts and goals
  // Circle only: each start is moved by an offset drawn uniformly in a disc of this radius [m] and its
  // goal stays diametrically opposite (goal = −start). 0 (default) is the paper's exact circle, where an
  // obstacle-free trial is the same scenario whatever the seed; a few cm make the trials of one cell
  // differ, so a success rate over them measures reliability instead of repeating one run.
  double start_jitter = 0.0;
};

// Limits of a scenario spec (ValidateSpec): robots and obstacles of each kind, and the map side [m].
inline constexpr int kMaxScenarioRobots = 10000;
inline constexpr double kMaxScenarioMap = 10000.0;

// Throws InputError for robots < 1, map_size ≤ 0, negative obstacle counts, an unknown layout or a
// start_jitter outside [0, 1] m.
void ValidateSpec(const ScenarioSpec& spec);

// Circle (Sec. V-B): robots evenly spaced on the circle of radius L/2, each goal diametrically opposite;
// dynamic obstacles start uniformly in the disc of radius 0.6·L/2, ≥ 1 m from every start.
// Random: starts and goals uniform in the map, pairwise ≥ 4 robot radii apart.
// Corridor: head-on lanes through a walled corridor (scenario.cc has the geometry).
// Deterministic in `seed`.
Scenario MakeScenario(const ScenarioSpec& spec, const Config& config, uint64_t seed);

// The hook for more layouts: build a Scenario directly (World accepts any Scenario) and let this fill in
// its time limit: factor × (longest start–goal distance / v_max) + slack (config.world).
void SetTimeLimit(Scenario& scenario, const Config& config);

}  // namespace swarmnav
