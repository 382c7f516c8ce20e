#include "render/scene_plot_data.h"

#include "core/config.h"
#include "sim/custom_keys.h"
#include "sim/mj_model.h"
#include "sim/scene_config.h"

namespace swarmnav::render {

void AddSceneToPlot(const mjModel* m, const std::string& source, plot::TrajectoryData* data) {
  if (!IsSwarmnavScene(ReadCustomKeys(m, source))) return;
  const SceneConfig sc = SceneConfig::FromModel(m, source);
  if (data->map_size <= 0.0 && sc.map_size > 0.0) data->map_size = sc.map_size;
  data->goal_radius = sc.goal_radius;
  for (plot::RobotPath& r : data->robots)
    for (size_t i = 0; i < sc.agents.size() && i < sc.goals.size(); ++i)
      if (r.name == sc.agents[i]) {
        r.has_goal = true;
        r.goal = sc.goals[i];
      }
  MjDataPtr d = MakeData(m);
  mj_forward(m, d.get());
  for (const std::string& name : sc.static_obstacles) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name.c_str());
    if (g < 0) throw InputError(source + ": swarmnav/static_obstacles: no geom named '" + name + "'");
    const Vec2 c{d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]};
    if (m->geom_type[g] == mjGEOM_BOX)
      data->boxes.push_back({c, {m->geom_size[3 * g], m->geom_size[3 * g + 1]}});
    else
      data->discs.push_back({c, m->geom_size[3 * g]});
  }
}

}  // namespace swarmnav::render
