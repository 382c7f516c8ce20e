// swarmnav rollout-table: many seeded MuJoCo rollouts of several scenes with one brain → a Markdown/CSV
// table of success (every car at its goal, zero collisions), collisions and arrival times. This is the
// measurement behind the real-world scenes' results in media/.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "cli/command.h"
#include "cli/planner_choice.h"
#include "cli/progress.h"
#include "eval/output_schema.h"
#include "eval/report.h"
#include "cli/plugin_brain.h"
#include "planners/factory.h"
#include "planners/registry.h"
#include "plugin/rollout.h"
#include "sim/mjcf_text.h"

namespace swarmnav::cli {
namespace {

struct TableArgs {
  std::string scenes =
      "models/scenes/real_random.xml,models/scenes/real_corridor.xml,models/scenes/real_circle_static.xml,"
      "models/scenes/real_circle_pedestrians.xml";
  std::string planner, policy, extra, out = "out/tables", name = "realworld";  // planner "": each scene's
  int seeds = 20, first_seed = 1, threads = 2;
  double seconds = 0.0;  // 0: each scene's swarmnav/time_limit
};


// The scene's name in the table: its file stem (as regress names scenes).
std::string Stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// The scenes of --scenes, resolved; refused when empty or when two share a file stem (rows are named by it).
std::vector<std::string> TableScenes(const TableArgs& a) {
  std::vector<std::string> scenes;
  for (const std::string& item : SplitList(a.scenes)) scenes.push_back(ResolveDataPath(item));
  if (scenes.empty()) throw InputError("--scenes: empty list");
  for (size_t i = 0; i < scenes.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (Stem(scenes[i]) == Stem(scenes[j]))
        throw InputError("--scenes: " + scenes[j] + " and " + scenes[i] + " have the same name '" + Stem(scenes[i]) +
                         "' (the table's rows are named by it)");
  return scenes;
}

RolloutOptions TableRun(const TableArgs& a, const std::string& scene, double seconds, uint64_t seed) {
  RolloutOptions o;
  o.scene = scene;
  o.planner = a.planner;
  o.policy = a.policy;
  o.extra_options = a.extra;
  o.seconds = seconds;
  o.seed = seed;
  o.planner_factory = MakePluginBrain;
  return o;
}

// Every scene x seed, scene-major (run j is scene j / seeds, seed first_seed + j % seeds). A bad scene
// or checkpoint fails early: one short rollout per scene on this thread first.
std::vector<RolloutOptions> TableRuns(const TableArgs& a, const std::vector<std::string>& scenes) {
  for (const std::string& scene : scenes) RunRollout(TableRun(a, scene, 0.1, 0));
  std::vector<RolloutOptions> runs;
  for (const std::string& scene : scenes)
    for (int k = 0; k < a.seeds; ++k) runs.push_back(TableRun(a, scene, a.seconds, static_cast<uint64_t>(a.first_seed + k)));
  return runs;
}

std::vector<RolloutResult> RunTableRuns(const TableArgs& a, const std::vector<RolloutOptions>& runs, size_t scenes) {
  const std::string label = "[rollout-table " + (a.planner.empty() ? std::string("scene planners") : a.planner) + "]";
  if (dist::IsRoot())
    std::fprintf(stderr, "%s %zu rollouts (%zu scenes x %d seeds) on %d thread(s)\n", label.c_str(), runs.size(), scenes,
                 a.seeds, a.threads);
  std::atomic<int> finished{0};
  const auto started = std::chrono::steady_clock::now();
  const Heartbeat heartbeat([&] {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return label + " " + std::to_string(finished.load()) + "/" + std::to_string(runs.size()) + " rollouts done, " +
           std::to_string(static_cast<int>(s)) + " s";
  });
  return RunRollouts(runs, a.threads, [&](int done, int total) {
    finished = done;
    ReportProgress(label + " rollout", done, total);
  });
}

// The Markdown rows (one per scene) and the CSV (one row per run) of the results.
void TableRows(const std::vector<std::string>& scenes, int seeds, const std::vector<RolloutResult>& results,
               std::ostringstream& md, std::ostringstream& csv) {
  md << "| Scene | Success (all cars at goal, 0 collisions) | Runs with a collision | Collision events | "
        "All arrived | Mean arrival time of the last car [s] | Min car–car centre distance [m] | "
        "Safety-filter interventions per run | Brain ms/step |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  csv << CsvSchemaLine("swarmnav.rollout_table.csv") << CsvHeader("swarmnav.rollout_table.csv");
  for (size_t s = 0; s < scenes.size(); ++s) {
    int ok = 0, with_collision = 0, events = 0, all_arrived = 0, n = 0;
    double last_sum = 0.0, min_sep = kInfinity, ms = 0.0;
    long long interventions = 0;
    for (size_t j = s * static_cast<size_t>(seeds); j < (s + 1) * static_cast<size_t>(seeds); ++j) {
      const RolloutResult& r = results[j];
      ++n;
      ok += r.success;
      with_collision += r.collisions > 0;
      events += r.collisions;
      int arrived = 0, safety = 0;
      double last = 0.0;
      for (const AgentResult& ag : r.agents) {
        arrived += ag.reached;
        last = std::max(last, ag.arrival_time);
        safety += ag.safety_adjusted + ag.safety_braking + ag.safety_recovering;
      }
      interventions += safety;
      const bool all = arrived == static_cast<int>(r.agents.size());
      all_arrived += all;
      if (all) last_sum += last;
      min_sep = std::min(min_sep, r.min_separation);
      ms += r.compute_ms_mean;
      csv << Stem(scenes[s]) << "," << r.seed << "," << (r.success ? 1 : 0) << "," << r.collisions << "," << arrived
          << "," << r.agents.size() << "," << (all ? last : -1.0) << "," << r.min_separation << ","
          << r.compute_ms_mean << "," << safety << "\n";
    }
    char arrival[32] = "-";
    if (all_arrived) std::snprintf(arrival, sizeof arrival, "%.2f", last_sum / all_arrived);
    char row[512];
    std::snprintf(row, sizeof row, "| %s | %d/%d (%.2f) | %d | %d | %d/%d | %s | %.3f | %.1f | %.3f |\n",
                  Stem(scenes[s]).c_str(), ok, n, static_cast<double>(ok) / n, with_collision, events, all_arrived,
                  n, arrival, min_sep, static_cast<double>(interventions) / n, ms / n);
    md << row;
  }
}

// The Markdown document: what ran, the command that reproduces it, the rows.
std::string TableDocument(const TableArgs& a, const std::string& rows) {
  std::ostringstream doc;
  const bool default_scenes = a.scenes == TableArgs{}.scenes;
  doc << "# MuJoCo rollouts: " << (a.planner.empty() ? std::string("each scene's planner (swarmnav/planner)") : a.planner)
      << (a.policy.empty() ? "" : " (" + a.policy + ")") << "\n\n"
      << "Seeds " << a.first_seed << "–" << a.first_seed + a.seeds - 1 << ", "
      << (a.seconds > 0.0 ? Num(a.seconds) + " s per run" : "each scene's time limit (swarmnav/time_limit)")
      << ", LiDAR-only perception with each scene's sensor noise and start jitter (its <custom> keys"
      << (a.extra.empty() ? "" : "; --set \"" + a.extra + "\"") << ")"
      << (a.policy.empty() && IsLearnedMethod(a.planner) ? ", each scene's policy (its swarmnav/policy key)" : "")
      << (a.policy.empty() && a.planner.empty() ? ", each scene's policy (its swarmnav/policy key) where its planner is learned" : "")
      << ".\nMade by `swarmnav rollout-table" << (default_scenes ? "" : " --scenes " + a.scenes)
      << (a.planner.empty() ? "" : " --planner " + a.planner) << (a.policy.empty() ? "" : " --policy " + a.policy) << " --seeds " << a.seeds << " --first-seed "
      << a.first_seed << (a.seconds > 0.0 ? " --seconds " + Num(a.seconds) : "") << (a.extra.empty() ? "" : " --set \"" + a.extra + "\"")
      << " --out " << a.out << " --name " << a.name << "`.\n\n"
      << rows;
  return doc.str();
}

// rollout-table, top to bottom: check the outputs and scenes, run every scene x seed, write the table.
int RunTable(const TableArgs& a) {
  const auto lock = LockOutput(a.out + "/" + a.name + ".md", "--out", false);
  RecoverCommit(a.out + "/" + a.name + ".md");  // a killed earlier run: complete its set of files first
  for (const char* f : {".md", ".csv"}) ResolveOutput(a.out + "/" + a.name + f, "--out");
  if (a.seeds < 1) throw InputError("--seeds: must be >= 1");
  if (a.threads < 1) throw InputError("--threads: must be >= 1");
  if (!a.policy.empty() && !a.planner.empty()) RefusePolicyUnlessLearned(a.planner, "--planner", "planners");
  const std::vector<std::string> scenes = TableScenes(a);
  const std::vector<RolloutOptions> runs = TableRuns(a, scenes);
  const std::vector<RolloutResult> results = RunTableRuns(a, runs, scenes.size());
  std::ostringstream md, csv;
  TableRows(scenes, a.seeds, results, md, csv);
  WriteFilesAtomic({{a.out + "/" + a.name + ".md", TableDocument(a, md.str())}, {a.out + "/" + a.name + ".csv", csv.str()}});
  std::printf("%s\nwrote %s/%s.md and .csv\n", md.str().c_str(), a.out.c_str(), a.name.c_str());
  return 0;
}

SWARMNAV_COMMAND("rollout-table", "Seeded MuJoCo rollouts of several scenes → success/collision table", [](CLI::App& sub) {
  auto a = std::make_shared<TableArgs>();
  sub.add_option("--scenes", a->scenes, "comma-separated MJCF scenes (default: the four real-world scenes)");
  sub.add_option("--planner", a->planner, PlannerChoices() + " (default: each scene's swarmnav/planner; listed below)");
  sub.add_option("--policy", a->policy,
                 "checkpoint for " + JoinNames(PlannerNames(true), " / ", " / ") +
                     " (default: each scene's swarmnav/policy key, else the planner's own, listed below)");
  sub.add_option("--seeds", a->seeds, "number of seeds per scene")->capture_default_str();
  sub.add_option("--first-seed", a->first_seed, "first seed")->capture_default_str();
  sub.add_option("--seconds", a->seconds, "simulated seconds per run (default: each scene's swarmnav/time_limit)")->check(::swarmnav::cli::SimulatedSeconds());
  sub.add_option("--set", a->extra, "plugin options key=value;...");
  sub.add_option("--threads", a->threads, "rollouts in parallel")->capture_default_str();
  sub.add_option("--out", a->out, "output directory")->capture_default_str();
  sub.add_option("--name", a->name, "output file stem")->capture_default_str();
  sub.footer("Planners:\n" + PlannerHelp());
  return [a] { return RunTable(*a); };
});

}  // namespace
}  // namespace swarmnav::cli
