// A traffic rule for head-on encounters (ours; the paper's robots need none). Two cars that meet
// head-on in a 1.2 m corridor each swerve the way their policy happens to pick; when both pick the same
// side they cross over, or stop nose to nose, and a car that ended up facing the wrong way inside the
// corridor needed most of the run to turn round. KeepRight turns the goal direction the planner sees by
// `angle` to the right (clockwise) while an oncoming moving object is ahead: closer than `distance` and
// than the goal, its bearing within `cone` of the goal direction, and moving towards the car. Both cars
// of a head-on pair then keep to their own right and pass left side to left side, as drivers do.
// Stateless; the goal itself is unchanged otherwise.
#pragma once

#include <span>
#include <string>

#include "core/observation.h"
#include "core/vec2.h"

namespace swarmnav {

struct KeepRightParams {
  double angle = 0.3;     // how far the goal direction turns right [rad], in [0, π/2); 0 turns it off
  double distance = 1.5;  // an oncoming object this close counts [m]
  double cone = 0.6;      // … when its bearing is within this of the goal direction [rad]
};

// Throws InputError "<source>/<field> ..." for a bad field.
void ValidateKeepRight(const KeepRightParams& params, const std::string& source = "keep_right");

// Whether `n` counts as oncoming for a robot at `position` heading for `goal` (see the top).
bool Oncoming(const KeepRightParams& params, Vec2 position, Vec2 goal, const Neighbor& n);

// The goal the planner should see: `goal` rotated about `position` by −angle while any of `neighbors` is
// oncoming, else `goal`.
Vec2 KeepRightGoal(const KeepRightParams& params, Vec2 position, Vec2 goal, std::span<const Neighbor> neighbors);

}  // namespace swarmnav
