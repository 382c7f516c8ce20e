#include "eval/train_log.h"

#include <algorithm>
#include <cstdio>
#include <type_traits>

namespace swarmnav {

const std::vector<TrainColumn>& TrainColumns() {
  using E = EpochStats;
  static const std::vector<TrainColumn> columns = {
      {"stage", "", "stage index (0 = the config's first)", &E::stage},
      {"stage_name", "", "the stage's name", &E::stage_name},
      {"epoch", "", "epoch within the stage", &E::epoch},
      {"total_epochs", "", "epochs of the whole run so far", &E::total_epochs},
      {"env_steps", "", "robot-steps collected so far", &E::env_steps, " steps %.2fM", 2, 1e6},
      {"wall_s", "s", "wall time of this process's run so far", &E::wall_s, " %5.0fs", 1},
      {"mean_reward", "", "mean per-step reward of the batch (before reward_scale)", &E::mean_reward, " rew %+.3f", 3},
      {"episode_return", "", "mean return of the episodes that ended in the batch", &E::episode_return, " ret %+6.2f", 4},
      {"episodes", "", "episodes that ended in the batch", &E::episodes, " ep %3d", 5},
      {"train_success", "", "share of those episodes' worlds with every robot arrived", &E::train_success, " succ %.2f", 6},
      {"arrive_frac", "", "share of ended robot episodes that arrived", &E::arrive_frac, " arr %.2f", 7},
      {"collide_frac", "", "share of ended robot episodes that collided", &E::collide_frac, " col %.2f", 8},
      {"pg_loss", "", "PPO policy loss (last update epoch)", &E::pg_loss, " | pg %+.4f", 9},
      {"v_loss", "", "value loss", &E::v_loss, " v %.3f", 10},
      {"entropy", "", "policy entropy", &E::entropy},
      {"approx_kl", "", "approximate KL of the update", &E::approx_kl, " kl %.4f", 11},
      {"clip_frac", "", "share of clipped ratios", &E::clip_frac},
      {"explained_var", "", "explained variance of the value targets", &E::explained_var, " ev %.2f", 12},
      {"rollout_s", "s", "wall time collecting the batch", &E::rollout_s, " | %.1fs", 13},
      {"update_s", "s", "wall time of the PPO update", &E::update_s, "+%.1fs", 14},
      {"eval_success", "", "success rate of this epoch's evaluation (nan: none this epoch)", &E::eval_success,
       " | eval success %g", 15, 1, true},
  };
  return columns;
}

namespace {

bool IsNone(const TrainColumn& c, const EpochStats& e) {
  const auto* d = std::get_if<double EpochStats::*>(&c.value);
  return c.negative_is_none && d && e.**d < 0;
}

// The column's part of the progress line, its value formatted by c.progress.
std::string ProgressPart(const TrainColumn& c, const EpochStats& e) {
  char buf[400];
  std::visit(
      [&](auto member) {
        using V = std::remove_cv_t<std::remove_reference_t<decltype(e.*member)>>;
        if constexpr (std::is_same_v<V, std::string>) {
          std::snprintf(buf, sizeof buf, c.progress, (e.*member).c_str());
        } else if constexpr (std::is_same_v<V, int>) {
          std::snprintf(buf, sizeof buf, c.progress, e.*member);  // a %d format
        } else {  // a floating-point format

          std::snprintf(buf, sizeof buf, c.progress, e.*member / c.progress_divisor);
        }
      },
      c.value);
  return buf;
}

}  // namespace

void WriteTrainCsvRow(std::ostream& out, const EpochStats& e) {
  bool first = true;
  for (const TrainColumn& c : TrainColumns()) {
    if (!first) out << ',';
    first = false;
    if (IsNone(c, e)) out << "nan";
    else std::visit([&](auto member) { out << e.*member; }, c.value);
  }
  out << '\n';
}

void WriteTrainProgress(std::ostream& out, const EpochStats& e) {
  char head[128];
  std::snprintf(head, sizeof head, "[%s %4d/%d]", e.stage_name.c_str(), e.epoch + 1, e.stage_epochs);
  // The always-shown parts form one line of at most 399 characters; optional values follow it.
  std::vector<const TrainColumn*> shown;
  for (const TrainColumn& c : TrainColumns())
    if (c.progress) shown.push_back(&c);
  std::sort(shown.begin(), shown.end(), [](const TrainColumn* a, const TrainColumn* b) { return a->progress_place < b->progress_place; });
  std::string line = head, optional;
  for (const TrainColumn* p : shown) {
    const TrainColumn& c = *p;
    if (c.negative_is_none) {
      if (!IsNone(c, e)) optional += ProgressPart(c, e);
    } else {
      line += ProgressPart(c, e);
    }
  }
  if (line.size() > 399) line.resize(399);
  out << line << optional;
}

}  // namespace swarmnav
