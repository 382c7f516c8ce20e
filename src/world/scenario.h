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
};

// Throws InputError for robots < 1, map_size ≤ 0, negative obstacle counts or an unknown layout.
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
