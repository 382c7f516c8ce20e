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
  ExpectError(WriteTemp("sn_range.yaml", "table_i:\n  v_min: 2\n"), "table_i.v_min: must be < v_max");
  ExpectError(WriteTemp("sn_section.yaml", "tabel_i:\n  m: 5\n"), "tabel_i: unknown section");
  ExpectError(WriteTemp("sn_syntax.yaml", "table_i: [1, 2\n"), "line");
  ExpectError("/nonexistent/swarmnav.yaml", "cannot open");
  ExpectError(WriteTemp("sn_dyn.yaml", "world:\n  dynamics: tank\n"), "world.dynamics: must be holonomic or ackermann");
  ExpectError(WriteTemp("sn_steer.yaml", "world:\n  car_max_steer: 2\n"), "world.car_max_steer: must be in (0, pi/2)");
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
