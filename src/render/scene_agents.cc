#include "render/scene_agents.h"

#include "sim/car_names.h"
#include "sim/custom_section.h"
#include "sim/scene_config.h"

namespace swarmnav::render {

std::vector<AgentTrack> AgentTracksFromScene(const mjModel* m, const std::string& source) {
  std::vector<AgentTrack> tracks;
  if (IsSwarmnavScene(ReadCustomKeys(m, source))) {
    const SceneConfig sc = SceneConfig::FromModel(m, source);
    for (size_t i = 0; i < sc.agents.size(); ++i) {
      AgentTrack t;
      t.body = CarNames{sc.agents[i]}.Chassis();
      if (i < sc.goals.size()) {
        t.has_goal = true;
        t.goal = sc.goals[i];
      }
      t.goal_radius = sc.goal_radius;
      tracks.push_back(std::move(t));
    }
    return tracks;
  }
  for (int b = 1; b < m->nbody; ++b) {
    const int j = m->body_jntadr[b];
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (j >= 0 && m->jnt_type[j] == mjJNT_FREE && name && *name) tracks.push_back({name, false, {}, 0.2});
  }
  return tracks;
}

}  // namespace swarmnav::render
