#include "onboard/keep_right.h"

#include <cmath>

#include "core/config.h"

namespace swarmnav {

void ValidateKeepRight(const KeepRightParams& p, const std::string& source) {
  auto bad = [&](const char* field, const char* what) { throw InputError(source + "/" + field + " " + what); };
  if (!(p.angle >= 0.0 && p.angle < 0.5 * M_PI)) bad("angle", "must be in [0, pi/2) (0 turns the rule off)");
  if (!(p.distance > 0.0) || !std::isfinite(p.distance)) bad("distance", "must be > 0");
  if (!(p.cone > 0.0 && p.cone <= M_PI)) bad("cone", "must be in (0, pi]");
}

bool Oncoming(const KeepRightParams& p, Vec2 position, Vec2 goal, const Neighbor& n) {
  if (n.kind == Neighbor::Kind::kStaticObstacle) return false;
  const Vec2 to_goal = goal - position;
  const Vec2 rel = n.position - position;
  const double d = Norm(rel);
  if (d > p.distance || d > Norm(to_goal)) return false;
  if (std::abs(WrapAngle(Angle(rel) - Angle(to_goal))) > p.cone) return false;
  return Dot(n.velocity, rel) < 0.0;  // closing in
}

Vec2 KeepRightGoal(const KeepRightParams& p, Vec2 position, Vec2 goal, std::span<const Neighbor> neighbors) {
  if (p.angle <= 0.0) return goal;
  for (const Neighbor& n : neighbors)
    if (Oncoming(p, position, goal, n)) return position + Rotated(goal - position, -p.angle);
  return goal;
}

}  // namespace swarmnav
