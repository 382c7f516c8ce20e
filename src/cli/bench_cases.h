// Workloads of `swarmnav bench`.
#pragma once

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "eval/evaluation.h"

namespace swarmnav::cli {

// N robots in a random layout of constant density (L = 10 m · sqrt(N / 10)), advanced 20 steps with the
// planner itself so velocities are realistic, then frozen: RunPlan times one Plan() for all robots.
class BenchCase {
 public:
  BenchCase(std::string method, const PlannerFactory& factory, const Config& config, int robots);
  void RunPlan(benchmark::State& state);

 private:
  void Prepare();
  std::string method_;
  PlannerFactory factory_;
  Config config_;
  int robots_;
  std::unique_ptr<Planner> planner_;
  std::vector<LocalView> views_;
  std::vector<Vec2> out_;
};

// RVO2's classic circle benchmark with ORCA: 250 agents on a circle of radius 200 going to antipodes,
// time step 0.25, neighbour distance 15, 10 neighbours, time horizons 10/10, radius 1.5, max speed 2,
// preferred speed 1 (RVO2's example normalises the goal vector). Whole runs (every step until all
// arrive) of an ensemble of starts: member k has the layout rotated by k·1e-6 rad (the scenario is
// chaotic: its step count moves with the last bits of the starts). Each member runs on both sensing
// paths (same neighbours, so the same run) with this thread's CPU time split into sense / plan / world.
class OrcaClassicCase {
 public:
  explicit OrcaClassicCase(int ensemble) : ensemble_(ensemble) {}
  struct Run {
    bool all_arrived = false;
    int steps = 0;
    long long overlap_steps = 0;  // agent-steps spent overlapping another agent
    double min_separation = 0.0;  // smallest surface gap [m]
    SwarmStepper::PhaseTimes cpu;  // CPU seconds per phase over the whole run
    double cpu_total() const { return cpu.sense + cpu.plan + cpu.world; }
  };
  static Run RunOnce(int member, SwarmStepper::SensingPath path);
  // The benchmark body: the whole ensemble on `path` (Iterations(1)).
  void RunEnsemble(benchmark::State& state, SwarmStepper::SensingPath path);
  const std::vector<Run>& runs(SwarmStepper::SensingPath path) const {
    return path == SwarmStepper::SensingPath::kNearest ? nearest_ : gather_;
  }
  static Config ClassicConfig();

 private:
  int ensemble_;
  std::vector<Run> nearest_, gather_;
};

}  // namespace swarmnav::cli
