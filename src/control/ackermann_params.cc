#include "control/ackermann_params.h"

#include <cmath>

#include "core/config.h"

namespace swarmnav {

AckermannParams AckermannParams::FromValues(double wheelbase, double track, double front_track,
                                            double wheel_radius, double max_steer) {
  AckermannParams p;
  p.wheelbase = wheelbase;
  p.track = track;
  p.front_track = front_track;
  p.wheel_radius = wheel_radius;
  p.max_steer = max_steer;
  ValidateAckermannParams(p);
  return p;
}

void ValidateAckermannParams(const AckermannParams& p, const std::string& source) {
  auto bad = [&](const char* field, const std::string& why) {
    throw InputError(source + ": " + field + " " + why);
  };
  auto positive = [&](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v)) bad(field, "must be > 0");
  };
  positive(p.wheelbase, "wheelbase");
  positive(p.track, "track");
  positive(p.front_track, "front_track");
  positive(p.wheel_radius, "wheel_radius");
  positive(p.max_speed, "max_speed");
  positive(p.max_reverse_speed, "max_reverse_speed");
  positive(p.max_yaw_rate, "max_yaw_rate");
  positive(p.max_accel, "max_accel");
  positive(p.max_steer_rate, "max_steer_rate");
  positive(p.heading_gain, "heading_gain");
  if (!(p.max_steer > 0.0 && p.max_steer < 0.5 * M_PI)) bad("max_steer", "must be in (0, pi/2)");
  const double min_radius = p.wheelbase / std::tan(p.max_steer);
  if (!(min_radius > 0.5 * p.front_track))
    bad("max_steer", "gives a turn radius L/tan(max_steer) = " + std::to_string(min_radius) +
                         " m inside the inner knuckle (front_track/2)");
  if (!(p.min_speed_fraction >= 0.0 && p.min_speed_fraction <= 1.0))
    bad("min_speed_fraction", "must be in [0, 1]");
  if (!(p.reverse_angle > 0.5 * M_PI && p.reverse_angle <= M_PI)) bad("reverse_angle", "must be in (pi/2, pi]");
  if (!(p.reverse_max_command >= 0.0) || !std::isfinite(p.reverse_max_command))
    bad("reverse_max_command", "must be >= 0");
  if (!(p.reverse_max_distance >= 0.0) || !std::isfinite(p.reverse_max_distance))
    bad("reverse_max_distance", "must be >= 0 (0: no limit)");
  if (!(p.stop_speed >= 0.0) || !std::isfinite(p.stop_speed)) bad("stop_speed", "must be >= 0");
}

}  // namespace swarmnav
