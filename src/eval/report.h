// The paper's Tables II and III beside ours: reading the transcribed CSVs and writing Markdown/CSV.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "eval/evaluation.h"

namespace swarmnav {

// One environment row of Table II: map, robots, obstacles.
struct TableRowKey {
  double map = 0.0;
  int robots = 0, obstacles = 0;
  auto operator<=>(const TableRowKey&) const = default;
};

// Paper values: [row][metric][method] with metric in {success_rate, avg_speed, avg_distance,
// avg_compute_ms} and method as the CSV header names it (RL-RVO, PCA, ORCA, RVO, SwarmNav); "-" is absent.
struct PaperTable2 {
  std::vector<TableRowKey> rows;  // in the paper's order
  std::map<TableRowKey, std::map<std::string, std::map<std::string, std::optional<double>>>> values;
};

// Reads media/paper/table2.csv (a transcription of the paper's Table II). Throws InputError naming the
// file and line for malformed input.
PaperTable2 LoadPaperTable2(const std::string& path);

// Our method name ("rl-rvo", "orca", …) → the paper's column name ("RL-RVO", "ORCA", …).
std::string PaperMethodName(const std::string& method);

// Table II in the paper's layout: one line per environment, four metric groups, one column per method;
// each cell is "ours (paper)". `results[key][method]`.
std::string Table2Markdown(const PaperTable2& paper, const std::map<TableRowKey, std::map<std::string, EvalResult>>& results,
                           const std::vector<std::string>& methods);
std::string Table2Csv(const PaperTable2& paper, const std::map<TableRowKey, std::map<std::string, EvalResult>>& results,
                      const std::vector<std::string>& methods);

// Trial trajectories as CSV, one row per body and step:
//   time,agent,kind,x,y,vx,vy,goal_x,goal_y,radius
// agent is "robot<i>" or "obstacle<j>", kind "robot" | "obstacle" (goal columns empty for obstacles).
// Static obstacles follow as rows with kind "static_disc" / "static_box" (x,y = centre; vx,vy = box
// half extents; radius for discs) at time 0.
std::string TraceCsv(const TrialTrace& trace);

// Writes `content` to `path` atomically (temp file + rename). Throws InputError when it cannot. In an MPI
// job (dist/job.h) only rank 0 writes; the other ranks hold the same gathered results and skip it.
void WriteFileAtomic(const std::string& path, const std::string& content);

// Writes files that belong together (a table's .md, .csv and .json) as one unit: every file goes to
// <path>.tmp first; once all are complete, a journal <dir of the first>/.swarmnav-commit-<name of the
// first> lists them, the renames follow, and the journal is removed. A kill before the journal leaves
// the old set; a kill during the renames leaves the journal, which RecoverCommit (called here first,
// and by every command writing such a set) completes, so readers get the whole old or the whole new
// set once a command has started again. Only rank 0 of an MPI job writes.
void WriteFilesAtomic(const std::vector<std::pair<std::string, std::string>>& files);

// Completes an interrupted WriteFilesAtomic whose first file was `first_path` (its journal), if any;
// says so on stderr.
void RecoverCommit(const std::string& first_path);

}  // namespace swarmnav
