#include "sim/scene_config.h"

#include "core/config.h"
#include "sim/car_names.h"
#include "sim/custom_keys.h"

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

}  // namespace swarmnav
