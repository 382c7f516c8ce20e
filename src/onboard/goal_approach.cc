#include "onboard/goal_approach.h"

#include <algorithm>
#include <cmath>
#include "core/config.h"

namespace swarmnav {

namespace {
// Arrival margins of the "goal inside the turning circle" test, in goal radii: a manoeuvre starts when
// the full-lock circle misses the goal by more than kEnter and ends once it misses by less than kExit.
constexpr double kEnter = 0.75;
constexpr double kExit = 0.25;
// Offset of a manoeuvre command from the car's axis [rad]: enough that the controller's yaw-rate target
// asks for full lock at manoeuvre speeds.
constexpr double kLockAngle = 0.6;
}  // namespace

GoalApproach GoalApproach::Create(const GoalApproachParams& p, const AckermannParams& car, double rear_axle_x,
                                  const std::string& source) {
  auto bad = [&](const std::string& field, const std::string& why) {
    throw InputError(source + "/" + field + " " + why);
  };
  if (!(p.radius >= 0.0) || !std::isfinite(p.radius)) bad("radius", "must be >= 0");
  if (!(p.speed > 0.0 && p.speed <= car.reverse_max_command))
    bad("speed", "must be in (0, reverse_max_command = " + std::to_string(car.reverse_max_command) + "]");
  if (!(p.behind_angle >= car.reverse_angle && p.behind_angle <= M_PI))
    bad("behind_angle", "must be in [reverse_angle = " + std::to_string(car.reverse_angle) + ", pi]");
  if (!(p.clearance >= 0.0) || !std::isfinite(p.clearance)) bad("clearance", "must be >= 0");
  if (!(p.drive_radius >= 0.0 && p.drive_radius <= p.radius)) bad("drive_radius", "must be in [0, radius]");
  if (!(p.drive_speed > 0.0) || !std::isfinite(p.drive_speed)) bad("drive_speed", "must be > 0");
  if (!(p.sweep >= 0.0) || !std::isfinite(p.sweep)) bad("sweep", "must be >= 0");
  if (!(p.half_length >= 0.0) || !std::isfinite(p.half_length)) bad("half_length", "must be >= 0");
  if (!std::isfinite(rear_axle_x)) bad("rear_axle_x", "must be finite");
  return GoalApproach(p, car.wheelbase / std::tan(car.max_steer), rear_axle_x);
}

ApproachManoeuvre GoalApproach::Choose(Vec2 g, double goal_radius) const {
  if (Norm(g) > params_.radius) return ApproachManoeuvre::kNone;
  // The chassis centre at full lock towards the goal's side circles c = (rear_axle_x, s·R) at radius ρ.
  const double s = g.y >= 0.0 ? 1.0 : -1.0;
  const Vec2 c{rear_axle_x_, s * turn_radius_};
  const double rho = std::hypot(turn_radius_, rear_axle_x_);
  const double miss = rho - Norm(g - c);  // > 0: the goal is inside the circle, missed by this much
  const bool circling = manoeuvre_ == ApproachManoeuvre::kBackOut || manoeuvre_ == ApproachManoeuvre::kPullOut;
  if (miss > (circling ? kExit : kEnter) * goal_radius) {
    if (circling) return manoeuvre_;
    return g.x >= rear_axle_x_ ? ApproachManoeuvre::kBackOut : ApproachManoeuvre::kPullOut;
  }
  const double bearing = std::abs(Angle(g));
  const double behind = manoeuvre_ == ApproachManoeuvre::kReverseToGoal ? 0.5 * M_PI : params_.behind_angle;
  if (bearing > behind) return ApproachManoeuvre::kReverseToGoal;
  return Norm(g) <= params_.drive_radius ? ApproachManoeuvre::kDriveToGoal : ApproachManoeuvre::kNone;
}

std::optional<Vec2> GoalApproach::Compute(Vec2 position, double heading, Vec2 goal, double goal_radius,
                                          const std::vector<Neighbor>& around) {
  const Vec2 g = Rotated(goal - position, -heading);
  manoeuvre_ = Choose(g, goal_radius);
  if (manoeuvre_ == ApproachManoeuvre::kNone) return std::nullopt;

  // The segment the centre sweeps, in the car frame: to the goal (the car stops a goal radius, about
  // its half-length, before it), or `sweep` along the axis lengthened by the half-length.
  Vec2 end = g;
  if (manoeuvre_ == ApproachManoeuvre::kBackOut) end = {-params_.sweep - params_.half_length, 0.0};
  if (manoeuvre_ == ApproachManoeuvre::kPullOut) end = {params_.sweep + params_.half_length, 0.0};
  for (const Neighbor& o : around) {
    const Vec2 local = Rotated(o.position - position, -heading);
    const double t = std::clamp(Dot(local, end) / std::max(NormSq(end), 1e-12), 0.0, 1.0);
    if (Norm(local - end * t) - o.radius < params_.clearance) {
      manoeuvre_ = ApproachManoeuvre::kNone;
      return std::nullopt;
    }
  }

  const double s = g.y >= 0.0 ? 1.0 : -1.0;
  double direction = heading;
  switch (manoeuvre_) {
    case ApproachManoeuvre::kBackOut: direction = heading + M_PI + s * kLockAngle; break;   // reverse, lock −s
    case ApproachManoeuvre::kPullOut: direction = heading - s * kLockAngle; break;          // forward, lock −s
    case ApproachManoeuvre::kReverseToGoal:                                              // at the goal
    case ApproachManoeuvre::kDriveToGoal: direction = heading + Angle(g); break;
    case ApproachManoeuvre::kNone: break;
  }
  return FromPolar(manoeuvre_ == ApproachManoeuvre::kDriveToGoal ? params_.drive_speed : params_.speed, direction);
}

}  // namespace swarmnav
