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
  const std::vector<uint8_t>& active() const { return active_; }
  const std::vector<float>& rewards() const { return rewards_; }
  const std::vector<uint8_t>& terminated() const { return terminated_; }
  bool truncated() const { return truncated_; }
  bool done() const { return world_->done(); }
  const World& world() const { return *world_; }
  const ParallelEnvSpec& spec() const { return spec_; }

 private:
  void Observe();  // views, observations (and the features for the reward) of the active robots
  ParallelEnvSpec spec_;
  std::unique_ptr<World> world_;
  int obs_dim_ = 0;
  std::vector<LocalView> views_;
  std::vector<std::vector<NeighborFeature>> features_;
  std::vector<SelfState> selves_;
  std::vector<Neighbor> scaled_;
  std::vector<float> obs_, rewards_;
  std::vector<uint8_t> active_, terminated_;
  bool truncated_ = false;
};

}  // namespace swarmnav
