#include "render/scene_plot_data.h"

#include "core/config.h"
#include "sim/custom_section.h"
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
  for (const StaticObstacle& o : StaticObstaclesOfScene(m, sc.static_obstacles, source)) {
    if (o.shape == StaticObstacle::Shape::kBox)
      data->boxes.push_back({o.center, o.half_extents});
    else
      data->discs.push_back({o.center, o.radius});
  }
}

}  // namespace swarmnav::render
