// The car as a rectangle on the bicycle model: what SafetyFilter and ManoeuvrePlanner check scan points
// against.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vec2.h"

namespace swarmnav {

struct CarFootprint {
  double half_length = 0.15;  // about the chassis centre [m]
  double half_width = 0.10;
  double rear_axle_x = -0.1;  // the rear axle (the bicycle model's reference point) in the chassis frame [m]

  // Smallest signed distance from `p` to the rectangle of a chassis at (centre, θ), negative inside [m].
  double Clearance(Vec2 p, Vec2 centre, double theta) const {
    const Vec2 local = Rotated(p - centre, -theta);
    const double dx = std::abs(local.x) - half_length;
    const double dy = std::abs(local.y) - half_width;
    if (dx > 0.0 || dy > 0.0) return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    return std::max(dx, dy);
  }
  // The chassis centre of a car whose rear axle is at `rear` with heading θ.
  Vec2 Centre(Vec2 rear, double theta) const { return rear + FromPolar(-rear_axle_x, theta); }
};

// Moves a rear-axle pose along the bicycle model by signed distance `s` with curvature tan δ / L
// (midpoint heading: exact for the heading, second order for the position).
inline void AdvanceBicycle(Vec2& rear, double& theta, double s, double curvature) {
  const double dtheta = s * curvature;
  rear += s * FromPolar(1.0, theta + 0.5 * dtheta);
  theta += dtheta;
}

}  // namespace swarmnav
