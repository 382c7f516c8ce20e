// A scene's keys as values: SceneSettings holds one member for each scene-wide key (its car pipeline's
// OnboardSettings and the run's settings), PedestrianKeys one for each key of a pedestrian. Every row of
// the key table (keys/scene_keys.cc) names the member it sets, and a key's default is that member's
// default; ReadSceneSettings and ReadPedestrianKeys read every bound key through the table, and code
// that needs one key finds it by its member (KeyOf), not by its name. MuJoCo-free value types.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/config.h"
#include "core/vec2.h"
#include "keys/key_reader.h"
#include "keys/scene_keys.h"
#include "onboard/onboard_config.h"

namespace swarmnav {

// The scene-wide keys. The onboard pipeline's part (OnboardSettings) is the same for every car.
struct SceneSettings : OnboardSettings {
  std::vector<std::string> pedestrians;       // bodies driven by the host
  std::vector<std::string> static_obstacles;  // geom names
  std::string layout;                         // how the generator placed the scene ("" when absent)
  double map_size = 0.0;                      // arena side L [m] (0 when absent)
  uint64_t layout_seed = 0;                   // the generator's seed (informative)
  uint64_t seed = 0;                          // the run seed (noise, start jitter, pedestrian walks)
  double control_rate = 10.0;                 // perception, planner and controller rate [Hz]
  double time_limit = 0.0;                    // [s] (0 when absent)
  std::string planner = "orca";
  std::string policy;                         // checkpoint of a learned planner
  // Start-pose jitter: each Reset(seed) puts every car at its start pose moved by N(0, σ) in x and y
  // and turned by N(0, σ_heading), each clipped to 3 σ (0: the scene's pose exactly).
  double start_position_sigma = 0.0;  // [m]
  double start_heading_sigma = 0.0;   // [rad]
  int lidar_rays = 72;
  double lidar_range = TableI{}.r_max;  // [m]
  double lidar_noise = 0.0;             // range noise std [m]
  double lidar_height = 0.0;            // scan plane height [m] (informative)
  double steer_limit = 0.0;             // the steering knuckles' limit [rad] (car.max_steer is the bicycle model's)
  double wheel_speed_limit = 0.0;       // drive actuators' limit [rad/s] (informative)
  // ORCA's τ for robots and for obstacles [s]; ≤ 0 keeps OrcaParams::FromConfig's values.
  double orca_time_horizon = 0.0;
  double orca_time_horizon_obstacle = 0.0;
};

// The keys of one pedestrian (the "<ped>" keys).
struct PedestrianKeys {
  std::string mode;             // "waypoints" | "random"
  double speed = 0.0;           // [m/s]
  std::vector<double> waypoints;  // x0 y0 x1 y1 ...
  double turn_mean = WorldParams{}.obstacle_turn_mean;  // [s]
  double speed_spread = 0.0;
};

// Every bound scene-wide key of `r`: a present key's value, else its default (the member's), else, for
// a key with a derived default, that (car/front_track = car/track, ...). Required keys are not checked
// here (RequireKeys).
SceneSettings ReadSceneSettings(const KeyReader& r);
// The keys of pedestrian `name` the same way.
PedestrianKeys ReadPedestrianKeys(const KeyReader& r, const std::string& name);

// Refuses (KeyReader's Require* message) the first absent key, in table order, of those the table
// requires `when` ("scene", "each pedestrian", ...), for the car or pedestrian `entity` where the key
// has a placeholder.
void RequireKeys(const KeyReader& r, const std::string& when, const std::string& entity = "");

// The cars of the scene: swarmnav/agents and each one's goal (both required; KeyReader's Require*
// messages). `check` (if given) sees each car as it is read, before the next one's goal.
struct AgentKeys {
  std::string name;  // car prefix, e.g. "car0"
  Vec2 goal;         // [m]
};
std::vector<AgentKeys> ReadAgents(const KeyReader& r, const std::function<void(const AgentKeys&)>& check = {});

// The keys the table binds to no member: the car list and each car's goal.
const SceneKey& AgentsKey();
const SceneKey& GoalKey();

// A key's value as its member holds it (the generator writes these): the numbers of a numeric key,
// the text of a text key (a name list space-separated).
KeyValue ValueOf(const SceneKey& key, const SceneSettings& s);
KeyValue ValueOf(const SceneKey& key, const PedestrianKeys& p);

// The key whose member lies at `member` in the default SceneSettings() / PedestrianKeys() (KeyOf's
// probes); std::logic_error for a member no row names.
const SceneSettings& SettingsProbe();
const PedestrianKeys& PedestrianProbe();
const SceneKey& KeyAt(const void* member);

// The key bound to a member: KeyOf(&SceneSettings::lidar_rays), KeyOf(&PedestrianKeys::speed), or of a
// parameter struct inside the settings: KeyOf(&SceneSettings::car, &AckermannParams::wheelbase). A key
// of several values is found by its first member (car/limits: car.max_speed).
template <class C, class T>
const SceneKey& KeyOf(T C::*member) {
  if constexpr (std::is_base_of_v<C, SceneSettings>) {
    return KeyAt(&(SettingsProbe().*member));
  } else {
    static_assert(std::is_same_v<C, PedestrianKeys>, "KeyOf: a member of SceneSettings or PedestrianKeys");
    return KeyAt(&(PedestrianProbe().*member));
  }
}
template <class C, class P, class T>
const SceneKey& KeyOf(P C::*part, T P::*member) {
  static_assert(std::is_base_of_v<C, SceneSettings>, "KeyOf: a parameter struct of SceneSettings");
  return KeyAt(&((SettingsProbe().*part).*member));
}

}  // namespace swarmnav
