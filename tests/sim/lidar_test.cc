// LiDAR ring golden checks at t = 0 against hand-computed distances to known boxes, a car shell and a
// pedestrian capsule; -1 for misses and for hits beyond r_max = 4 m; the own car never hits itself.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sim/car_mjcf.h"
#include "sim/car_names.h"
#include "sim/car_spec.h"
#include "sim/lidar.h"
#include "sim/lidar_caster.h"
#include "sim/mj_model.h"

namespace swarmnav {
namespace {

const std::string kUrdf = std::string(SWARMNAV_SOURCE_DIR) + "/models/cars/ackermann_car.urdf";

// car0 at the origin with heading yaw0, car1 at (0, 1.5) heading +x; a wall box centred at (2, 0) with
// half extents 0.1 x 0.5 (near face x = 1.9), a far box centred at (0, -5) with half extent 0.1 in y
// (near face y = -4.9), and a 0.15 m capsule standing at (-1, -1).
std::string TestScene(double yaw0, double noise) {
  CarSpec car = CarSpecFromUrdf(kUrdf);
  car.lidar_noise = noise;
  std::ostringstream os;
  os << "<mujoco><compiler angle=\"radian\"/><option timestep=\"0.002\"/>\n";
  WriteSize(os, 2, 0);
  os << "<default>\n";
  WriteCarDefaults(os, car);
  os << "</default><custom>\n";
  WriteCarCustom(os, car);
  os << "</custom><worldbody>\n"
     << "<geom name=\"floor\" type=\"plane\" size=\"6 6 0.1\"/>\n"
     << "<geom name=\"wall\" type=\"box\" pos=\"2 0 0.25\" size=\"0.1 0.5 0.25\"/>\n"
     << "<geom name=\"far\" type=\"box\" pos=\"0 -5 0.25\" size=\"1 0.1 0.25\"/>\n"
     << "<body name=\"person\" pos=\"-1 -1 0\"><geom type=\"capsule\" fromto=\"0 0 0.15 0 0 1.55\" size=\"0.15\"/></body>\n";
  WriteCarBody(os, car, "car0", 0, 0, yaw0);
  WriteCarBody(os, car, "car1", 0, 1.5, 0);
  os << "</worldbody><contact>\n";
  WriteCarExcludes(os, "car0");
  WriteCarExcludes(os, "car1");
  os << "</contact><actuator>\n";
  WriteCarActuators(os, car, "car0");
  WriteCarActuators(os, car, "car1");
  os << "</actuator><sensor>\n";
  WriteCarSensors(os, car, "car0");
  WriteCarSensors(os, car, "car1");
  os << "</sensor></mujoco>\n";
  return os.str();
}

// The ring's rays cast as the plugin casts them (mj_ray's values: distance, or -1 on a miss).
std::vector<mjtNum> Cast(const mjModel* m, const mjData* d, const LidarRing& ring) {
  LidarCaster caster(m, {ring.config().site_id});
  caster.Cast(m, d);
  return caster.ranges(0);
}

constexpr double kDeg = M_PI / 180.0;

TEST(Lidar, RangesAtTimeZeroMatchGeometry) {
  MjModelPtr m = LoadModelFromString(TestScene(0.0, 0.0), "lidar_scene");
  MjDataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  LidarRing ring = LidarRing::Create(LidarRing::Config::FromModel(m.get(), "car0", "lidar_scene"));
  ASSERT_EQ(ring.rays(), 72);  // 5 deg apart
  std::vector<double> r;
  ring.Compute(Cast(m.get(), d.get(), ring), r);
  const double tol = 1e-6;
  EXPECT_NEAR(r[0], 1.9, tol);                        // wall face x = 2 - 0.1
  EXPECT_NEAR(r[1], 1.9 / std::cos(5 * kDeg), tol);    // = 1.907252; hits at y = 1.9 tan 5 deg = 0.166 < 0.5
  EXPECT_NEAR(r[18], 1.4, tol);                       // car1 shell face y = 1.5 - 0.1
  EXPECT_NEAR(r[17], 1.4 / std::sin(85 * kDeg), tol);  // = 1.405333 at x = 0.122 < 0.15 (shell half length)
  EXPECT_NEAR(r[45], std::sqrt(2.0) - 0.15, tol);     // capsule axis at (-1,-1): sqrt(2) - radius = 1.264214
  EXPECT_EQ(r[36], -1.0);                             // -x: nothing (own shell and own wheels excluded/below)
  EXPECT_NEAR(Cast(m.get(), d.get(), ring)[54], 4.9, tol);  // far box face y = -4.9 ...
  EXPECT_EQ(r[54], -1.0);                                          // ... beyond r_max = 4 m
  EXPECT_EQ(Cast(m.get(), d.get(), ring)[36], -1.0);       // MuJoCo's miss value
  // No ray sees its own car: every hit is at least 1.2 m away in this scene.
  for (int k = 0; k < 72; ++k)
    if (r[k] >= 0.0) {
      EXPECT_GT(r[k], 1.2) << "ray " << k;
    }
  // car1 looking down (-y, ray 54) sees car0's shell face y = 0.1 at 1.5 - 0.1 = 1.4.
  LidarRing ring1 = LidarRing::Create(LidarRing::Config::FromModel(m.get(), "car1", "lidar_scene"));
  ring1.Compute(Cast(m.get(), d.get(), ring1), r);
  EXPECT_NEAR(r[54], 1.4, tol);
}

TEST(Lidar, RaysTurnWithTheCar) {
  // car0 turned to face +y: ray 0 now sees car1 (1.4), ray 54 (-90 deg relative) sees the wall (1.9),
  // ray 18 (+90 deg relative, world -x) sees nothing.
  MjModelPtr m = LoadModelFromString(TestScene(M_PI / 2, 0.0), "lidar_scene");
  MjDataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  LidarRing ring = LidarRing::Create(LidarRing::Config::FromModel(m.get(), "car0", "lidar_scene"));
  std::vector<double> r;
  ring.Compute(Cast(m.get(), d.get(), ring), r);
  EXPECT_NEAR(r[0], 1.4, 1e-6);
  EXPECT_NEAR(r[54], 1.9, 1e-6);
  EXPECT_EQ(r[18], -1.0);
}

TEST(Lidar, NoiseIsSeededAndLeavesMissesAlone) {
  MjModelPtr m = LoadModelFromString(TestScene(0.0, 0.05), "lidar_scene");
  MjDataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  auto config = LidarRing::Config::FromModel(m.get(), "car0", "lidar_scene");
  EXPECT_DOUBLE_EQ(config.noise, 0.05);  // from swarmnav/lidar/noise
  LidarRing a = LidarRing::Create(config), b = LidarRing::Create(config);
  a.Reset(3);
  b.Reset(3);
  std::vector<double> ra, rb;
  const std::vector<mjtNum> cast = Cast(m.get(), d.get(), a);
  const int n = 4000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    a.Compute(cast, ra);
    b.Compute(cast, rb);
    ASSERT_EQ(ra, rb);              // same seed, same readings
    ASSERT_EQ(ra[36], -1.0);        // a miss stays a miss
    sum += ra[0];
    sum_sq += ra[0] * ra[0];
  }
  const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
  // Mean within 4 standard errors (4 x 0.05 / sqrt(4000) = 0.0032) of 1.9; std within 10% of 0.05.
  EXPECT_NEAR(mean, 1.9, 0.0032);
  EXPECT_NEAR(sd, 0.05, 0.005);
}

}  // namespace
}  // namespace swarmnav
