#include "cli/bench_cases.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <unordered_map>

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

// kHashGridSort's sensing: World::Perceive, SpatialGrid and MakeLocalView as they were before k-nearest
// sensing, so the ORCA circle's speed-up is measured against the code the speed issue measured. The grid is rebuilt in Prepare (then part of World::Step); today's World::Step still builds
// its own dense grid, which this row pays for as well (a few microseconds a step).
class HashGridSortSensing final : public SwarmStepper::CustomSensing {
 public:
  void Prepare(const World& world) override {
    cell_ = std::max(world.config().table.r_max, 1.0);  // World's grid then: cells of r_max
    const std::vector<Robot>& robots = world.robots();
    points_.resize(robots.size());
    for (size_t i = 0; i < robots.size(); ++i) points_[i] = robots[i].position;
    for (auto& kv : cells_) kv.second.clear();
    for (int i = 0; i < static_cast<int>(points_.size()); ++i) {
      const auto ix = static_cast<long long>(std::floor(points_[i].x / cell_));
      const auto iy = static_cast<long long>(std::floor(points_[i].y / cell_));
      cells_[Key(ix, iy)].push_back(i);
    }
  }

  void View(const World& world, int i, const SensingParams& sensing, LocalView& view) override {
    Perceive(world, i, candidates_);
    MakeView(world.Self(i), candidates_, sensing, view);
  }

 private:
  static long long Key(long long ix, long long iy) { return (ix << 32) ^ (iy & 0xffffffffLL); }

  void Query(Vec2 p, double radius, std::vector<int>& out) const {
    const double r2 = radius * radius;
    const auto x0 = static_cast<long long>(std::floor((p.x - radius) / cell_));
    const auto x1 = static_cast<long long>(std::floor((p.x + radius) / cell_));
    const auto y0 = static_cast<long long>(std::floor((p.y - radius) / cell_));
    const auto y1 = static_cast<long long>(std::floor((p.y + radius) / cell_));
    for (long long ix = x0; ix <= x1; ++ix)
      for (long long iy = y0; iy <= y1; ++iy) {
        auto it = cells_.find(Key(ix, iy));
        if (it == cells_.end()) continue;
        for (int k : it->second)
          if (NormSq(points_[k] - p) <= r2) out.push_back(k);
      }
  }

  void Perceive(const World& world, int i, std::vector<Neighbor>& out) {
    out.clear();
    const double range = world.config().table.r_max;
    const Vec2 p = world.robots()[i].position;
    query_.clear();
    Query(p, range, query_);
    std::sort(query_.begin(), query_.end());  // deterministic order whatever the hash layout
    for (int j : query_) {
      if (j == i) continue;
      const Robot& o = world.robots()[j];
      out.push_back({o.position, o.velocity, o.radius,
                     o.active() ? Neighbor::Kind::kRobot : Neighbor::Kind::kStaticObstacle});
    }
    const double r2 = range * range;
    for (const DynamicObstacle& o : world.dynamic_obstacles())
      if (NormSq(o.position - p) <= r2) out.push_back({o.position, o.velocity, o.radius, Neighbor::Kind::kDynamicObstacle});
    for (const StaticObstacle& o : world.static_obstacles()) {
      if (o.shape == StaticObstacle::Shape::kDisc) {
        if (NormSq(o.center - p) <= r2) out.push_back({o.center, {}, o.radius, Neighbor::Kind::kStaticObstacle});
      } else {
        const Vec2 q = o.ClosestPoint(p);
        if (NormSq(q - p) <= r2) out.push_back({q, {}, 0.0, Neighbor::Kind::kStaticObstacle});
      }
    }
  }

  static void MakeView(const SelfState& self, std::span<const Neighbor> candidates, const SensingParams& sensing,
                       LocalView& view) {
    view.self = self;
    view.radius = sensing.radius;
    view.max_speed = sensing.max_speed;
    view.pref_velocity = DesiredVelocity(self.position, self.goal, sensing.max_speed, self.at_goal);
    view.neighbors.clear();
    const double r2 = sensing.range * sensing.range;
    for (const Neighbor& n : candidates)
      if (NormSq(n.position - self.position) <= r2) view.neighbors.push_back(n);
    const size_t m = std::min<size_t>(view.neighbors.size(), static_cast<size_t>(sensing.max_neighbors));
    auto closer = [&](const Neighbor& a, const Neighbor& b) {
      return NormSq(a.position - self.position) < NormSq(b.position - self.position);
    };
    std::partial_sort(view.neighbors.begin(), view.neighbors.begin() + m, view.neighbors.end(), closer);
    view.neighbors.resize(m);
  }

  double cell_ = 1.0;
  std::vector<Vec2> points_;
  std::unordered_map<long long, std::vector<int>> cells_;
  std::vector<int> query_;
  std::vector<Neighbor> candidates_;
};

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

namespace {

// One member's run with one sensing: its own world, planner and stepper.
struct ClassicRun {
  ClassicRun(int member, ClassicSensing sensing) {
    const Config c = OrcaClassicCase::ClassicConfig();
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
    world = std::make_unique<World>(std::move(scenario), c, 0);
    planner = OrcaPlanner::Create(params);
    if (sensing == ClassicSensing::kHashGridSort) stepper.custom_sensing = &hash_grid_sort;
    stepper.sensing_path = sensing == ClassicSensing::kGatherAndSort ? SwarmStepper::SensingPath::kGatherAndSort
                                                                    : SwarmStepper::SensingPath::kNearest;
    stepper.measure_cpu = true;
    Rvo2PrefVelocity(*world, stepper, 1.0);
  }
  OrcaClassicCase::Run Result() const {
    OrcaClassicCase::Run r;
    r.all_arrived = world->status() == TrialStatus::kSuccess;
    r.steps = world->steps();
    r.overlap_steps = world->overlap_steps();
    r.min_separation = world->min_separation();
    r.cpu = stepper.cpu;
    return r;
  }
  std::unique_ptr<World> world;
  std::unique_ptr<OrcaPlanner> planner;
  HashGridSortSensing hash_grid_sort;
  SwarmStepper stepper;
};

constexpr ClassicSensing kAllSensing[] = {ClassicSensing::kHashGridSort, ClassicSensing::kGatherAndSort,
                                          ClassicSensing::kNearest};

}  // namespace

OrcaClassicCase::Run OrcaClassicCase::RunOnce(int member, ClassicSensing sensing) {
  ClassicRun run(member, sensing);
  while (!run.world->done()) run.stepper.Step(*run.world, *run.planner);
  return run.Result();
}

void OrcaClassicCase::RunEnsemble(benchmark::State& state) {
  for (auto _ : state) {
    for (auto& r : runs_) r.clear();
    for (int k = 0; k < ensemble_; ++k) {
      // The three runs of a member in lockstep, one step of each in turn.
      std::vector<std::unique_ptr<ClassicRun>> runs;
      for (ClassicSensing s : kAllSensing) runs.push_back(std::make_unique<ClassicRun>(k, s));
      for (bool more = true; more;) {
        more = false;
        for (auto& run : runs) {
          if (run->world->done()) continue;
          run->stepper.Step(*run->world, *run->planner);
          more = true;
        }
      }
      for (size_t s = 0; s < runs.size(); ++s) runs_[static_cast<int>(kAllSensing[s])].push_back(runs[s]->Result());
    }
  }
  long long steps = 0;
  for (const Run& r : runs_[static_cast<int>(ClassicSensing::kNearest)]) steps += r.steps;
  state.counters["steps"] = static_cast<double>(steps);
}

}  // namespace swarmnav::cli
