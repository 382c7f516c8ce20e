// Drives a scene's pedestrians at run time: waypoint following or a random omnidirectional walk at
// constant speed, read from the scene's <custom> keys (models/scenes/README.md). Writes the velocity
// commands of the pedestrian's two velocity actuators (<name>_vx, <name>_vy); MuJoCo's contacts do the
// rest, so a pedestrian pushes and is blocked like a body.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/vec2.h"
#include "keys/key_reader.h"
#include "keys/scene_settings.h"

namespace swarmnav {

class PedestrianDriver {
 public:
  enum class Mode { kWaypoints, kRandom };

  struct Config {
    std::string name;            // body name, e.g. "ped0"
    Mode mode = Mode::kWaypoints;
    double speed = 0.3;          // [m/s]
    std::vector<Vec2> waypoints; // visited in order, then from the first again (waypoints mode)
    double turn_mean = PedestrianKeys{}.turn_mean;  // mean time between heading re-draws [s] (random mode)
    double half_extent = 0.0;    // the walk reflects at |x|, |y| = half_extent - radius (random mode)
    double radius = 0.0;         // capsule radius [m]
    double switch_distance = 0.05;  // a waypoint counts as reached within this distance [m]
    // Spread of the walking speed between runs: each Reset draws speed × (1 + N(0, speed_spread)),
    // clipped to [0.5, 1.5] × speed (swarmnav/ped/<name>/speed_spread; 0: always `speed`).
    double speed_spread = 0.0;
    // Model indices.
    int qpos_x = -1, qpos_y = -1, act_x = -1, act_y = -1;
    Vec2 origin;                 // the body's position at qpos = 0 (world frame)

    // Reads swarmnav/ped/<name>/{mode,speed,waypoints,turn_mean,speed_spread} and swarmnav/map_size, and finds the
    // body, its slide joints <name>_x/<name>_y and actuators <name>_vx/<name>_vy. Throws InputError
    // naming `source` (the model file) and the missing or bad key.
    static Config FromModel(const mjModel* m, const std::string& name, const std::string& source);
    // The same from keys already read (the host's, with its options applied).
    static Config FromModel(const mjModel* m, const std::string& name, const KeyReader& keys);
  };

  // Refuses a bad config (speed <= 0, no waypoints, half_extent <= radius, ...) with InputError.
  static PedestrianDriver Create(const Config& config);

  // Restarts the walk: the next waypoint is the first one that is not the current position; the run's
  // walking speed (speed_spread) and, in random mode, the heading and the first turn time are drawn
  // from `seed`.
  void Reset(uint64_t seed);

  // Computes the velocity command for the pedestrian's current position (from d->qpos) at d->time,
  // writes it to d->ctrl and returns it. Call it before every mj_step (or at any lower rate).
  Vec2 Compute(const mjModel* m, mjData* d);

  const Config& config() const { return config_; }
  double speed() const { return speed_; }  // this run's walking speed [m/s]
  Vec2 Position(const mjData* d) const;
  size_t target_index() const { return target_; }

 private:
  explicit PedestrianDriver(const Config& c) : config_(c), speed_(c.speed) {}
  Config config_;
  size_t target_ = 0;
  Vec2 heading_{1.0, 0.0};
  double speed_ = 0.0;
  double next_turn_ = 0.0;
  bool started_ = false;
  std::mt19937_64 rng_;
};

// One driver per name in swarmnav/pedestrians (empty when the key is absent).
std::vector<PedestrianDriver> PedestrianDriversFromModel(const mjModel* m, const std::string& source);
std::vector<PedestrianDriver> PedestrianDriversFromModel(const mjModel* m, const KeyReader& keys);

}  // namespace swarmnav
