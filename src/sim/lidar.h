// One car's LiDAR ring: the sites <prefix>_lidar_00 ... (ray k points at 2 pi k / rays from the car's
// +x, counter-clockwise, in the scan plane swarmnav/lidar/height above the ground), cast by LidarCaster
// (sim/lidar_caster.h) with mj_ray's values: the distance to the first geom along the ray, or -1 on a
// miss. This reader applies the sensor range r_max (a hit farther than r_max reads -1 as well) and
// optional Gaussian range noise (std swarmnav/lidar/noise, seeded, off when 0) to hits only.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "keys/key_reader.h"
#include "keys/scene_settings.h"

namespace swarmnav {

class LidarRing {
 public:
  struct Config {
    std::string prefix;          // car prefix, e.g. "car0"
    double range = SettingsProbe().lidar_range;  // r_max [m]
    double noise = SettingsProbe().lidar_noise;  // range noise std [m]
    std::vector<int> site_id;    // the site ray k starts from, along its z axis

    // Rays from swarmnav/lidar/rays, range and noise from swarmnav/lidar/range and /noise; finds the
    // sites "<prefix>_lidar_%02d". Throws InputError naming `source` and what is missing.
    static Config FromModel(const mjModel* m, const std::string& prefix, const std::string& source);
    // The same from keys already read (the host's, with its options applied).
    static Config FromModel(const mjModel* m, const std::string& prefix, const KeyReader& keys);
  };

  // Refuses range <= 0, noise < 0 or no rays (InputError).
  static LidarRing Create(const Config& config);
  void Reset(uint64_t seed) { rng_.seed(seed); }
  // out[k] = range of ray k in [0, r_max], or -1 when nothing lies within r_max, from the ring's cast
  // distances (LidarCaster::ranges).
  void Compute(const std::vector<mjtNum>& cast, std::vector<double>& out);
  int rays() const { return static_cast<int>(config_.site_id.size()); }
  const Config& config() const { return config_; }

 private:
  explicit LidarRing(const Config& c) : config_(c) {}
  Config config_;
  std::mt19937_64 rng_;
};

}  // namespace swarmnav
