// swarmnav eval: many trials of one method in one scenario family → JSON metrics.
#include <cstdio>
#include <iostream>

#include "cli/command.h"
#include "cli/planner_choice.h"
#include "cli/progress.h"
#include "eval/report.h"
#include "planners/registry.h"
#ifdef SWARMNAV_WITH_PLOT
#include "plot/trajectory_plot.h"
#endif

namespace swarmnav::cli {
namespace {

struct EvalArgs {
  std::string method = "orca", policy, config = "models/configs/swarmnav.yaml", json, trace, plot;
  EvalSpec spec;
};

#ifdef SWARMNAV_WITH_PLOT
// Fig. 4-style plot of trial 0: robot paths with start/goal markers, dynamic-obstacle paths, statics.
void PlotTrace(const TrialTrace& t, const Config& c, const std::string& path, const std::string& title) {
  plot::TrajectoryData d;
  d.map_size = t.map_size;
  d.goal_radius = c.table.R_goal;
  d.robot_radius = c.world.robot_radius;
  for (size_t i = 0; i < t.robots.size(); ++i)
    d.robots.push_back({"robot" + std::to_string(i), t.robots[i], true, true, t.starts[i], t.goals[i]});
  for (size_t j = 0; j < t.obstacles.size(); ++j)
    d.obstacles.push_back({"obstacle" + std::to_string(j), t.obstacles[j], c.world.obstacle_radius});
  for (const StaticObstacle& o : t.statics) {
    if (o.shape == StaticObstacle::Shape::kDisc) d.discs.push_back({o.center, o.radius});
    else d.boxes.push_back({o.center, o.half_extents});
  }
  plot::PlotStyle style;
  style.title = title;
  plot::PlotTrajectories(d, path, style);
}
#endif

int RunEval(const EvalArgs& a) {
  auto ends_with = [](const std::string& s, const std::string& e) {
    return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
  };
  if (!a.plot.empty() && !ends_with(a.plot, ".png") && !ends_with(a.plot, ".svg"))
    throw InputError("--plot: '" + a.plot + "' must end in .png or .svg");
  const auto lock = LockOutput(!a.json.empty() ? a.json : a.trace, !a.json.empty() ? "--json" : "--trace");
  const Config config = LoadCliConfig(a.config);
  const PlannerFactory factory = MakePlannerFactory(a.method, a.policy, config);
  EvalSpec spec = a.spec;
  spec.trace_first = !a.trace.empty() || !a.plot.empty();
  const EvalResult r = RunEvaluation(a.method, spec, config, factory, [&](int done, int total) {
    ReportProgress("[eval " + a.method + "] trial", done, total);
  });
  std::vector<std::pair<std::string, std::string>> files;
  if (!a.json.empty()) files.emplace_back(a.json, EvalResultJson(r, config) + "\n");
  if (!a.trace.empty()) files.emplace_back(a.trace, TraceCsv(r.first_trace));
  WriteFilesAtomic(files);
#ifdef SWARMNAV_WITH_PLOT
  if (!a.plot.empty()) {
    char title[160];
    std::snprintf(title, sizeof title, "%s, %gx%g m, %d robots, %d obstacles (seed %llu, trial 0: %s)",
                  a.method.c_str(), spec.scenario.map_size, spec.scenario.map_size, spec.scenario.robots,
                  spec.scenario.dynamic_obstacles, static_cast<unsigned long long>(spec.seed),
                  r.trials[0].status == TrialStatus::kSuccess ? "success" : "failed");
    PlotTrace(r.first_trace, config, a.plot, title);
  }
#endif
  std::printf("method=%s layout=%s map=%g robots=%d obstacles=%d trials=%d seed=%llu\n", a.method.c_str(),
              spec.scenario.layout.c_str(), spec.scenario.map_size, spec.scenario.robots,
              spec.scenario.dynamic_obstacles, spec.trials, static_cast<unsigned long long>(spec.seed));
  std::printf("success_rate=%.3f collision_rate=%.3f timeout_rate=%.3f avg_speed=%.3f avg_distance=%.3f "
              "avg_compute_ms=%.4f compute_us_per_robot=%.3f min_separation=%.3f\n",
              r.success_rate, r.collision_rate, r.timeout_rate, r.avg_speed, r.avg_distance, r.avg_compute_ms,
              r.compute_us_per_robot, r.min_separation);
  std::printf("robot_collision_rate=%.4f robot_arrival_rate=%.4f failures: robot=%d dynamic_obstacle=%d "
              "static_obstacle=%d timeout=%d\n",
              r.robot_collision_rate, r.robot_arrival_rate, r.failures_robot, r.failures_dynamic,
              r.failures_static, r.failures_timeout);
  return 0;
}

SWARMNAV_COMMAND("eval", "Run trials of one method and write metrics (JSON)", [](CLI::App& sub) {
  auto a = std::make_shared<EvalArgs>();
  sub.add_option("--method", a->method, PlannerChoices() + " (listed below)")->capture_default_str();
  sub.add_option("--policy", a->policy,
                 "checkpoint for a learned method: " + JoinNames(PlannerNames(true)) + " (default: its own, listed below)");
  sub.add_option("--config", a->config, "YAML config")->capture_default_str();
  sub.add_option("--layout", a->spec.scenario.layout, "circle | random | corridor")->capture_default_str();
  sub.add_option("--map", a->spec.scenario.map_size, "map side L [m]")->capture_default_str();
  sub.add_option("--robots", a->spec.scenario.robots, "number of robots")->capture_default_str();
  sub.add_option("--obstacles", a->spec.scenario.dynamic_obstacles, "dynamic obstacles")->capture_default_str();
  sub.add_option("--static-obstacles", a->spec.scenario.static_obstacles, "static discs (random: anywhere clear; circle: inside the circle)")
      ->capture_default_str();
  sub.add_option("--start-jitter", a->spec.scenario.start_jitter,
                 "circle: each start moved within a disc of this radius [m], goal kept opposite (0: exact circle)")
      ->capture_default_str();
  sub.add_option("--trials", a->spec.trials, "independent trials")->capture_default_str();
  sub.add_option("--seed", a->spec.seed, "base seed (trial k uses a seed derived from it)")->capture_default_str()->transform(::swarmnav::cli::SeedDigits());
  sub.add_option("--threads", a->spec.threads, "worker threads")->capture_default_str();
  sub.add_option("--json", a->json, "write the metrics JSON here");
  sub.add_option("--trace", a->trace, "write trial 0's trajectories (CSV) here");
#ifdef SWARMNAV_WITH_PLOT
  sub.add_option("--plot", a->plot, "plot trial 0's trajectories here (.png or .svg, Fig. 4 style)");
#endif
  sub.footer("Methods:\n" + PlannerHelp());
  return [a] { return RunEval(*a); };
});

}  // namespace
}  // namespace swarmnav::cli
