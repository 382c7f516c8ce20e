#include "sim/pedestrian_driver.h"

#include <algorithm>
#include <cmath>

#include "core/config.h"
#include "keys/scene_settings.h"
#include "sim/custom_section.h"
#include "sim/scene_config.h"

namespace swarmnav {
namespace {

int Find(const mjModel* m, mjtObj type, const std::string& name, const char* what, const std::string& source) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(source + ": pedestrian " + what + " '" + name + "' is missing");
  return id;
}

}  // namespace

PedestrianDriver::Config PedestrianDriver::Config::FromModel(const mjModel* m, const std::string& name,
                                                              const std::string& source) {
  const CustomKeys keys = ReadCustomKeys(m, source);
  return FromModel(m, name, KeyReader(keys));
}

PedestrianDriver::Config PedestrianDriver::Config::FromModel(const mjModel* m, const std::string& name,
                                                              const KeyReader& r) {
  const std::string& source = r.keys().source;
  Config c;
  c.name = name;
  RequireKeys(r, kRequiredByPedestrian, name);  // mode and speed
  const PedestrianKeys k = ReadPedestrianKeys(r, name);
  c.mode = k.mode == "waypoints" ? Mode::kWaypoints : Mode::kRandom;  // a choice (key table)
  c.speed = k.speed;
  const std::string waypoints = KeyOf(&PedestrianKeys::waypoints).Instance(name);
  if (c.mode == Mode::kWaypoints || r.Has(waypoints)) {
    const std::vector<double> wp = r.RequireNumbers(waypoints);
    for (size_t i = 0; i < wp.size(); i += 2) c.waypoints.push_back({wp[i], wp[i + 1]});
  }
  c.turn_mean = k.turn_mean;
  c.speed_spread = k.speed_spread;
  if (c.mode == Mode::kRandom) c.half_extent = r.RequireNumber(KeyOf(&SceneSettings::map_size).name) / 2;
  const int body = Find(m, mjOBJ_BODY, name, "body", source);
  const int jx = Find(m, mjOBJ_JOINT, name + "_x", "joint", source);
  const int jy = Find(m, mjOBJ_JOINT, name + "_y", "joint", source);
  if (m->jnt_type[jx] != mjJNT_SLIDE || m->jnt_type[jy] != mjJNT_SLIDE || m->jnt_bodyid[jx] != body ||
      m->jnt_bodyid[jy] != body)
    throw InputError(source + ": pedestrian '" + name + "': " + name + "_x/_y must be slide joints of its body");
  c.qpos_x = m->jnt_qposadr[jx];
  c.qpos_y = m->jnt_qposadr[jy];
  c.act_x = Find(m, mjOBJ_ACTUATOR, name + "_vx", "actuator", source);
  c.act_y = Find(m, mjOBJ_ACTUATOR, name + "_vy", "actuator", source);
  // The body's world position at qpos = 0: its pos plus its parents' (pedestrians sit in the worldbody).
  Vec2 origin;
  for (int b = body; b > 0; b = m->body_parentid[b]) origin += Vec2{m->body_pos[3 * b], m->body_pos[3 * b + 1]};
  c.origin = origin;
  c.radius = BodyRadius(m, body);
  return c;
}

PedestrianDriver PedestrianDriver::Create(const Config& c) {
  const std::string who = "pedestrian '" + c.name + "': ";
  if (!(c.speed > 0.0)) throw InputError(who + "speed must be > 0");
  if (c.mode == Mode::kWaypoints && c.waypoints.empty()) throw InputError(who + "waypoints mode needs waypoints");
  if (c.mode == Mode::kRandom && !(c.turn_mean > 0.0)) throw InputError(who + "turn_mean must be > 0");
  if (c.mode == Mode::kRandom && !(c.half_extent > c.radius)) throw InputError(who + "map_size/2 must exceed the radius");
  if (!(c.switch_distance > 0.0)) throw InputError(who + "switch_distance must be > 0");
  if (!(c.speed_spread >= 0.0 && c.speed_spread <= 0.5)) throw InputError(who + "speed_spread must be in [0, 0.5]");
  if (c.qpos_x < 0 || c.qpos_y < 0 || c.act_x < 0 || c.act_y < 0) throw InputError(who + "model indices unset");
  return PedestrianDriver(c);
}

void PedestrianDriver::Reset(uint64_t seed) {
  rng_.seed(seed);
  target_ = 0;
  started_ = false;
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  heading_ = FromPolar(1.0, angle(rng_));
  speed_ = config_.speed;
  if (config_.speed_spread > 0.0) {  // drawn after the heading, so a spread of 0 leaves the walk as before
    std::normal_distribution<double> factor(1.0, config_.speed_spread);
    speed_ = config_.speed * std::clamp(factor(rng_), 0.5, 1.5);
  }
  next_turn_ = 0.0;
}

Vec2 PedestrianDriver::Position(const mjData* d) const {
  return config_.origin + Vec2{d->qpos[config_.qpos_x], d->qpos[config_.qpos_y]};
}

Vec2 PedestrianDriver::Compute(const mjModel* m, mjData* d) {
  const Vec2 p = Position(d);
  Vec2 v;
  if (config_.mode == Mode::kWaypoints) {
    const size_t n = config_.waypoints.size();
    // Skip waypoints already reached (the first one is usually the start itself).
    for (size_t tries = 0; tries < n && Norm(config_.waypoints[target_] - p) < config_.switch_distance; ++tries)
      target_ = (target_ + 1) % n;
    const Vec2 to = config_.waypoints[target_] - p;
    v = Norm(to) < config_.switch_distance ? Vec2{} : Normalized(to) * speed_;
  } else {
    std::exponential_distribution<double> turn(1.0 / config_.turn_mean);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    if (!started_) next_turn_ = d->time + turn(rng_);
    while (d->time >= next_turn_) {
      heading_ = FromPolar(1.0, angle(rng_));
      next_turn_ += turn(rng_);
    }
    // Reflect at the arena edge (like the 2-D world's dynamic obstacles).
    const double lim = config_.half_extent - config_.radius;
    if ((p.x > lim && heading_.x > 0) || (p.x < -lim && heading_.x < 0)) heading_.x = -heading_.x;
    if ((p.y > lim && heading_.y > 0) || (p.y < -lim && heading_.y < 0)) heading_.y = -heading_.y;
    v = heading_ * speed_;
  }
  started_ = true;
  d->ctrl[config_.act_x] = v.x;
  d->ctrl[config_.act_y] = v.y;
  (void)m;
  return v;
}

std::vector<PedestrianDriver> PedestrianDriversFromModel(const mjModel* m, const std::string& source) {
  const CustomKeys keys = ReadCustomKeys(m, source);
  return PedestrianDriversFromModel(m, KeyReader(keys));
}

std::vector<PedestrianDriver> PedestrianDriversFromModel(const mjModel* m, const KeyReader& keys) {
  std::vector<PedestrianDriver> out;
  for (const std::string& name : keys.Names(KeyOf(&SceneSettings::pedestrians).name))
    out.push_back(PedestrianDriver::Create(PedestrianDriver::Config::FromModel(m, name, keys)));
  return out;
}

}  // namespace swarmnav
