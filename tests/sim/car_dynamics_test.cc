// The car model on flat ground, driven through its actuators with hand-computed Ackermann commands:
// speed and heading hold on a straight line, the turn radius matches the commanded one within 10%, the
// acceleration of a 0.5 m/s^2 ramp stays within the limit, the steering limit holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>

#include "sim/car_names.h"
#include "sim/custom_section.h"
#include "sim/mj_model.h"
#include "sim/step_check.h"

namespace swarmnav {
namespace {

const std::string kCar = std::string(SWARMNAV_SOURCE_DIR) + "/models/cars/ackermann_car.xml";

struct Car {
  MjModelPtr m = LoadModel(kCar);
  MjDataPtr d = MakeData(m.get());
  CarNames n{"car0"};
  CustomKeys keys = ReadCustomKeys(m.get(), kCar);
  double L = KeyReader(keys).RequireNumber("car/wheelbase");         // 0.2 m
  double w = KeyReader(keys).RequireNumber("car/track");             // 0.17 m
  double r = KeyReader(keys).RequireNumber("car/wheel_radius");      // 0.04 m
  double x_rear = KeyReader(keys).RequireNumber("car/rear_axle_x");  // -0.1 m
  StepMonitor monitor;

  int Act(const std::string& name) const {
    const int id = mj_name2id(m.get(), mjOBJ_ACTUATOR, name.c_str());
    EXPECT_GE(id, 0) << name;
    return id;
  }
  const double* Sensor(const std::string& name) const {
    const int id = mj_name2id(m.get(), mjOBJ_SENSOR, name.c_str());
    EXPECT_GE(id, 0) << name;
    return d->sensordata + m->sensor_adr[id];
  }
  double Yaw() const {
    const double* q = Sensor(n.Quat());  // w x y z
    return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
  }
  // Steering angles and rear wheel speeds for rear-axle speed v on a circle of radius R about a centre
  // on the rear axle line (R > 0 left, R < 0 right, R = 0 straight):
  //   delta_left = atan(L / (R - w/2)), delta_right = atan(L / (R + w/2)),
  //   omega_rl = v (R - w/2) / (R r),   omega_rr = v (R + w/2) / (R r).
  void Command(double v, double R) {
    double dl = 0, dr = 0, wl = v / r, wr = v / r;
    if (R != 0.0) {
      dl = std::atan(L / (R - w / 2));
      dr = std::atan(L / (R + w / 2));
      wl = v * (R - w / 2) / (R * r);
      wr = v * (R + w / 2) / (R * r);
    }
    d->ctrl[Act(n.ActSteerFL())] = dl;
    d->ctrl[Act(n.ActSteerFR())] = dr;
    d->ctrl[Act(n.ActDriveRL())] = wl;
    d->ctrl[Act(n.ActDriveRR())] = wr;
  }
  // Steps until time t_end, calling `control(t)` before each step; fails on any MuJoCo warning.
  void Run(double t_end, const std::function<void(double)>& control) {
    monitor.Reset(d.get());
    while (d->time < t_end - 1e-9) {
      control(d->time);
      mj_step(m.get(), d.get());
      const std::string problem = monitor.Check(m.get(), d.get());
      ASSERT_EQ(problem, "") << "t = " << d->time;
    }
  }
};

// v(t) = min(v_target, a t): the 0.5 m/s^2 ramp the controller would apply.
double Ramp(double t, double v_target, double a = 0.5) { return std::min(v_target, a * t); }

TEST(CarDynamics, ReachesHalfAMetrePerSecondAndHoldsHeading) {
  Car car;
  double max_accel = 0.0, v_prev = 0.0, t_prev = 0.0;
  car.Run(4.0, [&](double t) {
    car.Command(Ramp(t, 0.5), 0.0);
    // Acceleration over 0.1 s windows (velocimeter x, forward).
    if (t - t_prev >= 0.1 - 1e-9) {
      const double v = car.Sensor(car.n.Vel())[0];
      max_accel = std::max(max_accel, (v - v_prev) / (t - t_prev));
      v_prev = v;
      t_prev = t;
    }
  });
  mj_forward(car.m.get(), car.d.get());
  const double* vel = car.Sensor(car.n.Vel());
  const double* pos = car.Sensor(car.n.Pos());
  std::cout << "straight: forward speed " << vel[0] << " m/s, lateral " << vel[1] << " m/s, yaw " << car.Yaw()
            << " rad, x " << pos[0] << " m, y " << pos[1] << " m, max 0.1 s acceleration " << max_accel << " m/s^2\n";
  EXPECT_NEAR(vel[0], 0.5, 0.01);            // within 2% of the commanded 0.5 m/s
  EXPECT_NEAR(vel[1], 0.0, 0.005);           // no sideways drift
  EXPECT_NEAR(car.Yaw(), 0.0, 0.01);         // heading held [rad]
  EXPECT_NEAR(pos[1], 0.0, 0.01);
  // Distance of the ramp: 0.5 * 0.5 * 1^2 = 0.25 m in the first second, then 0.5 m/s for 3 s: 1.75 m.
  EXPECT_NEAR(pos[0], 1.75, 0.05);
  // The 0.5 m/s^2 ramp is followed without overshooting the limit by more than 10%.
  EXPECT_LE(max_accel, 0.55);
  EXPECT_GT(max_accel, 0.4);
}

void ExpectTurnRadius(double R) {
  Car car;
  const double v = 0.3;
  double speed_sum = 0.0, yaw_rate_sum = 0.0;
  int samples = 0;
  car.Run(8.0, [&](double t) {
    car.Command(Ramp(t, v), R);
    if (t >= 4.0) {  // steady state
      const double* vel = car.Sensor(car.n.Vel());
      speed_sum += std::hypot(vel[0], vel[1]);
      yaw_rate_sum += car.Sensor(car.n.Gyro())[2];
      ++samples;
    }
  });
  ASSERT_GT(samples, 0);
  const double speed = speed_sum / samples, yaw_rate = yaw_rate_sum / samples;
  // The chassis origin sits |x_rear| = 0.1 m ahead of the rear axle, so it circles at
  // sqrt(R^2 + x_rear^2): 1.005 m for R = 1, 0.608 m for R = 0.6.
  const double expected = std::hypot(R, car.x_rear);
  const double measured = speed / std::abs(yaw_rate);
  std::cout << "turn R = " << R << " m: chassis origin radius " << measured << " m (expected " << expected
            << "), yaw rate " << yaw_rate << " rad/s (expected " << v / R << ")\n";
  EXPECT_NEAR(measured, expected, 0.1 * expected) << "R = " << R;
  EXPECT_GT(yaw_rate * R, 0.0) << "turns the commanded way";
  // Yaw rate v_rear / R: 0.3 rad/s for R = 1 (within 10%).
  EXPECT_NEAR(std::abs(yaw_rate), v / std::abs(R), 0.1 * v / std::abs(R));
}

TEST(CarDynamics, LeftTurnRadiusOneMetre) { ExpectTurnRadius(1.0); }
TEST(CarDynamics, RightTurnRadiusSixtyCentimetres) { ExpectTurnRadius(-0.6); }

// The simulation settings (sim/car_mjcf.h: 4 ms step, sparse Jacobian, sphere tyres) were chosen for
// speed (issue #17); the car must still drive as it did with the earlier 2 ms step and cylinder tyres.
// Reference numbers, measured on that model with this test's commands (git 46a45ad, models/cars/
// ackermann_car.xml): speed after the 0.5 m/s ramp 0.49701 m/s; chassis-origin circle diameter / 2 for
// R = 1 m 1.04597 m and for R = -0.6 m 0.63082 m (the cylinders' two scrubbing contacts per tyre made it
// 4% wider than the kinematic 1.005 / 0.608 m); stopping distance from 0.6 m/s with a 0.5 m/s^2 ramp
// down 0.37791 m. Tolerances: speed 1%, radius 5%, stopping distance 2%.
TEST(CarDynamics, StaysWithinToleranceOfThe2msCylinderModel) {
  {
    Car car;
    car.Run(4.0, [&](double t) { car.Command(Ramp(t, 0.5), 0.0); });
    const double* vel = car.Sensor(car.n.Vel());
    EXPECT_NEAR(std::hypot(vel[0], vel[1]), 0.49701, 0.01 * 0.49701);
  }
  for (const auto& [R, reference] : {std::pair{1.0, 1.04597}, std::pair{-0.6, 0.63082}}) {
    Car car;
    double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
    const int body = mj_name2id(car.m.get(), mjOBJ_BODY, car.n.Chassis().c_str());
    car.Run(30.0, [&](double t) {
      car.Command(Ramp(t, 0.3), R);
      if (t <= 6.0) return;
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], car.d->xpos[3 * body + k]);
        hi[k] = std::max(hi[k], car.d->xpos[3 * body + k]);
      }
    });
    const double radius = 0.25 * ((hi[0] - lo[0]) + (hi[1] - lo[1]));
    EXPECT_NEAR(radius, reference, 0.05 * reference) << "R = " << R;
    EXPECT_NEAR(radius, std::hypot(R, car.x_rear), 0.01 * std::abs(R)) << "R = " << R << ": kinematic radius";
  }
  {
    Car car;
    const int body = mj_name2id(car.m.get(), mjOBJ_BODY, car.n.Chassis().c_str());
    double x0 = 0.0, stopped_at = -1.0;
    car.Run(8.0, [&](double t) {
      const double v = t < 3.0 ? Ramp(t, 0.6) : std::max(0.0, 0.6 - 0.5 * (t - 3.0));
      car.Command(v, 0.0);
      if (t < 3.0) x0 = car.d->xpos[3 * body];
      if (t >= 3.0 && stopped_at < 0.0 && std::hypot(car.d->qvel[0], car.d->qvel[1]) < 0.005)
        stopped_at = car.d->xpos[3 * body] - x0;
    });
    EXPECT_NEAR(stopped_at, 0.37791, 0.02 * 0.37791);
  }
}

TEST(CarDynamics, SteeringLimitHolds) {
  Car car;
  const double limit = KeyReader(car.keys).RequireNumber("car/steer_limit");  // 0.5 rad
  car.Run(1.0, [&](double) {
    car.d->ctrl[car.Act(car.n.ActSteerFL())] = 1.0;  // beyond the limit: MuJoCo clamps to ctrlrange
    car.d->ctrl[car.Act(car.n.ActSteerFR())] = -1.0;
  });
  const double fl = car.Sensor(car.n.Name("steer_fl_pos"))[0], fr = car.Sensor(car.n.Name("steer_fr_pos"))[0];
  EXPECT_NEAR(fl, limit, 0.01);
  EXPECT_NEAR(fr, -limit, 0.01);
}

}  // namespace
}  // namespace swarmnav
