#include "sim/scene_config.h"

#include "core/config.h"
#include "sim/car_names.h"
#include "sim/custom_section.h"
#include "sim/mj_model.h"

#include <algorithm>

namespace swarmnav {

SceneConfig SceneConfig::FromModel(const mjModel* m, const std::string& source) {
  const CustomKeys keys = ReadCustomKeys(m, source);
  const KeyReader r(keys);
  SceneConfig c;
  static_cast<SceneSettings&>(c) = ReadSceneSettings(r);
  for (const AgentKeys& a : ReadAgents(r, [&](const AgentKeys& a) {
         if (mj_name2id(m, mjOBJ_BODY, CarNames{a.name}.Chassis().c_str()) < 0)
           throw InputError(source + ": agent '" + a.name + "' has no body '" + CarNames{a.name}.Chassis() + "'");
       })) {
    c.agents.push_back(a.name);
    c.goals.push_back(a.goal);
  }
  return c;
}

std::vector<StaticObstacle> StaticObstaclesOfScene(const mjModel* m, const std::vector<std::string>& names,
                                                   const std::string& source) {
  std::vector<StaticObstacle> out;
  if (names.empty()) return out;
  MjDataPtr d = MakeData(m);
  mj_forward(m, d.get());
  for (const std::string& name : names) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name.c_str());
    if (g < 0) throw InputError(source + ": " + KeyOf(&SceneSettings::static_obstacles).Full() + ": no geom named '" + name + "'");
    StaticObstacle o;
    o.center = {d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]};
    if (m->geom_type[g] == mjGEOM_BOX) {
      o.shape = StaticObstacle::Shape::kBox;
      o.half_extents = {m->geom_size[3 * g], m->geom_size[3 * g + 1]};
    } else {
      o.radius = m->geom_size[3 * g];
    }
    out.push_back(o);
  }
  return out;
}

double BodyRadius(const mjModel* m, int body) {
  double radius = 0.0;
  if (body < 0) return radius;
  for (int g = m->body_geomadr[body]; g >= 0 && g < m->body_geomadr[body] + m->body_geomnum[body]; ++g)
    radius = std::max(radius, m->geom_size[3 * g]);
  return radius;
}

}  // namespace swarmnav
