// swarmnav generalisation: every method on the scenario rows of a YAML list (models/eval/generalisation.yaml:
// random layouts, corridors, fast obstacles, noisy sensing), written as generalisation.md/csv/json.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/planner_choice.h"
#include "cli/progress.h"
#include "core/strict_yaml.h"
#include "core/yaml_fields.h"
#include "eval/output_schema.h"
#include "eval/report.h"

namespace swarmnav::cli {
namespace {

constexpr const char* kCsvSchema = "swarmnav.generalisation.csv";  // columns: eval/output_schema.cc

struct GeneralisationArgs {
  std::string methods = "orca,rvo,pca,rl-rvo,swarmnav", config = "models/configs/swarmnav.yaml";
  std::string rows = "models/eval/generalisation.yaml", out = "out/tables", policy;
  int trials = 100, threads = 2;
  uint64_t seed = 7000;
};

// One row: a scenario family and the world settings it changes from the config's.
struct GenRow {
  std::string name;
  ScenarioSpec scenario;
  double speed_min = -1, speed_max = -1;  // dynamic obstacle speeds [m/s]; < 0: the config's
  double sensing_noise = 0.0;             // world.sensing_noise [m]
};

std::vector<GenRow> ReadRows(const std::string& path) {
  using yaml_fields::As;
  using yaml_fields::Fail;
  const YAML::Node root = LoadStrictYamlFile(path);
  if (!root.IsMap() || !root["rows"] || root.size() != 1) Fail(path, "(top level)", "expected one key, rows: a list");
  const YAML::Node list = root["rows"];
  if (!list.IsSequence() || list.size() == 0) Fail(path, "rows", "expected a non-empty list");
  std::vector<GenRow> rows;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string sec = "rows[" + std::to_string(i) + "]";
    GenRow r;
    ScenarioSpec& s = r.scenario;
    yaml_fields::ReadMap(
        list[i], path, sec,
        {{"name", [&](const YAML::Node& v, const std::string& f) { r.name = As<std::string>(v, path, f); }},
         {"layout", [&](const YAML::Node& v, const std::string& f) { s.layout = As<std::string>(v, path, f); }},
         {"map", [&](const YAML::Node& v, const std::string& f) { s.map_size = As<double>(v, path, f); }},
         {"robots", [&](const YAML::Node& v, const std::string& f) { s.robots = As<int>(v, path, f); }},
         {"obstacles", [&](const YAML::Node& v, const std::string& f) { s.dynamic_obstacles = As<int>(v, path, f); }},
         {"static_obstacles",
          [&](const YAML::Node& v, const std::string& f) { s.static_obstacles = As<int>(v, path, f); }},
         {"start_jitter", [&](const YAML::Node& v, const std::string& f) { s.start_jitter = As<double>(v, path, f); }},
         {"obstacle_speed",
          [&](const YAML::Node& v, const std::string& f) {
            if (!v.IsSequence() || v.size() != 2) Fail(path, f, "expected [min, max] in m/s");
            r.speed_min = As<double>(v[0], path, f);
            r.speed_max = As<double>(v[1], path, f);
            if (!(r.speed_min >= 0 && r.speed_min <= r.speed_max && r.speed_max > 0 && r.speed_max <= 100))
              Fail(path, f, "must be 0 <= min <= max <= 100 m/s with max > 0");
          }},
         {"sensing_noise", [&](const YAML::Node& v, const std::string& f) {
            r.sensing_noise = As<double>(v, path, f);
            if (!(r.sensing_noise >= 0 && r.sensing_noise <= 1)) Fail(path, f, "must be in [0, 1] m");
          }}});
    if (r.name.empty()) Fail(path, sec + ".name", "every row needs a name");
    if (r.name.find_first_of(",|\"\n\r") != std::string::npos)
      Fail(path, sec + ".name", "must not hold a comma, '|', a quote or a line break (it is a CSV and table cell)");
    if (!(s.map_size >= 1 && s.map_size <= 1000)) Fail(path, sec + ".map", "must be in [1, 1000] m");
    if (s.robots < 1 || s.robots > 1000) Fail(path, sec + ".robots", "must be in [1, 1000]");
    if (s.dynamic_obstacles < 0 || s.dynamic_obstacles > 1000) Fail(path, sec + ".obstacles", "must be in [0, 1000]");
    if (s.static_obstacles < 0 || s.static_obstacles > 1000)
      Fail(path, sec + ".static_obstacles", "must be in [0, 1000]");
    try {
      ValidateSpec(s);
    } catch (const InputError& e) {
      Fail(path, sec, e.what());
    }
    for (const GenRow& o : rows)
      if (o.name == r.name) Fail(path, sec + ".name", "'" + r.name + "' is given twice");
    rows.push_back(r);
  }
  return rows;
}

Config RowConfig(const Config& base, const GenRow& r) {
  Config c = base;
  if (r.speed_max > 0) {
    c.world.obstacle_speed_min = r.speed_min;
    c.world.obstacle_speed_max = r.speed_max;
  }
  c.world.sensing_noise = r.sensing_noise;
  ValidateConfig(c);
  return c;
}

std::string Cell(const EvalResult& e) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", e.success_rate);
  return buf;
}

int RunGeneralisation(const GeneralisationArgs& a) {
  const std::string md_path = a.out + "/generalisation.md";
  const auto lock = LockOutput(md_path, "--out", false);
  RecoverCommit(md_path);
  for (const char* f : {"/generalisation.md", "/generalisation.csv", "/generalisation.json"}) ResolveOutput(a.out + f, "--out");
  const Config config = LoadCliConfig(a.config);
  const std::string rows_path = ResolveDataPath(a.rows);
  const std::vector<GenRow> rows = ReadRows(rows_path);
  const std::vector<std::string> methods = SplitList(a.methods);
  if (methods.empty()) throw InputError("--methods: empty list");
  std::vector<PlannerFactory> factories;
  if (!a.policy.empty() && std::find(methods.begin(), methods.end(), "swarmnav") == methods.end())
    throw InputError("--policy: is the swarmnav method's checkpoint, but --methods has no swarmnav");
  for (const auto& m : methods)
    factories.push_back(MakePlannerFactory(m, m == "swarmnav" ? a.policy : "", config, "--methods"));

  std::vector<std::vector<EvalResult>> results(rows.size());
  std::vector<std::string> json;
  for (size_t ri = 0; ri < rows.size(); ++ri) {
    const Config row_config = RowConfig(config, rows[ri]);
    for (size_t mi = 0; mi < methods.size(); ++mi) {
      EvalSpec spec;
      spec.scenario = rows[ri].scenario;
      spec.trials = a.trials;
      spec.seed = a.seed;
      spec.threads = a.threads;
      EvalResult r = RunEvaluation(methods[mi], spec, row_config, factories[mi], [&](int done, int total) {
        char label[160];
        std::snprintf(label, sizeof label, "[generalisation row %zu/%zu %s %s] trial", ri + 1, rows.size(),
                      rows[ri].name.c_str(), methods[mi].c_str());
        ReportProgress(label, done, total);
      });
      std::fprintf(stderr, "[generalisation] %s %s: success %.2f\n", rows[ri].name.c_str(), methods[mi].c_str(),
                   r.success_rate);
      nlohmann::json j = nlohmann::json::parse(EvalResultJson(r, row_config));
      j["row"] = rows[ri].name;
      json.push_back(j.dump());
      results[ri].push_back(std::move(r));
    }
  }

  // Markdown: success rate per row and method, then collision / timeout rates; CSV: one line per cell.
  auto table = [&](const std::function<std::string(const EvalResult&)>& cell) {
    std::ostringstream t;
    t << "| row |";
    for (const auto& m : methods) t << " " << m << " |";
    t << "\n|---|";
    for (size_t i = 0; i < methods.size(); ++i) t << "---|";
    t << "\n";
    for (size_t ri = 0; ri < rows.size(); ++ri) {
      t << "| " << rows[ri].name << " |";
      for (const EvalResult& e : results[ri]) t << " " << cell(e) << " |";
      t << "\n";
    }
    return t.str();
  };
  const std::string success = table(Cell);
  const std::string failures = "\nFailed trials by cause (collision / timeout):\n\n" + table([](const EvalResult& e) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f / %.2f", e.collision_rate, e.timeout_rate);
    return std::string(buf);
  });
  std::ostringstream csv;
  csv << CsvSchemaLine(kCsvSchema) << CsvHeader(kCsvSchema);
  for (size_t ri = 0; ri < rows.size(); ++ri)
    for (size_t mi = 0; mi < methods.size(); ++mi) {
      const EvalResult& e = results[ri][mi];
      char line[256];
      std::snprintf(line, sizeof line, "%s,%s,%.4f,%.4f,%.4f,%s\n", rows[ri].name.c_str(), methods[mi].c_str(),
                    e.success_rate, e.collision_rate, e.timeout_rate,
                    std::isfinite(e.avg_speed) ? std::to_string(e.avg_speed).c_str() : "");
      csv << line;
    }
  std::ostringstream md;
  md << "# Generalisation — outside the paper's circle\n\n"
     << "Success rate (every robot at its goal, no collision, within the time limit), " << a.trials
     << " trials per cell, base seed " << a.seed << ", config `" << a.config << "`, rows `" << a.rows << "`.\n"
     << "Made by `swarmnav generalisation --methods " << a.methods << " --trials " << a.trials << " --seed " << a.seed
     << " --rows " << a.rows << (a.policy.empty() ? "" : " --policy " + a.policy) << " --out " << a.out << "`.\n\n"
     << success << failures;
  WriteFilesAtomic({{md_path, md.str()},
                    {a.out + "/generalisation.csv", csv.str()},
                    {a.out + "/generalisation.json", ResultsJson("swarmnav.generalisation", json)}});
  std::printf("%s", success.c_str());
  std::printf("\nwrote %s/generalisation.md, generalisation.csv, generalisation.json\n", a.out.c_str());
  return 0;
}

SWARMNAV_COMMAND("generalisation",
                 "Run every method on the rows of a YAML list (random, corridor, fast obstacles, noisy sensing)",
                 [](CLI::App& sub) {
                   auto a = std::make_shared<GeneralisationArgs>();
                   sub.add_option("--methods", a->methods, MethodListHelp())
                       ->capture_default_str();
                   sub.add_option("--rows", a->rows, "YAML list of rows (rows: [{name, layout, map, robots, "
                                                     "obstacles, static_obstacles, start_jitter, obstacle_speed, "
                                                     "sensing_noise}])")
                       ->capture_default_str();
                   sub.add_option("--policy", a->policy, "checkpoint of the swarmnav method (default models/policies/swarmnav.pt)");
                   sub.add_option("--trials", a->trials, "trials per cell")->capture_default_str();
                   sub.add_option("--seed", a->seed, "base seed")->capture_default_str()->transform(SeedDigits());
                   sub.add_option("--threads", a->threads, "worker threads")->capture_default_str();
                   sub.add_option("--config", a->config, "YAML config")->capture_default_str();
                   sub.add_option("--out", a->out, "output directory")->capture_default_str();
                   return [a] { return RunGeneralisation(*a); };
                 });

}  // namespace
}  // namespace swarmnav::cli
