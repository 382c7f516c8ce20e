#include "perception/clustering.h"

#include <algorithm>
#include <cmath>

namespace swarmnav {

std::vector<double> RingAngles(int n) {
  std::vector<double> a(std::max(n, 0));
  for (int i = 0; i < n; ++i) a[i] = 2.0 * M_PI * i / n;
  return a;
}

namespace {

// Spacing between ray i and ray i+1 (mod n when the scan wraps).
double Spacing(const std::vector<double>& angles, int i, bool wraps) {
  const int n = static_cast<int>(angles.size());
  if (i + 1 < n) return angles[i + 1] - angles[i];
  return wraps ? angles[0] + 2.0 * M_PI - angles[n - 1] : 0.0;
}

// Whether `next` continues the straight run from `first` to `last`: ahead of `last` along that line,
// within line_tolerance of it, at most line_max_gap from `last`.
bool ContinuesLine(Vec2 first, Vec2 last, Vec2 next, const PerceptionParams& params) {
  const double length = Norm(last - first);
  if (params.line_tolerance <= 0.0 || length < 1e-9) return false;
  const Vec2 dir = (last - first) / length;
  const Vec2 step = next - last;
  if (Dot(step, dir) <= 0.0 || Norm(step) > params.line_max_gap) return false;
  return std::abs(Cross(dir, step)) <= params.line_tolerance;
}

// Whether ray-adjacent clusters a (earlier) and b belong to one straight structure: b's first point
// continues a's line, or a's last point continues b's line backwards.
bool SameLine(const Cluster& a, const Cluster& b, const PerceptionParams& params) {
  if (a.points.size() >= 2 && ContinuesLine(a.points.front(), a.points.back(), b.points.front(), params)) return true;
  return b.points.size() >= 2 && ContinuesLine(b.points.back(), b.points.front(), a.points.back(), params);
}

}  // namespace

std::vector<Cluster> ClusterScan(const LidarScan& scan, const Pose2& sensor_pose, const PerceptionParams& params) {
  const int n = static_cast<int>(std::min(scan.angles.size(), scan.ranges.size()));
  std::vector<Cluster> out;
  if (n == 0) return out;
  // The ring closes when the gap from the last ray back to the first is no larger than 1.5 mean spacings.
  const double span = scan.angles[n - 1] - scan.angles[0];
  const double mean_spacing = n > 1 ? span / (n - 1) : 2.0 * M_PI;
  const bool wraps = n > 2 && (2.0 * M_PI - span) <= 1.5 * mean_spacing;

  auto valid = [&](int i) {
    const double r = scan.ranges[i];
    return std::isfinite(r) && r >= params.range_min && r < params.range_max;
  };
  auto point = [&](int i) {
    return sensor_pose.position + FromPolar(scan.ranges[i], sensor_pose.heading + scan.angles[i]);
  };
  // Whether valid rays i and i+1 (mod n) belong to the same object.
  auto joined = [&](int i) {
    const int j = (i + 1) % n;
    if (!valid(i) || !valid(j)) return false;
    const double dphi = Spacing(scan.angles, i, wraps);
    const double limit =
        std::max(params.break_distance, params.break_factor * std::min(scan.ranges[i], scan.ranges[j]) * dphi);
    return Norm(point(j) - point(i)) <= limit;
  };

  // Start at a ray that begins a cluster so a wrapped cluster is not cut in two.
  int start = 0;
  if (wraps) {
    start = -1;
    for (int i = 0; i < n; ++i)
      if (valid(i) && !joined((i + n - 1) % n)) { start = i; break; }
    if (start < 0) {
      // Either no valid return at all, or one closed ring of returns (a surrounding wall): cut it at ray 0.
      start = 0;
    }
  }
  Cluster current;
  std::vector<int> first_ray, last_ray;  // of each cluster in `out`
  int current_first = -1, current_last = -1;
  auto flush = [&]() {
    if (!current.points.empty()) {
      out.push_back(std::move(current));
      first_ray.push_back(current_first);
      last_ray.push_back(current_last);
    }
    current = Cluster{};
  };
  for (int k = 0; k < n; ++k) {
    const int i = (start + k) % n;
    if (!valid(i)) { flush(); continue; }
    if (!current.points.empty()) {
      const int prev = (i + n - 1) % n;
      if (!joined(prev)) flush();
    }
    if (current.points.empty()) current_first = i;
    current_last = i;
    current.points.push_back(point(i));
    current.ranges.push_back(scan.ranges[i]);
    current.bearings.push_back(sensor_pose.heading + scan.angles[i]);
    // Local ray spacing: the mean of the gaps on both sides (one side at the ends of a partial scan).
    const double before = (i > 0 || wraps) ? Spacing(scan.angles, (i + n - 1) % n, wraps) : 0.0;
    const double after = Spacing(scan.angles, i, wraps);
    const double dphi = before > 0.0 && after > 0.0 ? 0.5 * (before + after) : std::max(before, after);
    current.ray_spacing = std::max(current.ray_spacing, dphi > 0.0 ? dphi : mean_spacing);
  }
  flush();

  // A wall seen at a grazing angle has returns ρΔφ/sin α apart and falls apart at the jump rule:
  // ray-adjacent clusters on one straight line are merged back (PerceptionParams::line_tolerance).
  for (bool merged = true; merged && out.size() > 1;) {
    merged = false;
    for (size_t k = 0; k < out.size() && !merged; ++k) {
      const size_t j = k + 1 < out.size() ? k + 1 : 0;
      if (j == 0 && !wraps) break;
      if ((last_ray[k] + 1) % n != first_ray[j] || !SameLine(out[k], out[j], params)) continue;
      Cluster& a = out[k];
      Cluster& b = out[j];
      a.points.insert(a.points.end(), b.points.begin(), b.points.end());
      a.ranges.insert(a.ranges.end(), b.ranges.begin(), b.ranges.end());
      a.bearings.insert(a.bearings.end(), b.bearings.begin(), b.bearings.end());
      a.ray_spacing = std::max(a.ray_spacing, b.ray_spacing);
      last_ray[k] = last_ray[j];
      out.erase(out.begin() + static_cast<long>(j));
      first_ray.erase(first_ray.begin() + static_cast<long>(j));
      last_ray.erase(last_ray.begin() + static_cast<long>(j));
      merged = true;
    }
  }
  return out;
}

}  // namespace swarmnav
