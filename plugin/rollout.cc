#include "plugin/rollout.h"

#include "eval/output_schema.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/parallel.h"
#include "keys/key_reader.h"
#include "keys/scene_settings.h"
#include "dist/bytes.h"
#include "dist/job.h"
#include "eval/report.h"
#include "planners/registry.h"
#include "plugin/engine_plugin.h"
#include "plugin/mujoco_host.h"
#include "sim/mj_model.h"
#include "sim/step_check.h"

namespace swarmnav {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The run seed is the command's (--seed, --seeds / --first-seed): a seed in --set would make every run
// of a multi-seed command the same one under different labels.
void CheckRolloutOptions(const RolloutOptions& o) {
  const SceneKey& run_seed = KeyOf(&SceneSettings::seed);
  CustomKeys set;  // what --set holds, parsed as the host parses it (ApplyOptions: seed is run_seed)
  ApplyOptions(o.extra_options, set);
  if (set.Has(run_seed.Full())) {
    const std::string key = o.extra_options.find(run_seed.name) != std::string::npos ? run_seed.name : run_seed.PluginAttribute();
    throw InputError("--set " + key + "=...: the run seed is given by --seed (or --seeds / --first-seed), not by --set");
  }
  if (!(o.seconds >= 0.0) || !std::isfinite(o.seconds))
    throw InputError("--seconds must be > 0 (or 0: the scene's " + KeyOf(&SceneSettings::time_limit).Full() + ")");
}

// The run's options for the scene's own swarmnav.swarm instance: seed, planner, policy, --set.
HostOptions RolloutHostOptions(const RolloutOptions& o) {
  HostOptions ho;
  ho.source = o.scene;
  ho.planner_factory = o.planner_factory;
  ho.threads = o.threads;
  ho.options = "seed=" + std::to_string(o.seed);
  if (!o.planner.empty()) ho.options += ";planner=" + o.planner;
  if (!o.policy.empty()) ho.options += ";policy=" + o.policy;
  if (!o.extra_options.empty()) ho.options += ";" + o.extra_options;
  return ho;
}

// One rollout's bookkeeping between physics steps: the result so far and what the next step's
// records depend on (last positions, contacts seen, goals reached).
class RolloutRecord {
 public:
  RolloutRecord(const RolloutOptions& o, const MujocoHost& host, double t0)
      : host_(host), cfg_(host.config()), n_(static_cast<int>(cfg_.agents.size())), t0_(t0),
        goal2_(cfg_.goal_radius * cfg_.goal_radius), last_(n_), positions_(n_),
        pedestrian_positions_(host.pedestrians()), last_pedestrian_(host.pedestrians()),
        last_heading_(host.pedestrians(), 0.0) {
    r_.time_limit = o.seconds > 0.0 ? o.seconds : cfg_.time_limit > 0.0 ? cfg_.time_limit : kDefaultRolloutSeconds;
    r_.scene = o.scene;
    r_.planner = host.brain().planner().name();
    if (const PlannerInfo* p = FindPlanner(cfg_.planner); p && p->learned)
      r_.policy = cfg_.policy.empty() ? p->default_checkpoint : cfg_.policy;
    r_.seed = o.seed;
    r_.threads = o.threads;
    r_.min_separation = kInfinity;
    r_.min_pedestrian_separation = kInfinity;
    r_.agents.resize(n_);
    for (int i = 0; i < n_; ++i) r_.agents[i].name = cfg_.agents[i].name;
    for (int i = 0; i < n_; ++i) agent_index_[cfg_.agents[i].name] = i;
    for (int k = 0; k < host.pedestrians(); ++k) r_.pedestrians.push_back(host.PedestrianName(k));
  }

  RolloutResult& result() { return r_; }
  bool all_reached() const { return reached_ == n_; }

  // After a control step: its compute time, each car's safety action and state, each pedestrian's.
  void RecordControlStep(double t) {
    compute_sum_ += host_.last_control_seconds();
    r_.compute_ms_max = std::max(r_.compute_ms_max, 1e3 * host_.last_control_seconds());
    ++r_.control_steps;
    const auto& cm = host_.measurements();
    for (int i = 0; i < n_; ++i) {
      switch (host_.brain().agent(i).safety().action()) {
        case SafetyAction::kPass: break;
        case SafetyAction::kAdjusted: ++r_.agents[i].safety_adjusted; break;
        case SafetyAction::kBraking: ++r_.agents[i].safety_braking; break;
        case SafetyAction::kRecovering: ++r_.agents[i].safety_recovering; break;
      }
      const Vec2 cmd = host_.brain().velocity_command(i);
      const AckermannCommand& ack = host_.commands()[i];
      // The state the controller saw (sensor time, before this step's integration).
      r_.trajectory.push_back({cm[i].time, i, cm[i].pose.position.x, cm[i].pose.position.y, cm[i].pose.heading,
                               cmd.x, cmd.y, cm[i].velocity.x, cm[i].velocity.y, ack.speed, ack.steering, false,
                               host_.brain().agent(i).safety().action()});
    }
    const double period = 1.0 / cfg_.control_rate;
    for (int k = 0; k < host_.pedestrians(); ++k) {
      const Vec2 p = host_.PedestrianPosition(k);
      const Vec2 v = r_.control_steps > 1 ? (p - last_pedestrian_[k]) / period : Vec2{};
      const double heading = Norm(v) > 1e-6 ? Angle(v) : (r_.control_steps > 1 ? last_heading_[k] : 0.0);
      r_.trajectory.push_back({cm.empty() ? t : cm[0].time, k, p.x, p.y, heading, 0, 0, v.x, v.y, 0, 0, true});
      last_pedestrian_[k] = p;
      last_heading_[k] = heading;
    }
  }

  // After every step: path lengths, goals reached, the smallest separations.
  void TrackCars(double t) {
    for (int i = 0; i < n_; ++i) positions_[i] = host_.TruePose(i).position;
    for (int k = 0; k < host_.pedestrians(); ++k) pedestrian_positions_[k] = host_.PedestrianPosition(k);
    // The smallest distance, a square root only where it can be below the smallest so far (the slack
    // keeps the squared test below the one that decides): the same minimum.
    auto closer = [](double& best, Vec2 d) {
      const double d2 = NormSq(d);
      if (std::isfinite(best) && d2 > best * best * (1.0 + 1e-9) + 1e-300) return;
      best = std::min(best, Norm(d));
    };
    for (int i = 0; i < n_; ++i) {
      const Vec2 p = positions_[i];
      // Path length sampled at the control rate: per physics step, the chassis' mm-scale vibration on
      // its wheels would add up to more than the distance travelled.
      // The path ends at the goal: a parked car's braking and settling are not part of it.
      if (host_.controlled_last_step() && !r_.agents[i].reached) {
        if (r_.control_steps > 1) r_.agents[i].path_length += Norm(p - last_[i]);  // xpos is valid after step 1
        last_[i] = p;
      }
      if (!r_.agents[i].reached && NormSq(p - cfg_.agents[i].goal) <= goal2_) {
        r_.agents[i].reached = true;
        r_.agents[i].path_length += Norm(p - last_[i]);
        last_[i] = p;
        r_.agents[i].arrival_time = t - t0_;
        r_.events.push_back({t - t0_, cfg_.agents[i].name, "goal_reached", ""});
        ++reached_;
      }
      for (int j = i + 1; j < n_; ++j) closer(r_.min_separation, p - positions_[j]);
      for (int k = 0; k < host_.pedestrians(); ++k) closer(r_.min_pedestrian_separation, p - pedestrian_positions_[k]);
    }
  }

  // A collision is a contact pair that starts touching after at least kRetouch s apart (contact points
  // flicker while two bodies press on each other). A car-car pair counts once.
  void TrackContacts(double t) {
    constexpr double kRetouch = 0.5;  // [s]
    host_.Contacts(contacts_);
    for (const ContactRecord& c : contacts_) {
      std::string a = cfg_.agents[c.agent].name, b = c.other;
      if (a > b && agent_index_.count(b)) std::swap(a, b);
      const auto key = std::make_pair(a, b);
      auto it = last_touch_.find(key);
      const bool fresh = it == last_touch_.end() || t - it->second > kRetouch;
      last_touch_[key] = t;
      if (!fresh) continue;
      r_.events.push_back({t - t0_, cfg_.agents[c.agent].name, "collision", c.other});
      ++r_.agents[c.agent].collisions;
      if (agent_index_.count(c.other)) ++r_.agents[agent_index_.at(c.other)].collisions;
      ++r_.collisions;
    }
  }

  // The totals, once the run has ended at simulated time `t`.
  RolloutResult Finish(double wall_time, const RolloutProfile& profile, double plugin_seconds, double t) {
    r_.wall_time = wall_time;
    r_.profile = profile;
    r_.plugin_seconds = plugin_seconds;
    r_.sim_time = t - t0_;
    r_.real_time_factor = r_.wall_time > 0.0 ? r_.sim_time / r_.wall_time : 0.0;
    r_.compute_ms_mean = r_.control_steps > 0 ? 1e3 * compute_sum_ / r_.control_steps : 0.0;
    for (AgentResult& a : r_.agents) {
      const double duration = a.reached ? a.arrival_time : r_.sim_time;
      a.average_speed = duration > 0.0 ? a.path_length / duration : 0.0;
    }
    r_.success = reached_ == n_ && r_.collisions == 0;
    return r_;
  }

 private:
  const MujocoHost& host_;
  const PluginConfig& cfg_;
  const int n_;
  const double t0_, goal2_;
  RolloutResult r_;
  int reached_ = 0;
  double compute_sum_ = 0.0;
  std::vector<Vec2> last_, positions_, pedestrian_positions_;  // this step's positions, read once
  std::vector<Vec2> last_pedestrian_;
  std::vector<double> last_heading_;
  std::map<std::pair<std::string, std::string>, double> last_touch_;  // contact pair → last time touching
  std::map<std::string, int> agent_index_;
  std::vector<ContactRecord> contacts_;
};

}  // namespace

RolloutResult RunRollout(const RolloutOptions& o) {
  CheckRolloutOptions(o);
  // The scene's own swarmnav.swarm instance runs the cars inside mj_step; this host of it gives the
  // run's options (seed, planner, --set) as MuJoCo creates the plugin's host, and reads what happened.
  const HostOptions ho = RolloutHostOptions(o);
  MjModelPtr model = LoadEngineModel(o.scene, ho);
  MjDataPtr data = MakeEngineData(model.get(), ho);
  MujocoHost* host = EnginePluginHost(model.get(), data.get());
  const double t0 = data->time;
  RolloutRecord record(o, *host, t0);
  const double time_limit = record.result().time_limit;
  StepMonitor monitor;
  monitor.Reset(data.get());

  const auto wall_start = Clock::now();
  double video = 0.0, bookkeeping = 0.0, stepping = 0.0;  // stepping: all of mj_step, the plugin's work in it too
  if (o.on_step) {
    const auto v0 = Clock::now();
    mj_forward(model.get(), data.get());  // body poses of the initial state for the first frame
    o.on_step(model.get(), data.get());
    video += Seconds(v0, Clock::now());
  }
  while (data->time - t0 < time_limit - 1e-9) {
    const auto s0 = Clock::now();
    mj_step(model.get(), data.get());
    auto after_video = Clock::now();
    stepping += Seconds(s0, after_video);
    if (o.on_step) {
      const auto after_step = after_video;
      o.on_step(model.get(), data.get());
      after_video = Clock::now();
      video += Seconds(after_step, after_video);
    }
    const std::string problem = monitor.Check(model.get(), data.get());
    RolloutResult& r = record.result();
    if (!problem.empty() && r.health.empty()) r.health = problem;
    const double t = data->time;
    if (host->controlled_last_step()) {
      if (o.on_control) o.on_control(data->time - t0);
      if (o.observe) o.observe(*host);
      record.RecordControlStep(t);
    }
    record.TrackCars(t);
    record.TrackContacts(t);
    bookkeeping += Seconds(after_video, Clock::now());  // health check, trajectory rows, goals, contacts
    if (o.stop_when_done && record.all_reached()) break;
  }
  const double wall_time = Seconds(wall_start, Clock::now());
  const HostProfile& hp = host->profile();
  const BrainProfile& bp = host->brain().profile();
  // MuJoCo's own physics: mj_step's time less the plugin's work inside it.
  const RolloutProfile profile = {wall_time, std::max(0.0, stepping - hp.plugin), hp.sensors, hp.measure, bp.perception,
                                  bp.planner, bp.control, hp.pedestrians, bookkeeping, video};
  return record.Finish(wall_time, profile, hp.plugin, data->time);
}

namespace {

void PutRollout(dist::ByteWriter& w, const RolloutResult& r) {
  w.Put(r.scene).Put(r.planner).Put(r.policy).Put(r.seed).Put(r.time_limit).Put(r.sim_time).Put(r.wall_time)
      .Put(r.real_time_factor).Put(r.success).Put(r.collisions).Put(r.min_separation).Put(r.min_pedestrian_separation)
      .Put(r.compute_ms_mean).Put(r.compute_ms_max).Put(r.control_steps).Put(r.health).Put(r.threads).Put(r.profile);
  w.Put(static_cast<unsigned long long>(r.agents.size()));
  for (const AgentResult& a : r.agents)
    w.Put(a.name).Put(a.reached).Put(a.arrival_time).Put(a.path_length).Put(a.average_speed).Put(a.collisions)
        .Put(a.safety_adjusted).Put(a.safety_braking).Put(a.safety_recovering);
  w.Put(static_cast<unsigned long long>(r.events.size()));
  for (const RolloutEvent& e : r.events) w.Put(e.time).Put(e.agent).Put(e.type).Put(e.other);
  w.Put(static_cast<unsigned long long>(r.trajectory.size()));
  for (const RolloutResult::Row& row : r.trajectory) w.Put(row);
  w.Put(static_cast<unsigned long long>(r.pedestrians.size()));
  for (const std::string& p : r.pedestrians) w.Put(p);
}

RolloutResult GetRollout(dist::ByteReader& in) {
  RolloutResult r;
  r.scene = in.GetString();
  r.planner = in.GetString();
  r.policy = in.GetString();
  r.seed = in.Get<uint64_t>();
  r.time_limit = in.Get<double>();
  r.sim_time = in.Get<double>();
  r.wall_time = in.Get<double>();
  r.real_time_factor = in.Get<double>();
  r.success = in.Get<bool>();
  r.collisions = in.Get<int>();
  r.min_separation = in.Get<double>();
  r.min_pedestrian_separation = in.Get<double>();
  r.compute_ms_mean = in.Get<double>();
  r.compute_ms_max = in.Get<double>();
  r.control_steps = in.Get<int>();
  r.health = in.GetString();
  r.threads = in.Get<int>();
  r.profile = in.Get<RolloutProfile>();
  r.agents.resize(in.Get<unsigned long long>());
  for (AgentResult& a : r.agents) {
    a.name = in.GetString();
    a.reached = in.Get<bool>();
    a.arrival_time = in.Get<double>();
    a.path_length = in.Get<double>();
    a.average_speed = in.Get<double>();
    a.collisions = in.Get<int>();
    a.safety_adjusted = in.Get<int>();
    a.safety_braking = in.Get<int>();
    a.safety_recovering = in.Get<int>();
  }
  r.events.resize(in.Get<unsigned long long>());
  for (RolloutEvent& e : r.events) {
    e.time = in.Get<double>();
    e.agent = in.GetString();
    e.type = in.GetString();
    e.other = in.GetString();
  }
  r.trajectory.resize(in.Get<unsigned long long>());
  for (RolloutResult::Row& row : r.trajectory) row = in.Get<RolloutResult::Row>();
  r.pedestrians.resize(in.Get<unsigned long long>());
  for (std::string& p : r.pedestrians) p = in.GetString();
  return r;
}

}  // namespace

std::vector<RolloutResult> RunRollouts(const std::vector<RolloutOptions>& runs, int threads,
                                       const std::function<void(int, int)>& progress) {
  if (threads < 1) throw InputError("--threads: must be >= 1");
  std::vector<RolloutResult> results(runs.size());
  // In an MPI job (dist/job.h) rank r runs r, r + K, ...; every rank then gathers them all.
  const std::vector<size_t> mine = dist::MyShare(runs.size());
  ParallelFor(
      mine, threads, [&] { return [&](size_t j) { results[j] = RunRollout(runs[j]); }; }, progress);
  dist::AllGatherShares(results, PutRollout, GetRollout);
  return results;
}

namespace {

nlohmann::json FiniteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

void WriteRollout(const RolloutResult& r, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create directory (" + ec.message() + ")");
  const std::filesystem::path d(dir);

  std::ostringstream traj;
  traj << std::setprecision(6) << std::fixed;
  traj << CsvSchemaLine("swarmnav.rollout.trajectories.csv") << CsvHeader("swarmnav.rollout.trajectories.csv");
  for (const auto& row : r.trajectory)
    traj << row.time << "," << (row.pedestrian ? r.pedestrians[row.agent] : r.agents[row.agent].name) << ","
         << row.x << "," << row.y << "," << row.heading << "," << row.cmd_vx << "," << row.cmd_vy << "," << row.vx
         << "," << row.vy << "," << row.speed << "," << row.steering << "," << (row.pedestrian ? "pedestrian" : "car")
         << "," << (row.pedestrian ? "" : SafetyActionName(row.safety)) << "\n";

  std::ostringstream ev;
  ev << std::setprecision(4) << std::fixed << CsvSchemaLine("swarmnav.rollout.events.csv") << CsvHeader("swarmnav.rollout.events.csv");
  for (const RolloutEvent& e : r.events) ev << e.time << "," << e.agent << "," << e.type << "," << e.other << "\n";

  nlohmann::json j;
  j["schema"] = "swarmnav.rollout.metrics";
  j["schema_version"] = FindOutputSchema("swarmnav.rollout.metrics").version;
  j["scene"] = r.scene;
  j["planner"] = r.planner;
  j["mujoco_version"] = mj_versionString();
  j["seed"] = r.seed;
  j["success"] = r.success;
  j["collisions"] = r.collisions;
  j["time_limit"] = r.time_limit;
  j["sim_time"] = r.sim_time;
  j["wall_time"] = r.wall_time;
  j["real_time_factor"] = r.real_time_factor;
  j["min_separation"] = FiniteOrNull(r.min_separation);
  j["min_pedestrian_separation"] = FiniteOrNull(r.min_pedestrian_separation);
  j["compute_time_per_control_step_ms"] = {{"mean", r.compute_ms_mean}, {"max", r.compute_ms_max}};
  j["control_steps"] = r.control_steps;
  j["health"] = r.health.empty() ? "ok" : r.health;
  j["threads"] = r.threads;
  const RolloutProfile& p = r.profile;
  j["profile"] = {{"wall_s", p.wall}, {"physics_s", p.physics}, {"sensors_s", p.sensors}, {"measure_s", p.measure},
                  {"perception_s", p.perception}, {"planner_s", p.planner}, {"control_s", p.control},
                  {"pedestrians_s", p.pedestrians}, {"bookkeeping_s", p.bookkeeping}, {"video_s", p.video},
                  {"unaccounted_s", p.unaccounted()}};
  j["agents"] = nlohmann::json::array();
  for (const AgentResult& a : r.agents)
    j["agents"].push_back({{"name", a.name},
                           {"reached", a.reached},
                           {"arrival_time", a.reached ? nlohmann::json(a.arrival_time) : nlohmann::json(nullptr)},
                           {"path_length", a.path_length},
                           {"average_speed", a.average_speed},
                           {"collisions", a.collisions},
                           {"safety_steps", {{"adjusted", a.safety_adjusted},
                                             {"braking", a.safety_braking},
                                             {"recovering", a.safety_recovering}}}});
  // The three files of a run as one unit (eval/report.h): a kill never leaves them from two runs.
  WriteFilesAtomic({{(d / "trajectories.csv").string(), traj.str()},
                    {(d / "events.csv").string(), ev.str()},
                    {(d / "metrics.json").string(), j.dump(2) + "\n"}});
}

}  // namespace swarmnav
