// The per-car stack without MuJoCo: OnboardPipeline and SwarmBrain on synthetic scans.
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
TEST(OnboardPipeline, BuildsTheLocalViewFromTheScan) {
  const PluginConfig c = TwoCarConfig();
  OnboardPipeline a(c.Onboard(0), 0);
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
TEST(OnboardPipeline, SelfVelocityIsMeasuredOrTheLastCommand) {
  for (bool command : {false, true}) {
    PluginConfig c = TwoCarConfig();
    c.self_velocity_command = command;
    OnboardPipeline a(c.Onboard(0), 0);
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
TEST(OnboardPipeline, LatchesAtGoal) {
  OnboardPipeline a(TwoCarConfig().Onboard(0), 0);
  a.Reset(1);
  LocalView view;
  a.Perceive(At(0.0, {1.85, 0.0}, 0.0, {}), view);
  EXPECT_TRUE(a.at_goal());
  EXPECT_EQ(view.pref_velocity, Vec2{});
  a.Perceive(At(0.1, {1.5, 0.0}, 0.0, {}), view);
  EXPECT_TRUE(a.at_goal());
  EXPECT_EQ(view.pref_velocity, Vec2{});
}

// Each hand-written stage has an explicit off switch that passes its input through. A disc of r = 0.1
// at (0.265, 0) has its front 0.165 m ahead of the chassis centre, inside the car's rectangle grown by
// its margin (half-length 0.15 + 0.02): a point inside the margin may not come closer, so the safety
// filter refuses to drive on, while with the filter off the controller's first step from rest
// (a_max·dt = 0.05 m/s) is applied. A goal 0.5 m straight behind the car (bearing pi > behind_angle 2.2,
// within approach/radius 1) makes GoalApproach substitute its reversing manoeuvre for the planner's
// command; with the stage off the command (-0.6, 0) goes to the controller as it is.
TEST(OnboardPipeline, StagesSwitchOffToPassThrough) {
  for (bool on : {true, false}) {
    PluginConfig c = TwoCarConfig();
    c.stages.safety_filter = on;
    OnboardPipeline a(c.Onboard(0), 0);
    EXPECT_EQ(a.stages().safety_filter, on);
    a.Reset(1);
    LocalView view;
    a.Perceive(At(0.0, {0, 0}, 0.0, {{{0.265, 0.0}, 0.1}}), view);
    const AckermannCommand cmd = a.Act({0.6, 0.0}, 0.1);
    if (on) {
      EXPECT_NE(a.safety().action(), SafetyAction::kPass);
      EXPECT_LE(cmd.speed, 0.0);
    } else {
      EXPECT_EQ(a.safety().action(), SafetyAction::kPass);
      EXPECT_NEAR(cmd.speed, 0.05, 1e-12);
    }
  }
  for (bool on : {true, false}) {
    PluginConfig c = TwoCarConfig();
    c.agents[0].goal = {-0.5, 0.0};
    c.stages.goal_approach = on;
    OnboardPipeline a(c.Onboard(0), 0);
    a.Reset(1);
    LocalView view;
    a.Perceive(At(0.0, {0, 0}, 0.0, {}), view);
    a.Act({-0.6, 0.0}, 0.1);
    if (on)
      EXPECT_NE(a.last_command(), (Vec2{-0.6, 0.0}));
    else
      EXPECT_EQ(a.last_command(), (Vec2{-0.6, 0.0}));
  }
}

// The switches are scene keys: safety/enabled=0 etc. through the table (integers in [0, 1]).
TEST(OnboardPipeline, StageSwitchesAreSceneKeys) {
  CustomKeys k;
  k.source = "test";
  k.text["swarmnav/agents"] = "car0";
  k.numeric["swarmnav/goal/car0"] = {2.0, 0.0};
  k.numeric["swarmnav/car/wheelbase"] = {0.2};
  k.numeric["swarmnav/car/track"] = {0.17};
  k.numeric["swarmnav/car/wheel_radius"] = {0.04};
  k.numeric["swarmnav/car/steer_limit"] = {0.5};
  const PluginConfig on = PluginConfigFromKeys(k);
  EXPECT_TRUE(on.stages.safety_filter && on.stages.goal_approach && on.stages.keep_right && on.stages.stuck_escape);
  ApplyOptions("safety/enabled=0;approach/enabled=0;keep_right/enabled=0;escape/enabled=0", k);
  const PluginConfig off = PluginConfigFromKeys(k);
  EXPECT_FALSE(off.stages.safety_filter || off.stages.goal_approach || off.stages.keep_right || off.stages.stuck_escape);
  EXPECT_FALSE(off.Onboard(0).stages.safety_filter);
  ApplyOptions("safety/enabled=2", k);
  EXPECT_THROW(PluginConfigFromKeys(k), InputError);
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
