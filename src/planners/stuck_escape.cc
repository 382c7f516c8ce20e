#include "planners/stuck_escape.h"

#include <cmath>
#include <string>

#include "core/config.h"

namespace swarmnav {

StuckEscape StuckEscape::Create(const StuckEscapeParams& p, const std::string& source) {
  auto check = [&](double v, const char* field, bool ok, const char* range) {
    if (!ok || !std::isfinite(v)) throw InputError(source + "/" + field + " must be " + range);
  };
  check(p.stuck_time, "stuck_time", p.stuck_time >= 0.0, ">= 0");
  check(p.progress, "progress", p.progress > 0.0, "> 0");
  check(p.escape_time, "escape_time", p.escape_time > 0.0, "> 0");
  check(p.angle, "angle", p.angle > 0.0 && p.angle < M_PI, "in (0, pi)");
  check(p.distance, "distance", p.distance > 0.0, "> 0");
  check(p.min_goal_distance, "min_goal_distance", p.min_goal_distance >= 0.0, ">= 0");
  return StuckEscape(p);
}

void StuckEscape::Reset() { *this = StuckEscape(params_); }

Vec2 StuckEscape::Goal(double time, Vec2 position, Vec2 goal) {
  if (params_.stuck_time <= 0.0) return goal;
  const double d = Norm(goal - position);
  if (escaping_) {
    if (time < escape_end_) return escape_goal_;
    escaping_ = false;
    started_ = false;  // a fresh window from here
  }
  if (!started_ || d < best_distance_ - params_.progress) {
    started_ = true;
    window_start_ = time;
    best_distance_ = d;
    return goal;
  }
  if (time - window_start_ < params_.stuck_time || d <= params_.min_goal_distance) return goal;
  const double side = escapes_ % 2 == 0 ? -1.0 : 1.0;  // right first
  escape_goal_ = position + FromPolar(params_.distance, Angle(goal - position) + side * params_.angle);
  escaping_ = true;
  escape_end_ = time + params_.escape_time;
  ++escapes_;
  return escape_goal_;
}

}  // namespace swarmnav
