#include "eval/report.h"

#include "eval/output_schema.h"

#include "core/crash_point.h"
#include "core/output_file.h"
#include "dist/job.h"
#include "planners/registry.h"

#include <cmath>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarmnav {
namespace {

const char* kMetrics[] = {"success_rate", "avg_speed", "avg_distance", "avg_compute_ms"};
const char* kMetricTitles[] = {"Success Rate", "Average Speed (m/s)", "Average Travel Distance (m)",
                               "Average Computation Time (ms)"};

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

std::optional<double> Ours(const EvalResult& r, int metric) {
  double v = 0.0;
  switch (metric) {
    case 0: v = r.success_rate; break;
    case 1: v = r.avg_speed; break;
    case 2: v = r.avg_distance; break;
    default: v = r.success_rate > 0.0 ? r.avg_compute_ms : std::nan(""); break;  // paper: "-" without success
  }
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::string Fmt(std::optional<double> v, int decimals = 2) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, *v);
  return buf;
}

std::string FmtMap(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", m);
  return buf;
}

using MethodResults = std::map<std::string, EvalResult>;

// Ours and the paper's value of metric g for one method in one row (nullopt where absent or "-").
std::pair<std::optional<double>, std::optional<double>> Cell(const PaperTable2& paper, const MethodResults& row,
                                                             const TableRowKey& key, const std::string& method,
                                                             int g) {
  auto eit = row.find(method);
  const std::optional<double> ours = eit == row.end() ? std::nullopt : Ours(eit->second, g);
  std::optional<double> theirs;
  const auto& metrics = paper.values.at(key);
  if (auto pm = metrics.find(kMetrics[g]); pm != metrics.end())
    if (auto pv = pm->second.find(PaperMethodName(method)); pv != pm->second.end()) theirs = pv->second;
  return {ours, theirs};
}

}  // namespace

PaperTable2 LoadPaperTable2(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the paper's Table II");
  PaperTable2 t;
  std::string line;
  std::vector<std::string> header;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.rfind("# map_m,", 0) == 0) header = SplitCsv(line.substr(2));
      continue;
    }
    const auto cells = SplitCsv(line);
    if (header.size() < 5 || cells.size() != header.size())
      throw InputError(path + ": line " + std::to_string(lineno) + ": expected " + std::to_string(header.size()) +
                       " columns after a '# map_m,…' header");
    TableRowKey key;
    try {
      key = {std::stod(cells[0]), std::stoi(cells[1]), std::stoi(cells[2])};
    } catch (const std::exception&) {
      throw InputError(path + ": line " + std::to_string(lineno) + ": map/robots/obstacles must be numbers");
    }
    if (!t.values.count(key)) t.rows.push_back(key);
    auto& metric = t.values[key][cells[3]];
    for (size_t c = 4; c < cells.size(); ++c) {
      if (cells[c] == "-") {
        metric[header[c]] = std::nullopt;
        continue;
      }
      try {
        metric[header[c]] = std::stod(cells[c]);
      } catch (const std::exception&) {
        throw InputError(path + ": line " + std::to_string(lineno) + ": column " + header[c] + ": not a number");
      }
    }
  }
  if (t.rows.empty()) throw InputError(path + ": no rows");
  return t;
}

std::string PaperMethodName(const std::string& m) {
  if (const PlannerInfo* p = FindPlanner(m)) return p->title;
  std::string up = m;
  for (char& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return up;
}

std::string Table2Markdown(const PaperTable2& paper, const std::map<TableRowKey, std::map<std::string, EvalResult>>& results,
                           const std::vector<std::string>& methods) {
  std::ostringstream md;
  for (int g = 0; g < 4; ++g) {
    md << "\n**" << kMetricTitles[g] << "** — ours (paper)\n\n| Map (m²) | N_r / N_o |";
    for (const auto& m : methods) md << " " << PaperMethodName(m) << " |";
    md << "\n|---|---|";
    for (size_t i = 0; i < methods.size(); ++i) md << "---|";
    md << "\n";
    for (const TableRowKey& key : paper.rows) {
      auto rit = results.find(key);
      if (rit == results.end()) continue;
      md << "| " << FmtMap(key.map) << " × " << FmtMap(key.map) << " | " << key.robots << " / " << key.obstacles << " |";
      for (const auto& m : methods) {
        const auto [ours, theirs] = Cell(paper, rit->second, key, m, g);
        md << " " << Fmt(ours, g == 3 ? 3 : 2) << " (" << Fmt(theirs) << ") |";
      }
      md << "\n";
    }
  }
  return md.str();
}

std::string Table2Csv(const PaperTable2& paper, const std::map<TableRowKey, std::map<std::string, EvalResult>>& results,
                      const std::vector<std::string>& methods) {
  std::ostringstream csv;
  csv << CsvSchemaLine("swarmnav.table2.csv") << CsvHeader("swarmnav.table2.csv");
  for (const TableRowKey& key : paper.rows) {
    auto rit = results.find(key);
    if (rit == results.end()) continue;
    for (int g = 0; g < 4; ++g)
      for (const auto& m : methods) {
        const auto [ours, theirs] = Cell(paper, rit->second, key, m, g);
        csv << FmtMap(key.map) << "," << key.robots << "," << key.obstacles << "," << kMetrics[g] << "," << m << ","
            << Fmt(ours, 4) << "," << Fmt(theirs) << "\n";
      }
  }
  return csv.str();
}

std::string TraceCsv(const TrialTrace& t) {
  std::ostringstream csv;
  csv.precision(6);
  csv << std::fixed << CsvSchemaLine("swarmnav.eval.trace.csv") << CsvHeader("swarmnav.eval.trace.csv");
  const size_t steps = t.robots.empty() ? 0 : t.robots[0].size();
  for (size_t k = 0; k < steps; ++k) {
    const double time = k * t.dt;
    for (size_t i = 0; i < t.robots.size(); ++i) {
      const Vec2 p = t.robots[i][k], v = t.velocities[i][k];
      csv << time << ",robot" << i << ",robot," << p.x << "," << p.y << "," << v.x << "," << v.y << ","
          << t.goals[i].x << "," << t.goals[i].y << ",\n";
    }
    for (size_t j = 0; j < t.obstacles.size(); ++j) {
      const Vec2 p = t.obstacles[j][k];
      csv << time << ",obstacle" << j << ",obstacle," << p.x << "," << p.y << ",,,,,\n";
    }
  }
  for (size_t j = 0; j < t.statics.size(); ++j) {
    const StaticObstacle& o = t.statics[j];
    const bool disc = o.shape == StaticObstacle::Shape::kDisc;
    csv << 0.0 << ",static" << j << "," << (disc ? "static_disc," : "static_box,") << o.center.x << "," << o.center.y
        << "," << (disc ? 0.0 : o.half_extents.x) << "," << (disc ? 0.0 : o.half_extents.y) << ",,," << o.radius
        << "\n";
  }
  return csv.str();
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  if (!dist::IsRoot()) return;  // in an MPI job every rank holds the same gathered results; rank 0 writes
  WriteOutput(ResolveOutput(path), content);
}

namespace {

std::filesystem::path JournalFor(const std::string& first_path) {
  const std::filesystem::path p(first_path);
  return p.parent_path() / (".swarmnav-commit-" + p.filename().string());
}

}  // namespace

void RecoverCommit(const std::string& first_path) {
  if (!dist::IsRoot()) return;
  namespace fs = std::filesystem;
  const fs::path journal = JournalFor(first_path);
  std::error_code ec;
  if (!fs::is_regular_file(journal, ec)) return;
  std::ifstream in(journal);
  // One line per file: "<target>\t<its temporary>" (older journals: "<target>", temporary "<target>.tmp").
  std::vector<std::pair<std::string, std::string>> paths;
  for (std::string line; paths.size() < 64 && std::getline(in, line);) {
    if (line.empty()) continue;
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) paths.emplace_back(line, line + ".tmp");
    else paths.emplace_back(line.substr(0, tab), line.substr(tab + 1));
  }
  in.close();
  // Each listed file whose temporary is still there is renamed into place; one that cannot be (its
  // path became a directory, say) is dropped with a message: the journal never outlives this call.
  int done = 0, dropped = 0;
  for (const auto& [p, tmp] : paths)
    if (fs::is_regular_file(tmp, ec)) {
      fs::rename(tmp, p, ec);
      if (!ec) {
        ++done;
        continue;
      }
      std::fprintf(stderr, "swarmnav: %s: could not complete an interrupted write (%s); its temporary is removed\n",
                   p.c_str(), ec.message().c_str());
      fs::remove(tmp, ec);
      ++dropped;
    }
  fs::remove(journal, ec);
  std::fprintf(stderr, "swarmnav: completed an interrupted write of %zu files (%d renamed, %d dropped), journal %s\n",
               paths.size(), done, dropped, journal.string().c_str());
}

void WriteFilesAtomic(const std::vector<std::pair<std::string, std::string>>& files) {
  if (!dist::IsRoot() || files.empty()) return;
  namespace fs = std::filesystem;
  RecoverCommit(files.front().first);
  // Every path is checked before anything is written: a refusal commits nothing and creates nothing.
  std::vector<OutputPath> outs;
  for (const auto& f : files) {
    outs.push_back(ResolveOutput(f.first));
    for (size_t k = 0; k + 1 < outs.size(); ++k)
      if (outs[k].target == outs.back().target && !outs.back().direct)
        throw InputError(f.first + ": given for two outputs of one command (" + files[k].first + ")");
  }
  std::vector<size_t> regular;
  for (size_t i = 0; i < outs.size(); ++i)
    if (!outs[i].direct) regular.push_back(i);
  // The temporaries, next to their targets; on any failure they go again (and directories this call made).
  std::vector<std::string> made_dirs;  // outermost first
  std::vector<std::string> temps;
  auto undo = [&] {
    std::error_code ec;
    for (const std::string& t : temps) fs::remove(t, ec);
    for (auto it = made_dirs.rbegin(); it != made_dirs.rend(); ++it) fs::remove(*it, ec);  // only if empty
  };
  try {
    for (size_t i : regular) {
      const fs::path target(outs[i].target);
      const std::vector<std::string> missing = MissingDirectories(target.parent_path().string());
      if (!missing.empty()) {
        std::error_code ec;
        fs::create_directories(target.parent_path(), ec);
        if (ec) throw InputError(files[i].first + ": cannot create its directory (" + ec.message() + ")");
        made_dirs.insert(made_dirs.end(), missing.begin(), missing.end());
      }
      const std::string tmp = TemporaryFor(outs[i]);
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw InputError(files[i].first + ": cannot write the output file (" + std::strerror(errno) + ")");
      temps.push_back(tmp);
      out << files[i].second;
      out.close();
      if (!out) throw InputError(files[i].first + ": write failed");
    }
  } catch (...) {
    undo();
    throw;
  }
  CrashPoint("commit.temporaries");
  if (regular.size() > 1) {
    const fs::path journal = JournalFor(files[regular.front()].first);
    const std::string tmp = journal.string() + ".tmp-" + std::to_string(static_cast<long>(getpid()));
    std::ofstream j(tmp, std::ios::trunc);
    for (size_t k = 0; k < regular.size(); ++k) j << outs[regular[k]].target << "\t" << temps[k] << "\n";
    j.close();
    std::error_code ec;
    if (j) fs::rename(tmp, journal, ec);  // from here on the new set is committed
    if (!j || ec) {
      fs::remove(tmp, ec);
      undo();
      throw InputError(journal.string() + ": cannot write the commit journal");
    }
  }
  CrashPoint("commit.journal");
  for (size_t k = 0; k < regular.size(); ++k) {
    const size_t i = regular[k];
    std::error_code ec;
    fs::rename(temps[k], outs[i].target, ec);
    if (ec) throw InputError(files[i].first + ": cannot rename the temporary file into place (" + ec.message() + ")");
    CrashPoint("commit.rename");
  }
  if (regular.size() > 1) {
    std::error_code ec;
    fs::remove(JournalFor(files[regular.front()].first), ec);
  }
  for (size_t i = 0; i < outs.size(); ++i)
    if (outs[i].direct) WriteOutput(outs[i], files[i].second);
}

}  // namespace swarmnav
