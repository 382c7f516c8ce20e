#include "policy/vec_env.h"

#include <algorithm>
#include <cmath>

#include "core/reward.h"
#include "world/scenario.h"

namespace swarmnav {

void PolicyObservation(const SelfState& self, std::span<const Neighbor> candidates, const TableI& table,
                       std::span<float> out, std::vector<NeighborFeature>& features) {
  features = NeighborFeatures(self, candidates, table);
  const Observation obs = BuildObservation(self, features, table);
  FlattenObservation(obs, out);
}

SelfState ScaledPolicyObservation(SelfState self, std::span<const Neighbor> candidates, double k,
                                  const TableI& table, std::span<float> out, std::vector<NeighborFeature>& features,
                                  std::vector<Neighbor>& scaled) {
  if (k == 1.0) {
    PolicyObservation(self, candidates, table, out, features);
    return self;
  }
  self.velocity *= k;
  scaled.assign(candidates.begin(), candidates.end());
  for (Neighbor& nb : scaled) nb.velocity *= k;
  PolicyObservation(self, scaled, table, out, features);
  return self;
}

Vec2 ApplyAction(Vec2 velocity, float ax, float ay, double mu, double clip) {
  const double cx = std::clamp(static_cast<double>(ax), -clip, clip);
  const double cy = std::clamp(static_cast<double>(ay), -clip, clip);
  return velocity + Vec2{cx, cy} * mu;  // eq. (6)
}

VecEnv::VecEnv(const Config& config, const StageParams& stage, int envs, uint64_t seed, double action_clip,
               double collision_penalty)
    : config_(config),
      stage_(stage),
      envs_(envs),
      slots_per_env_(stage.robots_max),
      obs_dim_(kSelfDim + config.table.m * kSurDim),
      action_clip_(action_clip),
      collision_penalty_(collision_penalty),
      frame_(SpeedFrameScale(config.table, config.world.MaxSpeed(config.table.v_max))),
      rng_(seed) {
  worlds_.resize(envs_);
  obs_.assign(static_cast<size_t>(slots()) * obs_dim_, 0.0f);
  active_.assign(slots(), 0);
  returns_.assign(slots(), 0.0);
  for (int e = 0; e < envs_; ++e) Reset(e);
}

void VecEnv::Reset(int e) {
  ScenarioSpec spec;
  spec.layout = stage_.layouts[std::uniform_int_distribution<size_t>(0, stage_.layouts.size() - 1)(rng_)];
  spec.map_size = stage_.map_min == stage_.map_max
                      ? stage_.map_min
                      : std::uniform_real_distribution<double>(stage_.map_min, stage_.map_max)(rng_);
  spec.robots = std::uniform_int_distribution<int>(stage_.robots_min, stage_.robots_max)(rng_);
  spec.dynamic_obstacles = std::uniform_int_distribution<int>(stage_.obstacles_min, stage_.obstacles_max)(rng_);
  // Drawn only when the stage has static discs, so stages without them replay exactly as before.
  if (stage_.statics_max > 0)
    spec.static_obstacles = std::uniform_int_distribution<int>(stage_.statics_min, stage_.statics_max)(rng_);
  const uint64_t scenario_seed = rng_(), world_seed = rng_();
  worlds_[e] = std::make_unique<World>(MakeScenario(spec, config_, scenario_seed), config_, world_seed);
  for (int k = 0; k < slots_per_env_; ++k) {
    const int s = e * slots_per_env_ + k;
    active_[s] = k < spec.robots;
    returns_[s] = 0.0;
  }
  ObserveWorld(e);
}

void VecEnv::ObserveWorld(int e) {
  const World& w = *worlds_[e];
  for (int k = 0; k < slots_per_env_; ++k) {
    const int s = e * slots_per_env_ + k;
    std::span<float> out(obs_.data() + static_cast<size_t>(s) * obs_dim_, obs_dim_);
    if (!active_[s]) {
      std::fill(out.begin(), out.end(), 0.0f);
      continue;
    }
    w.Perceive(k, candidates_);
    ScaledPolicyObservation(w.Self(k), candidates_, frame_, config_.table, out, features_, scaled_);
  }
}

void VecEnv::Step(std::span<const float> actions, std::vector<float>& rewards, std::vector<uint8_t>& dones) {
  rewards.assign(slots(), 0.0f);
  dones.assign(slots(), 0);
  const TableI& t = config_.table;
  for (int e = 0; e < envs_; ++e) {
    World& w = *worlds_[e];
    const int n = static_cast<int>(w.robots().size());
    velocities_.assign(n, Vec2{});
    for (int k = 0; k < n; ++k) {
      const int s = e * slots_per_env_ + k;
      if (active_[s])
        velocities_[k] =
            ApplyAction(w.robots()[k].velocity * frame_, actions[2 * s], actions[2 * s + 1], t.mu, action_clip_) / frame_;
    }
    const StepEvents ev = w.Step(velocities_);
    const bool timeout = w.time() >= w.scenario().time_limit - 1e-9;
    obstacle_pos_.clear();
    obstacle_radii_.clear();
    for (const DynamicObstacle& o : w.dynamic_obstacles()) {
      obstacle_pos_.push_back(o.position);
      obstacle_radii_.push_back(o.radius);
    }
    bool any_active = false;
    for (int k = 0; k < n; ++k) {
      const int s = e * slots_per_env_ + k;
      if (!active_[s]) continue;
      const bool arrived = std::find(ev.arrived.begin(), ev.arrived.end(), k) != ev.arrived.end();
      const bool collided = std::find(ev.collided.begin(), ev.collided.end(), k) != ev.collided.end();
      std::span<float> out(obs_.data() + static_cast<size_t>(s) * obs_dim_, obs_dim_);
      w.Perceive(k, candidates_);
      RewardInput in;
      in.self = ScaledPolicyObservation(w.Self(k), candidates_, frame_, t, out, features_, scaled_);
      in.features = features_;
      in.dynamic_obstacles = obstacle_pos_;
      in.dynamic_radii = obstacle_radii_;
      in.reached_goal = arrived;
      in.collided = collided;
      RewardTerms terms = ComputeReward(in, t, stage_.use_ap);
      if (collided && collision_penalty_ > 0) terms.collision = -collision_penalty_;
      const double r = terms.Total();  // eq. (15)
      rewards[s] = static_cast<float>(r);
      returns_[s] += r;
      if (arrived || collided || timeout) {
        dones[s] = 1;
        active_[s] = 0;
        stats_.robots += 1;
        stats_.arrived += arrived;
        stats_.collided += collided;
        stats_.return_sum += returns_[s];
      } else {
        any_active = true;
      }
    }
    if (!any_active) {
      stats_.episodes += 1;
      stats_.successes += w.status() == TrialStatus::kSuccess;
      Reset(e);
    }
  }
}

EpisodeStats VecEnv::TakeStats() {
  EpisodeStats s = stats_;
  stats_ = EpisodeStats{};
  return s;
}

}  // namespace swarmnav
