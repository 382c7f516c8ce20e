#include "perception/perception.h"

#include <cmath>

#include "core/config.h"

namespace swarmnav {

void ValidatePerceptionParams(const PerceptionParams& p, const std::string& source) {
  auto bad = [&](const char* field, const char* why) {
    throw InputError(source + ": " + field + " " + why);
  };
  auto finite = [](double v) { return std::isfinite(v); };
  if (!(p.range_max > 0.0) || !finite(p.range_max)) bad("range_max", "must be > 0");
  if (!(p.range_min >= 0.0) || !(p.range_min < p.range_max)) bad("range_min", "must be in [0, range_max)");
  if (!finite(p.sensor_offset.x) || !finite(p.sensor_offset.y)) bad("sensor_offset", "must be finite");
  if (!(p.break_distance > 0.0) || !finite(p.break_distance)) bad("break_distance", "must be > 0");
  if (!(p.break_factor >= 0.0) || !finite(p.break_factor)) bad("break_factor", "must be >= 0");
  if (!(p.line_tolerance >= 0.0) || !finite(p.line_tolerance)) bad("line_tolerance", "must be >= 0");
  if (!(p.line_max_gap >= 0.0) || !finite(p.line_max_gap)) bad("line_max_gap", "must be >= 0");
  if (p.min_fit_points < 3) bad("min_fit_points", "must be >= 3");
  if (!(p.min_radius > 0.0)) bad("min_radius", "must be > 0");
  if (!(p.max_radius > p.min_radius) || !finite(p.max_radius)) bad("max_radius", "must be > min_radius");
  if (!(p.segment_radius > 0.0) || !finite(p.segment_radius)) bad("segment_radius", "must be > 0");
  if (p.max_segment_discs < 0) bad("max_segment_discs", "must be >= 0");
  if (!(p.gate > 0.0) || !finite(p.gate)) bad("gate", "must be > 0");
  if (!(p.alpha > 0.0 && p.alpha <= 1.0)) bad("alpha", "must be in (0, 1]");
  if (!(p.beta > 0.0 && p.beta < 2.0)) bad("beta", "must be in (0, 2)");
  if (!(p.radius_gain > 0.0 && p.radius_gain <= 1.0)) bad("radius_gain", "must be in (0, 1]");
  if (p.max_misses < 0) bad("max_misses", "must be >= 0");
  if (!(p.velocity_gate >= 0.0) || !finite(p.velocity_gate)) bad("velocity_gate", "must be >= 0");
  if (!(p.static_speed >= 0.0) || !finite(p.static_speed)) bad("static_speed", "must be >= 0");
  if (!(p.move_distance >= 0.0) || !finite(p.move_distance)) bad("move_distance", "must be >= 0");
  if (!(p.max_speed > 0.0) || !finite(p.max_speed)) bad("max_speed", "must be > 0");
  if (!(p.robot_radius_min >= 0.0) || !(p.robot_radius_max >= p.robot_radius_min))
    bad("robot_radius_min/robot_radius_max", "must satisfy 0 <= min <= max");
}

Perception Perception::Create(const PerceptionParams& params) {
  ValidatePerceptionParams(params);
  return Perception(params);
}

void Perception::Reset() {
  tracker_.Reset();
  neighbors_.clear();
}

const std::vector<Neighbor>& Perception::Update(const LidarScan& scan, const Pose2& car_pose, double time) {
  const Pose2 sensor{car_pose.ToWorld(params_.sensor_offset), car_pose.heading};
  const std::vector<Cluster> clusters = ClusterScan(scan, sensor, params_);
  std::vector<Disc> compact;
  neighbors_.clear();
  for (const Cluster& c : clusters) {
    ClusterObjects objects = DescribeCluster(c, sensor.position, params_);
    if (objects.structure) {
      for (const Disc& d : objects.discs)
        neighbors_.push_back({d.centre, Vec2{}, d.radius, Neighbor::Kind::kStaticObstacle});
    } else {
      compact.insert(compact.end(), objects.discs.begin(), objects.discs.end());
    }
  }
  tracker_.Update(compact, time);
  for (const Track& t : tracker_.tracks()) {
    Neighbor n;
    n.position = t.position;
    n.radius = t.radius;
    const bool moving = t.hits >= 2 && t.moved && Norm(t.velocity) >= params_.static_speed;
    if (!moving) {
      n.kind = Neighbor::Kind::kStaticObstacle;
    } else {
      n.velocity = t.velocity;
      const bool car_like = t.radius >= params_.robot_radius_min && t.radius <= params_.robot_radius_max;
      n.kind = params_.classification == NeighborClassification::kByRadius && car_like
                   ? Neighbor::Kind::kRobot
                   : Neighbor::Kind::kDynamicObstacle;
    }
    neighbors_.push_back(n);
  }
  return neighbors_;
}

}  // namespace swarmnav
