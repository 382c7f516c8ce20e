#include "plugin/plugin_config.h"

#include <cmath>

namespace swarmnav {
namespace {

using S = SceneSettings;

// The cars and their goals; a goal may sit up to 1 m outside the arena's square (a car parked beyond
// the boundary line). The arena is optional here (the scene generator writes it).
std::vector<AgentConfig> Agents(const KeyReader& r, double map_size) {
  const SceneKey& map = KeyOf(&S::map_size);
  const double half_map = (map_size > 0.0 ? map_size : 2e4) / 2.0;
  return ReadAgents(r, [&](const AgentConfig& a) {
    for (double v : {a.goal.x, a.goal.y})
      if (!(std::fabs(v) <= half_map + 1.0))
        throw InputError(r.Where(GoalKey().Instance(a.name)) + " lies outside the arena: |x| and |y| must be <= " +
                         map.Full() + " / 2 + 1 m" + (r.Has(map.name) ? "" : " (no " + map.name + ": 1e4 m)"));
  });
}

// The knuckle joints' limit is steer_limit. The inner knuckle turns furthest, so the bicycle model's
// limit is the δ at which the inner knuckle reaches it: with T = tan(steer_limit),
// tan δ_inner = L tan δ/(L − (W_f/2) tan δ) = T  ⇔  tan δ = L T/(L + (W_f/2) T).
void BicycleSteerLimit(PluginConfig& c) {
  const double T = std::tan(c.steer_limit);
  c.car.max_steer = std::atan(c.car.wheelbase * T / (c.car.wheelbase + 0.5 * c.car.front_track * T));
}

// The parameter structs' own checks, in the order of their keys (each message names the keys' group).
void ValidateStages(const PluginConfig& c) {
  const std::string& src = c.source;
  ValidateAckermannParams(c.car, src + ": swarmnav/car, swarmnav/control");
  GoalApproach::Create(c.approach, c.car, c.rear_axle_x, src + ": <custom> key swarmnav/approach");
  StuckEscape::Create(c.escape, src + ": <custom> key swarmnav/escape");
  ValidateKeepRight(c.keep_right, src + ": <custom> key swarmnav/keep_right");
  SafetyFilter::Create(c.safety, c.car, c.rear_axle_x, src + ": <custom> key swarmnav/safety");
  ValidatePerceptionParams(c.perception, src + ": swarmnav/perception");
  ValidateLocalizationParams(c.localization, src + ": swarmnav/localization");
}

// What the planners are configured with: Table I but for the scene's rate, goal radius and sensing.
void PlannerConfig(PluginConfig& c) {
  c.planner_config.source = c.source;
  c.planner_config.world.dt = 1.0 / c.control_rate;
  c.planner_config.table.r_max = c.sensing.range;
  c.planner_config.table.R_c = c.sensing.radius;
  c.planner_config.table.v_max = c.sensing.max_speed;
  c.planner_config.table.v_min = -c.sensing.max_speed;
  c.planner_config.table.R_goal = c.goal_radius;
}

}  // namespace

PluginConfig PluginConfigFromKeys(const CustomKeys& keys) {
  const KeyReader r(keys);  // validates every key against the table
  PluginConfig c;
  static_cast<SceneSettings&>(c) = ReadSceneSettings(r);
  c.source = keys.source;
  c.agents = Agents(r, c.map_size);
  RequireKeys(r, kRequiredByScene);  // the car's geometry (written by the scene generator)
  BicycleSteerLimit(c);
  c.perception.range_max = c.lidar_range;
  ValidateStages(c);
  c.sensing.range = c.lidar_range;  // the planner sees what the LiDAR sees
  PlannerConfig(c);
  return c;
}

OnboardConfig PluginConfig::Onboard(int i) const {
  OnboardConfig o;
  static_cast<OnboardSettings&>(o) = *this;
  o.name = agents.at(i).name;
  o.goal = agents.at(i).goal;
  return o;
}

}  // namespace swarmnav
