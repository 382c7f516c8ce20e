#include "sim/lidar.h"

#include <cmath>

#include "core/config.h"
#include "sim/car_names.h"
#include "keys/scene_settings.h"
#include "sim/custom_section.h"

namespace swarmnav {

LidarRing::Config LidarRing::Config::FromModel(const mjModel* m, const std::string& prefix, const std::string& source) {
  const CustomKeys keys = ReadCustomKeys(m, source);
  return FromModel(m, prefix, KeyReader(keys));
}

LidarRing::Config LidarRing::Config::FromModel(const mjModel* m, const std::string& prefix, const KeyReader& r) {
  const std::string& source = r.keys().source;
  const SceneKey& rays_key = KeyOf(&SceneSettings::lidar_rays);
  Config c;
  c.prefix = prefix;
  const int rays = r.Integer(rays_key.name);
  c.range = r.Number(KeyOf(&SceneSettings::lidar_range).name);
  c.noise = r.Number(KeyOf(&SceneSettings::lidar_noise).name);
  const CarNames names{prefix};
  for (int k = 0; k < rays; ++k) {
    const std::string name = names.Ray(k);
    const int id = mj_name2id(m, mjOBJ_SITE, name.c_str());
    if (id < 0) throw InputError(source + ": LiDAR ray site '" + name + "' is missing");
    c.site_id.push_back(id);
  }
  // Every ray site of the ring is cast: a ray count below the sites there would leave some unread.
  const std::string extra = names.Ray(rays);
  if (mj_name2id(m, mjOBJ_SITE, extra.c_str()) >= 0)
    throw InputError(r.Where(rays_key.name) + " is " + std::to_string(rays) +
                     ", but car '" + prefix + "' has more LiDAR ray sites (" + extra + " exists)");
  return c;
}

LidarRing LidarRing::Create(const Config& c) {
  if (!(c.range > 0.0)) throw InputError("lidar '" + c.prefix + "': range must be > 0");
  if (!(c.noise >= 0.0)) throw InputError("lidar '" + c.prefix + "': noise must be >= 0");
  if (c.site_id.empty()) throw InputError("lidar '" + c.prefix + "': no rays");
  return LidarRing(c);
}

void LidarRing::Compute(const std::vector<mjtNum>& cast, std::vector<double>& out) {
  out.resize(config_.site_id.size());
  std::normal_distribution<double> noise(0.0, config_.noise > 0.0 ? config_.noise : 1.0);
  for (size_t k = 0; k < out.size(); ++k) {
    double r = cast[k];
    if (r >= 0.0 && config_.noise > 0.0) r = std::max(0.0, r + noise(rng_));
    out[k] = (r < 0.0 || r > config_.range) ? -1.0 : r;
  }
}

}  // namespace swarmnav
