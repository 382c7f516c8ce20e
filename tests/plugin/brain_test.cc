// The per-car stack without MuJoCo: CarAgent and SwarmBrain on synthetic scans.
#include <gtest/gtest.h>

#include "../perception/synthetic_scan.h"
#include "plugin/planner_factory.h"
#include "plugin/swarm_brain.h"

namespace swarmnav {
namespace {

PluginConfig TwoCarConfig() {
  CustomKeys k;
  k.source = "test";
  k.text["swarmnav/agents"] = "car0 car1";
  k.numeric["swarmnav/goal/car0"] = {2.0, 0.0};
  k.numeric["swarmnav/goal/car1"] = {-2.0, 0.0};
  k.numeric["swarmnav/car/wheelbase"] = {0.2};
  k.numeric["swarmnav/car/track"] = {0.17};
  k.numeric["swarmnav/car/wheel_radius"] = {0.04};
  k.numeric["swarmnav/car/steer_limit"] = {0.5};
  k.numeric["swarmnav/sensing/pref_perturbation"] = {0.0};
  return PluginConfigFromKeys(k);
}

CarMeasurement At(double t, Vec2 p, double heading, const std::vector<testing::SceneDisc>& discs) {
  CarMeasurement m;
  m.time = t;
  m.pose = {p, heading};
  m.scan = testing::Scan(72, m.pose, discs);
  return m;
}

// Car at the origin facing +x, goal (2, 0): v_pref = 0.6·(1, 0) (the car's v_max); a disc of r = 0.15
// at (1, 0) (4 rays: 2·asin(0.15/1) = 17.3° over Δφ = 5°) is its one neighbour, static on first sight.
TEST(CarAgent, BuildsTheLocalViewFromTheScan) {
  const PluginConfig c = TwoCarConfig();
  CarAgent a(c, 0);
  a.Reset(1);
  LocalView view;
  a.Perceive(At(0.0, {0, 0}, 0.0, {{{1.0, 0.0}, 0.15}}), view);
  EXPECT_EQ(view.self.position, (Vec2{0, 0}));
  EXPECT_NEAR(view.pref_velocity.x, 0.6, 1e-12);
  EXPECT_NEAR(view.pref_velocity.y, 0.0, 1e-12);
  EXPECT_EQ(view.radius, 0.3);  // Table I R_c
  ASSERT_EQ(view.neighbors.size(), 1u);
  EXPECT_NEAR(view.neighbors[0].position.x, 1.0, 0.05);
  EXPECT_NEAR(view.neighbors[0].position.y, 0.0, 0.05);
  EXPECT_EQ(view.neighbors[0].kind, Neighbor::Kind::kStaticObstacle);
  // From rest the controller gives a_max·dt = 0.05 m/s on the first step.
  EXPECT_NEAR(a.Act({0.6, 0.0}, 0.1).speed, 0.05, 1e-12);
}

// sensing/self_velocity: "measured" reports the localiser's velocity (here the measurement's 0.1 m/s),
// "command" the previous command clamped to the car's v_max: (0.9, 0) → (0.6, 0).
TEST(CarAgent, SelfVelocityIsMeasuredOrTheLastCommand) {
  for (bool command : {false, true}) {
    PluginConfig c = TwoCarConfig();
    c.self_velocity_command = command;
    CarAgent a(c, 0);
    a.Reset(1);
    LocalView view;
    CarMeasurement m = At(0.0, {0, 0}, 0.0, {});
    m.velocity = {0.1, 0.0};
    a.Perceive(m, view);
    EXPECT_EQ(view.self.velocity, command ? Vec2{} : (Vec2{0.1, 0.0}));
    a.Act({0.9, 0.0}, 0.1);
    m.time = 0.1;
    a.Perceive(m, view);
    EXPECT_NEAR(view.self.velocity.x, command ? 0.6 : 0.1, 1e-12) << command;
    EXPECT_NEAR(view.self.velocity.y, 0.0, 1e-12);
  }
}

// Within goal_radius = 0.2 of the goal the agent latches "at goal" (v_pref = 0) and keeps it when it
// is pushed out again (as the 2-D world's robots do).
TEST(CarAgent, LatchesAtGoal) {
  CarAgent a(TwoCarConfig(), 0);
  a.Reset(1);
  LocalView view;
  a.Perceive(At(0.0, {1.85, 0.0}, 0.0, {}), view);
  EXPECT_TRUE(a.at_goal());
  EXPECT_EQ(view.pref_velocity, Vec2{});
  a.Perceive(At(0.1, {1.5, 0.0}, 0.0, {}), view);
  EXPECT_TRUE(a.at_goal());
  EXPECT_EQ(view.pref_velocity, Vec2{});
}

// The brain plans all cars in one batch with the injected planner (ORCA here): two cars whose scans
// are empty (nothing within r_max) get their preferred velocities ±0.6 (free space) and start at
// a_max·dt = 0.05 m/s each.
TEST(SwarmBrain, PlansEveryCarWithTheInjectedPlanner) {
  const PluginConfig c = TwoCarConfig();
  SwarmBrain brain(c, MakeDefaultPlanner(c));
  brain.Reset(1);
  EXPECT_EQ(brain.planner().name(), "orca");
  std::vector<CarMeasurement> m{At(0.0, {-2.0, 0.0}, 0.0, {}), At(0.0, {2.0, 0.0}, M_PI, {})};
  std::vector<AckermannCommand> out;
  brain.Step(m, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(brain.velocity_command(0).x, 0.6, 1e-9);
  EXPECT_NEAR(brain.velocity_command(1).x, -0.6, 1e-9);
  EXPECT_NEAR(out[0].speed, 0.05, 1e-12);
  EXPECT_NEAR(out[1].speed, 0.05, 1e-12);
  EXPECT_THROW(SwarmBrain(c, nullptr), InputError);
}

// A car within goal_radius of its goal parks: its command is zero whatever the planner says, and the
// controller brakes from the measured state; the other car still drives.
TEST(SwarmBrain, ParksACarAtItsGoal) {
  const PluginConfig c = TwoCarConfig();
  SwarmBrain brain(c, MakeDefaultPlanner(c));
  brain.Reset(1);
  std::vector<CarMeasurement> m{At(0.0, {1.9, 0.05}, 0.0, {}), At(0.0, {2.0, 3.0}, M_PI, {})};
  std::vector<AckermannCommand> out;
  brain.Step(m, out);
  EXPECT_TRUE(brain.agent(0).at_goal());
  EXPECT_EQ(brain.velocity_command(0), Vec2{});
  EXPECT_EQ(out[0].speed, 0.0);
  EXPECT_GT(Norm(brain.velocity_command(1)), 0.5);
}

}  // namespace
}  // namespace swarmnav
