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
  rewards_.assign(n, 0.0f);
  truncated_ = false;
  Observe();
}

void ParallelWorldEnv::Observe() {
  // Sensing as SwarmStepper's default path: the nearest max_neighbors within min(range, r_max).
  const int n = robots();
  SensingParams sensing = SensingParams::FromTable(spec_.config.table);
  sensing.max_speed = spec_.config.world.MaxSpeed(sensing.max_speed);
  const double range = std::min(sensing.range, spec_.config.table.r_max);
  views_.resize(n);
  features_.resize(n);
  selves_.resize(n);
  obs_.assign(static_cast<size_t>(n) * obs_dim_, 0.0f);
  for (int i = 0; i < n; ++i) {
    active_[i] = world_->robots()[i].active() && !world_->done();
    if (!world_->robots()[i].active()) continue;
    world_->PerceiveNearest(i, sensing.max_neighbors, views_[i].neighbors, range);
    MakeLocalViewSelf(world_->Self(i), sensing, views_[i]);
    selves_[i] = ViewObservation(views_[i], spec_.config.table,
                                 std::span<float>(obs_.data() + static_cast<size_t>(i) * obs_dim_, obs_dim_),
                                 features_[i], scaled_, spec_.observation);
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
  // Observations of the robots that were active (an arrived or collided robot's last one too).
  SensingParams sensing = SensingParams::FromTable(spec_.config.table);
  sensing.max_speed = spec_.config.world.MaxSpeed(sensing.max_speed);
  const double range = std::min(sensing.range, spec_.config.table.r_max);
  std::vector<float> row(obs_dim_);
  for (int i = 0; i < n; ++i) {
    rewards_[i] = 0.0f;
    terminated_[i] = 0;
    if (!was_active[i]) continue;
    world_->PerceiveNearest(i, sensing.max_neighbors, views_[i].neighbors, range);
    MakeLocalViewSelf(world_->Self(i), sensing, views_[i]);
    RewardInput in;
    in.self = ViewObservation(views_[i], spec_.config.table, row, features_[i], scaled_, spec_.observation);
    in.features = features_[i];
    in.dynamic_obstacles = obstacle_pos;
    in.dynamic_radii = obstacle_radii;
    in.reached_goal = arrived[i];
    in.collided = collided[i];
    rewards_[i] = static_cast<float>(ComputeReward(in, spec_.config.table, spec_.use_ap).Total());  // eq. (15)
    terminated_[i] = arrived[i] || collided[i];
  }
  truncated_ = world_->done() && world_->status() != TrialStatus::kSuccess;
  Observe();
}

}  // namespace swarmnav
