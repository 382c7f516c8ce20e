#include "core/strict_yaml.h"
#include "core/config.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <filesystem>
#include <set>
#include <utility>

#include "core/yaml_fields.h"

namespace swarmnav {
using yaml_fields::Fail;
using yaml_fields::ReadMap;

namespace {
Config ReadConfig(const std::string& path);
}  // namespace

Config LoadConfig(const std::string& path) {
  try {
    return ReadConfig(path);
  } catch (const YAML::Exception& e) {  // a structure the field readers did not foresee
    throw InputError(path + ": " + e.what());
  }
}

namespace {
Config ReadConfig(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": " + (std::filesystem::exists(path, ec) ? "not a file" : "config file not found"));
  const YAML::Node root = LoadStrictYamlFile(path);
  if (!root.IsMap()) throw InputError(path + ": expected a YAML mapping at the top level");
  static const std::set<std::string> kSections = {"table_i", "world", "training", "network", "stages", "observation"};
  for (const auto& kv : root) {
    const std::string key = yaml_fields::KeyOf(kv.first, path, "");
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
               {"time_limit_slack", num(w.time_limit_slack)}, {"sensing_noise", num(w.sensing_noise)},
               {"dynamics", [&](const YAML::Node& n, const std::string& f) { w.dynamics = yaml_fields::As<std::string>(n, path, f); }},
               {"car_max_speed", num(w.car_max_speed)}, {"car_max_yaw_rate", num(w.car_max_yaw_rate)},
               {"car_max_accel", num(w.car_max_accel)}, {"car_wheelbase", num(w.car_wheelbase)},
               {"car_max_steer", num(w.car_max_steer)}, {"car_max_steer_rate", num(w.car_max_steer_rate)}});
  ValidateConfig(c);
  return c;
}
}  // namespace

void ValidateConfig(const Config& c) {
  const std::string& s = c.source.empty() ? std::string("<config>") : c.source;
  // Every number finite and within a range that keeps runs bounded (a 1e6 m robot or a 1e308 s step
  // would make a run hang or mean nothing).
  auto in = [&](double v, double lo, double hi, const char* field, bool lo_open = true) {
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (!ok) {
      char range[96];
      std::snprintf(range, sizeof range, "must be in %s%g, %g]", lo_open ? "(" : "[", lo, hi);
      Fail(s, field, range);
    }
  };
  const TableI& t = c.table;
  for (const auto& [v, name] : {std::pair{t.a_1, "table_i.a_1"}, {t.a_2, "table_i.a_2"}, {t.b, "table_i.b"},
                                {t.c_1, "table_i.c_1"}, {t.c_2, "table_i.c_2"}, {t.g, "table_i.g"},
                                {t.h, "table_i.h"}, {t.l_a, "table_i.l_a"}, {t.l_v, "table_i.l_v"}})
    if (!std::isfinite(v) || std::abs(v) > 1e6) Fail(s, name, "must be a finite number with |value| <= 1e6");
  // Sizes, speeds and times have positive minimums, not just > 0: a 1e-9 m/s robot or a 1e-9 s step
  // would make a trial's step count (time limit / dt, with the limit ∝ 1 / v_max) unbounded.
  in(t.R_c, 0, 10, "table_i.R_c");
  in(t.R_goal, 0.01, 10, "table_i.R_goal", false);
  in(t.r_max, 0.1, 100, "table_i.r_max", false);
  in(t.v_max, 0.01, 100, "table_i.v_max", false);
  in(t.mu, 0, 10, "table_i.mu");
  in(t.K, 0, 1000, "table_i.K");
  in(t.D, 0, 100, "table_i.D", false);
  in(t.f, 0, 100, "table_i.f");
  if (!(std::isfinite(t.v_min) && t.v_min < t.v_max && t.v_min >= -100)) Fail(s, "table_i.v_min", "must be in [-100, v_max)");
  if (t.m < 1 || t.m > 64) Fail(s, "table_i.m", "must be in [1, 64]");
  for (const auto& [v, name] : {std::pair{t.e_1, "table_i.e_1"}, {t.e_2, "table_i.e_2"}, {t.n_1, "table_i.n_1"},
                                {t.n_2, "table_i.n_2"}, {t.n_3, "table_i.n_3"}})
    if (v < 0 || v > 1000000) Fail(s, name, "must be in [0, 1000000]");
  const WorldParams& w = c.world;
  in(w.dt, 1e-3, 1, "world.dt", false);
  in(w.robot_radius, 0.01, 5, "world.robot_radius", false);
  in(w.obstacle_radius, 0.01, 5, "world.obstacle_radius", false);
  in(w.obstacle_speed_max, 0, 100, "world.obstacle_speed_max", false);
  if (!(std::isfinite(w.obstacle_speed_min) && w.obstacle_speed_min >= 0.0 && w.obstacle_speed_min <= w.obstacle_speed_max))
    Fail(s, "world.obstacle_speed_min", "must be in [0, obstacle_speed_max]");
  in(w.obstacle_turn_mean, 0.01, 1e4, "world.obstacle_turn_mean", false);
  in(w.time_limit_factor, 0, 100, "world.time_limit_factor");
  in(w.time_limit_slack, 0, 3600, "world.time_limit_slack", false);
  in(w.sensing_noise, 0, 1, "world.sensing_noise", false);
  if (w.dynamics != "holonomic" && w.dynamics != "ackermann")
    Fail(s, "world.dynamics", "must be holonomic or ackermann (got '" + w.dynamics + "')");
  in(w.car_max_speed, 0.01, 100, "world.car_max_speed", false);
  in(w.car_max_yaw_rate, 0.01, 100, "world.car_max_yaw_rate", false);
  in(w.car_max_accel, 0.01, 1000, "world.car_max_accel", false);
  in(w.car_wheelbase, 0.01, 10, "world.car_wheelbase", false);
  if (!(w.car_max_steer > 0.0 && w.car_max_steer < M_PI / 2)) Fail(s, "world.car_max_steer", "must be in (0, pi/2)");
  in(w.car_max_steer_rate, 0.01, 1000, "world.car_max_steer_rate", false);
}

}  // namespace swarmnav
