#include "core/config.h"

#include "core/yaml_fields.h"

#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace swarmnav {
using yaml_fields::Fail;
using yaml_fields::ReadMap;

Config LoadConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open the config file");
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw InputError(path + ": expected a YAML mapping at the top level");
  static const std::set<std::string> kSections = {"table_i", "world", "training", "network", "stages", "reward"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!kSections.count(key)) Fail(path, key, "unknown section");
  }

  Config c;
  c.source = path;
  using Setter = yaml_fields::Fields::mapped_type;
  auto num = [&](double& dst) -> Setter {
    return [&, p = &dst](const YAML::Node& n, const std::string& f) { *p = yaml_fields::As<double>(n, path, f); };
  };
  auto integer = [&](int& dst) -> Setter {
    return [&, p = &dst](const YAML::Node& n, const std::string& f) { *p = yaml_fields::As<int>(n, path, f); };
  };
  TableI& t = c.table;
  ReadMap(root["table_i"], path, "table_i",
              {{"a_1", num(t.a_1)}, {"a_2", num(t.a_2)}, {"b", num(t.b)}, {"c_1", num(t.c_1)}, {"c_2", num(t.c_2)},
               {"f", num(t.f)}, {"g", num(t.g)}, {"h", num(t.h)}, {"D", num(t.D)}, {"K", num(t.K)},
               {"R_c", num(t.R_c)}, {"R_goal", num(t.R_goal)}, {"r_max", num(t.r_max)}, {"v_min", num(t.v_min)},
               {"v_max", num(t.v_max)}, {"mu", num(t.mu)}, {"m", integer(t.m)}, {"l_a", num(t.l_a)},
               {"l_v", num(t.l_v)}, {"e_1", integer(t.e_1)}, {"e_2", integer(t.e_2)}, {"n_1", integer(t.n_1)},
               {"n_2", integer(t.n_2)}, {"n_3", integer(t.n_3)}});
  WorldParams& w = c.world;
  ReadMap(root["world"], path, "world",
              {{"dt", num(w.dt)}, {"robot_radius", num(w.robot_radius)}, {"obstacle_radius", num(w.obstacle_radius)},
               {"obstacle_speed_min", num(w.obstacle_speed_min)}, {"obstacle_speed_max", num(w.obstacle_speed_max)},
               {"obstacle_turn_mean", num(w.obstacle_turn_mean)}, {"time_limit_factor", num(w.time_limit_factor)},
               {"time_limit_slack", num(w.time_limit_slack)},
               {"dynamics", [&](const YAML::Node& n, const std::string& f) { w.dynamics = yaml_fields::As<std::string>(n, path, f); }},
               {"car_max_speed", num(w.car_max_speed)}, {"car_max_yaw_rate", num(w.car_max_yaw_rate)},
               {"car_max_accel", num(w.car_max_accel)}, {"car_wheelbase", num(w.car_wheelbase)},
               {"car_max_steer", num(w.car_max_steer)}, {"car_max_steer_rate", num(w.car_max_steer_rate)}});
  ValidateConfig(c);
  return c;
}

void ValidateConfig(const Config& c) {
  const std::string& s = c.source.empty() ? std::string("<config>") : c.source;
  auto positive = [&](double v, const char* field) {
    if (!(v > 0.0)) Fail(s, field, "must be > 0");
  };
  const TableI& t = c.table;
  positive(t.R_c, "table_i.R_c");
  positive(t.R_goal, "table_i.R_goal");
  positive(t.r_max, "table_i.r_max");
  positive(t.v_max, "table_i.v_max");
  positive(t.mu, "table_i.mu");
  positive(t.K, "table_i.K");
  if (!(t.D >= 0.0)) Fail(s, "table_i.D", "must be >= 0");
  if (!(t.f > 0.0)) Fail(s, "table_i.f", "must be > 0");
  if (!(t.v_min < t.v_max)) Fail(s, "table_i.v_min", "must be < v_max");
  if (t.m < 1 || t.m > 64) Fail(s, "table_i.m", "must be in [1, 64]");
  const WorldParams& w = c.world;
  positive(w.dt, "world.dt");
  positive(w.robot_radius, "world.robot_radius");
  positive(w.obstacle_radius, "world.obstacle_radius");
  if (!(w.obstacle_speed_min >= 0.0 && w.obstacle_speed_min <= w.obstacle_speed_max))
    Fail(s, "world.obstacle_speed_min", "must be in [0, obstacle_speed_max]");
  positive(w.obstacle_turn_mean, "world.obstacle_turn_mean");
  positive(w.time_limit_factor, "world.time_limit_factor");
  if (w.dynamics != "holonomic" && w.dynamics != "ackermann")
    Fail(s, "world.dynamics", "must be holonomic or ackermann (got '" + w.dynamics + "')");
  positive(w.car_max_speed, "world.car_max_speed");
  positive(w.car_max_yaw_rate, "world.car_max_yaw_rate");
  positive(w.car_max_accel, "world.car_max_accel");
  positive(w.car_wheelbase, "world.car_wheelbase");
  if (!(w.car_max_steer > 0.0 && w.car_max_steer < M_PI / 2)) Fail(s, "world.car_max_steer", "must be in (0, pi/2)");
  positive(w.car_max_steer_rate, "world.car_max_steer_rate");
}

}  // namespace swarmnav
