#include "policy/vec_env.h"

#include <stdexcept>

#include "dist/engine_bytes.h"

#include <algorithm>
#include <cmath>

#include "core/reward.h"
#include "world/scenario.h"

namespace swarmnav {

void PolicyObservation(const SelfState& self, std::span<const Neighbor> candidates, const TableI& table,
                       std::span<float> out, std::vector<NeighborFeature>& features, const ObservationParams& params) {
  features = NeighborFeatures(self, candidates, table, params);
  const Observation obs = BuildObservation(self, features, table, params);
  FlattenObservation(obs, out);
}

namespace {

// `self` and `candidates` in the speed frame k (velocities × k); k = 1 leaves both as they are (no copy).
std::span<const Neighbor> InSpeedFrame(SelfState& self, std::span<const Neighbor> candidates, double k,
                                       std::vector<Neighbor>& scaled) {
  if (k == 1.0) return candidates;
  self.velocity *= k;
  scaled.assign(candidates.begin(), candidates.end());
  for (Neighbor& nb : scaled) nb.velocity *= k;
  return scaled;
}

}  // namespace

SelfState ScaledPolicyObservation(SelfState self, std::span<const Neighbor> candidates, double k,
                                  const TableI& table, std::span<float> out, std::vector<NeighborFeature>& features,
                                  std::vector<Neighbor>& scaled, const ObservationParams& params) {
  PolicyObservation(self, InSpeedFrame(self, candidates, k, scaled), table, out, features, params);
  return self;
}

Vec2 ApplyAction(Vec2 velocity, float ax, float ay, double mu, double clip) {
  const double cx = std::clamp(static_cast<double>(ax), -clip, clip);
  const double cy = std::clamp(static_cast<double>(ay), -clip, clip);
  return velocity + Vec2{cx, cy} * mu;  // eq. (6)
}

VecEnvOptions VecEnvOptions::FromConfig(const PolicyConfig& pc, const StageParams& stage, int threads) {
  VecEnvOptions o;
  o.action_clip = pc.training.action_clip;
  o.collision_penalty = pc.stage_collision_penalty(stage);
  o.collision_margin = pc.stage_collision_margin(stage);
  o.observation = pc.observation;
  o.rl_rvo_reward = pc.training.rl_rvo_reward();
  o.restart_on_collision = pc.training.restart_on_collision();
  o.max_episode_steps = pc.training.max_episode_steps;
  o.stay_on_arrival = pc.training.stay_on_arrival();
  o.obstacle_margin = stage.obstacle_margin;
  o.threads = threads;
  return o;
}

VecEnv::VecEnv(const Config& config, const StageParams& stage, int envs, uint64_t seed, const VecEnvOptions& options)
    : config_(config),
      stage_(stage),
      envs_(envs),
      slots_per_env_(stage.robots_max),
      obs_dim_(kSelfDim + config.table.m * kSurDim),
      threads_(std::clamp(options.threads, 1, std::max(envs, 1))),
      opt_(options),
      frame_(SpeedFrameScale(config.table, config.world.MaxSpeed(config.table.v_max))),
      rng_(seed),
      pool_(threads_) {
  config_.world.collision_margin = opt_.collision_margin;
  config_.world.obstacle_margin = opt_.obstacle_margin;
  scratch_.resize(threads_);
  world_stats_.resize(envs_);
  finished_.assign(envs_, 0);
  worlds_.resize(envs_);
  obs_.assign(static_cast<size_t>(slots()) * obs_dim_, 0.0f);
  active_.assign(slots(), 0);
  returns_.assign(slots(), 0.0);
  episode_steps_.assign(slots(), 0);
  for (int e = 0; e < envs_; ++e) Reset(e);
}

VecEnv::~VecEnv() = default;

void VecEnv::StepBlock(int begin, int end, int thread) {
  // Contiguous blocks of worlds per thread, so the threads write disjoint stretches of the slot arrays.
  for (int e = begin; e < end; ++e) {
    world_stats_[e] = EpisodeStats{};
    finished_[e] = StepWorld(e, step_actions_, *step_rewards_, *step_dones_, world_stats_[e], scratch_[thread]);
  }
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
    episode_steps_[s] = 0;
  }
  ObserveWorld(e, scratch_[0]);
}

void VecEnv::PerceiveForObservation(const World& w, int k, std::vector<Neighbor>& candidates) const {
  // Eq. (4) keeps the m nearest: only those are needed (the same ones, in the same order, as from every
  // candidate in range). The highest-risk selection ranks every candidate in range.
  if (opt_.observation.selection == NeighborSelection::kNearest)
    w.PerceiveNearest(k, config_.table.m, candidates);
  else
    w.Perceive(k, candidates);
}

void VecEnv::ObserveWorld(int e, Scratch& sc) {
  const World& w = *worlds_[e];
  for (int k = 0; k < slots_per_env_; ++k) {
    const int s = e * slots_per_env_ + k;
    std::span<float> out(obs_.data() + static_cast<size_t>(s) * obs_dim_, obs_dim_);
    if (!active_[s]) {
      std::fill(out.begin(), out.end(), 0.0f);
      continue;
    }
    PerceiveForObservation(w, k, sc.candidates);
    ScaledPolicyObservation(w.Self(k), sc.candidates, frame_, config_.table, out, sc.features, sc.scaled,
                            opt_.observation);
  }
}

void VecEnv::Step(std::span<const float> actions, std::vector<float>& rewards, std::vector<uint8_t>& dones) {
  rewards.assign(slots(), 0.0f);
  dones.assign(slots(), 0);
  step_actions_ = actions;
  step_rewards_ = &rewards;
  step_dones_ = &dones;
  pool_.Run(envs_, [this](int begin, int end, int thread) { StepBlock(begin, end, thread); });
  // In world order: the statistics' sums and the resets' draws from rng_ do not depend on the threads.
  for (int e = 0; e < envs_; ++e) {
    const EpisodeStats& ws = world_stats_[e];
    stats_.episodes += ws.episodes;
    stats_.successes += ws.successes;
    stats_.robots += ws.robots;
    stats_.arrived += ws.arrived;
    stats_.collided += ws.collided;
    stats_.return_sum += ws.return_sum;
    if (finished_[e]) Reset(e);
  }
}

bool VecEnv::StepWorld(int e, std::span<const float> actions, std::vector<float>& rewards,
                       std::vector<uint8_t>& dones, EpisodeStats& stats, Scratch& sc) {
  const TableI& t = config_.table;
  World& w = *worlds_[e];
  const int n = static_cast<int>(w.robots().size());
  sc.velocities.assign(n, Vec2{});
  for (int k = 0; k < n; ++k) {
    const int s = e * slots_per_env_ + k;
    if (active_[s])
      sc.velocities[k] = ApplyAction(w.robots()[k].velocity * frame_, actions[2 * s], actions[2 * s + 1], t.mu,
                                     opt_.action_clip) /
                         frame_;
  }
  if (opt_.rl_rvo_reward) {
    // RL-RVO's reward is taken before the step, on the velocity each robot commands (clamped as the world
    // will clamp it), in the policy's speed frame.
    sc.pre_rewards.assign(n, 0.0f);
    for (int k = 0; k < n; ++k) {
      if (!active_[e * slots_per_env_ + k]) continue;
      w.Perceive(k, sc.candidates);
      SelfState self = w.Self(k);
      const std::span<const Neighbor> seen = InSpeedFrame(self, sc.candidates, frame_, sc.scaled);
      const Vec2 command = World::ClampVelocity(sc.velocities[k] * frame_, t);
      sc.pre_rewards[k] = static_cast<float>(RlRvoStepReward(self, command, seen, t));
    }
  }
  const StepEvents ev = w.Step(sc.velocities);
  const bool timeout = w.time() >= w.scenario().time_limit - 1e-9;
  sc.obstacle_pos.clear();
  sc.obstacle_radii.clear();
  for (const DynamicObstacle& o : w.dynamic_obstacles()) {
    sc.obstacle_pos.push_back(o.position);
    sc.obstacle_radii.push_back(o.radius);
  }
  // Robots restarted at their start this step (on_collision = restart, or the episode step limit), before
  // anyone observes, so every observation sees them where they now are.
  // Per robot: collided at this step / its episode cut by the step limit (the flags, not the world,
  // since a respawn clears the world's).
  sc.collided.assign(n, 0);
  sc.cut.assign(n, 0);
  for (int k : ev.collided) sc.collided[k] = 1;
  for (int k = 0; k < n; ++k) {
    const int s = e * slots_per_env_ + k;
    if (!active_[s]) continue;
    sc.cut[k] = opt_.max_episode_steps > 0 && episode_steps_[s] + 1 >= opt_.max_episode_steps;
    if (opt_.restart_on_collision && !timeout && (sc.collided[k] || sc.cut[k])) w.Respawn(k);
  }
  const bool all_arrived = opt_.stay_on_arrival && std::all_of(w.robots().begin(), w.robots().end(),
                                                               [](const Robot& r) { return r.arrived; });
  bool any_active = false;
  for (int k = 0; k < n; ++k) {
    const int s = e * slots_per_env_ + k;
    if (!active_[s]) continue;
    const bool arrived = std::find(ev.arrived.begin(), ev.arrived.end(), k) != ev.arrived.end();
    const bool collided = sc.collided[k], cut = sc.cut[k];
    std::span<float> out(obs_.data() + static_cast<size_t>(s) * obs_dim_, obs_dim_);
    PerceiveForObservation(w, k, sc.candidates);
    RewardInput in;
    in.self = ScaledPolicyObservation(w.Self(k), sc.candidates, frame_, t, out, sc.features, sc.scaled,
                                      opt_.observation);
    double r;
    if (opt_.rl_rvo_reward) {
      r = sc.pre_rewards[k];
    } else {
      in.features = sc.features;
      in.dynamic_obstacles = sc.obstacle_pos;
      in.dynamic_radii = sc.obstacle_radii;
      in.reached_goal = arrived;
      in.collided = collided;
      RewardTerms terms = ComputeReward(in, t, stage_.use_ap);
      if (collided && opt_.collision_penalty > 0) terms.collision = -opt_.collision_penalty;
      r = terms.Total();  // eq. (15)
    }
    rewards[s] = static_cast<float>(r);
    returns_[s] += r;
    ++episode_steps_[s];
    const bool restarted = opt_.restart_on_collision && !timeout && (collided || cut);
    // Under on_arrival = stay an arrival is no episode end: the robot waits at its goal, rewarded, until
    // the world's episode ends (every robot at its goal, or the time limit).
    const bool ends = (arrived && !opt_.stay_on_arrival) || collided || timeout || cut || all_arrived;
    if (ends) {
      dones[s] = 1;
      stats.robots += 1;
      stats.arrived += opt_.stay_on_arrival ? w.robots()[k].arrived : arrived;
      stats.collided += collided;
      stats.return_sum += returns_[s];
      returns_[s] = 0.0;
      episode_steps_[s] = 0;
      if (!restarted) active_[s] = 0;
    }
    if (active_[s]) any_active = true;
  }
  if (any_active) return false;
  stats.episodes += 1;
  stats.successes += w.status() == TrialStatus::kSuccess;
  return true;
}

EpisodeStats VecEnv::TakeStats() {
  EpisodeStats s = stats_;
  stats_ = EpisodeStats{};
  return s;
}

namespace {
constexpr unsigned long long kVecEnvStateVersion = 1;
}  // namespace

bool VecEnv::SaveState(std::string& out) const {
  dist::ByteWriter w;
  w.Put(kVecEnvStateVersion).Put(envs_).Put(slots_per_env_).Put(obs_dim_);
  dist::PutEngine(w, rng_);
  for (const auto& world : worlds_) world->SaveState(w);
  for (float x : obs_) w.Put(x);
  for (uint8_t a : active_) w.Put(a);
  for (double r : returns_) w.Put(r);
  for (int k : episode_steps_) w.Put(k);
  w.Put(stats_.episodes).Put(stats_.successes).Put(stats_.robots).Put(stats_.arrived).Put(stats_.collided)
      .Put(stats_.return_sum);
  out = w.bytes();
  return true;
}

void VecEnv::LoadState(const std::string& state) {
  dist::ByteReader in(state);
  try {
    if (in.Get<unsigned long long>() != kVecEnvStateVersion) throw std::runtime_error("unknown version");
    const int envs = in.Get<int>(), per_env = in.Get<int>(), dim = in.Get<int>();
    if (envs != envs_ || per_env != slots_per_env_ || dim != obs_dim_)
      throw std::runtime_error("saved for " + std::to_string(envs) + " worlds of " + std::to_string(per_env) +
                               " slots and observations of " + std::to_string(dim) + ", this stage has " +
                               std::to_string(envs_) + ", " + std::to_string(slots_per_env_) + " and " +
                               std::to_string(obs_dim_));
    const std::mt19937_64 engine = dist::GetEngine(in);
    for (auto& world : worlds_) world->LoadState(in);
    std::vector<float> obs(obs_.size());
    for (float& x : obs) {
      x = in.Get<float>();
      if (!std::isfinite(x)) throw std::runtime_error("an observation is not finite");
    }
    std::vector<uint8_t> active(active_.size());
    for (uint8_t& a : active) a = in.Get<uint8_t>();
    std::vector<double> returns(returns_.size());
    for (double& r : returns) {
      r = in.Get<double>();
      if (!std::isfinite(r)) throw std::runtime_error("a slot's return is not finite");
    }
    std::vector<int> steps(episode_steps_.size());
    for (int& k : steps) k = in.Get<int>();
    EpisodeStats stats;
    stats.episodes = in.Get<int>();
    stats.successes = in.Get<int>();
    stats.robots = in.Get<int>();
    stats.arrived = in.Get<int>();
    stats.collided = in.Get<int>();
    stats.return_sum = in.Get<double>();
    if (!in.done()) throw std::runtime_error("bytes left over");
    for (int e = 0; e < envs_; ++e)  // a slot acts only for a robot its world has
      for (int k = 0; k < slots_per_env_; ++k)
        if (active[static_cast<size_t>(e) * slots_per_env_ + k] && k >= static_cast<int>(worlds_[e]->robots().size()))
          throw std::runtime_error("an active slot without its robot");
    rng_ = engine;
    obs_ = std::move(obs);
    active_ = std::move(active);
    returns_ = std::move(returns);
    episode_steps_ = std::move(steps);
    stats_ = stats;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("environment state: ") + e.what());
  }
}

}  // namespace swarmnav
