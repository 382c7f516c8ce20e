// MuJoCo scenes as a PPO back-end (RolloutEnv, src/policy/rollout_env.h): the same trainer as the 2-D
// worlds, with the cars' Ackermann dynamics, their LiDAR perception and the 10 Hz control of the plugin.
//
// World e runs scene e % S of the stage's S scenes (its own mjModel and mjData, a MujocoHost with the
// stage's scene_options), one episode after another, each with a new seed (start jitter, sensor noise,
// pedestrian walks) and, optionally, its friction and car masses scaled (domain randomisation). Slot
// e·C + i is car i of world e (C the largest car count of the scenes).
//
// One step is one control period: the host runs SwarmBrain::Perceive; the observation of eq. (4) is built
// from each car's LocalView exactly as PolicyPlanner builds it; PPO's action (Δv, eq. 6) goes to the
// brain's planner (same speed frame); the onboard pipeline, controller and physics run until the next
// control instant. The reward is eq. (15) on the new observation: r_g when the true chassis centre came
// within swarmnav/goal_radius of the goal during the period, r_c when the car touched anything but the
// ground (rollout.h's definitions). A car's episode ends on arrival, collision or the scene's time limit;
// after that it is parked (velocity 0) and its slot is inactive. A world's episode ends when no car is
// active (or the physics reported a problem: it is then cut, and counted as a failure).
//
// Worlds are stepped on `threads` threads, each world its own state and RNG; statistics are merged in
// world order, so results are the same for every thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <mujoco/mujoco.h>

#include "policy/rollout_env.h"

namespace swarmnav {

class MujocoHost;

class MujocoVecEnv final : public RolloutEnv {
 public:
  // See MakeMujocoVecEnv.
  MujocoVecEnv(const PolicyConfig& pc, const StageParams& stage, const EnvRequest& request);
  ~MujocoVecEnv() override;
  MujocoVecEnv(const MujocoVecEnv&) = delete;  // the hosts' planners point into the worlds
  MujocoVecEnv& operator=(const MujocoVecEnv&) = delete;
  int slots() const override { return static_cast<int>(worlds_.size()) * cars_per_world_; }
  int obs_dim() const override { return obs_dim_; }
  const std::vector<float>& obs() const override { return obs_; }
  const std::vector<uint8_t>& active() const override { return active_; }
  void Step(std::span<const float> actions, std::vector<float>& rewards, std::vector<uint8_t>& dones) override;
  EpisodeStats TakeStats() override {
    EpisodeStats s = stats_;
    stats_ = {};
    return s;
  }
  // World `world`'s host (between two steps it has just run the perception of a control step) and the
  // seed of its current episode (MujocoHost::Reset's).
  const MujocoHost& host(int world) const;
  uint64_t episode_seed(int world) const;
  // World `world`'s model and data (for a renderer; the environment steps them).
  const mjModel* model(int world) const;
  mjData* data(int world) const;

 private:
  struct World;
  void StartEpisode(int e);
  void Observe(int e, std::vector<float>* rewards, std::vector<uint8_t>* dones);
  void StepWorld(int e, std::span<const float> actions, std::vector<float>& rewards, std::vector<uint8_t>& dones);
  int slot(int e, int i) const { return e * cars_per_world_ + i; }

  PolicyConfig pc_;
  StageParams stage_;
  EnvRequest request_;
  int obs_dim_ = 0, cars_per_world_ = 0;
  std::vector<std::unique_ptr<World>> worlds_;
  std::vector<float> obs_;
  std::vector<uint8_t> active_;
  EpisodeStats stats_;
};

// Throws InputError naming the scene for a scene that does not load, a bad key in scene_options or a
// scene without cars.
std::unique_ptr<RolloutEnv> MakeMujocoVecEnv(const PolicyConfig& config, const StageParams& stage, const EnvRequest& request);

}  // namespace swarmnav
