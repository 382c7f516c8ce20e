#include "plugin/planner_factory.h"

#include <stdexcept>

#include "core/data_path.h"

namespace swarmnav {
namespace {

// A planner key's value as PluginConfig holds it: its member of SceneSettings, which the key table binds
// (keys/scene_settings.h); a registered planner's PlannerInfo::keys may name any numeric one.
double PlannerKeyValue(const PluginConfig& c, const std::string& key) {
  const SceneKey* k = FindSceneKey(key);
  if (!k || !k->setting || (k->type != KeyType::kNumber && k->type != KeyType::kInteger))
    throw std::logic_error("planner key swarmnav/" + key + " is not read into PluginConfig (plugin/plugin_config.h)");
  return ValueOf(*k, c).numbers.at(0);
}

}  // namespace

std::unique_ptr<Planner> MakePluginPlanner(const PluginConfig& config, const CheckpointLoader& loader) {
  const PlannerInfo* p = FindPlanner(config.planner);
  if (!p || (p->learned && !loader))
    throw InputError(config.source + ": planner '" + config.planner + "' is not one of " +
                     JoinNames(PlannerNames(false), ", ", ", ") + ", and no learned-policy factory was given to the plugin");
  PlannerArgs args;
  args.config = config.planner_config;
  for (const std::string& key : p->keys) args.keys[key] = PlannerKeyValue(config, key);
  if (p->learned) {
    args.checkpoint = ResolveDataPath(config.policy.empty() ? p->default_checkpoint : config.policy);
    args.load_checkpoint = loader;
  }
  return p->make(args);
}

std::unique_ptr<Planner> MakeDefaultPlanner(const PluginConfig& config) { return MakePluginPlanner(config, {}); }

}  // namespace swarmnav
