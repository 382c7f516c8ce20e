// swarmnav regress record | check: golden metrics of seeded MuJoCo rollouts of a user's scenes, and a
// check that re-runs them (exit 0 all hold, 1 a regression, 2 bad input or changed inputs), with a
// readable report on stdout and JUnit XML for CI. src/regress/regress.h has the API.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "core/output_file.h"
#include "cli/planner_choice.h"
#include "planners/registry.h"
#include "cli/plugin_brain.h"
#include "cli/progress.h"
#include "eval/report.h"
#include "regress/regress.h"
#include "sim/mjcf_text.h"

namespace swarmnav::cli {
namespace {

struct RecordArgs {
  std::string scenes, planner, policy, set, out;
  int seeds = 5, threads = 2;
  uint64_t first_seed = 1;
  double seconds = 0.0;
};

struct CheckArgs {
  std::string golden, tolerance_file, junit, set;
  bool update = false, allow_changed = false;
  int threads = 2;
};

std::string Quote(const std::string& s) {
  return s.find_first_of(" ;\"'$`\\") == std::string::npos && !s.empty() ? s : "\"" + s + "\"";
}

int RunRecord(const RecordArgs& a) {
  regress::RecordOptions o;
  o.scenes = SplitList(a.scenes);
  std::vector<std::pair<std::string, std::string>> inputs = {{"--policy", a.policy}};
  for (const std::string& s : o.scenes) inputs.emplace_back("--scenes", s);
  RefuseInputAsOutput(a.out, "-o", inputs);
  if (!a.policy.empty() && !a.planner.empty()) RefusePolicyUnlessLearned(a.planner, "--planner", "planners");
  const auto lock = LockOutput(a.out, "-o");
  o.seeds = a.seeds;
  o.first_seed = a.first_seed;
  o.settings = {a.planner, a.policy, a.set, a.seconds};
  o.out = a.out;
  o.threads = a.threads;
  o.planner_factory = MakePluginBrain;
  o.command = "swarmnav regress record --scenes " + Quote(a.scenes) + " --seeds " + std::to_string(a.seeds) +
              " --first-seed " + std::to_string(a.first_seed) + (a.planner.empty() ? "" : " --planner " + a.planner) +
              (a.policy.empty() ? "" : " --policy " + Quote(a.policy)) + (a.set.empty() ? "" : " --set " + Quote(a.set)) +
              (a.seconds > 0.0 ? " --seconds " + Num(a.seconds) : "") + " -o " + Quote(a.out);
  std::fprintf(stderr, "[regress record] %zu scene(s) x %d seed(s) on %d thread(s)\n", o.scenes.size(), a.seeds, a.threads);
  o.progress = [](int done, int total) { ReportProgress("[regress record] rollout", done, total); };
  const regress::GoldenFile g = regress::Record(o);
  regress::WriteGolden(g, a.out);
  int ok = 0;
  for (const regress::GoldenRun& r : g.runs) ok += r.metrics.success;
  std::printf("recorded %zu runs (%d successful) of %zu scene(s) -> %s\n", g.runs.size(), ok, g.scenes.size(),
              a.out.c_str());
  return 0;
}

int RunCheck(const CheckArgs& a) {
  if (!a.junit.empty()) RefuseInputAsOutput(a.junit, "--junit", {{"golden", a.golden}, {"--tolerance-file", a.tolerance_file}});
  const regress::GoldenFile golden = regress::ReadGolden(a.golden);
  regress::CheckOptions o;
  if (!a.tolerance_file.empty()) o.tolerances = regress::LoadTolerances(a.tolerance_file);
  o.update = a.update;
  o.allow_changed = a.allow_changed;
  o.set = a.set;
  o.threads = a.threads;
  o.planner_factory = MakePluginBrain;
  std::fprintf(stderr, "[regress check] %s: %zu runs on %d thread(s)\n", a.golden.c_str(), golden.runs.size(), a.threads);
  o.progress = [](int done, int total) { ReportProgress("[regress check] rollout", done, total); };
  const regress::CheckReport report = regress::Check(golden, a.golden, o);
  int hard = 0;
  for (const regress::CaseResult& c : report.cases) {
    bool h = false;
    for (const regress::Finding& f : c.findings) h = h || f.hard;
    hard += h;
    std::printf("%s %s seed %llu\n", c.findings.empty() ? "ok  " : h ? "FAIL" : "DRIFT", c.scene.c_str(),
                static_cast<unsigned long long>(c.seed));
    for (const regress::Finding& f : c.findings)
      std::printf("       %s %s: %s\n", f.hard ? "regression" : "drift     ", f.metric.c_str(), f.message.c_str());
  }
  if (!a.junit.empty()) {
    const std::string suite = std::filesystem::path(a.golden).stem().string();
    WriteFileAtomic(a.junit, regress::JunitXml(suite, report.cases));
  }
  const int failed = report.failed();
  if (a.update) {
    regress::GoldenFile fresh = report.fresh;
    fresh.command = golden.command + (a.set.empty() ? "" : " (updated with --set " + Quote(a.set) + ")");
    regress::WriteGolden(fresh, a.golden);
    std::printf("updated %s: %zu runs re-recorded (%d differed from the old record)\n", a.golden.c_str(),
                fresh.runs.size(), failed);
    return 0;
  }
  std::printf("%s: %zu runs, %zu hold, %d failed (%d regression, %d drift only)%s\n", a.golden.c_str(),
              report.cases.size(), report.cases.size() - failed, failed, hard, failed - hard,
              a.junit.empty() ? "" : ("; JUnit: " + a.junit).c_str());
  return failed == 0 ? 0 : 1;
}

std::function<int()> Setup(CLI::App& sub) {
  sub.require_subcommand(1);
  auto r = std::make_shared<RecordArgs>();
  CLI::App* rec = sub.add_subcommand("record", "Run scenes x seeds and write their metrics to a golden file");
  rec->add_option("--scenes", r->scenes, "comma-separated MJCF scenes")->required();
  rec->add_option("--seeds", r->seeds, "seeds per scene")->capture_default_str();
  rec->add_option("--first-seed", r->first_seed, "first seed")->transform(SeedDigits())->capture_default_str();
  rec->add_option("--planner", r->planner, PlannerChoices() + " (default: each scene's swarmnav/planner; listed below)");
  rec->add_option("--policy", r->policy,
                  "checkpoint for " + JoinNames(PlannerNames(true), " / ", " / ") + " (default: each scene's swarmnav/policy)");
  rec->add_option("--set", r->set, "plugin options key=value;...");
  rec->add_option("--seconds", r->seconds, "simulated seconds per run (default: each scene's swarmnav/time_limit)")->check(::swarmnav::cli::SimulatedSeconds());
  rec->add_option("--threads", r->threads, "rollouts in parallel")->capture_default_str();
  rec->add_option("-o,--out", r->out, "golden file to write (JSON)")->required();
  rec->footer("Planners:\n" + PlannerHelp());
  auto c = std::make_shared<CheckArgs>();
  CLI::App* chk = sub.add_subcommand("check", "Re-run a golden file's runs: exit 0 all hold, 1 a regression, 2 bad input");
  chk->add_option("golden", c->golden, "golden file written by regress record")->required();
  chk->add_option("--tolerance-file", c->tolerance_file, "YAML: per-metric {relative, absolute} tolerances");
  chk->add_option("--junit", c->junit, "write JUnit XML here (one testcase per scene x seed)");
  chk->add_option("--set", c->set, "plugin options key=value;... added after the golden file's (e.g. a new controller setting)");
  CLI::Option* update =
      chk->add_flag("--update", c->update, "re-record the golden file after a deliberate change (exit 0)");
  chk->add_flag("--allow-changed", c->allow_changed,
                "compare the recorded runs against the scenes and checkpoints as they are now (an edited scene: "
                "what does the change do?); the golden file is not rewritten")
      ->excludes(update);
  chk->add_option("--threads", c->threads, "rollouts in parallel")->capture_default_str();
  return [r, c, rec, chk] {
    if (rec->parsed()) return RunRecord(*r);
    if (chk->parsed()) return RunCheck(*c);
    throw InputError("regress: expected record or check");
  };
}

SWARMNAV_COMMAND("regress", "Regression tests on MJCF scenes: record golden metrics, check them later", Setup);

}  // namespace
}  // namespace swarmnav::cli
