#include "regress/regress.h"

#include <filesystem>
#include <map>
#include <set>

#include "core/data_path.h"
#include "core/file_hash.h"

#include <cstdio>
#include "plugin/rollout.h"

namespace swarmnav::regress {
namespace fs = std::filesystem;

int CheckReport::failed() const {
  int n = 0;
  for (const CaseResult& c : cases) n += !c.findings.empty();
  return n;
}

namespace {

std::string Folder(const std::string& file) { return fs::path(file).parent_path().string(); }

// Both name one existing file (or are both empty).
bool SameFile(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

std::string Stem(const std::string& path) { return fs::path(path).stem().string(); }

RolloutOptions Options(const std::string& scene, const RunSettings& s, const std::string& policy, uint64_t seed,
                       const PluginPlannerFactory& factory) {
  RolloutOptions o;
  o.scene = scene;
  o.planner = s.planner;
  o.policy = policy;
  o.extra_options = s.set;
  o.seconds = s.seconds;
  o.seed = seed;
  o.planner_factory = factory;
  return o;
}

// One short rollout on this thread: a bad scene, option or checkpoint fails here, before the long runs.
// Returns the checkpoint the run loaded as named (first) and resolved ("" for a geometric planner).
std::pair<std::string, std::string> Preflight(RolloutOptions o) {
  o.seconds = 0.1;
  const RolloutResult r = RunRollout(o);
  return {r.policy, r.policy.empty() ? "" : ResolveDataPath(r.policy)};
}

std::vector<GoldenRun> Measure(const std::vector<std::pair<std::string, uint64_t>>& jobs,
                               const std::map<std::string, std::string>& scene_paths, const RunSettings& s,
                               const std::string& policy, int threads, const PluginPlannerFactory& factory,
                               const Progress& progress, std::vector<double>* wall) {
  std::vector<RolloutOptions> runs;
  for (const auto& [scene, seed] : jobs) runs.push_back(Options(scene_paths.at(scene), s, policy, seed, factory));
  const std::vector<RolloutResult> results = RunRollouts(runs, threads, progress);
  std::vector<GoldenRun> out;
  for (size_t i = 0; i < jobs.size(); ++i) {
    out.push_back({jobs[i].first, jobs[i].second, MetricsOf(results[i])});
    if (wall) wall->push_back(results[i].wall_time);
  }
  return out;
}

}  // namespace

GoldenFile Record(const RecordOptions& o) {
  if (o.scenes.empty()) throw InputError("--scenes: empty list");
  if (o.seeds < 1 || o.seeds > 100000) throw InputError("--seeds: must be in [1, 100000]");
  if (o.threads < 1 || o.threads > 256) throw InputError("--threads: must be in [1, 256]");
  const std::string dir = Folder(o.out);
  GoldenFile g;
  g.swarmnav_version = SWARMNAV_VERSION;
  g.command = o.command;
  g.settings = o.settings;
  g.settings.policy = StorePath(o.settings.policy, dir);
  const std::string policy = o.settings.policy.empty() ? "" : ResolveDataPath(o.settings.policy);
  std::map<std::string, std::string> paths;
  std::vector<std::pair<std::string, uint64_t>> jobs;
  for (const std::string& given : o.scenes) {
    const std::string path = ResolveDataPath(given);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError("--scenes: " + given + ": scene not found");
    GoldenScene sc;
    sc.name = Stem(path);
    if (paths.count(sc.name)) throw InputError("--scenes: two scenes named '" + sc.name + "' (file stems must differ)");
    sc.path = StorePath(given, dir);
    sc.sha256 = Sha256File(path);
    const auto [named, loaded] = Preflight(Options(path, o.settings, policy, o.first_seed, o.planner_factory));
    if (!loaded.empty()) {
      sc.policy = policy.empty() ? StorePath(named, dir) : g.settings.policy;
      sc.policy_sha256 = Sha256File(loaded);
    }
    paths[sc.name] = path;
    for (int k = 0; k < o.seeds; ++k) jobs.push_back({sc.name, o.first_seed + static_cast<uint64_t>(k)});
    g.scenes.push_back(std::move(sc));
  }
  g.runs = Measure(jobs, paths, o.settings, policy, o.threads, o.planner_factory, o.progress, nullptr);
  return g;
}

CheckReport Check(const GoldenFile& golden, const std::string& golden_path, const CheckOptions& o) {
  if (o.threads < 1 || o.threads > 256) throw InputError("--threads: must be in [1, 256]");
  const std::string dir = Folder(golden_path);
  const std::string policy = LoadPath(golden.settings.policy, dir);
  CheckReport report;
  report.fresh = golden;
  if (!o.set.empty()) report.fresh.settings.set += (golden.settings.set.empty() ? "" : ";") + o.set;
  const RunSettings& settings = report.fresh.settings;
  std::map<std::string, std::string> paths;
  for (GoldenScene& sc : report.fresh.scenes) {
    const std::string path = LoadPath(sc.path, dir);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      throw InputError(golden_path + ": scene " + sc.name + ": " + sc.path + " not found (looked for " + path + ")");
    const std::string sha = Sha256File(path);
    if (sha != sc.sha256 && o.allow_changed)
      std::fprintf(stderr, "[regress check] scene %s (%s) changed since recording: its runs are compared as it is now\n",
                   sc.name.c_str(), path.c_str());
    if (sha != sc.sha256 && !o.update && !o.allow_changed)
      throw InputError(golden_path + ": scene " + sc.name + " (" + path + ") changed since recording (sha256 " +
                       sc.sha256.substr(0, 12) + "... recorded, " + sha.substr(0, 12) +
                       "... now); after a deliberate change re-record with: swarmnav regress check " + golden_path +
                       " --update, or compare against the edited scene with --allow-changed");
    sc.sha256 = sha;
    const auto [named, loaded] = Preflight(Options(path, settings, policy, 0, o.planner_factory));
    const std::string policy_sha = loaded.empty() ? "" : Sha256File(loaded);
    if (policy_sha != sc.policy_sha256 && o.allow_changed)
      std::fprintf(stderr, "[regress check] scene %s: checkpoint %s changed since recording: compared as it is now\n",
                   sc.name.c_str(), loaded.empty() ? "(none)" : loaded.c_str());
    if (policy_sha != sc.policy_sha256 && !o.update && !o.allow_changed)
      throw InputError(golden_path + ": scene " + sc.name + ": checkpoint " +
                       (loaded.empty() ? std::string("(none)") : loaded) +
                       " changed since recording (sha256 " + (sc.policy_sha256.empty() ? "none" : sc.policy_sha256.substr(0, 12) + "...") +
                       " recorded, " + (policy_sha.empty() ? "none" : policy_sha.substr(0, 12) + "...") +
                       " now); after a deliberate change re-record with: swarmnav regress check " + golden_path +
                       " --update");
    sc.policy_sha256 = policy_sha;
    if (golden.settings.policy.empty() && !SameFile(LoadPath(sc.policy, dir), loaded))
      sc.policy = loaded.empty() ? "" : StorePath(named, dir);  // an unchanged checkpoint keeps its spelling
    paths[sc.name] = path;
  }
  std::vector<std::pair<std::string, uint64_t>> jobs;
  for (const GoldenRun& r : golden.runs) jobs.push_back({r.scene, r.seed});
  std::vector<double> wall;
  report.fresh.runs = Measure(jobs, paths, settings, policy, o.threads, o.planner_factory, o.progress, &wall);
  report.fresh.swarmnav_version = SWARMNAV_VERSION;
  for (size_t i = 0; i < jobs.size(); ++i)
    report.cases.push_back({jobs[i].first, jobs[i].second, wall[i],
                            Compare(golden.runs[i].metrics, report.fresh.runs[i].metrics, o.tolerances)});
  return report;
}

}  // namespace swarmnav::regress
