// Many 2-D worlds stepped together for PPO rollouts (torch-free). Slot s = world s / R, robot s % R, with
// R the stage's largest robot count; slots of robots that arrived, collided or do not exist in the current
// episode are inactive and contribute nothing. A world whose robots are all inactive, or that reached its
// time limit, starts a new episode (scenario drawn from the stage's ranges).
//
// Step runs the worlds on `threads` threads, a WorkerPool started once (core/worker_pool.h; each world
// owns its RNG and its slots, each thread a contiguous block of worlds and its scratch buffers); statistics are merged and finished
// worlds reset afterwards in world order, from the one scenario RNG. So the results are the same for
// every thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "core/config.h"
#include "core/observation.h"
#include "core/worker_pool.h"
#include "policy/policy_config.h"
#include "policy/rollout_env.h"
#include "world/world.h"

namespace swarmnav {

// o^t of robot `self` from its perceived candidates, flattened (kSelfDim + m·kSurDim floats). The
// features used are returned in `features` (for the reward).
void PolicyObservation(const SelfState& self, std::span<const Neighbor> candidates, const TableI& table,
                       std::span<float> out, std::vector<NeighborFeature>& features,
                       const ObservationParams& params = {});

// The speed frame: a robot whose speed limit `max_speed` differs from the policy's training v_max (a
// 0.6 m/s car running a policy trained at 1.5 m/s) is seen in a time-scaled world: every velocity is
// multiplied by k = v_max / max_speed, positions stay, so geometry, cones and orderings are those the
// policy was trained on (times to collision shrink by k); the chosen velocity is divided by k again.
inline double SpeedFrameScale(const TableI& table, double max_speed) {
  return max_speed > 0.0 ? table.v_max / max_speed : 1.0;
}

// PolicyObservation in the speed frame k (k = 1: unchanged). Returns `self` with its velocity scaled
// (what the reward sees); `scaled` is scratch space for the scaled candidates.
SelfState ScaledPolicyObservation(SelfState self, std::span<const Neighbor> candidates, double k,
                                  const TableI& table, std::span<float> out, std::vector<NeighborFeature>& features,
                                  std::vector<Neighbor>& scaled, const ObservationParams& params = {});

// v^{t+1} = v^t + μ · clip(a, ±clip) (eq. 6); the world then clamps it to [v_min, v_max] and |v| ≤ v_max.
Vec2 ApplyAction(Vec2 velocity, float ax, float ay, double mu, double clip);

// How the worlds train: the action, the reward and what a collision does (from the policy config).
struct VecEnvOptions {
  double action_clip = 1.5;
  double collision_penalty = -1.0;  // > 0: replaces |r_c| = g of eq. (14)
  double collision_margin = 0.0;    // the worlds' WorldParams::collision_margin
  ObservationParams observation;    // which neighbours o_sur holds
  bool rl_rvo_reward = false;       // RlRvoStepReward before the step instead of eq. (15) after it
  bool restart_on_collision = false;  // a collided robot goes back to its start (new episode of its slot)
  int max_episode_steps = 0;        // > 0: a robot's episode is cut after this many steps (then restarted)
  bool stay_on_arrival = false;     // an arrived robot keeps its slot (rewarded at its goal) until the world ends
  double obstacle_margin = -1.0;    // the worlds' WorldParams::obstacle_margin (< 0: collision_margin)
  int threads = 1;
  // The options of `pc`'s training section for `stage` (its penalty and margin overrides).
  static VecEnvOptions FromConfig(const PolicyConfig& pc, const StageParams& stage, int threads);
};

class VecEnv final : public RolloutEnv {
 public:
  VecEnv(const Config& config, const StageParams& stage, int envs, uint64_t seed, const VecEnvOptions& options);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;  // the pool's threads hold `this`
  VecEnv& operator=(const VecEnv&) = delete;
  int slots() const override { return envs_ * slots_per_env_; }
  int obs_dim() const override { return obs_dim_; }
  const std::vector<float>& obs() const override { return obs_; }
  const std::vector<uint8_t>& active() const override { return active_; }
  void Step(std::span<const float> actions, std::vector<float>& rewards, std::vector<uint8_t>& dones) override;
  EpisodeStats TakeStats() override;
  bool SaveState(std::string& out) const override;
  void LoadState(const std::string& state) override;

 private:
  // Per-thread buffers.
  struct Scratch {
    std::vector<Neighbor> candidates, scaled;
    std::vector<NeighborFeature> features;
    std::vector<Vec2> velocities, obstacle_pos;
    std::vector<double> obstacle_radii;
    std::vector<float> pre_rewards;  // RL-RVO: each robot's reward, computed before the step
    std::vector<uint8_t> collided, cut;  // per robot of the world being stepped
  };
  void Reset(int e);
  void ObserveWorld(int e, Scratch& scratch);
  void PerceiveForObservation(const World& w, int k, std::vector<Neighbor>& candidates) const;
  // Steps world e and fills its slots' rewards and dones; returns true when its episode is over.
  bool StepWorld(int e, std::span<const float> actions, std::vector<float>& rewards, std::vector<uint8_t>& dones,
                 EpisodeStats& stats, Scratch& scratch);
  void StepBlock(int begin, int end, int thread);  // worlds [begin, end), the current step's inputs below

  Config config_;
  StageParams stage_;
  int envs_, slots_per_env_, obs_dim_, threads_;
  VecEnvOptions opt_;
  double frame_;  // speed frame k: table v_max / the robots' speed limit (1 unless Ackermann dynamics)
  std::mt19937_64 rng_;
  std::vector<std::unique_ptr<World>> worlds_;
  std::vector<float> obs_;
  std::vector<uint8_t> active_;
  std::vector<double> returns_;
  std::vector<int> episode_steps_;  // per slot: steps of the robot's current episode
  EpisodeStats stats_;
  std::vector<Scratch> scratch_;          // one per thread
  std::vector<EpisodeStats> world_stats_; // per world, merged in world order after each step
  std::vector<uint8_t> finished_;         // per world: episode over at this step
  // The current step's inputs and outputs, for the pool.
  std::span<const float> step_actions_;
  std::vector<float>* step_rewards_ = nullptr;
  std::vector<uint8_t>* step_dones_ = nullptr;
  WorkerPool pool_;  // threads_ threads, the caller's included
};

}  // namespace swarmnav
