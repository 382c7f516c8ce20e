// train.csv of `swarmnav train` and its progress line on stderr: one row per epoch, the columns
// declared once in TrainColumns() (name, unit, meaning, the EpochStats member it shows, its part of
// the progress line). The output schema swarmnav.train.csv (eval/output_schema.h), the header, each
// row and the progress line all come from that list. Torch-free.
#pragma once

#include <ostream>
#include <string>
#include <variant>
#include <vector>

namespace swarmnav {

// One training epoch, as train.csv and the progress line show it.
struct EpochStats {
  int stage = 0, epoch = 0;  // stage index, epoch within the stage
  std::string stage_name;
  int stage_epochs = 0;      // the stage's epochs (the progress line's "epoch/epochs")
  int total_epochs = 0;      // epochs of the whole run so far, this one included
  long long env_steps = 0;   // robot-steps collected so far
  double wall_s = 0;
  double mean_reward = 0;    // per valid robot-step of this rollout
  double episode_return = 0; // mean return of the robot-episodes finished in this rollout (NaN if none)
  int episodes = 0;
  double train_success = 0, arrive_frac = 0, collide_frac = 0;
  double pg_loss = 0, v_loss = 0, entropy = 0, approx_kl = 0, clip_frac = 0, explained_var = 0;
  double rollout_s = 0, update_s = 0;  // wall time of this epoch's rollout and PPO update
  double eval_success = -1;  // < 0: no evaluation this epoch
};

struct TrainColumn {
  const char* name;  // the CSV column
  const char* unit;  // "s" or "" (dimensionless, a count, a name)
  const char* doc;
  std::variant<int EpochStats::*, long long EpochStats::*, double EpochStats::*, std::string EpochStats::*> value;
  // The column's part of the progress line, separator first: a printf format of its value (%d for an
  // int member; for the other numbers a floating-point one of value / progress_divisor); nullptr when
  // the line does not show it.
  const char* progress = nullptr;
  int progress_place = 0;       // where the line shows it (1 first; the line's order differs from the file's)
  double progress_divisor = 1;  // env_steps in millions
  bool negative_is_none = false;  // a value < 0 is no value: "nan" in the CSV, left out of the line
};

// Every column in file order.
const std::vector<TrainColumn>& TrainColumns();

// One CSV row (newline-terminated), every value as `out <<` writes it (the stream's own format).
void WriteTrainCsvRow(std::ostream& out, const EpochStats& e);

// The progress line without its newline: "[<stage> <epoch>/<epochs>]" and each shown column's part.
void WriteTrainProgress(std::ostream& out, const EpochStats& e);

}  // namespace swarmnav
