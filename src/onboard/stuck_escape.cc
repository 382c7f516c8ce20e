#include "onboard/stuck_escape.h"

#include <algorithm>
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
  check(p.clearance, "clearance", p.clearance >= 0.0, ">= 0");
  check(p.min_free, "min_free", p.min_free >= 0.0 && p.min_free <= p.distance, "in [0, distance]");
  return StuckEscape(p);
}

double FreeLength(Vec2 from, Vec2 direction, std::span<const Vec2> obstacles, double clearance, double limit) {
  double free = limit;
  for (const Vec2& p : obstacles) {
    const Vec2 r = p - from;
    const double along = Dot(r, direction);
    const double off = std::abs(Cross(direction, r));
    if (off > clearance || along + clearance <= 0.0) continue;
    // The path is a line of half-width `clearance` from `from`: the point stops it where the line's
    // front edge reaches it, along − sqrt(clearance² − off²) (0 for a point already beside the robot).
    free = std::min(free, std::max(0.0, along - std::sqrt(clearance * clearance - off * off)));
  }
  return free;
}

void StuckEscape::Reset() { *this = StuckEscape(params_); }

Vec2 StuckEscape::Goal(double time, Vec2 position, Vec2 goal, std::span<const Vec2> obstacles, double heading) {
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
  const double first = escapes_ % 2 == 0 ? -1.0 : 1.0;  // right first, then alternating
  const double bearing = Angle(goal - position);
  double side = 0.0;
  for (double s : {first, -first}) {
    if (params_.min_free <= 0.0 ||
        FreeLength({0.0, 0.0}, FromPolar(1.0, bearing + s * params_.angle - heading), obstacles,
                   params_.clearance, params_.distance) >= params_.min_free) {
      side = s;
      break;
    }
  }
  if (side == 0.0) {  // both ways out blocked: not stuck in a way an escape resolves
    ++refused_;
    window_start_ = time;
    return goal;
  }
  escape_goal_ = position + FromPolar(params_.distance, bearing + side * params_.angle);
  escaping_ = true;
  escape_end_ = time + params_.escape_time;
  ++escapes_;
  return escape_goal_;
}

}  // namespace swarmnav
