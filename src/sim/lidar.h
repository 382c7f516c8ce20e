// Reads one car's LiDAR ring: the rangefinders <prefix>_lidar_00 ... (ray k points at 2 pi k / rays
// from the car's +x, counter-clockwise, in the scan plane swarmnav/lidar/height above the ground).
// MuJoCo's rangefinder reports the distance to the first geom along the ray (any distance) or -1 on a
// miss; this reader applies the sensor range r_max: a hit farther than r_max reads -1 as well, and
// optional Gaussian range noise (std swarmnav/lidar/noise, seeded, off when 0) is added to hits only.
// Sensors must have been evaluated for the current state (mj_forward, or mj_step with mjDSBL_SENSOR
// clear); a host that reads the ring at 10 Hz can disable sensors on the other steps.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "keys/custom_keys.h"

namespace swarmnav {

class LidarRing {
 public:
  struct Config {
    std::string prefix;          // car prefix, e.g. "car0"
    double range = 4.0;          // r_max [m]
    double noise = 0.0;          // range noise std [m]
    std::vector<int> sensor_adr; // sensordata address of ray k
    std::vector<int> sensor_id;  // its rangefinder sensor

    // Rays from swarmnav/lidar/rays, range and noise from swarmnav/lidar/range and /noise; finds the
    // rangefinders "<prefix>_lidar_%02d". Throws InputError naming `source` and what is missing.
    static Config FromModel(const mjModel* m, const std::string& prefix, const std::string& source);
    // The same from keys already read (the host's, with its options applied).
    static Config FromModel(const mjModel* m, const std::string& prefix, const KeyReader& keys);
  };

  // Refuses range <= 0, noise < 0 or no rays (InputError).
  static LidarRing Create(const Config& config);
  void Reset(uint64_t seed) { rng_.seed(seed); }
  // out[k] = range of ray k in [0, r_max], or -1 when nothing lies within r_max.
  void Compute(const mjData* d, std::vector<double>& out);
  int rays() const { return static_cast<int>(config_.sensor_adr.size()); }
  const Config& config() const { return config_; }

 private:
  explicit LidarRing(const Config& c) : config_(c) {}
  Config config_;
  std::mt19937_64 rng_;
};

}  // namespace swarmnav
