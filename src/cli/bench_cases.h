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
// sensing below (same neighbours, so the same run) with this thread's CPU time split into sense / plan /
// world.
//
// The sensing compared: kHashGridSort, the sensing the speed issue measured, kept verbatim as the
// baseline (a hash grid of r_max cells rebuilt every step, everything in range listed, its indices
// sorted, the nearest m picked by partial_sort on recomputed distances);
// kGatherAndSort, today's World::Perceive (everything in range, on the dense grid) and MakeLocalView;
// kNearest, World::PerceiveNearest (the default). Plan and world step are today's code in all three.
enum class ClassicSensing { kHashGridSort, kGatherAndSort, kNearest };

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
  static Run RunOnce(int member, ClassicSensing sensing);
  // The benchmark body (Iterations(1)): each member's three runs (one per sensing) in lockstep, a step of
  // each in turn, so that a slower or faster spell of the machine falls on all three alike.
  void RunEnsemble(benchmark::State& state);
  const std::vector<Run>& runs(ClassicSensing sensing) const { return runs_[static_cast<int>(sensing)]; }
  static Config ClassicConfig();

 private:
  int ensemble_;
  std::vector<Run> runs_[3];
};

}  // namespace swarmnav::cli
