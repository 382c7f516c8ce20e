#include "sim/scene_config.h"

#include "core/config.h"
#include "sim/car_names.h"
#include "sim/custom_keys.h"
#include "sim/mj_model.h"

#include <algorithm>

namespace swarmnav {

SceneConfig SceneConfig::FromModel(const mjModel* m, const std::string& source) {
  const CustomKeys keys = ReadCustomKeys(m, source);
  const KeyReader r(keys);
  SceneConfig c;
  c.layout = r.Text("layout");
  c.map_size = r.FindNumber("map_size").value_or(0.0);
  c.control_rate = r.Number("control_rate");
  c.time_limit = r.FindNumber("time_limit").value_or(0.0);
  c.goal_radius = r.Number("goal_radius");
  c.agents = r.RequireNames("agents");
  for (const std::string& a : c.agents) {
    const std::vector<double> g = r.RequireNumbers("goal/" + a);
    c.goals.push_back({g[0], g[1]});
    if (mj_name2id(m, mjOBJ_BODY, CarNames{a}.Chassis().c_str()) < 0)
      throw InputError(source + ": agent '" + a + "' has no body '" + CarNames{a}.Chassis() + "'");
  }
  c.pedestrians = r.Names("pedestrians");
  c.static_obstacles = r.Names("static_obstacles");
  c.lidar_rays = r.Integer("lidar/rays");
  c.lidar_range = r.Number("lidar/range");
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
    if (g < 0) throw InputError(source + ": swarmnav/static_obstacles: no geom named '" + name + "'");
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
