#include "cli/bench_cases.h"

#include <chrono>
#include <cmath>

#include "planners/orca_planner.h"

namespace swarmnav::cli {
namespace {

// One control step of a whole swarm: sense, plan, integrate. Returns false once the world is done.
// RVO2's example rule for the preferred velocity: towards the goal at `speed`, slowing within one metre
// of it (the goal vector is normalised only when longer than 1).
void Rvo2PrefVelocity(const World& w, SwarmStepper& stepper, double speed) {
  stepper.adjust = [&w, speed](int i, LocalView& view) {
    const Vec2 g = w.robots()[i].goal - w.robots()[i].position;
    view.pref_velocity = (NormSq(g) > 1.0 ? Normalized(g) : g) * speed;
  };
}

}  // namespace

BenchCase::BenchCase(std::string method, const PlannerFactory& factory, const Config& config, int robots)
    : method_(std::move(method)), factory_(factory), config_(config), robots_(robots) {}

void BenchCase::Prepare() {
  planner_ = factory_();
  planner_->Reset(1);
  ScenarioSpec spec{"random", 10.0 * std::sqrt(robots_ / 10.0), robots_, 0, 0};
  Config c = config_;
  c.world.time_limit_slack = 1e6;
  World w(MakeScenario(spec, c, 7), c, 7);
  SwarmStepper stepper;
  for (int k = 0; k < 20 && !w.done(); ++k) stepper.Step(w, *planner_);
  std::vector<Neighbor> cand;
  const SensingParams sensing = SensingParams::FromTable(c.table);
  views_.resize(robots_);
  for (int i = 0; i < robots_; ++i) {
    w.Perceive(i, cand);
    MakeLocalView(w.Self(i), cand, sensing, views_[i]);
  }
  out_.assign(robots_, Vec2{});
}

void BenchCase::RunPlan(benchmark::State& state) {
  if (!planner_) Prepare();
  for (auto _ : state) {
    planner_->Plan(views_, out_);
    benchmark::DoNotOptimize(out_.data());
  }
  state.counters["robots"] = robots_;
  state.counters["us_per_robot"] = benchmark::Counter(
      static_cast<double>(robots_), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

Config OrcaClassicCase::ClassicConfig() {
  Config c;
  c.source = "<RVO2 circle benchmark>";
  c.table.R_c = 1.5;      // avoidance radius = agent radius
  c.table.r_max = 15.0;   // neighbour distance
  c.table.m = 10;         // max neighbours
  c.table.v_max = 2.0;
  c.table.v_min = -2.0;
  c.table.R_goal = 1.5;   // RVO2's example: reached when within one radius
  c.world.dt = 0.25;
  c.world.robot_radius = 1.5;
  c.world.time_limit_factor = 10.0;
  c.world.stop_on_collision = false;  // RVO2 reports steps until all arrive; overlaps are counted
  return c;
}

OrcaClassicCase::Run OrcaClassicCase::RunOnce(int member, SwarmStepper::SensingPath path) {
  const Config c = ClassicConfig();
  OrcaParams params = OrcaParams::FromConfig(c);
  params.time_horizon = 10.0;
  params.time_horizon_obstacle = 10.0;
  Scenario scenario = MakeScenario(ScenarioSpec{"circle", 400.0, 250, 0, 0}, c, 0);
  const double angle = member * 1e-6;
  for (Robot& r : scenario.robots) {
    r.position = r.start = Rotated(r.start, angle);
    r.goal = Rotated(r.goal, angle);
    r.heading += angle;
  }
  World w(std::move(scenario), c, 0);
  auto planner = OrcaPlanner::Create(params);
  SwarmStepper stepper;
  stepper.sensing_path = path;
  stepper.measure_cpu = true;
  Rvo2PrefVelocity(w, stepper, 1.0);
  while (!w.done()) stepper.Step(w, *planner);
  Run r;
  r.all_arrived = w.status() == TrialStatus::kSuccess;
  r.steps = w.steps();
  r.overlap_steps = w.overlap_steps();
  r.min_separation = w.min_separation();
  r.cpu = stepper.cpu;
  return r;
}

void OrcaClassicCase::RunEnsemble(benchmark::State& state, SwarmStepper::SensingPath path) {
  std::vector<Run>& out = path == SwarmStepper::SensingPath::kNearest ? nearest_ : gather_;
  for (auto _ : state) {
    out.clear();
    for (int k = 0; k < ensemble_; ++k) out.push_back(RunOnce(k, path));
  }
  long long steps = 0;
  for (const Run& r : out) steps += r.steps;
  state.counters["steps"] = static_cast<double>(steps);
}

}  // namespace swarmnav::cli
