#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "plugin/plugin_config.h"

namespace swarmnav {
namespace {

CustomKeys MinimalKeys() {
  CustomKeys k;
  k.source = "scene.xml";
  k.text["swarmnav/agents"] = "car0 car1";
  k.numeric["swarmnav/goal/car0"] = {1.0, 2.0};
  k.numeric["swarmnav/goal/car1"] = {-1.0, -2.0};
  k.numeric["swarmnav/car/wheelbase"] = {0.2};
  k.numeric["swarmnav/car/track"] = {0.17};
  k.numeric["swarmnav/car/wheel_radius"] = {0.04};
  k.numeric["swarmnav/car/steer_limit"] = {0.5};
  return k;
}

TEST(PluginConfig, ReadsAgentsGoalsAndDefaults) {
  const PluginConfig c = PluginConfigFromKeys(MinimalKeys());
  ASSERT_EQ(c.agents.size(), 2u);
  EXPECT_EQ(c.agents[1].name, "car1");
  EXPECT_EQ(c.agents[1].goal, (Vec2{-1.0, -2.0}));
  EXPECT_EQ(c.control_rate, 10.0);
  EXPECT_EQ(c.planner, "orca");
  EXPECT_EQ(c.car.max_speed, 0.6);
  EXPECT_EQ(c.sensing.max_speed, 0.6);  // the planner plans at the car's v_max
  EXPECT_EQ(c.sensing.range, 4.0);
  EXPECT_EQ(c.perception.range_max, 4.0);
  EXPECT_NEAR(c.planner_config.world.dt, 0.1, 1e-12);
  EXPECT_EQ(c.planner_config.table.m, 5);  // the policy's observation keeps Table I's m
}

// sensing/self_velocity defaults by planner: the learned ones are told their previous command (what
// they were trained with), the geometric ones the localiser's measured velocity; the key overrides both.
TEST(PluginConfig, SelfVelocityDefaultsByPlanner) {
  for (const char* planner : {"orca", "rvo", "pca"}) {
    CustomKeys k = MinimalKeys();
    k.text["swarmnav/planner"] = planner;
    EXPECT_FALSE(PluginConfigFromKeys(k).self_velocity_command) << planner;
    k.text["swarmnav/sensing/self_velocity"] = "command";
    EXPECT_TRUE(PluginConfigFromKeys(k).self_velocity_command) << planner;
  }
  for (const char* planner : {"swarmnav", "rl-rvo", "rl-rvo-ours"}) {
    CustomKeys k = MinimalKeys();
    ApplyOptions(std::string("planner=") + planner, k);
    EXPECT_TRUE(PluginConfigFromKeys(k).self_velocity_command) << planner;
    ApplyOptions("sensing/self_velocity=measured", k);
    EXPECT_FALSE(PluginConfigFromKeys(k).self_velocity_command) << planner;
  }
}

// The knuckle limit 0.5 rad applies to the inner wheel: T = tan 0.5 = 0.546302,
// tan δ = L T/(L + (W_f/2) T) = 0.2·0.546302/(0.2 + 0.085·0.546302) = 0.109260/0.246436 = 0.443363,
// δ = atan 0.443364 = 0.417321 rad for the bicycle model.
TEST(PluginConfig, BicycleSteeringLimitKeepsTheInnerKnuckleInItsRange) {
  const PluginConfig c = PluginConfigFromKeys(MinimalKeys());
  EXPECT_NEAR(c.car.max_steer, 0.417321, 1e-6);
}

TEST(PluginConfig, RefusesMissingAndBadKeysNamingThem) {
  auto message = [](CustomKeys k) {
    try {
      PluginConfigFromKeys(k);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CustomKeys k = MinimalKeys();
  k.text.erase("swarmnav/agents");
  EXPECT_NE(message(k).find("swarmnav/agents"), std::string::npos);
  k = MinimalKeys();
  k.numeric.erase("swarmnav/goal/car1");
  EXPECT_NE(message(k).find("swarmnav/goal/car1"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/goal/car0"] = {1.0};
  EXPECT_NE(message(k).find("2 value"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/perception/gatee"] = {0.5};  // typo
  EXPECT_NE(message(k).find("swarmnav/perception/gatee"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/perception/alpha"] = {1.5};
  const std::string m = message(k);
  EXPECT_NE(m.find("scene.xml"), std::string::npos);
  EXPECT_NE(m.find("alpha"), std::string::npos);
  k = MinimalKeys();
  k.text["swarmnav/perception/classification"] = "cars";
  EXPECT_NE(message(k).find("classification"), std::string::npos);
  k = MinimalKeys();
  k.text["swarmnav/sensing/self_velocity"] = "guessed";
  EXPECT_NE(message(k).find("swarmnav/sensing/self_velocity"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/perception/move_distance"] = {-1.0};
  EXPECT_NE(message(k).find("move_distance"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/car/wheelbase"] = {0.0};
  EXPECT_NE(message(k).find("wheelbase"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/approach/speed"] = {0.5};  // above control/reverse_max_command (0.3)
  EXPECT_NE(message(k).find("scene.xml: <custom> key swarmnav/approach/speed"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/approach/radiuss"] = {0.5};  // typo
  EXPECT_NE(message(k).find("swarmnav/approach/radiuss"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/escape/angle"] = {4.0};
  EXPECT_NE(message(k).find("scene.xml: <custom> key \"swarmnav/escape/angle\" must be in (0, pi) rad, got 4"), std::string::npos)
      << message(k);
  k = MinimalKeys();
  k.numeric["swarmnav/safety/recovery_speed"] = {0.5};  // above control/max_reverse_speed (0.3)
  EXPECT_NE(message(k).find("scene.xml: <custom> key swarmnav/safety/recovery_speed"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/safety/marign"] = {0.05};  // typo
  EXPECT_NE(message(k).find("swarmnav/safety/marign"), std::string::npos);
  k = MinimalKeys();
  k.numeric["swarmnav/perception/line_tolerance"] = {-0.1};
  EXPECT_NE(message(k).find("line_tolerance"), std::string::npos);
}

TEST(PluginConfig, ReadsApproachAndEscapeKeys) {
  CustomKeys k = MinimalKeys();
  k.numeric["swarmnav/approach/radius"] = {0.8};
  k.numeric["swarmnav/approach/drive_radius"] = {0.5};
  k.numeric["swarmnav/escape/stuck_time"] = {0.0};
  const PluginConfig c = PluginConfigFromKeys(k);
  EXPECT_EQ(c.approach.radius, 0.8);
  EXPECT_EQ(c.approach.drive_radius, 0.5);
  EXPECT_EQ(c.approach.speed, 0.2);  // default
  EXPECT_EQ(c.escape.stuck_time, 0.0);
  EXPECT_EQ(c.escape.distance, 1.5);  // default
  EXPECT_EQ(c.escape.min_free, 0.6);  // default
  k.numeric["swarmnav/escape/clearance"] = {0.2};
  k.numeric["swarmnav/escape/min_free"] = {0.0};
  const PluginConfig d = PluginConfigFromKeys(k);
  EXPECT_EQ(d.escape.clearance, 0.2);
  EXPECT_EQ(d.escape.min_free, 0.0);
  k.numeric["swarmnav/escape/min_free"] = {2.0};  // beyond escape/distance 1.5
  try {
    PluginConfigFromKeys(k);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("swarmnav/escape/min_free must be in [0, distance]"), std::string::npos)
        << e.what();
  }
}

TEST(PluginConfig, ReadsSafetyKeys) {
  CustomKeys k = MinimalKeys();
  k.numeric["swarmnav/safety/margin"] = {0.05};
  k.numeric["swarmnav/safety/range"] = {0.0};
  k.numeric["swarmnav/perception/line_tolerance"] = {0.03};
  k.numeric["swarmnav/safety/mover_factor"] = {1.5};
  k.numeric["swarmnav/control/reverse_max_distance"] = {0.8};
  k.numeric["swarmnav/safety/wheel_half_width"] = {0.0};
  k.numeric["swarmnav/safety/bridge_gap"] = {0.1};
  k.numeric["swarmnav/safety/previous_scan"] = {0.0};
  k.numeric["swarmnav/keep_right/angle"] = {0.2};
  const PluginConfig c = PluginConfigFromKeys(k);
  EXPECT_EQ(c.safety.wheel_half_width, 0.0);
  EXPECT_EQ(c.safety.bridge_gap, 0.1);
  EXPECT_EQ(c.safety.bridge_spacing, 0.01);  // default
  EXPECT_EQ(c.safety.previous_scan, 0.0);
  EXPECT_EQ(c.keep_right.angle, 0.2);
  EXPECT_EQ(c.keep_right.distance, 1.5);  // default
  EXPECT_EQ(c.safety.mover_factor, 1.5);
  EXPECT_EQ(c.car.reverse_max_distance, 0.8);
  EXPECT_EQ(c.safety.margin, 0.05);
  EXPECT_EQ(c.safety.range, 0.0);
  EXPECT_EQ(c.safety.recovery_time, 1.0);  // default
  EXPECT_EQ(c.perception.line_tolerance, 0.03);
}

TEST(PluginConfig, RefusesBadSafetyAndKeepRightKeysNamingThem) {
  auto message = [](const CustomKeys& k) {
    try {
      PluginConfigFromKeys(k);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CustomKeys k = MinimalKeys();
  k.numeric["swarmnav/safety/previous_scan"] = {0.5};
  EXPECT_NE(message(k).find("swarmnav/safety/previous_scan"), std::string::npos) << message(k);
  k = MinimalKeys();
  k.numeric["swarmnav/keep_right/angle"] = {-0.1};
  EXPECT_NE(message(k).find("swarmnav/keep_right/angle"), std::string::npos) << message(k);
  k = MinimalKeys();
  k.numeric["swarmnav/keep_right/side"] = {1.0};
  EXPECT_NE(message(k).find("key \"swarmnav/keep_right/side\": unknown key"), std::string::npos) << message(k);
}

TEST(PluginConfig, OptionsOverrideKeys) {
  CustomKeys k = MinimalKeys();
  ApplyOptions("planner=rvo; seed=7;perception/gate=0.5;localization/latency=0.1;control_rate=20", k);
  const PluginConfig c = PluginConfigFromKeys(k);
  EXPECT_EQ(c.planner, "rvo");
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.perception.gate, 0.5);
  EXPECT_EQ(c.localization.latency, 0.1);
  EXPECT_EQ(c.control_rate, 20.0);
  EXPECT_NEAR(c.planner_config.world.dt, 0.05, 1e-12);
  ApplyOptions("perception/classification=by_radius;perception/robot_radius=0.1,0.3", k);
  const PluginConfig d = PluginConfigFromKeys(k);
  EXPECT_EQ(d.perception.classification, NeighborClassification::kByRadius);
  EXPECT_EQ(d.perception.robot_radius_max, 0.3);
  EXPECT_FALSE(d.self_velocity_command);  // default for rvo: the localiser's measured velocity
  ApplyOptions("sensing/self_velocity=command;perception/move_distance=0.3", k);
  EXPECT_TRUE(PluginConfigFromKeys(k).self_velocity_command);
  EXPECT_EQ(PluginConfigFromKeys(k).perception.move_distance, 0.3);
  EXPECT_THROW(ApplyOptions("planner", k), InputError);
  ApplyOptions("orca/time_horizon=3", k);
  EXPECT_EQ(PluginConfigFromKeys(k).orca_time_horizon, 3.0);
  EXPECT_EQ(PluginConfigFromKeys(k).orca_time_horizon_obstacle, 0.0);  // 0: OrcaParams' default
  ApplyOptions("orca/tau=3", k);
  EXPECT_THROW(PluginConfigFromKeys(k), InputError);
}

}  // namespace
}  // namespace swarmnav
