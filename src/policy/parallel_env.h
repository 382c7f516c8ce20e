// One 2-D world as a multi-agent environment (torch-free): every robot an agent with the paper's
// observation (eq. 4, as the policy sees it), action (Δv of eq. 6) and reward (eq. 10-15). The Python
// package's PettingZoo ParallelEnv wraps it (python/swarmnav/envs.py).
//
// An episode is trial 0 of `swarmnav eval --seed S` with the same scenario and config: Reset(S) builds
// the same world, the robots sense as eval's do (the nearest neighbours within the sensing range), and
// an action of the policy's mean reproduces eval's run step for step (test in tests/python).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/config.h"
#include "core/observation.h"
#include "core/worker_pool.h"
#include "planners/planner.h"
#include "world/scenario.h"
#include "world/world.h"

namespace swarmnav {

struct ParallelEnvSpec {
  ScenarioSpec scenario;            // layout, map, robots, obstacles (swarmnav eval's --layout ... options)
  Config config;                    // Table I and the world (models/configs/swarmnav.yaml)
  ObservationParams observation;    // which neighbours o_sur holds (the shipped policy's: the default)
  double action_clip = 1.5;         // |a| per component (eq. 6 clips before μ)
  bool use_ap = true;               // r_ap of eq. (12) in the reward
};

class ParallelWorldEnv {
 public:
  // Throws InputError for a bad scenario (swarmnav eval's messages) or a non-positive action clip.
  explicit ParallelWorldEnv(ParallelEnvSpec spec);

  // A new episode: trial 0 of `swarmnav eval --seed seed`.
  void Reset(uint64_t seed);
  // One control step: row i of `actions` (robots() × 2) is robot i's Δv command (eq. 6; rows of robots
  // no longer active are ignored). Throws InputError for a wrong size or a non-finite action of an
  // active robot. Afterwards rewards()[i] is robot i's reward of this step (eq. 15; 0 for robots that
  // were not active), terminated()[i] whether it arrived or collided at this step, and truncated()
  // whether the episode ended otherwise (a collision elsewhere ends a trial, as in eval; the time limit).
  void Step(std::span<const float> actions);

  int robots() const { return static_cast<int>(world_->robots().size()); }
  int obs_dim() const { return obs_dim_; }
  const std::vector<float>& obs() const { return obs_; }        // robots() × obs_dim(); zero rows when inactive
  // After a Step: the observation each robot that was active saw at its end (an arrived, collided or
  // truncated robot's final one; zero rows for robots that were not active).
  const std::vector<float>& last_obs() const { return last_obs_; }
  const std::vector<uint8_t>& active() const { return active_; }
  const std::vector<float>& rewards() const { return rewards_; }
  const std::vector<uint8_t>& terminated() const { return terminated_; }
  bool truncated() const { return truncated_; }
  bool done() const { return world_->done(); }
  const World& world() const { return *world_; }
  const ParallelEnvSpec& spec() const { return spec_; }

 private:
  void Observe();  // views and observations of the active robots (a new episode)
  // Robot i's view, observation (into out) and features of the current state; its own state returned.
  SelfState ObserveRobot(int i, std::span<float> out);
  ParallelEnvSpec spec_;
  std::unique_ptr<World> world_;
  int obs_dim_ = 0;
  std::vector<LocalView> views_;
  std::vector<std::vector<NeighborFeature>> features_;
  std::vector<Neighbor> scaled_;
  std::vector<float> obs_, last_obs_, rewards_;
  std::vector<uint8_t> active_, terminated_;
  bool truncated_ = false;
};

// Many such worlds stepped together on threads (the Python package's Gymnasium VectorEnv): slot
// s = world s / R, robot s % R (R robots per world). A world whose episode ended is reset at once with
// the next seed of the batch's sequence (episode e of world k: seed SplitMix(seed, k, e)); a robot that
// arrived or collided before its world ended waits, inactive (zero observation and reward), until then.
// The same results on any thread count.
class BatchWorldEnv {
 public:
  BatchWorldEnv(const ParallelEnvSpec& spec, int worlds, uint64_t seed, int threads);
  void Reset(uint64_t seed);
  // actions: slots() × 2. Afterwards per slot: obs (of the episode now running: a new one where the
  // world was reset), active, rewards, terminated (arrived or collided at this step), truncated (its
  // world ended otherwise at this step), and final_obs (the observation the step ended on, for slots
  // that terminated or were truncated).
  void Step(std::span<const float> actions);
  // `steps` steps with zero actions, in C++ alone (the Python overhead benchmark's baseline).
  void StepZero(int steps);
  int slots() const { return static_cast<int>(worlds_.size()) * robots_; }
  int worlds() const { return static_cast<int>(worlds_.size()); }
  int robots() const { return robots_; }
  int obs_dim() const { return obs_dim_; }
  const std::vector<float>& obs() const { return obs_; }
  const std::vector<float>& final_obs() const { return final_obs_; }
  const std::vector<uint8_t>& active() const { return active_; }
  const std::vector<float>& rewards() const { return rewards_; }
  const std::vector<uint8_t>& terminated() const { return terminated_; }
  const std::vector<uint8_t>& truncated() const { return truncated_; }
  long long episodes() const { return episodes_; }  // worlds reset so far (after the first Reset)

 private:
  void Gather(int k, bool step_result);
  std::vector<ParallelWorldEnv> worlds_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<uint64_t> episode_;  // per world: episodes started
  uint64_t seed_ = 0;
  int robots_ = 0, obs_dim_ = 0;
  long long episodes_ = 0;
  std::vector<float> obs_, final_obs_, rewards_;
  std::vector<uint8_t> active_, terminated_, truncated_;
};

}  // namespace swarmnav
