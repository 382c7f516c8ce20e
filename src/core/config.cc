#include "core/strict_yaml.h"
#include "core/config.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "core/config_table.h"
#include "core/yaml_fields.h"

namespace swarmnav {
using config_table::Field;
using config_table::Key;
using yaml_fields::Fail;

namespace {

// ---- table_i and world, each key declared once (core/config_table.h), in the order they are checked ----

// Sizes, speeds and times have positive minimums, not just > 0: a 1e-9 m/s robot or a 1e-9 s step
// would make a trial's step count (time limit / dt, with the limit ∝ 1 / v_max) unbounded; every
// range keeps runs bounded (a 1e6 m robot or a 1e308 s step would make a run hang or mean nothing).
const std::vector<Field<TableI>>& TableIFields() {
  using T = TableI;
  const char* weight = "must be a finite number with |value| <= 1e6";
  static const std::vector<Field<T>> fields = {
      Key("a_1", &T::a_1, "eq. (10) baseline reward outside the RVO").In("[-1e6, 1e6]").What(weight),
      Key("a_2", &T::a_2, "eq. (10) baseline reward inside the RVO").In("[-1e6, 1e6]").What(weight),
      Key("b", &T::b, "eq. (10) weight of |v - v_des|").In("[-1e6, 1e6]").What(weight),
      Key("c_1", &T::c_1, "eq. (10) weight of 1/(xi + f) inside the RVO").In("[-1e6, 1e6]").What(weight),
      Key("c_2", &T::c_2, "eq. (10) weight of 1/(xi + f) close to collision").In("[-1e6, 1e6]").What(weight),
      Key("g", &T::g, "eq. (13) goal reward, eq. (14) collision penalty").In("[-1e6, 1e6]").What(weight),
      Key("h", &T::h, "eq. (12) goal-region amplification").In("[-1e6, 1e6]").What(weight),
      Key("l_a", &T::l_a, "actor learning rate").In("[-1e6, 1e6]").What(weight),
      Key("l_v", &T::l_v, "critic learning rate").In("[-1e6, 1e6]").What(weight),
      Key("R_c", &T::R_c, "virtual radius [m]").In("(0, 10]"),
      Key("R_goal", &T::R_goal, "goal radius [m]").In("[0.01, 10]"),
      Key("r_max", &T::r_max, "sensing range [m]").In("[0.1, 100]"),
      Key("v_max", &T::v_max, "eq. (6) per-component upper bound [m/s]").In("[0.01, 100]"),
      Key("mu", &T::mu, "eq. (6)").In("(0, 10]"),
      Key("K", &T::K, "eq. (7)").In("(0, 1000]"),
      Key("D", &T::D, "eq. (5)").In("[0, 100]"),
      Key("f", &T::f, "eq. (10)").In("(0, 100]"),
      Key("v_min", &T::v_min, "eq. (6) per-component lower bound [m/s]")
          .In("[-100, v_max)")
          .Checked([](const T& t) -> std::string {
            return std::isfinite(t.v_min) && t.v_min < t.v_max && t.v_min >= -100 ? "" : "must be in [-100, v_max)";
          }),
      Key("m", &T::m, "neighbours in the observation").In("[1, 64]"),
      Key("e_1", &T::e_1, "stage-1 epochs (the stages a config without `stages:` trains)").In("[0, 1000000]"),
      Key("e_2", &T::e_2, "stage-2 epochs").In("[0, 1000000]"),
      Key("n_1", &T::n_1, "stage-1 robots").In("[0, 1000000]"),
      Key("n_2", &T::n_2, "stage-2 robots").In("[0, 1000000]"),
      Key("n_3", &T::n_3, "stage-2 dynamic obstacles").In("[0, 1000000]"),
  };
  return fields;
}

const std::vector<Field<WorldParams>>& WorldFields() {
  using W = WorldParams;
  static const std::vector<Field<W>> fields = {
      Key("dt", &W::dt, "control and integration step [s]").In("[0.001, 1]"),
      Key("robot_radius", &W::robot_radius, "physical radius used for collisions [m]").In("[0.01, 5]"),
      Key("obstacle_radius", &W::obstacle_radius, "dynamic obstacle radius [m]").In("[0.01, 5]"),
      Key("obstacle_speed_max", &W::obstacle_speed_max, "dynamic obstacles' speed, upper end [m/s]").In("[0, 100]"),
      Key("obstacle_speed_min", &W::obstacle_speed_min, "dynamic obstacles' speed, lower end [m/s]")
          .In("[0, obstacle_speed_max]")
          .Checked([](const W& w) -> std::string {
            return std::isfinite(w.obstacle_speed_min) && w.obstacle_speed_min >= 0.0 &&
                           w.obstacle_speed_min <= w.obstacle_speed_max
                       ? ""
                       : "must be in [0, obstacle_speed_max]";
          }),
      Key("obstacle_turn_mean", &W::obstacle_turn_mean, "mean time between an obstacle's heading re-draws [s]")
          .In("[0.01, 10000]"),
      Key("time_limit_factor", &W::time_limit_factor, "step limit = factor × straight-line time at v_max + slack")
          .In("(0, 100]"),
      Key("time_limit_slack", &W::time_limit_slack, "[s]").In("[0, 3600]"),
      Key("sensing_noise", &W::sensing_noise, "std. dev. of every sensed position [m] (0: exact)").In("[0, 1]"),
      Key("dynamics", &W::dynamics, "holonomic (the paper's world) or ackermann (kinematic bicycles, the car's limits)")
          .OneOf({"holonomic", "ackermann"})
          .Checked([](const W& w) -> std::string {
            return w.dynamics == "holonomic" || w.dynamics == "ackermann"
                       ? ""
                       : "must be holonomic or ackermann (got '" + w.dynamics + "')";
          }),
      Key("car_max_speed", &W::car_max_speed, "ackermann: speed limit [m/s]").In("[0.01, 100]"),
      Key("car_max_yaw_rate", &W::car_max_yaw_rate, "ackermann: yaw-rate limit [rad/s]").In("[0.01, 100]"),
      Key("car_max_accel", &W::car_max_accel, "ackermann: acceleration limit [m/s²]").In("[0.01, 1000]"),
      Key("car_wheelbase", &W::car_wheelbase, "ackermann: wheelbase [m]").In("[0.01, 10]"),
      Key("car_max_steer", &W::car_max_steer, "ackermann: bicycle-model steering limit [rad]")
          .In("(0, pi/2)")
          .Checked([](const W& w) -> std::string {
            return w.car_max_steer > 0.0 && w.car_max_steer < M_PI / 2 ? "" : "must be in (0, pi/2)";
          }),
      Key("car_max_steer_rate", &W::car_max_steer_rate, "ackermann: steering rate limit [rad/s]").In("[0.01, 1000]"),
  };
  return fields;
}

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
  config_table::Read(root["table_i"], path, "table_i", TableIFields(), c.table);
  config_table::Read(root["world"], path, "world", WorldFields(), c.world);
  ValidateConfig(c);
  return c;
}
}  // namespace

void ValidateConfig(const Config& c) {
  const std::string& s = c.source.empty() ? std::string("<config>") : c.source;
  config_table::Validate(c.table, s, "table_i", TableIFields());
  config_table::Validate(c.world, s, "world", WorldFields());
}

std::string ConfigKeysMarkdown() {
  return "### `table_i`\n\n" + config_table::Markdown(TableIFields(), TableI{}) + "\n### `world`\n\n" +
         config_table::Markdown(WorldFields(), WorldParams{});
}

}  // namespace swarmnav
