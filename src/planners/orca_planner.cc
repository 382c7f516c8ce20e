#include "planners/orca_planner.h"

#include <cmath>

namespace swarmnav {

OrcaParams OrcaParams::FromConfig(const Config& config) {
  OrcaParams p;
  p.time_step = config.world.dt;
  return p;
}

namespace {

// ComputeOrcaConstraint with 1 / time_horizon and 1 / time_step given (the planner computes them once
// per robot, not once per neighbour; the same values, so the same results).
inline OrcaConstraint OrcaConstraintInv(Vec2 rel_pos, Vec2 rel_vel, double combined_radius, double inv_tau,
                                        double inv_dt) {
  const double dist_sq = NormSq(rel_pos);
  const double r_sq = combined_radius * combined_radius;
  OrcaConstraint c;
  if (dist_sq > r_sq) {
    // w: from the centre of the cut-off disc (p_B − p_A)/τ to the relative velocity.
    const Vec2 w = rel_vel - rel_pos * inv_tau;
    const double w_sq = NormSq(w);
    const double dot1 = Dot(w, rel_pos);
    if (dot1 < 0.0 && dot1 * dot1 > r_sq * w_sq) {
      // The closest boundary point lies on the cut-off circle of radius R/τ.
      const double w_len = std::sqrt(w_sq);
      const Vec2 unit_w = w / w_len;
      c.n = unit_w;
      c.u = unit_w * (combined_radius * inv_tau - w_len);
    } else {
      // The closest boundary point lies on a leg of the cone. Leg direction d (unit, pointing away
      // from the apex): rel_pos rotated by ±asin(R/|rel_pos|), written with cos = leg/|rel_pos|,
      // sin = R/|rel_pos|.
      const double leg = std::sqrt(dist_sq - r_sq);
      Vec2 d;
      if (Cross(rel_pos, w) > 0.0) {
        // Left leg: rotate counter-clockwise; the outward normal points to the left of d.
        d = Vec2{rel_pos.x * leg - rel_pos.y * combined_radius, rel_pos.x * combined_radius + rel_pos.y * leg} /
            dist_sq;
        c.n = Vec2{-d.y, d.x};
      } else {
        // Right leg (also the exactly symmetric case w ∥ rel_pos): rotate clockwise; outward normal to
        // the right of d.
        d = Vec2{rel_pos.x * leg + rel_pos.y * combined_radius, -rel_pos.x * combined_radius + rel_pos.y * leg} /
            dist_sq;
        c.n = Vec2{d.y, -d.x};
      }
      // Project the relative velocity on the leg: u = (v_rel·d) d − v_rel.
      c.u = d * Dot(rel_vel, d) - rel_vel;
    }
  } else {
    // Overlap: the "cut-off disc" of radius R/dt around rel_pos/dt; u moves the relative velocity to its
    // boundary, which separates the pair within one step.
    const Vec2 w = rel_vel - rel_pos * inv_dt;
    const double w_len = Norm(w);
    Vec2 unit_w;
    if (w_len > 1e-12) {
      unit_w = w / w_len;
    } else if (dist_sq > 0.0) {
      unit_w = -Normalized(rel_pos);  // w = 0: push straight away from B
    } else {
      unit_w = Vec2{-1.0, 0.0};  // coincident centres and w = 0: no direction; fixed convention
    }
    c.n = unit_w;
    c.u = unit_w * (combined_radius * inv_dt - w_len);
  }
  return c;
}

}  // namespace

OrcaConstraint ComputeOrcaConstraint(Vec2 rel_pos, Vec2 rel_vel, double combined_radius, double time_horizon,
                                     double time_step) {
  return OrcaConstraintInv(rel_pos, rel_vel, combined_radius, 1.0 / time_horizon, 1.0 / time_step);
}

HalfPlane OrcaHalfPlane(const OrcaConstraint& c, Vec2 vel_a, double responsibility) {
  // Permitted: (v − point)·n ≥ 0, i.e. left of the direction n rotated clockwise by π/2.
  return {vel_a + c.u * responsibility, Vec2{c.n.y, -c.n.x}};
}

OrcaPlanner::OrcaPlanner(const OrcaParams& params) : params_(params) {
  if (!(params.time_horizon > 0.0) || !(params.time_horizon_obstacle > 0.0) || !(params.time_step > 0.0))
    throw InputError("orca: time_horizon, time_horizon_obstacle and time_step must be > 0");
}

void OrcaPlanner::Plan(std::span<const LocalView> views, std::span<Vec2> velocities) {
  for (size_t i = 0; i < views.size() && i < velocities.size(); ++i) velocities[i] = ComputeVelocity(views[i]);
}

Vec2 OrcaPlanner::ComputeVelocity(const LocalView& view) {
  lines_.clear();
  const Vec2 p_a = view.self.position;
  const Vec2 v_a = view.self.velocity;
  const double inv_tau = 1.0 / params_.time_horizon, inv_tau_obstacle = 1.0 / params_.time_horizon_obstacle,
               inv_dt = 1.0 / params_.time_step;
  // Static obstacles first: they are the hard constraints of the 3-D LP.
  for (const Neighbor& nb : view.neighbors) {
    if (nb.kind != Neighbor::Kind::kStaticObstacle) continue;
    const OrcaConstraint c = OrcaConstraintInv(nb.position - p_a, v_a, view.radius + nb.radius, inv_tau_obstacle, inv_dt);
    lines_.push_back(OrcaHalfPlane(c, v_a, 1.0));
  }
  const size_t num_hard = lines_.size();
  for (const Neighbor& nb : view.neighbors) {
    if (nb.kind == Neighbor::Kind::kStaticObstacle) continue;
    const bool robot = nb.reciprocal();
    const OrcaConstraint c = OrcaConstraintInv(nb.position - p_a, v_a - nb.velocity, view.radius + nb.radius,
                                               robot ? inv_tau : inv_tau_obstacle, inv_dt);
    lines_.push_back(OrcaHalfPlane(c, v_a, robot ? 0.5 : 1.0));
  }

  Vec2 result;
  const size_t failed = LinearProgram2(lines_, view.max_speed, view.pref_velocity, false, result);
  used_fallback_ = failed < lines_.size();
  if (used_fallback_) LinearProgram3(lines_, num_hard, failed, view.max_speed, result, scratch_);
  // The LPs keep |result| ≤ v_max up to rounding (the 3-D LP's bisectors can land ~1e-8 outside).
  return ClampNorm(result, view.max_speed);
}

}  // namespace swarmnav
