#include "eval/evaluation.h"

#include "eval/output_schema.h"

#include "core/crash_point.h"
#include "core/parallel.h"
#include "dist/bytes.h"
#include "dist/job.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <time.h>

namespace swarmnav {

uint64_t TrialSeed(uint64_t seed, int trial) {
  // SplitMix64 of (seed, trial): well-mixed, independent of the thread that runs the trial.
  uint64_t z = seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(trial) + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

namespace {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

double SwarmStepper::Step(World& world, Planner& planner) {
  const double c0 = measure_cpu ? ThreadCpuSeconds() : 0.0;
  const int n = static_cast<int>(world.robots().size());
  SensingParams sensing = SensingParams::FromTable(world.config().table);
  sensing.max_speed = world.config().world.MaxSpeed(sensing.max_speed);
  const double nearest_range = std::min(sensing.range, world.config().table.r_max);
  commands_.assign(n, Vec2{});
  index_.clear();
  size_t count = 0;
  if (custom_sensing) custom_sensing->Prepare(world);
  for (int i = 0; i < n; ++i) {
    if (!world.robots()[i].active()) continue;
    if (views_.size() <= count) views_.emplace_back();  // views keep their neighbour buffers
    if (custom_sensing) {
      custom_sensing->View(world, i, sensing, views_[count]);
    } else if (sensing_path == SensingPath::kNearest) {
      // The nearest max_neighbors within min(range, r_max), nearest first: MakeLocalView would keep
      // them all, in that order, so they go straight into the view.
      world.PerceiveNearest(i, sensing.max_neighbors, views_[count].neighbors, nearest_range);
      MakeLocalViewSelf(world.Self(i), sensing, views_[count]);
    } else {
      world.Perceive(i, candidates_);  // everything in range; MakeLocalView keeps the nearest
      MakeLocalView(world.Self(i), candidates_, sensing, views_[count]);
    }
    if (adjust) adjust(i, views_[count]);
    index_.push_back(i);
    ++count;
  }
  planned_.assign(count, Vec2{});
  const double c1 = measure_cpu ? ThreadCpuSeconds() : 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  planner.Plan(std::span<const LocalView>(views_.data(), count), planned_);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double c2 = measure_cpu ? ThreadCpuSeconds() : 0.0;
  for (size_t k = 0; k < count; ++k) commands_[index_[k]] = planned_[k];
  world.Step(commands_);
  if (measure_cpu) {
    const double c3 = ThreadCpuSeconds();
    cpu.sense += c1 - c0;
    cpu.plan += c2 - c1;
    cpu.world += c3 - c2;
  }
  return seconds;
}

TrialResult RunTrial(const ScenarioSpec& spec, const Config& config, uint64_t trial_seed, Planner& planner,
                     TrialTrace* trace) {
  World world(MakeScenario(spec, config, trial_seed), config, trial_seed ^ 0x5bd1e995ULL);
  planner.Reset(trial_seed);
  const int n = static_cast<int>(world.robots().size());
  SwarmStepper stepper;
  TrialResult r;
  r.seed = trial_seed;
  r.robots = n;

  auto record = [&] {
    if (!trace) return;
    for (int i = 0; i < n; ++i) {
      trace->robots[i].push_back(world.robots()[i].position);
      trace->velocities[i].push_back(world.robots()[i].velocity);
    }
    for (size_t j = 0; j < world.dynamic_obstacles().size(); ++j)
      trace->obstacles[j].push_back(world.dynamic_obstacles()[j].position);
  };
  if (trace) {
    *trace = TrialTrace{};
    trace->dt = config.world.dt;
    trace->map_size = spec.map_size;
    for (const Robot& rb : world.robots()) {
      trace->starts.push_back(rb.start);
      trace->goals.push_back(rb.goal);
    }
    trace->robots.resize(n);
    trace->velocities.resize(n);
    trace->obstacles.resize(world.dynamic_obstacles().size());
    trace->statics = world.static_obstacles();
    record();
  }

  while (!world.done()) {
    r.plan_seconds += stepper.Step(world, planner);
    record();
  }

  r.status = world.status();
  r.time = world.time();
  r.steps = world.steps();
  r.min_separation = world.min_separation();
  double speed_sum = 0.0, dist_sum = 0.0;
  for (const Robot& rb : world.robots()) {
    dist_sum += rb.path_length;
    if (rb.arrived) {
      ++r.arrived;
      speed_sum += rb.arrival_time > 0.0 ? rb.path_length / rb.arrival_time : 0.0;
    }
  }
  r.avg_distance = dist_sum / n;
  r.avg_speed = r.arrived ? speed_sum / r.arrived : 0.0;
  r.collisions = world.collisions();
  r.collided = static_cast<int>(r.collisions.size());
  if (r.status == TrialStatus::kTimeout) r.failure = "timeout";
  if (r.status == TrialStatus::kCollision && !r.collisions.empty())
    r.failure = HitKindName(r.collisions.front().other_kind);
  return r;
}

namespace {

void PutTrial(dist::ByteWriter& w, const TrialResult& t) {
  w.Put(t.seed).Put(static_cast<int>(t.status)).Put(t.time).Put(t.steps).Put(t.avg_speed).Put(t.avg_distance)
      .Put(t.plan_seconds).Put(t.min_separation).Put(t.robots).Put(t.arrived).Put(t.collided).Put(t.failure);
  w.Put(static_cast<unsigned long long>(t.collisions.size()));
  for (const CollisionRecord& c : t.collisions)
    w.Put(c.time).Put(c.robot).Put(static_cast<int>(c.other_kind)).Put(c.other).Put(c.position.x).Put(c.position.y)
        .Put(c.speed).Put(c.depth).Put(c.rank_before);
}

TrialResult GetTrial(dist::ByteReader& in) {
  TrialResult t;
  t.seed = in.Get<uint64_t>();
  t.status = static_cast<TrialStatus>(in.Get<int>());
  t.time = in.Get<double>();
  t.steps = in.Get<int>();
  t.avg_speed = in.Get<double>();
  t.avg_distance = in.Get<double>();
  t.plan_seconds = in.Get<double>();
  t.min_separation = in.Get<double>();
  t.robots = in.Get<int>();
  t.arrived = in.Get<int>();
  t.collided = in.Get<int>();
  t.failure = in.GetString();
  t.collisions.resize(in.Get<unsigned long long>());
  for (CollisionRecord& c : t.collisions) {
    c.time = in.Get<double>();
    c.robot = in.Get<int>();
    c.other_kind = static_cast<HitKind>(in.Get<int>());
    c.other = in.Get<int>();
    c.position.x = in.Get<double>();
    c.position.y = in.Get<double>();
    c.speed = in.Get<double>();
    c.depth = in.Get<double>();
    c.rank_before = in.Get<int>();
  }
  return t;
}

}  // namespace

EvalResult RunEvaluation(const std::string& method, const EvalSpec& spec, const Config& config,
                         const PlannerFactory& factory, const std::function<void(int, int)>& progress) {
  ValidateSpec(spec.scenario);
  if (spec.trials < 1 || spec.trials > 1000000) throw InputError("--trials: must be in [1, 1000000]");
  if (spec.threads < 1 || spec.threads > 256) throw InputError("--threads: must be in [1, 256]");
  EvalResult out;
  out.method = method;
  out.spec = spec;
  out.trials.resize(spec.trials);
  // In an MPI job (dist/job.h) rank r runs trials r, r + K, r + 2K, ... and every rank then gathers them
  // all: trial k's seed depends only on k, so the result equals a single process's whatever K.
  const std::vector<size_t> mine = dist::MyShare(spec.trials);
  ParallelFor(
      mine, spec.threads,
      [&] {
        return [&, planner = std::shared_ptr<Planner>(factory())](size_t k) {
          TrialTrace* trace = (k == 0 && spec.trace_first) ? &out.first_trace : nullptr;
          out.trials[k] = RunTrial(spec.scenario, config, TrialSeed(spec.seed, static_cast<int>(k)), *planner, trace);
          CrashPoint("eval.trial");  // a kill test's instant: this process has finished one more trial
        };
      },
      progress);
  dist::AllGatherShares(out.trials, PutTrial, GetTrial);

  int success = 0, collision = 0, timeout = 0;
  double speed = 0.0, dist = 0.0, plan_s = 0.0;
  long long steps = 0, robot_steps = 0, robots = 0, collided = 0, arrived = 0;
  for (const TrialResult& t : out.trials) {
    robots += t.robots;
    collided += t.collided;
    arrived += t.arrived;
    out.failures_robot += t.failure == "robot";
    out.failures_dynamic += t.failure == "dynamic_obstacle";
    out.failures_static += t.failure == "static_obstacle";
    out.failures_timeout += t.failure == "timeout";
    success += t.status == TrialStatus::kSuccess;
    collision += t.status == TrialStatus::kCollision;
    timeout += t.status == TrialStatus::kTimeout;
    if (t.status == TrialStatus::kSuccess) {
      speed += t.avg_speed;
      dist += t.avg_distance;
    }
    plan_s += t.plan_seconds;
    steps += t.steps;
    robot_steps += static_cast<long long>(t.steps) * t.robots;
    out.min_separation = std::min(out.min_separation, t.min_separation);
  }
  const double n = spec.trials;
  out.success_rate = success / n;
  out.collision_rate = collision / n;
  out.timeout_rate = timeout / n;
  out.avg_speed = success ? speed / success : std::nan("");
  out.avg_distance = success ? dist / success : std::nan("");
  out.avg_compute_ms = steps ? 1e3 * plan_s / steps : 0.0;
  out.compute_us_per_robot = robot_steps ? 1e6 * plan_s / robot_steps : 0.0;
  out.robot_collision_rate = robots ? static_cast<double>(collided) / robots : 0.0;
  out.robot_arrival_rate = robots ? static_cast<double>(arrived) / robots : 0.0;
  return out;
}

namespace {
const char* StatusName(TrialStatus s) {
  switch (s) {
    case TrialStatus::kSuccess: return "success";
    case TrialStatus::kCollision: return "collision";
    case TrialStatus::kTimeout: return "timeout";
    default: return "running";
  }
}
nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

std::string EvalResultJson(const EvalResult& r, const Config& c) {
  nlohmann::json j;
  j["schema"] = "swarmnav.eval";
  j["schema_version"] = FindOutputSchema("swarmnav.eval").version;
  j["method"] = r.method;
  j["layout"] = r.spec.scenario.layout;
  j["map"] = r.spec.scenario.map_size;
  j["robots"] = r.spec.scenario.robots;
  j["obstacles"] = r.spec.scenario.dynamic_obstacles;
  j["static_obstacles"] = r.spec.scenario.static_obstacles;
  j["start_jitter"] = r.spec.scenario.start_jitter;
  j["trials"] = r.spec.trials;
  j["seed"] = r.spec.seed;
  j["success_rate"] = r.success_rate;
  j["collision_rate"] = r.collision_rate;
  j["timeout_rate"] = r.timeout_rate;
  j["avg_speed"] = Num(r.avg_speed);
  j["avg_distance"] = Num(r.avg_distance);
  j["avg_compute_ms"] = r.avg_compute_ms;
  j["compute_us_per_robot"] = r.compute_us_per_robot;
  j["min_separation"] = Num(r.min_separation);
  j["robot_collision_rate"] = r.robot_collision_rate;
  j["robot_arrival_rate"] = r.robot_arrival_rate;
  j["failures"] = {{"robot", r.failures_robot}, {"dynamic_obstacle", r.failures_dynamic},
                   {"static_obstacle", r.failures_static}, {"timeout", r.failures_timeout}};
  const TableI& t = c.table;
  j["config"] = {{"source", c.source},
                 {"table_i", {{"R_c", t.R_c}, {"R_goal", t.R_goal}, {"r_max", t.r_max}, {"m", t.m},
                              {"v_min", t.v_min}, {"v_max", t.v_max}, {"D", t.D}}},
                 {"world", {{"dt", c.world.dt}, {"robot_radius", c.world.robot_radius},
                            {"obstacle_radius", c.world.obstacle_radius},
                            {"obstacle_speed_max", c.world.obstacle_speed_max},
                            {"time_limit_factor", c.world.time_limit_factor}}}};
  // Recorded only where a run changes them from the paper's world (older outputs are unchanged).
  if (c.world.obstacle_speed_min != WorldParams{}.obstacle_speed_min)
    j["config"]["world"]["obstacle_speed_min"] = c.world.obstacle_speed_min;
  if (c.world.sensing_noise > 0) j["config"]["world"]["sensing_noise"] = c.world.sensing_noise;
  nlohmann::json trials = nlohmann::json::array();
  for (const TrialResult& tr : r.trials) {
    nlohmann::json hits = nlohmann::json::array();
    for (const CollisionRecord& c : tr.collisions)
      hits.push_back({{"robot", c.robot}, {"hit", HitKindName(c.other_kind)}, {"other", c.other},
                      {"x", c.position.x}, {"y", c.position.y}, {"speed", c.speed}, {"depth", c.depth},
                      {"rank_before", c.rank_before}});
    trials.push_back({{"seed", tr.seed}, {"status", StatusName(tr.status)}, {"failure", tr.failure},
                      {"time", tr.time}, {"arrived", tr.arrived}, {"collided", tr.collided},
                      {"avg_speed", tr.avg_speed}, {"avg_distance", tr.avg_distance},
                      {"min_separation", Num(tr.min_separation)}, {"collisions", hits}});
  }
  j["per_trial"] = trials;
  return j.dump(2);
}

}  // namespace swarmnav
