// What PPO collects from: slots of robots that observe, act and are rewarded in lock-step. One trainer
// (ppo.cc), two back-ends: the 2-D worlds (VecEnv, vec_env.h) and MuJoCo scenes through the plugin
// (MujocoVecEnv, plugin/mujoco_vec_env.h), chosen per curriculum stage (StageParams::backend).
// Torch-free.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "policy/policy_config.h"

namespace swarmnav {

struct EpisodeStats {
  int episodes = 0;      // finished episodes (of a whole world)
  int successes = 0;     // every robot arrived
  int robots = 0, arrived = 0, collided = 0;
  double return_sum = 0; // sum over finished robot-episodes of their undiscounted return
};

class RolloutEnv {
 public:
  virtual ~RolloutEnv() = default;
  virtual int slots() const = 0;
  virtual int obs_dim() const = 0;
  virtual const std::vector<float>& obs() const = 0;          // slots × obs_dim: o^t of eq. (4)
  virtual const std::vector<uint8_t>& active() const = 0;     // slots: 1 where a robot acts this step
  // actions: slots × 2 (Δv of eq. 6). rewards/dones for slots active before the step (0 for others);
  // done = the robot's episode ended at this step (arrived, collided or time limit).
  virtual void Step(std::span<const float> actions, std::vector<float>& rewards, std::vector<uint8_t>& dones) = 0;
  // Statistics of the episodes finished since the last call.
  virtual EpisodeStats TakeStats() = 0;
  // Everything the environment will go on from (worlds mid-episode, RNGs, per-slot bookkeeping), for a
  // checkpoint between two epochs: an environment built for the same stage and given it by LoadState
  // continues exactly as this one would. false: this environment cannot (its episodes restart on resume).
  virtual bool SaveState(std::string& out) const { return false; }
  // Throws std::runtime_error on a state it cannot take (another stage's, or damaged bytes); the
  // environment is then not to be used.
  virtual void LoadState(const std::string& state) { throw std::runtime_error("this environment keeps no state"); }
};

struct EnvRequest {
  int envs = 1;             // worlds
  uint64_t seed = 0;        // all of the environment's randomness
  int threads = 1;          // stepping threads (results the same for every count)
  int episodes_per_world = 0;  // > 0: a world stops (its slots stay inactive) after this many episodes
};

// Builds a stage's environment. InputError for a stage it cannot build (naming the file and field).
using RolloutEnvFactory =
    std::function<std::unique_ptr<RolloutEnv>(const PolicyConfig& config, const StageParams& stage, const EnvRequest& request)>;

}  // namespace swarmnav
