#include "policy/parallel_env.h"

#include <cmath>
#include <string>

#include "core/reward.h"
#include "eval/evaluation.h"
#include "policy/policy_planner.h"

namespace swarmnav {

ParallelWorldEnv::ParallelWorldEnv(ParallelEnvSpec spec) : spec_(std::move(spec)) {
  ValidateSpec(spec_.scenario);
  if (!(spec_.action_clip > 0.0) || !std::isfinite(spec_.action_clip))
    throw InputError("action_clip: must be a finite number > 0, got " + std::to_string(spec_.action_clip));
  obs_dim_ = kSelfDim + spec_.config.table.m * kSurDim;
  Reset(0);
}

void ParallelWorldEnv::Reset(uint64_t seed) {
  // As RunTrial builds trial 0 of `swarmnav eval --seed seed`.
  const uint64_t trial_seed = TrialSeed(seed, 0);
  world_ = std::make_unique<World>(MakeScenario(spec_.scenario, spec_.config, trial_seed), spec_.config,
                                   trial_seed ^ 0x5bd1e995ULL);
  const int n = robots();
  active_.assign(n, 1);
  terminated_.assign(n, 0);
  last_obs_.assign(static_cast<size_t>(n) * obs_dim_, 0.0f);
  rewards_.assign(n, 0.0f);
  truncated_ = false;
  Observe();
}

SelfState ParallelWorldEnv::ObserveRobot(int i, std::span<float> out) {
  // Sensing as SwarmStepper's default path: the nearest max_neighbors within min(range, r_max).
  SensingParams sensing = SensingParams::FromTable(spec_.config.table);
  sensing.max_speed = spec_.config.world.MaxSpeed(sensing.max_speed);
  world_->PerceiveNearest(i, sensing.max_neighbors, views_[i].neighbors, std::min(sensing.range, spec_.config.table.r_max));
  MakeLocalViewSelf(world_->Self(i), sensing, views_[i]);
  return ViewObservation(views_[i], spec_.config.table, out, features_[i], scaled_, spec_.observation);
}

void ParallelWorldEnv::Observe() {
  const int n = robots();
  views_.resize(n);
  features_.resize(n);
  obs_.assign(static_cast<size_t>(n) * obs_dim_, 0.0f);
  for (int i = 0; i < n; ++i) {
    active_[i] = world_->robots()[i].active() && !world_->done();
    if (world_->robots()[i].active())
      ObserveRobot(i, std::span<float>(obs_.data() + static_cast<size_t>(i) * obs_dim_, obs_dim_));
  }
}

void ParallelWorldEnv::Step(std::span<const float> actions) {
  const int n = robots();
  if (static_cast<int>(actions.size()) != 2 * n)
    throw InputError("actions: expected " + std::to_string(n) + " x 2 values, got " + std::to_string(actions.size()));
  if (world_->done()) throw InputError("step: the episode is over (reset it)");
  std::vector<Vec2> velocities(n);
  const std::vector<uint8_t> was_active = active_;
  for (int i = 0; i < n; ++i) {
    if (!was_active[i]) continue;
    const float ax = actions[2 * i], ay = actions[2 * i + 1];
    if (!std::isfinite(ax) || !std::isfinite(ay))
      throw InputError("actions: robot " + std::to_string(i) + "'s action is not finite");
    velocities[i] = ViewVelocity(views_[i], spec_.config.table, ax, ay, spec_.action_clip);  // eq. (6)
  }
  const StepEvents ev = world_->Step(velocities);
  std::vector<uint8_t> arrived(n, 0), collided(n, 0);
  for (int i : ev.arrived) arrived[i] = 1;
  for (int i : ev.collided) collided[i] = 1;
  // The reward of the step from the state after it (eq. 10-15): the robot's own observation and the
  // features of what it perceives now.
  std::vector<Vec2> obstacle_pos;
  std::vector<double> obstacle_radii;
  for (const DynamicObstacle& o : world_->dynamic_obstacles()) {
    obstacle_pos.push_back(o.position);
    obstacle_radii.push_back(o.radius);
  }
  // Each robot that was active observes the new state once: its observation (the next step's input
  // while it stays active, its final one when it left) and the features its reward reads.
  last_obs_.assign(static_cast<size_t>(n) * obs_dim_, 0.0f);
  obs_.assign(static_cast<size_t>(n) * obs_dim_, 0.0f);
  for (int i = 0; i < n; ++i) {
    rewards_[i] = 0.0f;
    terminated_[i] = 0;
    const size_t row = static_cast<size_t>(i) * obs_dim_;
    active_[i] = world_->robots()[i].active() && !world_->done();
    if (!was_active[i]) continue;
    RewardInput in;
    in.self = ObserveRobot(i, std::span<float>(last_obs_.data() + row, obs_dim_));
    in.features = features_[i];
    in.dynamic_obstacles = obstacle_pos;
    in.dynamic_radii = obstacle_radii;
    in.reached_goal = arrived[i];
    in.collided = collided[i];
    rewards_[i] = static_cast<float>(ComputeReward(in, spec_.config.table, spec_.use_ap).Total());  // eq. (15)
    terminated_[i] = arrived[i] || collided[i];
    if (active_[i]) std::copy_n(last_obs_.begin() + row, obs_dim_, obs_.begin() + row);
  }
  truncated_ = world_->done() && world_->status() != TrialStatus::kSuccess;
}

namespace {

uint64_t WorldEpisodeSeed(uint64_t seed, int world, uint64_t episode) {
  return TrialSeed(TrialSeed(seed, world), static_cast<int>(episode));
}

}  // namespace

BatchWorldEnv::BatchWorldEnv(const ParallelEnvSpec& spec, int worlds, uint64_t seed, int threads) {
  if (worlds < 1 || worlds > 4096) throw InputError("num_worlds: must be in [1, 4096], got " + std::to_string(worlds));
  if (threads < 1 || threads > 256) throw InputError("threads: must be in [1, 256], got " + std::to_string(threads));
  worlds_.reserve(worlds);
  for (int k = 0; k < worlds; ++k) worlds_.emplace_back(spec);
  robots_ = worlds_[0].robots();
  obs_dim_ = worlds_[0].obs_dim();
  if (threads > 1) pool_ = std::make_unique<WorkerPool>(threads);
  const size_t n = static_cast<size_t>(slots());
  obs_.assign(n * obs_dim_, 0.0f);
  final_obs_.assign(n * obs_dim_, 0.0f);
  rewards_.assign(n, 0.0f);
  active_.assign(n, 0);
  terminated_.assign(n, 0);
  truncated_.assign(n, 0);
  Reset(seed);
}

void BatchWorldEnv::Reset(uint64_t seed) {
  seed_ = seed;
  episode_.assign(worlds_.size(), 0);
  episodes_ = 0;
  RunBlocks(pool_.get(), worlds(), [&](int begin, int end, int) {
    for (int k = begin; k < end; ++k) {
      worlds_[k].Reset(WorldEpisodeSeed(seed_, k, 0));
      Gather(k, false);
    }
  });
}

void BatchWorldEnv::Gather(int k, bool step_result) {
  const ParallelWorldEnv& w = worlds_[k];
  const size_t s0 = static_cast<size_t>(k) * robots_, row = obs_dim_;
  std::copy(w.obs().begin(), w.obs().end(), obs_.begin() + s0 * row);
  for (int i = 0; i < robots_; ++i) {
    active_[s0 + i] = w.active()[i];
    rewards_[s0 + i] = step_result ? w.rewards()[i] : 0.0f;
    terminated_[s0 + i] = step_result ? w.terminated()[i] : 0;
    truncated_[s0 + i] = 0;
  }
}

void BatchWorldEnv::Step(std::span<const float> actions) {
  if (static_cast<int>(actions.size()) != 2 * slots())
    throw InputError("actions: expected " + std::to_string(slots()) + " x 2 values, got " + std::to_string(actions.size()));
  std::vector<uint8_t> reset(worlds_.size(), 0);
  RunBlocks(pool_.get(), worlds(), [&](int begin, int end, int) {
    for (int k = begin; k < end; ++k) {
      ParallelWorldEnv& w = worlds_[k];
      const size_t s0 = static_cast<size_t>(k) * robots_;
      std::vector<uint8_t> was_active(active_.begin() + s0, active_.begin() + s0 + robots_);
      w.Step(actions.subspan(2 * s0, 2 * static_cast<size_t>(robots_)));
      Gather(k, true);
      for (int i = 0; i < robots_; ++i)
        if (terminated_[s0 + i])
          std::copy_n(w.last_obs().begin() + static_cast<size_t>(i) * obs_dim_, obs_dim_,
                      final_obs_.begin() + (s0 + i) * obs_dim_);
      if (!w.done()) continue;
      // The episode's end: the final observations, truncation of the robots still active, a new episode.
      std::copy(w.last_obs().begin(), w.last_obs().end(), final_obs_.begin() + s0 * obs_dim_);
      for (int i = 0; i < robots_; ++i)
        truncated_[s0 + i] = was_active[i] && !terminated_[s0 + i] && w.truncated();
      w.Reset(WorldEpisodeSeed(seed_, k, ++episode_[k]));
      const std::vector<float> rewards(rewards_.begin() + s0, rewards_.begin() + s0 + robots_);
      const std::vector<uint8_t> term(terminated_.begin() + s0, terminated_.begin() + s0 + robots_);
      const std::vector<uint8_t> trunc(truncated_.begin() + s0, truncated_.begin() + s0 + robots_);
      Gather(k, false);
      std::copy(rewards.begin(), rewards.end(), rewards_.begin() + s0);
      std::copy(term.begin(), term.end(), terminated_.begin() + s0);
      std::copy(trunc.begin(), trunc.end(), truncated_.begin() + s0);
      reset[k] = 1;
    }
  });
  for (uint8_t r : reset) episodes_ += r;
}

void BatchWorldEnv::StepZero(int steps) {
  const std::vector<float> zero(2 * static_cast<size_t>(slots()), 0.0f);
  for (int t = 0; t < steps; ++t) Step(zero);
}

}  // namespace swarmnav
