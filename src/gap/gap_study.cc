#include "gap/gap_study.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/config.h"
#include "core/parallel.h"
#include "keys/scene_settings.h"
#include "eval/evaluation.h"
#include "eval/output_schema.h"
#include "eval/report.h"
#include "plot/trajectory_plot.h"
#include "plugin/mujoco_host.h"
#include "plugin/plugin_config.h"
#include "plugin/rollout.h"
#include "sim/custom_section.h"
#include "sim/mj_model.h"
#include "sim/scene_config.h"
#include "world/world.h"

namespace swarmnav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNearMover = 3.0;  // a true mover this close to a car should be tracked [m]
constexpr double kMatch = 0.3;      // a track this close to it is its track [m]

std::string Stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// What every run of a scene shares, read once: the arena, the static obstacles (as plots draw them) and
// the pedestrians' radii.
struct SceneGeometry {
  double map_size = 0.0;
  std::vector<StaticObstacle> statics;
  std::vector<double> pedestrian_radius;
};

SceneGeometry ReadGeometry(const std::string& scene) {
  MjModelPtr m = LoadModel(scene);
  const SceneConfig sc = SceneConfig::FromModel(m.get(), scene);
  SceneGeometry g;
  g.map_size = sc.map_size;
  g.statics = StaticObstaclesOfScene(m.get(), sc.static_obstacles, scene);
  for (const std::string& p : sc.pedestrians)
    g.pedestrian_radius.push_back(BodyRadius(m.get(), mj_name2id(m.get(), mjOBJ_BODY, p.c_str())));
  return g;
}

double Mean(double sum, int n) { return n > 0 ? sum / n : kNaN; }

// Arrival, path and speed means over the arrived cars.
void Finish(GapRunMetrics& out, const std::vector<bool>& arrived, const std::vector<double>& arrival,
            const std::vector<double>& path) {
  double t = 0.0, l = 0.0, v = 0.0;
  for (size_t i = 0; i < arrived.size(); ++i)
    if (arrived[i]) {
      t += arrival[i];
      l += path[i];
      v += arrival[i] > 0.0 ? path[i] / arrival[i] : 0.0;
    }
  out.arrival_time = Mean(t, out.arrived);
  out.path_length = Mean(l, out.arrived);
  out.avg_speed = Mean(v, out.arrived);
}

// The MuJoCo run's metrics and paths.
GapRunMetrics FromRollout(const RolloutResult& r) {
  GapRunMetrics m;
  m.cars = static_cast<int>(r.agents.size());
  m.paths.resize(m.cars);
  std::vector<bool> arrived;
  std::vector<double> arrival, path;
  for (const AgentResult& a : r.agents) {
    m.arrived += a.reached;
    m.collided += a.collisions > 0;
    arrived.push_back(a.reached);
    arrival.push_back(a.arrival_time);
    path.push_back(a.path_length);
  }
  for (const RolloutResult::Row& row : r.trajectory)
    if (!row.pedestrian) m.paths[row.agent].push_back({row.x, row.y});
  m.success = r.success;
  m.min_separation = std::isfinite(r.min_separation) ? r.min_separation : kNaN;
  Finish(m, arrived, arrival, path);
  return m;
}

TwoDEpisode TwoDEpisodeOf(const RolloutResult& r, const PluginConfig& pc, const SceneGeometry& g, bool holonomic) {
  const int n = static_cast<int>(pc.agents.size());
  TwoDEpisode e;
  Scenario& s = e.scenario;
  s.layout = "mujoco";
  s.map_size = g.map_size > 0.0 ? g.map_size : 1e4;
  s.time_limit = r.time_limit;
  s.robots.resize(n);
  std::vector<bool> placed(n, false);
  std::vector<std::vector<Vec2>> tracks(r.pedestrians.size());
  for (const RolloutResult::Row& row : r.trajectory) {
    if (row.pedestrian) {
      tracks[row.agent].push_back({row.x, row.y});
    } else if (!placed[row.agent]) {
      Robot& rb = s.robots[row.agent];
      rb.position = rb.start = {row.x, row.y};
      rb.heading = row.heading;
      placed[row.agent] = true;
    }
  }
  Config& cfg = e.config;
  cfg = pc.planner_config;
  // The car as a disc of its half-length (the safety filter's rectangle, 0.15 m for the shipped car):
  // the training world's 0.2 m robots would already overlap at the corridor's starts, 0.35 m apart.
  cfg.world.robot_radius = pc.safety.half_length;
  for (int i = 0; i < n; ++i) {
    s.robots[i].goal = pc.agents[i].goal;
    s.robots[i].radius = cfg.world.robot_radius;
  }
  for (size_t k = 0; k < tracks.size(); ++k) {
    if (tracks[k].empty()) continue;
    DynamicObstacle o;
    o.track = tracks[k];
    o.position = o.track.front();
    o.radius = k < g.pedestrian_radius.size() ? g.pedestrian_radius[k] : cfg.world.obstacle_radius;
    s.dynamic_obstacles.push_back(o);
  }
  s.static_obstacles = g.statics;
  cfg.world.dt = 1.0 / pc.control_rate;
  cfg.world.dynamics = holonomic ? "holonomic" : "ackermann";
  cfg.world.car_max_speed = pc.car.max_speed;
  cfg.world.car_max_yaw_rate = pc.car.max_yaw_rate;
  cfg.world.car_max_accel = pc.car.max_accel;
  cfg.world.car_wheelbase = pc.car.wheelbase;
  cfg.world.car_max_steer = pc.car.max_steer;
  cfg.world.car_max_steer_rate = pc.car.max_steer_rate;
  cfg.world.stop_on_collision = true;
  return e;
}

}  // namespace

TwoDEpisode MakeTwoDEpisode(const RolloutResult& r, const PluginConfig& pc, const std::string& scene, bool holonomic) {
  return TwoDEpisodeOf(r, pc, ReadGeometry(scene), holonomic);
}

namespace {

// The episode in the 2-D world. Robots that collide stop there (the 2-D world's rule), the others go
// on until all have arrived or stopped or the time is up.
GapRunMetrics RunTwoD(const RolloutResult& r, const PluginConfig& pc, const SceneGeometry& g, bool holonomic,
                      const PluginPlannerFactory& factory, uint64_t seed) {
  const int n = static_cast<int>(pc.agents.size());
  const TwoDEpisode e = TwoDEpisodeOf(r, pc, g, holonomic);
  const Scenario& s = e.scenario;
  const Config& cfg = e.config;
  World w(s, cfg, seed);
  std::unique_ptr<Planner> planner = factory(pc);
  planner->Reset(seed);
  SwarmStepper stepper;
  GapRunMetrics m;
  m.cars = n;
  m.paths.resize(n);
  double min_sep = kNaN;
  auto record = [&] {
    for (int i = 0; i < n; ++i) m.paths[i].push_back(w.robots()[i].position);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double d = Norm(w.robots()[i].position - w.robots()[j].position);
        if (!(d >= min_sep)) min_sep = std::isnan(min_sep) ? d : std::min(min_sep, d);
      }
  };
  record();
  auto any_active = [&] {
    return std::any_of(w.robots().begin(), w.robots().end(), [](const Robot& rb) { return rb.active(); });
  };
  while (any_active() && w.time() < s.time_limit - 1e-9) {
    stepper.Step(w, *planner);
    record();
  }
  std::vector<bool> arrived;
  std::vector<double> arrival, path;
  for (const Robot& rb : w.robots()) {
    m.arrived += rb.arrived;
    m.collided += rb.collided;
    arrived.push_back(rb.arrived);
    arrival.push_back(rb.arrival_time);
    path.push_back(rb.path_length);
  }
  m.success = m.arrived == n && m.collided == 0;
  m.min_separation = min_sep;
  Finish(m, arrived, arrival, path);
  return m;
}

// How far the LiDAR perception is from the truth, sampled at every control step: for each true mover
// (another car, a pedestrian) within kNearMover of a car, the nearest of that car's tracks.
struct PerceptionError {
  double position = 0.0, velocity = 0.0;
  int matched = 0, missed = 0;
  std::vector<Vec2> last_pedestrian;
  bool has_last = false;

  void Observe(const MujocoHost& host) {
    const int cars = host.brain().size(), peds = host.pedestrians();
    const double period = 1.0 / host.config().control_rate;
    std::vector<Vec2> ped(peds), ped_v(peds);
    for (int k = 0; k < peds; ++k) {
      ped[k] = host.PedestrianPosition(k);
      ped_v[k] = has_last ? (ped[k] - last_pedestrian[k]) / period : Vec2{};
    }
    for (int i = 0; i < cars; ++i) {
      const Vec2 p = host.TruePose(i).position;
      const std::vector<Neighbor>& tracks = host.brain().agent(i).PlannerNeighbors();
      auto check = [&](Vec2 q, Vec2 v) {
        if (Norm(q - p) > kNearMover) return;
        const Neighbor* best = nullptr;
        for (const Neighbor& t : tracks)
          if (!best || NormSq(t.position - q) < NormSq(best->position - q)) best = &t;
        if (best && Norm(best->position - q) <= kMatch) {
          position += Norm(best->position - q);
          velocity += Norm(best->velocity - v);
          ++matched;
        } else {
          ++missed;
        }
      };
      for (int j = 0; j < cars; ++j)
        if (j != i) check(host.TruePose(j).position, host.TrueVelocity(j));
      if (has_last)  // pedestrians' velocities need two samples
        for (int k = 0; k < peds; ++k) check(ped[k], ped_v[k]);
    }
    last_pedestrian = ped;
    has_last = true;
  }
};

nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json ToJson(const GapRunMetrics& m) {
  return {{"success", m.success},       {"cars", m.cars},
          {"arrived", m.arrived},       {"collided", m.collided},
          {"arrival_time", Num(m.arrival_time)}, {"path_length", Num(m.path_length)},
          {"avg_speed", Num(m.avg_speed)},       {"min_separation", Num(m.min_separation)}};
}

// Means over runs of a per-run number, skipping NaN (a run where no car arrived has no arrival time).
double MeanOf(const std::vector<const GapRun*>& runs, const std::function<double(const GapRun&)>& f) {
  double sum = 0.0;
  int n = 0;
  for (const GapRun* r : runs) {
    const double v = f(*r);
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  return Mean(sum, n);
}

std::string Fmt(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// One scene and seed in both worlds.
GapRun RunOne(const GapOptions& o, const std::string& extra, const std::string& scene, const SceneGeometry& geometry,
              uint64_t seed) {
  RolloutOptions ro;
  ro.scene = scene;
  ro.planner = o.planner;
  ro.policy = o.policy;
  ro.extra_options = extra;
  ro.seconds = o.seconds;
  ro.seed = seed;
  ro.planner_factory = o.planner_factory;
  PerceptionError pe;
  std::optional<PluginConfig> config;  // the plugin's configuration, exactly as the MuJoCo run read it
  ro.observe = [&](const MujocoHost& host) {
    if (!config) config = host.config();
    pe.Observe(host);
  };
  const RolloutResult r = RunRollout(ro);
  if (!config) throw InputError(scene + ": the rollout ran no control step");
  const PluginConfig& pc = *config;

  GapRun run;
  run.scene = Stem(scene);
  run.scene_path = scene;
  for (const AgentConfig& a : pc.agents) run.goals.push_back(a.goal);
  run.seed = seed;
  run.mujoco = FromRollout(r);
  run.two_d = RunTwoD(r, pc, geometry, o.holonomic, o.planner_factory, seed);
  double tracking = 0.0;
  int samples = 0;
  for (const RolloutResult::Row& row : r.trajectory) {
    if (row.pedestrian) {
      if (run.pedestrian_paths.size() <= static_cast<size_t>(row.agent)) run.pedestrian_paths.resize(row.agent + 1);
      run.pedestrian_paths[row.agent].push_back({row.x, row.y});
      continue;
    }
    const AgentResult& a = r.agents[row.agent];
    if (a.reached && row.time >= a.arrival_time) continue;  // parked
    tracking += Norm(Vec2{row.cmd_vx, row.cmd_vy} - Vec2{row.vx, row.vy});
    ++samples;
  }
  run.velocity_tracking_error = Mean(tracking, samples);
  run.perception_position_error = Mean(pe.position, pe.matched);
  run.perception_velocity_error = Mean(pe.velocity, pe.matched);
  run.perception_miss_rate = pe.matched + pe.missed > 0 ? static_cast<double>(pe.missed) / (pe.matched + pe.missed) : kNaN;
  run.localization_latency = pc.localization.latency;
  run.control_period = 1.0 / pc.control_rate;
  run.brain_ms = r.compute_ms_mean;
  return run;
}

}  // namespace

GapStudy RunGapStudy(const GapOptions& o, const std::function<void(const GapRun&, int, int)>& progress) {
  if (o.scenes.empty()) throw InputError("--scenes: no scene given");
  // Results are named by the file stem (gap.md sections, overlay files): two scenes of one stem would be merged.
  for (size_t i = 0; i < o.scenes.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (Stem(o.scenes[i]) == Stem(o.scenes[j]))
        throw InputError("--scenes: " + o.scenes[j] + " and " + o.scenes[i] + " have the same name '" +
                         Stem(o.scenes[i]) + "' (the study's results are named by it)");
  if (o.seeds < 1 || o.seeds > 10000) throw InputError("--seeds: must be in [1, 10000]");
  if (!(o.seconds >= 0.0) || !std::isfinite(o.seconds)) throw InputError("--seconds: must be a finite number >= 0");
  if (o.threads < 1 || o.threads > 256) throw InputError("--threads: must be in [1, 256]");
  std::string extra = o.extra;
  if (o.truth_neighbors) extra += (extra.empty() ? "" : ";") + KeyOf(&SceneSettings::truth_neighbors).name + "=truth";
  std::vector<SceneGeometry> geometry;  // one per scene; a bad scene fails before any run
  for (const std::string& scene : o.scenes) geometry.push_back(ReadGeometry(scene));
  GapStudy study;
  study.options = o;
  // Run i is scene i / seeds with seed first_seed + i % seeds; each writes only its own slot.
  study.runs.resize(o.scenes.size() * static_cast<size_t>(o.seeds));
  std::vector<size_t> items(study.runs.size());
  for (size_t i = 0; i < items.size(); ++i) items[i] = i;
  std::mutex mu;
  int done = 0;
  ParallelFor(items, o.threads, [&] {
    return [&](size_t i) {
      GapRun run = RunOne(o, extra, o.scenes[i / o.seeds], geometry[i / o.seeds],
                          o.first_seed + static_cast<uint64_t>(i % o.seeds));
      std::lock_guard<std::mutex> lock(mu);
      study.runs[i] = std::move(run);
      ++done;
      if (progress) progress(study.runs[i], done, static_cast<int>(items.size()));
    };
  });
  return study;
}

namespace {

nlohmann::json GapRunsJson(const GapStudy& study) {
  nlohmann::json runs = nlohmann::json::array();
  for (const GapRun& r : study.runs)
    runs.push_back({{"scene", r.scene},
                    {"seed", r.seed},
                    {"two_d", ToJson(r.two_d)},
                    {"mujoco", ToJson(r.mujoco)},
                    {"velocity_tracking_error", Num(r.velocity_tracking_error)},
                    {"perception_position_error", Num(r.perception_position_error)},
                    {"perception_velocity_error", Num(r.perception_velocity_error)},
                    {"perception_miss_rate", Num(r.perception_miss_rate)},
                    {"localization_latency", r.localization_latency},
                    {"control_period", r.control_period}});
  return runs;
}

// The Markdown report's head: what ran against what, and what the metrics mean.
void GapIntro(const GapOptions& o, const std::string& command, std::ostringstream& md) {
  md << "# Dynamics gap: the same episodes in the 2-D world and in MuJoCo\n\n"
     << "Made by `" << command << "`. Seeds " << o.first_seed << "–" << o.first_seed + o.seeds - 1 << " per scene; "
     << "2-D: " << (o.holonomic ? "holonomic robots" : "the car's kinematic bicycle (world.dynamics = ackermann)")
     << " as discs of the car's half-length (safety/half_length), the MuJoCo run's starts, the scene's goals and static obstacles, each pedestrian on its recorded MuJoCo "
        "track; MuJoCo: "
     << (o.truth_neighbors ? "ground-truth neighbours for the planner" : "LiDAR perception")
     << (o.extra.empty() ? "" : ", plugin options `" + o.extra + "`")
     << ". Arrival time, path length and speed are means over the cars that arrived; min separation is the smallest "
        "car–car centre distance; \"cars collided\" counts cars with a collision per run (2-D: a collision stops the "
        "car there). Fields: README.md \"Output files\", `swarmnav.gap`.\n\n";
}

// One scene's means over its seeds: its JSON entry, and its Markdown table into `md`.
nlohmann::json GapSceneSummary(const std::string& name, const std::vector<const GapRun*>& rs, const GapOptions& o,
                               std::ostringstream& md) {
  auto side = [&](bool mujoco) {
    auto pick = [mujoco](const GapRun& r) -> const GapRunMetrics& { return mujoco ? r.mujoco : r.two_d; };
    return nlohmann::json{
        {"success_rate", MeanOf(rs, [&](const GapRun& r) { return pick(r).success ? 1.0 : 0.0; })},
        {"collided_cars", MeanOf(rs, [&](const GapRun& r) { return static_cast<double>(pick(r).collided); })},
        {"arrival_time", Num(MeanOf(rs, [&](const GapRun& r) { return pick(r).arrival_time; }))},
        {"path_length", Num(MeanOf(rs, [&](const GapRun& r) { return pick(r).path_length; }))},
        {"avg_speed", Num(MeanOf(rs, [&](const GapRun& r) { return pick(r).avg_speed; }))},
        {"min_separation", Num(MeanOf(rs, [&](const GapRun& r) { return pick(r).min_separation; }))}};
  };
  const nlohmann::json two_d = side(false), mujoco = side(true);
  const double tracking = MeanOf(rs, [](const GapRun& r) { return r.velocity_tracking_error; });
  const double pos_err = MeanOf(rs, [](const GapRun& r) { return r.perception_position_error; });
  const double vel_err = MeanOf(rs, [](const GapRun& r) { return r.perception_velocity_error; });
  const double miss = MeanOf(rs, [](const GapRun& r) { return r.perception_miss_rate; });
  const nlohmann::json entry = {{"scene", name},
                                 {"runs", rs.size()},
                                 {"two_d", two_d},
                                 {"mujoco", mujoco},
                                 {"velocity_tracking_error", Num(tracking)},
                                 {"perception_position_error", Num(pos_err)},
                                 {"perception_velocity_error", Num(vel_err)},
                                 {"perception_miss_rate", Num(miss)}};
  auto val = [](const nlohmann::json& v) { return v.is_null() ? kNaN : v.get<double>(); };
  md << "## " << name << " (" << rs.size() << " runs)\n\n| Metric | 2-D | MuJoCo | MuJoCo − 2-D |\n|---|---|---|---|\n";
  for (const auto& [key, label, digits] :
       {std::tuple<const char*, const char*, int>{"success_rate", "Success rate", 2},
        {"collided_cars", "Cars collided per run", 2},
        {"arrival_time", "Arrival time [s]", 2},
        {"path_length", "Path length [m]", 2},
        {"avg_speed", "Average speed [m/s]", 3},
        {"min_separation", "Min separation [m]", 3}}) {
    const double a = val(two_d[key]), b = val(mujoco[key]);
    md << "| " << label << " | " << Fmt(a, digits) << " | " << Fmt(b, digits) << " | " << Fmt(b - a, digits) << " |\n";
  }
  md << "\nMuJoCo only: velocity-tracking error (commanded vs achieved, driving cars) " << Fmt(tracking, 3)
     << " m/s; perception (" << (o.truth_neighbors ? "ground truth" : "LiDAR tracks") << " vs true movers within "
     << kNearMover << " m): position error " << Fmt(pos_err, 3) << " m, velocity error " << Fmt(vel_err, 3)
     << " m/s, missed " << Fmt(100.0 * miss, 1) << " %; latency: control period " << Fmt(rs[0]->control_period, 2)
     << " s + localisation " << Fmt(rs[0]->localization_latency, 2) << " s; brain time "
     << Fmt(MeanOf(rs, [](const GapRun& r) { return r.brain_ms; }), 2) << " ms per control step (timing, this machine).\n\n";

  return entry;
}

// The overlay of a scene's first seed (MuJoCo and 2-D paths) as <dir>/<name>_overlay.png; returns its file name.
std::string PlotGapOverlay(const GapRun& first, const std::string& name, const std::string& dir) {
  namespace fs = std::filesystem;
  const SceneGeometry geometry = ReadGeometry(first.scene_path);
  plot::TrajectoryData data;
  data.map_size = geometry.map_size;
  for (const StaticObstacle& s : geometry.statics) {
    if (s.shape == StaticObstacle::Shape::kBox)
      data.boxes.push_back({s.center, s.half_extents});
    else
      data.discs.push_back({s.center, s.radius});
  }
  for (const auto& [paths, label] : {std::pair{&first.mujoco.paths, " MuJoCo"}, std::pair{&first.two_d.paths, " 2-D"}})
    for (size_t i = 0; i < paths->size(); ++i) {
      plot::RobotPath p;
      p.name = "car" + std::to_string(i) + label;
      p.points = (*paths)[i];
      if (i < first.goals.size()) {
        p.has_goal = true;
        p.goal = first.goals[i];
      }
      data.robots.push_back(p);
    }
  for (size_t k = 0; k < first.pedestrian_paths.size(); ++k)
    data.obstacles.push_back({"pedestrian " + std::to_string(k), first.pedestrian_paths[k], 0.15});
  const std::string png = name + "_overlay.png";
  plot::PlotStyle style;
  style.title = name + ", seed " + std::to_string(first.seed) + ": MuJoCo and 2-D paths";
  plot::PlotTrajectories(data, (fs::path(dir) / png).string(), style);
  return png;
}

}  // namespace

// gap's outputs: gap.json and gap.md (one section per scene), each scene's overlay PNG beside them.
void WriteGapStudy(const GapStudy& study, const std::string& dir, const std::string& command) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create directory (" + ec.message() + ")");
  const GapOptions& o = study.options;
  nlohmann::json j;
  j["schema"] = "swarmnav.gap";
  j["schema_version"] = FindOutputSchema("swarmnav.gap").version;
  j["command"] = command;
  j["options"] = {{"seeds", o.seeds},           {"first_seed", o.first_seed},
                  {"planner", o.planner},       {"policy", o.policy},
                  {"extra", o.extra},           {"truth_neighbors", o.truth_neighbors},
                  {"holonomic", o.holonomic},   {"seconds", o.seconds}};
  j["runs"] = GapRunsJson(study);
  std::vector<std::string> scenes;  // in the order of their first run
  for (const GapRun& r : study.runs)
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
  std::ostringstream md;
  GapIntro(o, command, md);
  nlohmann::json per_scene = nlohmann::json::array();
  for (const std::string& name : scenes) {
    std::vector<const GapRun*> rs;
    for (const GapRun& r : study.runs)
      if (r.scene == name) rs.push_back(&r);
    per_scene.push_back(GapSceneSummary(name, rs, o, md));
    const std::string png = PlotGapOverlay(*rs[0], name, dir);
    md << "![" << name << " overlay](" << png << ")\n\n";
  }
  j["scenes"] = per_scene;
  WriteFilesAtomic({{(fs::path(dir) / "gap.json").string(), j.dump(2) + "\n"}, {(fs::path(dir) / "gap.md").string(), md.str()}});
}

}  // namespace swarmnav
