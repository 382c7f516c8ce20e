// The scene generator's side of the key table: the <custom> elements it writes are named by the rows,
// and `swarmnav scene`'s settings are checked against the rows' ranges and choices, each message naming
// the option the row gives.
#include <gtest/gtest.h>

#include <sstream>

#include "core/config.h"
#include "keys/scene_settings.h"
#include "sim/car_mjcf.h"
#include "sim/car_spec.h"
#include "sim/mjcf_text.h"
#include "sim/scene.h"

namespace swarmnav {
namespace {

std::string Refusal(const SceneSpec& s) {
  try {
    ValidateSceneSpec(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SceneKeysWritten, ElementsAreNamedByTheRows) {
  std::ostringstream os;
  WriteCustomKey(os, KeyOf(&SceneSettings::lidar_rays), "36");
  WriteCustomKey(os, KeyOf(&SceneSettings::planner), "a&b");
  WriteCustomKey(os, GoalKey(), KeyValue{{1.5, -2}, ""}, "car3");
  EXPECT_EQ(os.str(),
            "    <numeric name=\"swarmnav/lidar/rays\" data=\"36\"/>\n"
            "    <text name=\"swarmnav/planner\" data=\"a&amp;b\"/>\n"
            "    <numeric name=\"swarmnav/goal/car3\" data=\"1.5 -2\"/>\n");
}

TEST(SceneKeysWritten, APedestriansKeysInTableOrder) {
  PedestrianKeys p;
  p.mode = "random";
  p.speed = 0.3;
  p.waypoints = {1, 0, -1, 0};
  p.speed_spread = 0.15;
  std::ostringstream os;
  WritePedestrianKeys(os, p, "ped2");
  EXPECT_EQ(os.str(),
            "    <text name=\"swarmnav/ped/ped2/mode\" data=\"random\"/>\n"
            "    <numeric name=\"swarmnav/ped/ped2/speed\" data=\"0.3\"/>\n"
            "    <numeric name=\"swarmnav/ped/ped2/waypoints\" data=\"1 0 -1 0\"/>\n"
            "    <numeric name=\"swarmnav/ped/ped2/turn_mean\" data=\"" + Num(WorldParams{}.obstacle_turn_mean) + "\"/>\n"
            "    <numeric name=\"swarmnav/ped/ped2/speed_spread\" data=\"0.15\"/>\n");
}

TEST(SceneKeysWritten, TheCarsKeysAreItsSpecs) {
  CarSpec car;
  car.wheelbase = 0.2;
  car.lidar_rays = 36;
  car.v_max = 0.5;
  std::ostringstream os;
  WriteCarCustom(os, car);
  const std::string xml = os.str();
  EXPECT_NE(xml.find("<numeric name=\"swarmnav/car/wheelbase\" data=\"0.2\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<numeric name=\"swarmnav/car/limits\" data=\"0.5 1.1 0.5\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<numeric name=\"swarmnav/lidar/rays\" data=\"36\"/>"), std::string::npos) << xml;
  // The LiDAR defaults are the keys'.
  EXPECT_EQ(CarSpec{}.lidar_rays, 72);
  EXPECT_EQ(CarSpec{}.lidar_range, 4.0);
}

TEST(SceneKeysWritten, SettingsAreCheckedByTheRowsNamingTheOption) {
  SceneSpec s;
  EXPECT_EQ(Refusal(s), "accepted");
  s.localization_position_sigma = 0.6;  // the key allows any >= 0, the generator at most 0.5
  EXPECT_EQ(Refusal(s), "--position-noise: must be in [0, 0.5] m");
  s = SceneSpec{};
  s.start_heading_sigma = -0.1;
  EXPECT_EQ(Refusal(s), "--start-heading-jitter: must be in [0, 0.3] rad");
  s = SceneSpec{};
  s.pedestrian_speed_spread = 0.6;
  EXPECT_EQ(Refusal(s), "--pedestrian-speed-spread: must be in [0, 0.5]");
  s = SceneSpec{};
  s.planner = "orcaa";
  EXPECT_EQ(Refusal(s), "--planner: unknown planner 'orcaa' (expected orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours)");
  CarSpec car;
  car.source = "car.urdf";
  car.lidar_rays = 0;
  try {
    ValidateCarSpec(car);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "car.urdf: lidar rays (--rays) must be in [1, 1000] (got 0)");
  }
}

}  // namespace
}  // namespace swarmnav
