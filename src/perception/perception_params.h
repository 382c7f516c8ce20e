// Settings of the LiDAR perception pipeline (clustering, disc fit, tracking, classification).
#pragma once

#include <string>

#include "core/vec2.h"

namespace swarmnav {

// How a tracked object's Neighbor::Kind is chosen.
enum class NeighborClassification {
  // Every moving track is a kDynamicObstacle (non-reciprocal, VO). A 72-ray slice cannot tell a car from
  // a pedestrian reliably (both are 1–4 returns, radius 0.1–0.2 m), and the VO is the conservative
  // choice: it assumes the other does not avoid us. This is the default.
  kNonReciprocal,
  // A moving track whose estimated radius lies in [robot_radius_min, robot_radius_max] is a kRobot
  // (reciprocal, RVO); any other moving track is a kDynamicObstacle.
  kByRadius,
};

struct PerceptionParams {
  // --- scan ---
  double range_max = 4.0;   // r_max: returns at or beyond it count as no return [m]
  double range_min = 0.05;  // returns closer than this are ignored (the car's own body) [m]
  Vec2 sensor_offset;       // LiDAR origin in the car frame [m]

  // --- clustering: consecutive returns p_i, p_{i+1} are split when |p_{i+1} − p_i| exceeds
  //     max(break_distance, break_factor · min(ρ_i, ρ_{i+1}) · Δφ) (Δφ = ray spacing), or when a ray
  //     between them has no return ---
  double break_distance = 0.10;  // [m]
  double break_factor = 2.0;     // [-] (a grazing return on a small disc sits up to ~1.6·ρ·Δφ from its neighbour)
  // Afterwards two ray-adjacent clusters are merged when one (≥ 2 returns) continues through the
  // other's nearest return: ahead along the line through its own first and last returns, within
  // line_tolerance of it and at most line_max_gap away. A wall seen at a grazing angle has returns
  // ρΔφ/sin α apart; split, its far part became small discs that slid along the wall as the car moved.
  double line_tolerance = 0.02;  // [m] (2σ of the scenes' LiDAR noise); 0 turns the merge off
  double line_max_gap = 1.0;     // [m]

  // --- disc fit ---
  int min_fit_points = 4;     // clusters with at least this many returns get a circle fit, fewer the
                              // angular-extent estimate (see object_fit.h)
  double min_radius = 0.05;   // estimated radii are clamped to [min_radius, max_radius] [m]
  double max_radius = 0.45;   // clusters longer than 2·max_radius are static structures [m]
                              // (0.45 keeps the scenes' cylinders, r ≤ 0.4, compact discs)
  double segment_radius = 0.10;  // radius of the chained discs a structure is split into [m]
  // Per structure, keep only this many discs, the nearest to the car (0: all). The default 1 keeps
  // the disc at the structure's nearest point: a planner sees only the m = 5 nearest objects, and a
  // full chain (one disc per 0.1 m of wall) would fill them all and hide an oncoming car (measured in
  // the corridor scene); the nearest disc's constraint is the wall's local tangent.
  int max_segment_discs = 1;

  // --- tracking (alpha-beta filter on the disc centre, greedy nearest-neighbour association) ---
  double gate = 0.4;          // a detection further than this from a track's prediction is not it [m]
  // alpha = 0.4, beta = 0.15 (near the critically damped β = α²/(2 − α) = 0.133): on a 72-ray ring the
  // centre of a small disc jumps by up to ~7 cm as it crosses the rays; these gains keep the velocity
  // within 0.06 m/s of the truth there (tests/perception) and settle a velocity step in ~5 scans.
  double alpha = 0.4;         // position gain [-], in (0, 1]
  double beta = 0.15;         // velocity gain [-], in (0, 2)
  double radius_gain = 0.2;   // exponential average of the radius [-], in (0, 1]
  // An innovation larger than this is a change of what the cluster covers (an object merging with or
  // splitting from a neighbour, a new face of a box coming into view), not motion: the position is
  // updated but the velocity is not [m]. 0 disables.
  double velocity_gate = 0.15;
  int max_misses = 3;         // a track not seen for more scans than this is dropped
  double static_speed = 0.05; // a track slower than this is reported as a kStaticObstacle [m/s]
  // A track is a moving object only once its filtered centre has left the place it was first seen by
  // more than this [m]; until then it is a kStaticObstacle with zero velocity, whatever its filtered
  // velocity says. Centre jitter of a static disc (ray crossings, ±1 cm localisation noise seen from 3 m
  // with 0.01 rad heading noise) gave two-point velocities up to 0.8 m/s in the MuJoCo scenes, and a
  // policy reading those sees every pillar walking about. A pedestrian at 0.3 m/s crosses 0.2 m in
  // 0.7 s. 0 restores the velocity-only test.
  double move_distance = 0.2;
  double max_speed = 1.0;     // estimated speeds are clamped to this (cars 0.6, walkers 0.3) [m/s]

  // --- classification ---
  NeighborClassification classification = NeighborClassification::kNonReciprocal;
  double robot_radius_min = 0.14;  // [m]
  double robot_radius_max = 0.26;  // [m]
};

// Throws InputError naming `source` and the field for a value out of range (negative distances,
// gains outside their interval, min_radius ≥ max_radius, …).
void ValidatePerceptionParams(const PerceptionParams& params, const std::string& source = "PerceptionParams");

}  // namespace swarmnav
