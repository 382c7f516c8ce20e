// Step 1 of perception: split a scan's returns into clusters, one per object (breakpoint detection).
#pragma once

#include <vector>

#include "core/vec2.h"
#include "perception/lidar_scan.h"
#include "perception/perception_params.h"

namespace swarmnav {

// Consecutive returns of one object, in ray order.
struct Cluster {
  std::vector<Vec2> points;     // world frame [m]
  std::vector<double> ranges;   // measured range of each point [m]
  std::vector<double> bearings; // world-frame direction of each point's ray [rad]
  double ray_spacing = 0.0;     // Δφ around this cluster [rad]
};

// Converts the valid returns (range_min ≤ ρ < range_max) of `scan`, taken from the LiDAR at
// `sensor_pose` (world frame; its heading is the car's), into world points and splits them at
//   - rays without a valid return,
//   - jumps |p_{i+1} − p_i| > max(break_distance, break_factor · min(ρ_i, ρ_{i+1}) · Δφ),
// then merges ray-adjacent clusters where one (≥ 2 returns) continues in a straight line through the
// other's nearest return (PerceptionParams::line_tolerance: a wall seen at a grazing angle).
// A scan that covers the full circle wraps: the last and first rays are neighbours.
std::vector<Cluster> ClusterScan(const LidarScan& scan, const Pose2& sensor_pose, const PerceptionParams& params);

}  // namespace swarmnav
