// swarmnav table2: the paper's Table II (12 circle environments) for chosen methods, beside the paper.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/input_file.h"
#include "cli/command.h"
#include "cli/planner_choice.h"
#include "cli/progress.h"
#include "eval/output_schema.h"
#include "eval/report.h"

namespace swarmnav::cli {
namespace {

struct Table2Args {
  std::string methods = "orca,rvo,pca", config = "models/configs/swarmnav.yaml", out = "out/tables";
  std::string paper = "media/paper/table2.csv", rows, notes;
  int trials = 100, threads = 2;
  uint64_t seed = 1000;
};

int RunTable2(const Table2Args& a) {
  const auto lock = LockOutput(a.out + "/table2.md", "--out", false);
  RecoverCommit(a.out + "/table2.md");  // a killed earlier run: complete its set of files first
  for (const char* f : {"/table2.md", "/table2.csv", "/table2.json"}) ResolveOutput(a.out + f, "--out");  // before hours of trials
  const Config config = LoadCliConfig(a.config);
  const PaperTable2 paper = LoadPaperTable2(ResolveDataPath(a.paper));
  std::string notes;  // read first: a bad path must fail before hours of trials, not after
  if (!a.notes.empty()) {
    notes = ReadInputFile(ResolveDataPath(a.notes), "notes file (--notes)");
  }
  const std::vector<std::string> methods = SplitList(a.methods);
  if (methods.empty()) throw InputError("--methods: empty list");
  std::vector<PlannerFactory> factories;
  for (const auto& m : methods) factories.push_back(MakePlannerFactory(m, "", config, "--methods"));
  // Optional subset of rows, "10x10/5,20x30/10" = map x robots / obstacles.
  std::vector<TableRowKey> rows = paper.rows;
  if (!a.rows.empty()) {
    rows.clear();
    for (const auto& r : SplitList(a.rows)) {
      TableRowKey k;
      if (std::sscanf(r.c_str(), "%lfx%d/%d", &k.map, &k.robots, &k.obstacles) != 3 || !paper.values.count(k))
        throw InputError("--rows: '" + r + "' is not a Table II row (format MAPxROBOTS/OBSTACLES, e.g. 10x10/5)");
      rows.push_back(k);
    }
  }
  std::map<TableRowKey, std::map<std::string, EvalResult>> results;
  std::vector<std::string> json;  // one swarmnav.eval result per row and method
  int row_no = 0;
  for (const TableRowKey& key : rows) {
    ++row_no;
    for (size_t mi = 0; mi < methods.size(); ++mi) {
      EvalSpec spec;
      spec.scenario = {"circle", key.map, key.robots, key.obstacles, 0};
      spec.trials = a.trials;
      spec.seed = a.seed;
      spec.threads = a.threads;
      const std::string& m = methods[mi];
      EvalResult r = RunEvaluation(m, spec, config, factories[mi], [&](int done, int total) {
        char label[128];
        std::snprintf(label, sizeof label, "[table2 row %d/%zu %gx%g %d/%d %s] trial", row_no, rows.size(), key.map,
                      key.map, key.robots, key.obstacles, m.c_str());
        ReportProgress(label, done, total);
      });
      std::fprintf(stderr, "[table2] %gx%g %d/%d %s: success %.2f\n", key.map, key.map, key.robots, key.obstacles,
                   m.c_str(), r.success_rate);
      json.push_back(EvalResultJson(r, config));
      results[key][m] = std::move(r);
    }
  }
  std::ostringstream md;
  md << "# Table II — measured beside the paper\n\n"
     << "Each cell is **ours (paper)**. Circle scenarios, " << a.trials << " trials per cell, base seed " << a.seed
     << ", config `" << a.config << "`.\n"
     << "Made by `swarmnav table2 --methods " << a.methods << " --trials " << a.trials << " --seed " << a.seed
     << " --out " << a.out << (a.rows.empty() ? "" : " --rows " + a.rows)
     << (a.notes.empty() ? "" : " --notes " + a.notes) << "`.\n"
     << "Success = every robot reached its goal with no collision before the time limit; speed and distance are "
        "averaged over successful trials; computation time is per control step for all robots together.\n"
     << Table2Markdown(paper, results, methods);
  if (!notes.empty()) md << "\n" << notes;
  WriteFilesAtomic({{a.out + "/table2.md", md.str()},
                    {a.out + "/table2.csv", Table2Csv(paper, results, methods)},
                    {a.out + "/table2.json", ResultsJson("swarmnav.table2", json)}});
  std::printf("%s", Table2Markdown(paper, results, methods).c_str());
  std::printf("\nwrote %s/table2.md, table2.csv, table2.json\n", a.out.c_str());
  return 0;
}

SWARMNAV_COMMAND("table2", "Run the paper's Table II environments and write table2.md/csv/json", [](CLI::App& sub) {
  auto a = std::make_shared<Table2Args>();
  sub.add_option("--methods", a->methods, MethodListHelp())->capture_default_str();
  sub.add_option("--trials", a->trials, "trials per cell")->capture_default_str();
  sub.add_option("--seed", a->seed, "base seed")->capture_default_str()->transform(::swarmnav::cli::SeedDigits());
  sub.add_option("--threads", a->threads, "worker threads")->capture_default_str();
  sub.add_option("--config", a->config, "YAML config")->capture_default_str();
  sub.add_option("--paper", a->paper, "the paper's Table II as CSV")->capture_default_str();
  sub.add_option("--rows", a->rows, "only these rows, e.g. 10x10/5,20x20/0");
  sub.add_option("--out", a->out, "output directory")->capture_default_str();
  sub.add_option("--notes", a->notes, "Markdown appended below the tables (the discussion)");
  return [a] { return RunTable2(*a); };
});

}  // namespace
}  // namespace swarmnav::cli
