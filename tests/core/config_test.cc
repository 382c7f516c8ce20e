#include "core/config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace swarmnav {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

void ExpectError(const std::string& path, const std::string& fragment) {
  try {
    LoadConfig(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Config, ShippedConfigHoldsTableI) {
  const Config c = LoadConfig(SWARMNAV_SOURCE_DIR "/models/configs/swarmnav.yaml");
  EXPECT_EQ(c.table.a_1, 0.3);
  EXPECT_EQ(c.table.c_2, 3.0);
  EXPECT_EQ(c.table.g, 6.0);
  EXPECT_EQ(c.table.K, 4.0);
  EXPECT_EQ(c.table.m, 5);
  EXPECT_EQ(c.table.v_min, -1.5);
  EXPECT_EQ(c.table.n_3, 5);
  EXPECT_EQ(c.world.dt, 0.1);
}

TEST(Config, RejectsBadInputNamingFileAndField) {
  ExpectError(WriteTemp("sn_unknown.yaml", "table_i:\n  a_3: 1\n"), "table_i.a_3: unknown key");
  ExpectError(WriteTemp("sn_type.yaml", "table_i:\n  m: five\n"), "table_i.m: expected an integer");
  ExpectError(WriteTemp("sn_range.yaml", "table_i:\n  v_min: 2\n"), "table_i.v_min: must be in [-100, v_max)");
  ExpectError(WriteTemp("sn_section.yaml", "tabel_i:\n  m: 5\n"), "tabel_i: unknown section");
  ExpectError(WriteTemp("sn_syntax.yaml", "table_i: [1, 2\n"), "line");
  ExpectError("/nonexistent/swarmnav.yaml", "config file not found");
  ExpectError("/tmp", "not a file");
  ExpectError(WriteTemp("sn_dyn.yaml", "world:\n  dynamics: tank\n"), "world.dynamics: must be holonomic or ackermann");
  ExpectError(WriteTemp("sn_steer.yaml", "world:\n  car_max_steer: 2\n"), "world.car_max_steer: must be in (0, pi/2)");
  // Numbers must be finite and within a range that keeps runs bounded (issue #19).
  ExpectError(WriteTemp("sn_inf.yaml", "table_i:\n  v_max: .inf\n"), "table_i.v_max: must be a finite number");
  ExpectError(WriteTemp("sn_nan.yaml", "table_i:\n  a_1: .nan\n"), "table_i.a_1: must be a finite number");
  ExpectError(WriteTemp("sn_dt.yaml", "world:\n  dt: 1e308\n"), "world.dt: must be in [0.001, 1]");
  ExpectError(WriteTemp("sn_radius.yaml", "world:\n  robot_radius: 1e6\n"), "world.robot_radius: must be in [0.01, 5]");
  // Degenerate but "positive" numbers: positive minimums (issue #39), or a trial would never end.
  ExpectError(WriteTemp("sn_dt_tiny.yaml", "world:\n  dt: 1e-9\n"), "world.dt: must be in [0.001, 1]");
  ExpectError(WriteTemp("sn_dt_denormal.yaml", "world:\n  dt: 5e-324\n"), "world.dt: must be in [0.001, 1]");
  ExpectError(WriteTemp("sn_vmax_tiny.yaml", "table_i:\n  v_max: 1e-9\n"), "table_i.v_max: must be in [0.01, 100]");
  ExpectError(WriteTemp("sn_turn_tiny.yaml", "world:\n  obstacle_turn_mean: 1e-12\n"),
              "world.obstacle_turn_mean: must be in [0.01, 10000]");
  ExpectError(WriteTemp("sn_noise.yaml", "world:\n  sensing_noise: 2\n"), "world.sensing_noise: must be in [0, 1]");
  ExpectError(WriteTemp("sn_slack.yaml", "world:\n  time_limit_slack: -1\n"), "world.time_limit_slack: must be in [0, 3600]");
  ExpectError(WriteTemp("sn_reward.yaml", "reward:\n  g: 3\n"), "reward: unknown section");
}

TEST(Config, CarConfigSelectsAckermannDynamicsAndTheCarSpeedLimit) {
  const Config c = LoadConfig(SWARMNAV_SOURCE_DIR "/models/configs/swarmnav_car.yaml");
  EXPECT_TRUE(c.world.ackermann());
  EXPECT_EQ(c.world.MaxSpeed(c.table.v_max), 0.6);  // the car's limit, not Table I's 1.5
  const Config paper = LoadConfig(SWARMNAV_SOURCE_DIR "/models/configs/swarmnav.yaml");
  EXPECT_FALSE(paper.world.ackermann());
  EXPECT_EQ(paper.world.MaxSpeed(paper.table.v_max), 1.5);
}

}  // namespace
}  // namespace swarmnav
