// swarmnav table3: the paper's Table III (large-scale circle scenarios, 40 and 60 robots) for the learned
// methods, beside the paper's numbers (media/paper/table3.csv).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/command.h"
#include "cli/planner_choice.h"
#include "cli/progress.h"
#include "eval/output_schema.h"
#include "eval/report.h"

namespace swarmnav::cli {
namespace {

struct Table3Args {
  std::string methods = "rl-rvo,swarmnav", config = "models/configs/swarmnav.yaml", out = "out/tables", name = "table3";
  std::string paper = "media/paper/table3.csv", robots = "40,60";
  // The paper gives no map size; 60 robots on a 10 m circle would start 0.12 m apart.
  std::string maps = "20";
  double start_jitter = 0.0;  // ScenarioSpec::start_jitter: 0 = the exact circle (one scenario per cell)
  int obstacles = 0, trials = 100, threads = 2;
  uint64_t seed = 3000;
};

// robots,method,success_rate,avg_speed (lines starting with '#' skipped) → [robots][method] = {sr, speed}.
std::map<int, std::map<std::string, std::pair<double, double>>> LoadPaperTable3(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the paper's Table III");
  std::map<int, std::map<std::string, std::pair<double, double>>> t;
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = SplitList(line);
    try {
      if (f.size() != 4) throw std::invalid_argument("fields");
      t[std::stoi(f[0])][f[1]] = {std::stod(f[2]), std::stod(f[3])};
    } catch (const std::exception&) {
      throw InputError(path + ": line " + std::to_string(no) + ": expected robots,method,success_rate,avg_speed");
    }
  }
  return t;
}

std::string Cell(double ours, const std::map<std::string, std::pair<double, double>>* paper, const std::string& method,
                 bool speed) {
  char buf[64];
  if (std::isnan(ours)) std::snprintf(buf, sizeof buf, "-");
  else std::snprintf(buf, sizeof buf, "%.2f", ours);
  std::string s = std::string("**") + buf + "**";
  if (paper) {
    auto it = paper->find(PaperMethodName(method));
    if (it != paper->end()) {
      std::snprintf(buf, sizeof buf, " (%.2f)", speed ? it->second.second : it->second.first);
      s += buf;
    }
  }
  return s;
}

int RunTable3(const Table3Args& a) {
  const auto lock = LockOutput(a.out + "/" + a.name + ".md", "--out", false);
  RecoverCommit(a.out + "/" + a.name + ".md");  // a killed earlier run: complete its set of files first
  for (const char* f : {".md", ".json"}) ResolveOutput(a.out + "/" + a.name + f, "--out");
  const Config config = LoadCliConfig(a.config);
  const auto paper = LoadPaperTable3(ResolveDataPath(a.paper));
  const std::vector<std::string> methods = SplitList(a.methods);
  if (methods.empty()) throw InputError("--methods: empty list");
  std::vector<PlannerFactory> factories;
  for (const auto& m : methods) factories.push_back(MakePlannerFactory(m, "", config, "--methods"));
  std::vector<double> maps;
  for (const auto& m : SplitList(a.maps)) {
    try {
      size_t used = 0;
      maps.push_back(std::stod(m, &used));
      if (used != m.size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw InputError("--map: '" + m + "' is not a number");
    }
    if (!(maps.back() > 0.0 && maps.back() <= 1000.0)) throw InputError("--map: sizes must be in (0, 1000] m");
  }
  if (maps.empty()) throw InputError("--map: empty list");
  std::vector<int> counts;
  for (const auto& r : SplitList(a.robots)) {
    try {
      counts.push_back(std::stoi(r));
    } catch (const std::exception&) {
      throw InputError("--robots: '" + r + "' is not an integer");
    }
    if (counts.back() < 1) throw InputError("--robots: counts must be >= 1");
  }
  std::ostringstream md;
  std::vector<std::string> json;  // one swarmnav.eval result per cell
  md << "# Table III — large-scale circle scenarios, measured beside the paper\n\n"
     << "Each cell is **ours (paper)**. Circle, map side " << a.maps << " m (the paper gives none), " << a.obstacles
     << " dynamic obstacles, start jitter " << a.start_jitter << " m";
  if (a.start_jitter == 0.0 && a.obstacles == 0)
    md << " (the exact circle: the world and the mean-action policies are deterministic, so every trial of a "
          "cell is the same run)";
  md << ", " << a.trials << " trials per cell, base seed " << a.seed << ", config `" << a.config
     << "`.\nMade by `swarmnav table3 --methods " << a.methods << " --robots " << a.robots << " --map " << a.maps
     << " --obstacles " << a.obstacles << " --start-jitter " << a.start_jitter << " --trials " << a.trials
     << " --seed " << a.seed << " --out " << a.out << (a.name == "table3" ? "" : " --name " + a.name) << "`.\n"
     << "Robot collisions: collided robots / robots over all trials. Failures: trials that ended in a "
        "robot-robot collision / a robot-obstacle collision / a timeout.\n\n"
     << "| Map (m) | Robots | Method | Success Rate | Average Speed (m/s) | Robot collisions | Failures r / o / t |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (double map : maps)
  for (int n : counts) {
    const auto pit = paper.find(n);
    for (size_t mi = 0; mi < methods.size(); ++mi) {
      EvalSpec spec;
      spec.scenario = {"circle", map, n, a.obstacles, 0, a.start_jitter};
      spec.trials = a.trials;
      spec.seed = a.seed;
      spec.threads = a.threads;
      const EvalResult r = RunEvaluation(methods[mi], spec, config, factories[mi], [&](int done, int total) {
        char label[96];
        std::snprintf(label, sizeof label, "[table3 %g m, %d robots, %s] trial", map, n, methods[mi].c_str());
        ReportProgress(label, done, total);
      });
      const auto* p = pit == paper.end() ? nullptr : &pit->second;
      char extra[96];
      std::snprintf(extra, sizeof extra, " | %.4f | %d / %d / %d |", r.robot_collision_rate, r.failures_robot,
                    r.failures_dynamic + r.failures_static, r.failures_timeout);
      md << "| " << map << " | " << n << " | " << PaperMethodName(methods[mi]) << " | "
         << Cell(r.success_rate, p, methods[mi], false) << " | " << Cell(r.avg_speed, p, methods[mi], true) << extra
         << "\n";
      json.push_back(EvalResultJson(r, config));
    }
  }
  WriteFilesAtomic({{a.out + "/" + a.name + ".md", md.str()}, {a.out + "/" + a.name + ".json", ResultsJson("swarmnav.table3", json)}});
  std::printf("%s\nwrote %s/%s.md, %s.json\n", md.str().c_str(), a.out.c_str(), a.name.c_str(), a.name.c_str());
  return 0;
}

SWARMNAV_COMMAND("table3", "Run the paper's Table III (40 and 60 robots, circle) and write table3.md/json", [](CLI::App& sub) {
  auto a = std::make_shared<Table3Args>();
  sub.add_option("--methods", a->methods, "comma-separated methods")->capture_default_str();
  sub.add_option("--robots", a->robots, "comma-separated swarm sizes")->capture_default_str();
  sub.add_option("--map", a->maps, "comma-separated map sides L [m]")->capture_default_str();
  sub.add_option("--start-jitter", a->start_jitter, "each circle start moved within a disc of this radius [m]")
      ->capture_default_str();
  sub.add_option("--obstacles", a->obstacles, "dynamic obstacles")->capture_default_str();
  sub.add_option("--trials", a->trials, "trials per cell")->capture_default_str();
  sub.add_option("--seed", a->seed, "base seed")->capture_default_str()->transform(::swarmnav::cli::SeedDigits());
  sub.add_option("--threads", a->threads, "worker threads")->capture_default_str();
  sub.add_option("--config", a->config, "YAML config")->capture_default_str();
  sub.add_option("--paper", a->paper, "the paper's Table III as CSV")->capture_default_str();
  sub.add_option("--out", a->out, "output directory")->capture_default_str();
  sub.add_option("--name", a->name, "file names: <out>/<name>.md and .json")
      ->capture_default_str()
      ->check([](const std::string& s) {
        return !s.empty() && s.find('/') == std::string::npos ? std::string() : std::string("a file name without '/'");
      });
  return [a] { return RunTable3(*a); };
});

}  // namespace
}  // namespace swarmnav::cli
