// The pedestrian model and PedestrianDriver: 0.3 m/s along a waypoint path, turning at the waypoints;
// the random walk keeps its speed, stays in the arena and is deterministic in the seed.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/car_spec.h"
#include "sim/mj_model.h"
#include "sim/pedestrian_driver.h"
#include "sim/scene.h"

namespace swarmnav {
namespace {

const std::string kRoot = SWARMNAV_SOURCE_DIR;

TEST(Pedestrian, KeepsPointThreeMetresPerSecondAlongItsPath) {
  const std::string path = kRoot + "/models/obstacles/pedestrian.xml";
  MjModelPtr m = LoadModel(path);
  MjDataPtr d = MakeData(m.get());
  std::vector<PedestrianDriver> peds = PedestrianDriversFromModel(m.get(), path);
  ASSERT_EQ(peds.size(), 1u);
  PedestrianDriver& p = peds[0];
  EXPECT_DOUBLE_EQ(p.config().speed, 0.3);
  // Waypoints (0,0) -> (1,0): 1 m takes 1 / 0.3 = 3.33 s, then it walks back.
  p.Reset(0);
  double max_dev = 0.0, min_speed = 1e9, max_speed = 0.0;
  while (d->time < 3.0) {
    p.Compute(m.get(), d.get());
    mj_step(m.get(), d.get());
    if (d->time > 0.5) {  // after the 0.1 s velocity servo has settled
      const double speed = std::hypot(d->qvel[0], d->qvel[1]);
      min_speed = std::min(min_speed, speed);
      max_speed = std::max(max_speed, speed);
    }
    max_dev = std::max(max_dev, std::abs(p.Position(d.get()).y));
  }
  EXPECT_NEAR(min_speed, 0.3, 0.003);  // within 1%
  EXPECT_NEAR(max_speed, 0.3, 0.003);
  EXPECT_LT(max_dev, 1e-6);            // stays on the segment y = 0
  // At t = 3 s it has walked about 0.3 * 3 = 0.9 m (less the servo's ~0.1 s lag: ~0.03 m).
  EXPECT_NEAR(p.Position(d.get()).x, 0.87, 0.02);
  while (d->time < 5.0) {
    p.Compute(m.get(), d.get());
    mj_step(m.get(), d.get());
  }
  // Reached (1, 0) at ~3.43 s and walks back: at 5 s it is near 1 - 0.3 * 1.57 = 0.53 m, heading -x.
  EXPECT_EQ(p.target_index(), 0u);
  EXPECT_LT(d->qvel[0], -0.29);
  EXPECT_NEAR(p.Position(d.get()).x, 0.53, 0.05);
}

TEST(Pedestrian, RandomWalkKeepsSpeedStaysInsideAndRepeatsPerSeed) {
  const CarSpec car = CarSpecFromUrdf(kRoot + "/models/cars/ackermann_car.urdf");
  SceneSpec s;
  s.layout = "circle";
  s.cars = 1;
  s.pedestrians = 3;
  s.map_size = 5.0;
  s.walk = "random";
  MjModelPtr m = LoadModelFromString(SceneXml(s, car), "random_walk");
  auto run = [&](uint64_t seed) {
    MjDataPtr d = MakeData(m.get());
    std::vector<PedestrianDriver> peds = PedestrianDriversFromModel(m.get(), "random_walk");
    for (size_t i = 0; i < peds.size(); ++i) {
      peds[i].Reset(seed + i);
      // This run's speed: 0.3 m/s × (1 + N(0, 0.15)) within [0.15, 0.45] m/s.
      EXPECT_GE(peds[i].speed(), 0.15);
      EXPECT_LE(peds[i].speed(), 0.45);
    }
    while (d->time < 30.0) {
      for (PedestrianDriver& p : peds) {
        const Vec2 v = p.Compute(m.get(), d.get());
        EXPECT_NEAR(Norm(v), p.speed(), 1e-12);  // the commanded speed is always the run's speed
        const Vec2 pos = p.Position(d.get());
        // Reflection at |x|, |y| = 2.5 - 0.15 keeps the body inside the arena (one step of overshoot).
        EXPECT_LT(std::abs(pos.x), 2.5);
        EXPECT_LT(std::abs(pos.y), 2.5);
      }
      mj_step(m.get(), d.get());
    }
    return std::vector<double>(d->qpos, d->qpos + m->nq);
  };
  const auto a = run(11), b = run(11), c = run(12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// speed_spread: each Reset draws speed × (1 + N(0, spread)) clipped to [0.5, 1.5] × speed; spread 0 is
// the speed itself. Over 2000 seeds at spread 0.15 around 0.3 m/s: mean 0.3, std 0.045 (the clip at
// 3.3 σ changes neither visibly).
TEST(Pedestrian, SpeedSpreadDrawsEachRunsSpeedFromTheSeed) {
  const CarSpec car = CarSpecFromUrdf(kRoot + "/models/cars/ackermann_car.urdf");
  SceneSpec s;
  s.cars = 1;
  s.pedestrians = 1;
  s.walk = "waypoints";
  s.pedestrian_speed_spread = 0.0;
  MjModelPtr flat = LoadModelFromString(SceneXml(s, car), "flat");
  PedestrianDriver p0 = PedestrianDriversFromModel(flat.get(), "flat")[0];
  for (uint64_t seed : {1, 2, 3}) {
    p0.Reset(seed);
    EXPECT_EQ(p0.speed(), 0.3);
  }
  s.pedestrian_speed_spread = 0.15;
  MjModelPtr m = LoadModelFromString(SceneXml(s, car), "spread");
  PedestrianDriver p = PedestrianDriversFromModel(m.get(), "spread")[0];
  double sum = 0.0, sum2 = 0.0;
  const int n = 2000;
  for (int seed = 0; seed < n; ++seed) {
    p.Reset(seed);
    EXPECT_GE(p.speed(), 0.15);
    EXPECT_LE(p.speed(), 0.45);
    sum += p.speed();
    sum2 += p.speed() * p.speed();
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.3, 0.004);  // standard error 0.045 / sqrt(2000) = 0.001
  EXPECT_NEAR(sd, 0.045, 0.004);
  p.Reset(7);
  const double first = p.speed();
  p.Reset(7);
  EXPECT_EQ(p.speed(), first);
}

}  // namespace
}  // namespace swarmnav
