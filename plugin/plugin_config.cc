#include "plugin/plugin_config.h"

#include <cmath>

#include "planners/factory.h"

namespace swarmnav {

PluginConfig PluginConfigFromKeys(const CustomKeys& keys) {
  const KeyReader r(keys);  // validates every key against the table
  PluginConfig c;
  c.source = keys.source;
  const std::vector<std::string> agents = r.RequireNames("agents");
  // The arena (optional here; the scene generator writes it): goals must lie in it.
  const double half_map = r.FindNumber("map_size").value_or(2e4) / 2.0;
  for (const std::string& a : agents) {
    const std::vector<double> g = r.RequireNumbers("goal/" + a);
    // A goal may sit up to 1 m outside the arena's square (a car parked beyond the boundary line).
    for (double v : g)
      if (!(std::fabs(v) <= half_map + 1.0))
        throw InputError(r.Where("goal/" + a) + " lies outside the arena: |x| and |y| must be <= swarmnav/map_size / 2 + 1 m" +
                         (r.Has("map_size") ? "" : " (no map_size: 1e4 m)"));
    c.agents.push_back({a, {g[0], g[1]}});
  }
  c.pedestrians = r.Names("pedestrians");
  c.control_rate = r.Number("control_rate");
  c.goal_radius = r.Number("goal_radius");
  c.time_limit = r.FindNumber("time_limit").value_or(0.0);
  c.planner = r.Text("planner");
  c.policy = r.Text("policy");
  c.seed = static_cast<uint64_t>(r.Number("run_seed"));
  c.start_position_sigma = r.Number("start/position_sigma");
  c.start_heading_sigma = r.Number("start/heading_sigma");

  // LiDAR.
  c.lidar_rays = r.Integer("lidar/rays");
  c.lidar_range = r.Number("lidar/range");
  c.lidar_noise = r.Number("lidar/noise");

  // Car geometry and limits (swarmnav/car/*, written by the scene generator), controller gains.
  AckermannParams& car = c.car;
  car.wheelbase = r.RequireNumber("car/wheelbase");
  car.track = r.RequireNumber("car/track");
  car.front_track = r.FindNumber("car/front_track").value_or(car.track);
  car.wheel_radius = r.RequireNumber("car/wheel_radius");
  // swarmnav/car/steer_limit is the knuckle joints' limit. The inner knuckle turns furthest, so the
  // bicycle model's limit is the δ at which the inner knuckle reaches it: with T = tan(steer_limit),
  // tan δ_inner = L tan δ/(L − (W_f/2) tan δ) = T  ⇔  tan δ = L T/(L + (W_f/2) T).
  {
    const double T = std::tan(r.RequireNumber("car/steer_limit"));
    car.max_steer = std::atan(car.wheelbase * T / (car.wheelbase + 0.5 * car.front_track * T));
  }
  car.max_steer_rate = r.Number("car/steer_rate");
  c.rear_axle_x = r.Number("car/rear_axle_x");
  if (auto lim = r.FindNumbers("car/limits")) {
    car.max_speed = (*lim)[0];
    car.max_yaw_rate = (*lim)[1];
    car.max_accel = (*lim)[2];
  }
  car.heading_gain = r.Number("control/heading_gain");
  car.min_speed_fraction = r.Number("control/min_speed_fraction");
  car.reverse_angle = r.Number("control/reverse_angle");
  car.reverse_max_command = r.Number("control/reverse_max_command");
  car.reverse_max_distance = r.Number("control/reverse_max_distance");
  car.max_reverse_speed = r.Number("control/max_reverse_speed");
  car.stop_speed = r.Number("control/stop_speed");
  ValidateAckermannParams(car, keys.source + ": swarmnav/car, swarmnav/control");

  GoalApproachParams& a = c.approach;
  a.radius = r.Number("approach/radius");
  a.speed = r.Number("approach/speed");
  a.behind_angle = r.Number("approach/behind_angle");
  a.drive_radius = r.Number("approach/drive_radius");
  a.drive_speed = r.Number("approach/drive_speed");
  a.clearance = r.Number("approach/clearance");
  a.sweep = r.Number("approach/sweep");
  a.half_length = r.Number("approach/half_length");
  GoalApproach::Create(c.approach, car, c.rear_axle_x, keys.source + ": <custom> key swarmnav/approach");

  StuckEscapeParams& e = c.escape;
  e.stuck_time = r.Number("escape/stuck_time");
  e.progress = r.Number("escape/progress");
  e.escape_time = r.Number("escape/escape_time");
  e.angle = r.Number("escape/angle");
  e.distance = r.Number("escape/distance");
  e.min_goal_distance = r.Number("escape/min_goal_distance");
  e.clearance = r.Number("escape/clearance");
  e.min_free = r.Number("escape/min_free");
  StuckEscape::Create(c.escape, keys.source + ": <custom> key swarmnav/escape");

  KeepRightParams& k = c.keep_right;
  k.angle = r.Number("keep_right/angle");
  k.distance = r.Number("keep_right/distance");
  k.cone = r.Number("keep_right/cone");
  ValidateKeepRight(c.keep_right, keys.source + ": <custom> key swarmnav/keep_right");

  SafetyFilterParams& f = c.safety;
  f.range = r.Number("safety/range");
  f.margin = r.Number("safety/margin");
  f.half_length = r.Number("safety/half_length");
  f.half_width = r.Number("safety/half_width");
  f.sample_time = r.Number("safety/sample_time");
  f.recovery_time = r.Number("safety/recovery_time");
  f.recovery_speed = r.Number("safety/recovery_speed");
  f.mover_factor = r.Number("safety/mover_factor");
  f.wheel_half_width = r.Number("safety/wheel_half_width");
  f.bridge_gap = r.Number("safety/bridge_gap");
  f.bridge_spacing = r.Number("safety/bridge_spacing");
  f.bridge_range = r.Number("safety/bridge_range");
  f.previous_scan = r.Number("safety/previous_scan");
  SafetyFilter::Create(c.safety, car, c.rear_axle_x, keys.source + ": <custom> key swarmnav/safety");

  // Perception.
  PerceptionParams& p = c.perception;
  p.range_max = c.lidar_range;
  p.range_min = r.Number("perception/range_min");
  p.break_distance = r.Number("perception/break_distance");
  p.break_factor = r.Number("perception/break_factor");
  p.line_tolerance = r.Number("perception/line_tolerance");
  p.line_max_gap = r.Number("perception/line_max_gap");
  p.min_fit_points = r.Integer("perception/min_fit_points");
  p.min_radius = r.Number("perception/min_radius");
  p.max_radius = r.Number("perception/max_radius");
  p.segment_radius = r.Number("perception/segment_radius");
  p.max_segment_discs = r.Integer("perception/max_segment_discs");
  p.gate = r.Number("perception/gate");
  p.alpha = r.Number("perception/alpha");
  p.beta = r.Number("perception/beta");
  p.radius_gain = r.Number("perception/radius_gain");
  p.velocity_gate = r.Number("perception/velocity_gate");
  p.max_misses = r.Integer("perception/max_misses");
  p.static_speed = r.Number("perception/static_speed");
  p.move_distance = r.Number("perception/move_distance");
  p.max_speed = r.Number("perception/max_speed");
  p.classification = r.Text("perception/classification") == "by_radius" ? NeighborClassification::kByRadius
                                                                       : NeighborClassification::kNonReciprocal;
  if (auto rr = r.FindNumbers("perception/robot_radius")) {
    p.robot_radius_min = (*rr)[0];
    p.robot_radius_max = (*rr)[1];
  }
  ValidatePerceptionParams(p, keys.source + ": swarmnav/perception");

  // Localisation.
  c.localization.rate = r.Number("localization/rate");
  c.localization.latency = r.Number("localization/latency");
  c.localization.position_sigma = r.Number("localization/position_sigma");
  c.localization.heading_sigma = r.Number("localization/heading_sigma");
  c.localization.velocity_sigma = r.Number("localization/velocity_sigma");
  ValidateLocalizationParams(c.localization, keys.source + ": swarmnav/localization");

  // What the planner senses: Table I's m, r_max (= the LiDAR range), R_c, and the car's v_max.
  // Default: a learned policy is told its own previous command, the velocity it was trained with (the
  // 2-D world's robot moves at its last command; eq. (6) adds Δv to it); ORCA, RVO and PCA the measured
  // one (plugin/README.md, "Which velocity the planner is told", has both measured for both).
  c.self_velocity_command = IsLearnedMethod(c.planner);
  if (auto sv = r.FindText("sensing/self_velocity")) c.self_velocity_command = *sv == "command";
  c.pref_perturbation = r.Number("sensing/pref_perturbation");
  c.sensing = SensingParams::FromTable(c.planner_config.table);
  c.sensing.range = c.lidar_range;
  c.sensing.max_speed = r.FindNumber("sensing/max_speed").value_or(car.max_speed);
  c.sensing.max_neighbors = r.Integer("sensing/max_neighbors");  // see plugin_config.h
  if (auto radius = r.FindNumber("sensing/radius")) c.sensing.radius = *radius;
  c.orca_time_horizon = r.Number("orca/time_horizon");
  c.orca_time_horizon_obstacle = r.Number("orca/time_horizon_obstacle");
  c.planner_config.source = keys.source;
  c.planner_config.world.dt = 1.0 / c.control_rate;
  c.planner_config.table.r_max = c.sensing.range;
  c.planner_config.table.R_c = c.sensing.radius;
  c.planner_config.table.v_max = c.sensing.max_speed;
  c.planner_config.table.v_min = -c.sensing.max_speed;
  c.planner_config.table.R_goal = c.goal_radius;
  c.stages.stuck_escape = r.Integer("escape/enabled") != 0;
  c.stages.keep_right = r.Integer("keep_right/enabled") != 0;
  c.stages.goal_approach = r.Integer("approach/enabled") != 0;
  c.stages.safety_filter = r.Integer("safety/enabled") != 0;
  c.truth_neighbors = r.Text("perception/source") == "truth";
  return c;
}

OnboardConfig PluginConfig::Onboard(int i) const {
  OnboardConfig o;
  o.name = agents.at(i).name;
  o.goal = agents.at(i).goal;
  o.goal_radius = goal_radius;
  o.localization = localization;
  o.perception = perception;
  o.escape = escape;
  o.keep_right = keep_right;
  o.sensing = sensing;
  o.pref_perturbation = pref_perturbation;
  o.self_velocity_command = self_velocity_command;
  o.approach = approach;
  o.car = car;
  o.rear_axle_x = rear_axle_x;
  o.safety = safety;
  o.stages = stages;
  o.truth_neighbors = truth_neighbors;
  return o;
}

}  // namespace swarmnav
