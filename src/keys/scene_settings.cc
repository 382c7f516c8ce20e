#include "keys/scene_settings.h"

#include <stdexcept>

namespace swarmnav {
namespace {

// A present key's value as KeyReader holds it.
std::optional<KeyValue> Present(const KeyReader& r, const SceneKey& k, const std::string& name) {
  if (k.numeric()) {
    if (auto v = r.FindNumbers(name)) return KeyValue{*v, ""};
  } else if (auto t = r.FindText(name)) {
    return KeyValue{{}, *t};
  }
  return std::nullopt;
}

}  // namespace

const SceneSettings& SettingsProbe() {
  static const SceneSettings probe;
  return probe;
}

const PedestrianKeys& PedestrianProbe() {
  static const PedestrianKeys probe;
  return probe;
}

const SceneKey& KeyAt(const void* member) {
  for (const SceneKey& k : SceneKeyTable()) {
    if (k.setting && k.setting->address(SettingsProbe()) == member) return k;
    if (k.pedestrian && k.pedestrian->address(PedestrianProbe()) == member) return k;
  }
  throw std::logic_error("KeyOf: no key of the table (keys/scene_keys.cc) is bound to this member");
}

SceneSettings ReadSceneSettings(const KeyReader& r) {
  SceneSettings s;
  std::vector<const SceneKey*> derived;
  for (const SceneKey& k : SceneKeyTable()) {
    if (!k.setting) continue;
    if (auto v = Present(r, k, k.name)) {
      k.setting->set(s, *v);
    } else if (k.setting->derive) {
      derived.push_back(&k);
    }
  }
  // After every present key: a derived default may follow another key (car/front_track = car/track).
  for (const SceneKey* k : derived) k->setting->derive(s);
  return s;
}

PedestrianKeys ReadPedestrianKeys(const KeyReader& r, const std::string& name) {
  PedestrianKeys p;
  for (const SceneKey& k : SceneKeyTable())
    if (k.pedestrian)
      if (auto v = Present(r, k, k.Instance(name))) k.pedestrian->set(p, *v);
  return p;
}

void RequireKeys(const KeyReader& r, const std::string& when, const std::string& entity) {
  for (const SceneKey& k : SceneKeyTable())
    if (k.required == when) r.Require(k.Instance(entity));
}

std::vector<AgentKeys> ReadAgents(const KeyReader& r, const std::function<void(const AgentKeys&)>& check) {
  std::vector<AgentKeys> agents;
  for (const std::string& a : r.RequireNames(AgentsKey().name)) {
    const std::vector<double> g = r.RequireNumbers(GoalKey().Instance(a));
    agents.push_back({a, {g[0], g[1]}});
    if (check) check(agents.back());
  }
  return agents;
}

KeyValue ValueOf(const SceneKey& key, const SceneSettings& s) {
  if (!key.setting) throw std::logic_error("scene key '" + key.name + "' is no member of SceneSettings");
  return key.setting->get(s);
}

KeyValue ValueOf(const SceneKey& key, const PedestrianKeys& p) {
  if (!key.pedestrian) throw std::logic_error("scene key '" + key.name + "' is no member of PedestrianKeys");
  return key.pedestrian->get(p);
}

}  // namespace swarmnav
