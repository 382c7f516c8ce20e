// One interface for every navigation method: a robot's local view in, a velocity command out.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/observation.h"

namespace swarmnav {

// What one robot senses: itself, its preferred velocity, and the (at most m) nearest objects within
// r_max — the same sensing for every method (Sec. IV-B).
struct LocalView {
  SelfState self;
  double radius = 0.3;      // the robot's virtual radius R_c used for avoidance
  double max_speed = 1.5;   // v_max
  Vec2 pref_velocity;       // v_des of Sec. IV-E.1 (0 at the goal)
  std::vector<Neighbor> neighbors;  // physical radii; avoidance adds `radius` to each
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Called before each trial; stochastic planners reseed from it so trials are reproducible.
  virtual void Reset(uint64_t seed) {}
  // velocities[i] = the new velocity v^{t+1} for views[i]. Batched so a learned policy runs one forward
  // pass for the whole swarm; geometric planners treat the views one by one.
  virtual void Plan(std::span<const LocalView> views, std::span<Vec2> velocities) = 0;
};

// Sensing shared by every method (from the config's Table I: m, r_max, R_c, v_max).
struct SensingParams {
  int max_neighbors = 5;
  double range = 4.0;
  double radius = 0.3;
  double max_speed = 1.5;
  static SensingParams FromTable(const TableI& t) { return {t.m, t.r_max, t.R_c, t.v_max}; }
};

// Keeps the `max_neighbors` nearest of `candidates` (by centre distance) and fills `view`.
void MakeLocalView(const SelfState& self, std::span<const Neighbor> candidates, const SensingParams& sensing,
                   LocalView& view);
// Fills every field of `view` but its neighbours (what MakeLocalView does besides choosing them), for a
// caller whose neighbour list is already MakeLocalView's answer (World::PerceiveNearest's nearest
// max_neighbors within at most sensing.range, nearest first).
void MakeLocalViewSelf(const SelfState& self, const SensingParams& sensing, LocalView& view);

}  // namespace swarmnav
