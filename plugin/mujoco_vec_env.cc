#include "plugin/mujoco_vec_env.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "core/data_path.h"
#include "core/parallel.h"
#include "core/reward.h"
#include "plugin/engine_plugin.h"
#include "plugin/mujoco_host.h"
#include "plugin/rollout.h"
#include "policy/policy_planner.h"
#include "sim/mj_model.h"
#include "sim/step_check.h"

namespace swarmnav {
namespace {

// The brain's planner during training: the velocity of eq. (6) from the action PPO sampled
// (ViewVelocity, PolicyPlanner's own step); a parked car (episode over) gets 0.
class ActionPlanner final : public Planner {
 public:
  ActionPlanner(const TableI& table, double clip) : table_(table), clip_(clip) {}
  std::string name() const override { return "swarmnav (training)"; }
  void Plan(std::span<const LocalView> views, std::span<Vec2> velocities) override {
    for (size_t i = 0; i < views.size(); ++i) {
      if (i >= actions.size() / 2 || parked[i]) {
        velocities[i] = {};
        continue;
      }
      velocities[i] = ViewVelocity(views[i], table_, actions[2 * i], actions[2 * i + 1], clip_);
    }
  }
  std::vector<float> actions;   // 2 per car
  std::vector<uint8_t> parked;  // per car

 private:
  TableI table_;
  double clip_;
};

constexpr double kDefaultTimeLimit = kDefaultRolloutSeconds;

}  // namespace

struct MujocoVecEnv::World {
  std::string scene;
  MjModelPtr model;
  MjDataPtr data;
  MujocoHost* host = nullptr;  // the scene's engine plugin host for `data` (split control)
  ActionPlanner* planner = nullptr;  // owned by the host's brain
  std::mt19937_64 rng;
  std::map<std::string, int> agent_index;
  StepMonitor monitor;
  double t0 = 0.0, time_limit = 0.0;
  uint64_t seed = 0;    // of the current episode
  int episodes = 0;     // started episodes
  int episode_arrived = 0;  // cars of the current episode that arrived without a collision
  bool stopped = false; // EnvRequest::episodes_per_world reached
  std::vector<uint8_t> arrived, touched;  // per car, this control period
  std::vector<double> returns;
  EpisodeStats stats;   // of this step, merged in world order
  // Scratch.
  std::vector<Neighbor> scaled;
  std::vector<NeighborFeature> features;
  std::vector<ContactRecord> contacts;
  std::vector<Vec2> pedestrians;
  std::vector<double> pedestrian_radii;
};

MujocoVecEnv::MujocoVecEnv(const PolicyConfig& pc, const StageParams& stage, const EnvRequest& request)
    : pc_(pc), stage_(stage), request_(request), obs_dim_(kSelfDim + pc.base.table.m * kSurDim) {
  if (stage.scenes.empty()) throw InputError("stage " + stage.name + ": scenes: none");
  if (request.envs < 1) throw InputError("stage " + stage.name + ": envs must be >= 1");
  for (int e = 0; e < request.envs; ++e) worlds_.push_back(std::make_unique<World>());
  std::mt19937_64 seeds(request.seed);
  for (int e = 0; e < request.envs; ++e) {
    World& w = *worlds_[e];
    const std::string& name = stage.scenes[e % stage.scenes.size()];
    w.scene = ResolveDataPath(name);
    HostOptions ho;
    ho.source = w.scene;
    ho.options = stage.scene_options;
    const TableI table = pc.base.table;
    const double clip = pc.training.action_clip;
    ho.planner_factory = [&w, table, clip](const PluginConfig&) {
      auto p = std::make_unique<ActionPlanner>(table, clip);
      w.planner = p.get();
      return p;
    };
    w.model = LoadEngineModel(w.scene, ho);
    w.data = MakeEngineData(w.model.get(), ho);
    w.host = EnginePluginHost(w.model.get(), w.data.get());
    // The policy's actions come between perception and planning: mj_step1, the actions, FinishControl,
    // mj_step2 (BeginStep / EndStep below).
    w.host->SetSplitControl(true);
    const PluginConfig& cfg = w.host->config();
    const int n = static_cast<int>(cfg.agents.size());
    if (n == 0) throw InputError(w.scene + ": swarmnav/agents: no cars to train");
    cars_per_world_ = std::max(cars_per_world_, n);
    w.time_limit = cfg.time_limit > 0.0 ? cfg.time_limit : kDefaultTimeLimit;
    for (int i = 0; i < n; ++i) w.agent_index[cfg.agents[i].name] = i;
    for (int k = 0; k < w.host->pedestrians(); ++k) w.pedestrian_radii.push_back(w.host->PedestrianRadius(k));
    w.rng.seed(seeds());
  }
  obs_.assign(static_cast<size_t>(slots()) * obs_dim_, 0.0f);
  active_.assign(slots(), 0);
  for (int e = 0; e < request.envs; ++e) StartEpisode(e);
}

namespace {

// A physics step in two halves around the policy's actions: mj_step1 runs the plugin (on a control step
// it stops after perception: true, the views are fresh), EndStep finishes the control step with the
// planner's actions and runs mj_step2.
template <class World>
bool BeginStep(World& w) {
  mj_step1(w.model.get(), w.data.get());
  return w.host->control_pending();
}
template <class World>
void EndStep(World& w) {
  if (w.host->control_pending()) w.host->FinishControl();
  mj_step2(w.model.get(), w.data.get());
}

}  // namespace

void MujocoVecEnv::StartEpisode(int e) {
  World& w = *worlds_[e];
  const int n = static_cast<int>(w.host->config().agents.size());
  for (int i = 0; i < cars_per_world_; ++i) active_[slot(e, i)] = 0;
  if (request_.episodes_per_world > 0 && w.episodes >= request_.episodes_per_world) {
    w.stopped = true;
    std::fill(obs_.begin() + static_cast<size_t>(slot(e, 0)) * obs_dim_,
              obs_.begin() + static_cast<size_t>(slot(e, cars_per_world_)) * obs_dim_, 0.0f);
    return;
  }
  ++w.episodes;
  const uint64_t seed = w.seed = w.rng();
  const double friction = std::uniform_real_distribution<double>(stage_.friction_min, stage_.friction_max)(w.rng);
  const double mass = std::uniform_real_distribution<double>(stage_.mass_min, stage_.mass_max)(w.rng);
  w.host->ScaleDynamics(w.model.get(), friction, mass);
  ResetEngineRun(w.model.get(), w.data.get(), seed);
  w.monitor.Reset(w.data.get());
  w.t0 = w.data->time;
  w.arrived.assign(n, 0);
  w.touched.assign(n, 0);
  w.returns.assign(n, 0.0);
  w.episode_arrived = 0;
  w.planner->parked.assign(n, 0);
  w.planner->actions.assign(2 * n, 0.0f);
  for (int i = 0; i < n; ++i) active_[slot(e, i)] = 1;
  BeginStep(w);  // Reset scheduled a control step now: perception runs, the views are fresh
  Observe(e, nullptr, nullptr);
}

// The observation of every active car from its view (as PolicyPlanner builds it) and, after a step, its
// reward and episode end.
void MujocoVecEnv::Observe(int e, std::vector<float>* rewards, std::vector<uint8_t>* dones) {
  World& w = *worlds_[e];
  const TableI& t = pc_.base.table;
  const int n = static_cast<int>(w.host->config().agents.size());
  const bool timeout = w.data->time - w.t0 >= w.time_limit - 1e-9;
  w.pedestrians.clear();
  for (int k = 0; k < w.host->pedestrians(); ++k) w.pedestrians.push_back(w.host->PedestrianPosition(k));
  for (int i = 0; i < n; ++i) {
    const int s = slot(e, i);
    std::span<float> out(obs_.data() + static_cast<size_t>(s) * obs_dim_, obs_dim_);
    if (!active_[s]) {
      std::fill(out.begin(), out.end(), 0.0f);
      continue;
    }
    const LocalView& v = w.host->brain().view(i);
    RewardInput in;
    in.self = ViewObservation(v, t, out, w.features, w.scaled, pc_.observation);
    if (!rewards) continue;
    in.features = w.features;
    in.dynamic_obstacles = w.pedestrians;
    in.dynamic_radii = w.pedestrian_radii;
    in.reached_goal = w.arrived[i];
    in.collided = w.touched[i];
    RewardTerms terms = ComputeReward(in, t, stage_.use_ap);
    const double penalty = pc_.stage_collision_penalty(stage_);
    if (in.collided && penalty > 0) terms.collision = -penalty;
    const double r = terms.Total();  // eq. (15)
    (*rewards)[s] = static_cast<float>(r);
    w.returns[i] += r;
    if (in.reached_goal || in.collided || timeout) {
      (*dones)[s] = 1;
      active_[s] = 0;
      w.planner->parked[i] = 1;
      w.stats.robots += 1;
      w.stats.arrived += in.reached_goal && !in.collided;
      w.episode_arrived += in.reached_goal && !in.collided;
      w.stats.collided += in.collided;
      w.stats.return_sum += w.returns[i];
    }
  }
}

void MujocoVecEnv::StepWorld(int e, std::span<const float> actions, std::vector<float>& rewards,
                             std::vector<uint8_t>& dones) {
  World& w = *worlds_[e];
  w.stats = {};
  if (w.stopped) return;
  const PluginConfig& cfg = w.host->config();
  const int n = static_cast<int>(cfg.agents.size());
  for (int i = 0; i < n; ++i) {
    w.planner->actions[2 * i] = actions[2 * slot(e, i)];
    w.planner->actions[2 * i + 1] = actions[2 * slot(e, i) + 1];
  }
  std::fill(w.arrived.begin(), w.arrived.end(), 0);
  std::fill(w.touched.begin(), w.touched.end(), 0);
  const double goal2 = cfg.goal_radius * cfg.goal_radius;
  bool failed = false;  // the physics reported a problem (a NaN reset, a full contact buffer)
  for (;;) {
    EndStep(w);
    failed = !w.monitor.Check(w.model.get(), w.data.get()).empty();
    for (int i = 0; i < n; ++i)
      if (active_[slot(e, i)] && NormSq(w.host->TruePose(i).position - cfg.agents[i].goal) <= goal2) w.arrived[i] = 1;
    w.host->Contacts(w.contacts);
    for (const ContactRecord& c : w.contacts) {
      w.touched[c.agent] = 1;
      const auto other = w.agent_index.find(c.other);
      if (other != w.agent_index.end()) w.touched[other->second] = 1;
    }
    const bool timeout = w.data->time - w.t0 >= w.time_limit - 1e-9;
    if (BeginStep(w) || timeout || failed) break;
  }
  // Touches of cars already parked (arrived or collided) are no new events.
  for (int i = 0; i < n; ++i)
    if (!active_[slot(e, i)]) w.touched[i] = w.arrived[i] = 0;
  Observe(e, &rewards, &dones);
  bool any_active = false;
  for (int i = 0; i < n; ++i) {
    const int s = slot(e, i);
    if (active_[s] && failed) {  // cut: the robot's episode ends here, as a failure
      dones[s] = 1;
      active_[s] = 0;
      w.stats.robots += 1;
      w.stats.return_sum += w.returns[i];
    }
    any_active |= active_[s] != 0;
  }
  if (any_active) return;
  w.stats.episodes = 1;
  w.stats.successes = !failed && w.episode_arrived == n;
}

void MujocoVecEnv::Step(std::span<const float> actions, std::vector<float>& rewards, std::vector<uint8_t>& dones) {
  rewards.assign(slots(), 0.0f);
  dones.assign(slots(), 0);
  std::vector<size_t> items(worlds_.size());
  for (size_t e = 0; e < items.size(); ++e) items[e] = e;
  ParallelFor(items, request_.threads, [&] {
    return [&](size_t e) { StepWorld(static_cast<int>(e), actions, rewards, dones); };
  });
  for (size_t e = 0; e < worlds_.size(); ++e) {
    const EpisodeStats& ws = worlds_[e]->stats;
    stats_.robots += ws.robots;
    stats_.arrived += ws.arrived;
    stats_.collided += ws.collided;
    stats_.return_sum += ws.return_sum;
    if (ws.episodes) {
      stats_.episodes += 1;
      stats_.successes += ws.successes;
      StartEpisode(static_cast<int>(e));
    }
  }
}

MujocoVecEnv::~MujocoVecEnv() = default;

const MujocoHost& MujocoVecEnv::host(int world) const { return *worlds_[world]->host; }
const mjModel* MujocoVecEnv::model(int world) const { return worlds_[world]->model.get(); }
mjData* MujocoVecEnv::data(int world) const { return worlds_[world]->data.get(); }
uint64_t MujocoVecEnv::episode_seed(int world) const { return worlds_[world]->seed; }

std::unique_ptr<RolloutEnv> MakeMujocoVecEnv(const PolicyConfig& config, const StageParams& stage, const EnvRequest& request) {
  return std::make_unique<MujocoVecEnv>(config, stage, request);
}

}  // namespace swarmnav
