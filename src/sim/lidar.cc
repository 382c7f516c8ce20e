#include "sim/lidar.h"

#include <cmath>

#include "core/config.h"
#include "sim/car_names.h"
#include "sim/custom_keys.h"

namespace swarmnav {

LidarRing::Config LidarRing::Config::FromModel(const mjModel* m, const std::string& prefix, const std::string& source) {
  const CustomKeys keys = ReadCustomKeys(m, source);
  return FromModel(m, prefix, KeyReader(keys));
}

LidarRing::Config LidarRing::Config::FromModel(const mjModel* m, const std::string& prefix, const KeyReader& r) {
  const std::string& source = r.keys().source;
  Config c;
  c.prefix = prefix;
  const int rays = r.Integer("lidar/rays");
  c.range = r.Number("lidar/range");
  c.noise = r.Number("lidar/noise");
  const CarNames names{prefix};
  // The next sensor when it has the next ray's name (the generated cars list their rays in order), else
  // MuJoCo's search by name (a linear scan over every sensor in MuJoCo 2.2.2): the same id either way.
  auto find = [&](const std::string& name, int after) {
    const int next = after + 1;
    if (after >= 0 && next < m->nsensor) {
      const char* n = mj_id2name(m, mjOBJ_SENSOR, next);
      if (n && name == n) return next;
    }
    return mj_name2id(m, mjOBJ_SENSOR, name.c_str());
  };
  for (int k = 0; k < rays; ++k) {
    const std::string name = names.Ray(k);
    const int id = find(name, c.sensor_id.empty() ? -1 : c.sensor_id.back());
    if (id < 0 || m->sensor_type[id] != mjSENS_RANGEFINDER)
      throw InputError(source + ": rangefinder sensor '" + name + "' is missing");
    c.sensor_adr.push_back(m->sensor_adr[id]);
    c.sensor_id.push_back(id);
  }
  // Every rangefinder of the ring is read: a ray count below the sensors there would leave some unread.
  const std::string extra = names.Ray(rays);
  if (mj_name2id(m, mjOBJ_SENSOR, extra.c_str()) >= 0)
    throw InputError(r.Where("lidar/rays") + " is " + std::to_string(rays) +
                     ", but car '" + prefix + "' has more rangefinders (" + extra + " exists)");
  return c;
}

LidarRing LidarRing::Create(const Config& c) {
  if (!(c.range > 0.0)) throw InputError("lidar '" + c.prefix + "': range must be > 0");
  if (!(c.noise >= 0.0)) throw InputError("lidar '" + c.prefix + "': noise must be >= 0");
  if (c.sensor_adr.empty()) throw InputError("lidar '" + c.prefix + "': no rays");
  return LidarRing(c);
}

void LidarRing::Compute(const mjData* d, std::vector<double>& out) {
  out.resize(config_.sensor_adr.size());
  std::normal_distribution<double> noise(0.0, config_.noise > 0.0 ? config_.noise : 1.0);
  for (size_t k = 0; k < out.size(); ++k) {
    double r = d->sensordata[config_.sensor_adr[k]];
    if (r >= 0.0 && config_.noise > 0.0) r = std::max(0.0, r + noise(rng_));
    out[k] = (r < 0.0 || r > config_.range) ? -1.0 : r;
  }
}

}  // namespace swarmnav
