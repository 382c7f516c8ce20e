#include "plugin/plugin_config.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "planners/factory.h"

namespace swarmnav {

namespace {

class Reader {
 public:
  explicit Reader(const CustomKeys& keys) : k_(keys) {}

  std::string Where(const std::string& key) const { return KeyWhere(k_, key); }

  const std::vector<double>* Numeric(const std::string& key, int size) const {
    auto it = k_.numeric.find(key);
    if (it == k_.numeric.end()) {
      // A number key given as text (--set "safety/range=nan", <text name=...>) is refused, not ignored.
      auto t = k_.text.find(key);
      if (t != k_.text.end()) throw InputError(Where(key) + " must be a number, got '" + t->second + "'");
      return nullptr;
    }
    if (size >= 0 && static_cast<int>(it->second.size()) != size)
      throw InputError(Where(key) + " must hold " + std::to_string(size) + " value(s), has " +
                       std::to_string(it->second.size()));
    for (double v : it->second)
      if (!std::isfinite(v)) throw InputError(Where(key) + " must be finite");
    return &it->second;
  }
  void Scalar(const std::string& key, double& out) const {
    if (auto v = Numeric(key, 1)) out = (*v)[0];
  }
  void Integer(const std::string& key, int& out) const {
    if (auto v = Numeric(key, 1)) {
      if ((*v)[0] != std::floor((*v)[0])) throw InputError(Where(key) + " must be an integer");
      out = static_cast<int>((*v)[0]);
    }
  }
  double RequireScalar(const std::string& key) const {
    auto v = Numeric(key, 1);
    if (!v) throw InputError(k_.source + ": <custom> has no <numeric name=\"" + key + "\">");
    return (*v)[0];
  }
  const std::string* Text(const std::string& key) const {
    auto it = k_.text.find(key);
    return it == k_.text.end() ? nullptr : &it->second;
  }

 private:
  const CustomKeys& k_;
};

std::vector<std::string> Words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Refuses keys under `prefix` that are not in `known`.
void CheckKnown(const CustomKeys& keys, const std::string& prefix, const std::vector<const char*>& known) {
  auto check = [&](const std::string& key) {
    if (key.rfind(prefix, 0) != 0) return;
    for (const char* k : known)
      if (key == prefix + k) return;
    std::string list;
    for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
    throw InputError(KeyWhere(keys, key) + ": unknown key (known under " + prefix + ": " + list +
                     ")");
  };
  for (const auto& [key, v] : keys.numeric) check(key);
  for (const auto& [key, v] : keys.text) check(key);
}

// One scalar key under a group prefix and the field it sets.
struct ScalarField {
  const char* name;
  double* field;
};

// Reads `prefix` + name into each field (when the key is there), refusing unknown keys under `prefix`.
void ReadScalars(const CustomKeys& keys, const Reader& r, const std::string& prefix,
                 std::initializer_list<ScalarField> fields) {
  std::vector<const char*> known;
  for (const ScalarField& f : fields) known.push_back(f.name);
  CheckKnown(keys, prefix, known);
  for (const ScalarField& f : fields) r.Scalar(prefix + f.name, *f.field);
}

// The keys outside the groups that check their own names (CheckKnown / ReadScalars below): every
// swarmnav/ key must be one of these, lie in such a group, or be an agent's goal or a pedestrian's key.
// A typo (swarmnav/goal_raduis, --set plannr=orca) is refused instead of ignored.
void CheckTopLevelKeys(const CustomKeys& keys, const std::vector<std::string>& agents,
                       const std::vector<std::string>& pedestrians) {
  static const std::vector<const char*> kTop = {
      "agents", "pedestrians", "static_obstacles", "layout", "seed", "run_seed", "map_size", "control_rate",
      "goal_radius", "time_limit", "planner", "policy"};
  static const std::vector<const char*> kGroups = {  // groups whose names are checked where they are read
      "control/", "approach/", "escape/", "keep_right/", "safety/", "perception/", "localization/", "sensing/", "orca/",
      "start/"};
  static const std::vector<const char*> kLidar = {"rays", "range", "noise", "height"};
  static const std::vector<const char*> kCar = {"wheelbase", "track", "front_track", "wheel_radius", "rear_axle_x",
                                                "steer_limit", "steer_rate", "wheel_speed_limit", "limits"};
  static const std::vector<const char*> kPed = {"mode", "speed", "waypoints", "turn_mean", "speed_spread"};
  auto in = [](const std::vector<const char*>& names, const std::string& n) {
    return std::any_of(names.begin(), names.end(), [&](const char* k) { return n == k; });
  };
  auto list = [](const std::vector<const char*>& names) {
    std::string out;
    for (const char* k : names) out += std::string(out.empty() ? "" : ", ") + k;
    return out;
  };
  auto check = [&](const std::string& key) {
    const std::string prefix = "swarmnav/";
    if (key.rfind(prefix, 0) != 0) return;
    const std::string n = key.substr(prefix.size());
    if (in(kTop, n)) return;
    for (const char* g : kGroups)
      if (n.rfind(g, 0) == 0) return;
    auto fail = [&](const std::string& why) {
      throw InputError(KeyWhere(keys, key) + ": unknown key (" + why + ")");
    };
    if (n.rfind("lidar/", 0) == 0) {
      if (!in(kLidar, n.substr(6))) fail("known under swarmnav/lidar/: " + list(kLidar));
      return;
    }
    if (n.rfind("car/", 0) == 0) {
      if (!in(kCar, n.substr(4))) fail("known under swarmnav/car/: " + list(kCar));
      return;
    }
    if (n.rfind("goal/", 0) == 0) {
      if (std::find(agents.begin(), agents.end(), n.substr(5)) == agents.end())
        fail("'" + n.substr(5) + "' is not in swarmnav/agents");
      return;
    }
    if (n.rfind("ped/", 0) == 0) {
      const size_t slash = n.find('/', 4);
      const std::string name = n.substr(4, slash == std::string::npos ? std::string::npos : slash - 4);
      if (std::find(pedestrians.begin(), pedestrians.end(), name) == pedestrians.end())
        fail("'" + name + "' is not in swarmnav/pedestrians");
      if (slash == std::string::npos || !in(kPed, n.substr(slash + 1)))
        fail("known under swarmnav/ped/<name>/: " + list(kPed));
      return;
    }
    std::string groups;
    for (const char* g : {"lidar/", "car/", "goal/<agent>", "ped/<name>/"}) groups += std::string(", ") + g;
    for (const char* g : kGroups) groups += std::string(", ") + g;
    fail("known: " + list(kTop) + groups);
  };
  for (const auto& [key, v] : keys.numeric) check(key);
  for (const auto& [key, v] : keys.text) check(key);
}

}  // namespace

std::string KeyWhere(const CustomKeys& keys, const std::string& key) {
  if (keys.from_options.count(key)) {
    std::string shown = key.rfind("swarmnav/", 0) == 0 ? key.substr(9) : key;
    if (shown == "run_seed") shown = "seed";
    return keys.source + ": option \"" + shown + "\" (--set or the host's options)";
  }
  return keys.source + ": <custom> key \"" + key + "\"";
}

PluginConfig PluginConfigFromKeys(const CustomKeys& keys) {
  const Reader r(keys);
  PluginConfig c;
  c.source = keys.source;
  const std::string* agents = r.Text("swarmnav/agents");
  if (!agents || Words(*agents).empty())
    throw InputError(keys.source + ": <custom> has no <text name=\"swarmnav/agents\"> listing the cars");
  if (const std::string* layout = r.Text("swarmnav/layout"))
    if (*layout != "circle" && *layout != "random" && *layout != "corridor" && *layout != "custom")
      throw InputError(r.Where("swarmnav/layout") + " must be circle, random, corridor or custom, not '" + *layout + "'");
  // The arena (optional here; the scene generator writes it): goals must lie in it.
  double half_map = 1e4;
  if (auto ms = r.Numeric("swarmnav/map_size", 1)) {
    if (!((*ms)[0] > 0.0 && (*ms)[0] <= 1e4)) throw InputError(r.Where("swarmnav/map_size") + " must be in (0, 10000] m");
    half_map = (*ms)[0] / 2.0;
  }
  std::set<std::string> seen;
  for (const std::string& a : Words(*agents)) {
    if (!seen.insert(a).second)
      throw InputError(r.Where("swarmnav/agents") + " lists '" + a + "' twice (every car once)");
    const std::string key = "swarmnav/goal/" + a;
    const std::vector<double>* g = r.Numeric(key, 2);
    if (!g) throw InputError(keys.source + ": <custom> has no <numeric name=\"" + key + "\"> (agent goal x y)");
    // A goal may sit up to 1 m outside the arena's square (a car parked beyond the boundary line).
    for (double v : *g)
      if (!(std::fabs(v) <= half_map + 1.0))
        throw InputError(r.Where(key) + " lies outside the arena: |x| and |y| must be <= swarmnav/map_size / 2 + 1 m" +
                         (half_map < 1e4 ? "" : " (no map_size: 1e4 m)"));
    c.agents.push_back({a, {(*g)[0], (*g)[1]}});
  }
  if (const std::string* p = r.Text("swarmnav/pedestrians")) c.pedestrians = Words(*p);
  CheckTopLevelKeys(keys, Words(*agents), c.pedestrians);
  r.Scalar("swarmnav/control_rate", c.control_rate);
  if (!(c.control_rate > 0.0)) throw InputError(r.Where("swarmnav/control_rate") + " must be > 0");
  r.Scalar("swarmnav/goal_radius", c.goal_radius);
  if (!(c.goal_radius > 0.0)) throw InputError(r.Where("swarmnav/goal_radius") + " must be > 0");
  if (r.Numeric("swarmnav/time_limit", 1)) {
    r.Scalar("swarmnav/time_limit", c.time_limit);
    if (!(c.time_limit > 0.0 && c.time_limit <= 1e6))
      throw InputError(r.Where("swarmnav/time_limit") + " must be in (0, 1e6] s (leave the key out for the default)");
  }
  if (const std::string* p = r.Text("swarmnav/planner")) c.planner = *p;
  if (c.planner != "orca" && c.planner != "rvo" && c.planner != "pca" && !IsLearnedMethod(c.planner))
    throw InputError(r.Where("swarmnav/planner") + " must be orca, rvo, pca, swarmnav or rl-rvo, not '" + c.planner +
                     "'");
  if (const std::string* p = r.Text("swarmnav/policy")) c.policy = *p;
  if (auto s = r.Numeric("swarmnav/run_seed", 1)) {
    if ((*s)[0] < 0 || (*s)[0] != std::floor((*s)[0])) throw InputError(r.Where("swarmnav/run_seed") + " must be a non-negative integer");
    c.seed = static_cast<uint64_t>((*s)[0]);
  }

  // Start-pose jitter.
  ReadScalars(keys, r, "swarmnav/start/",
              {{"position_sigma", &c.start_position_sigma}, {"heading_sigma", &c.start_heading_sigma}});
  if (!(c.start_position_sigma >= 0.0 && c.start_position_sigma <= 0.2))
    throw InputError(r.Where("swarmnav/start/position_sigma") + " must be in [0, 0.2] m");
  if (!(c.start_heading_sigma >= 0.0 && c.start_heading_sigma <= 0.3))
    throw InputError(r.Where("swarmnav/start/heading_sigma") + " must be in [0, 0.3] rad");

  // LiDAR.
  r.Integer("swarmnav/lidar/rays", c.lidar_rays);
  r.Scalar("swarmnav/lidar/range", c.lidar_range);
  r.Scalar("swarmnav/lidar/noise", c.lidar_noise);
  if (c.lidar_rays < 1) throw InputError(r.Where("swarmnav/lidar/rays") + " must be >= 1");
  if (!(c.lidar_range > 0.0)) throw InputError(r.Where("swarmnav/lidar/range") + " must be > 0");
  if (!(c.lidar_noise >= 0.0)) throw InputError(r.Where("swarmnav/lidar/noise") + " must be >= 0");

  // Car geometry and limits (swarmnav/car/*, written by the scene generator), controller gains.
  AckermannParams& car = c.car;
  car.wheelbase = r.RequireScalar("swarmnav/car/wheelbase");
  car.track = r.RequireScalar("swarmnav/car/track");
  car.front_track = car.track;
  r.Scalar("swarmnav/car/front_track", car.front_track);
  car.wheel_radius = r.RequireScalar("swarmnav/car/wheel_radius");
  // swarmnav/car/steer_limit is the knuckle joints' limit. The inner knuckle turns furthest, so the
  // bicycle model's limit is the δ at which the inner knuckle reaches it: with T = tan(steer_limit),
  // tan δ_inner = L tan δ/(L − (W_f/2) tan δ) = T  ⇔  tan δ = L T/(L + (W_f/2) T).
  const double knuckle_limit = r.RequireScalar("swarmnav/car/steer_limit");
  if (!(knuckle_limit > 0.0 && knuckle_limit < 0.5 * M_PI))
    throw InputError(r.Where("swarmnav/car/steer_limit") + " must be in (0, pi/2)");
  {
    const double T = std::tan(knuckle_limit);
    car.max_steer = std::atan(car.wheelbase * T / (car.wheelbase + 0.5 * car.front_track * T));
  }
  r.Scalar("swarmnav/car/steer_rate", car.max_steer_rate);
  r.Scalar("swarmnav/car/rear_axle_x", c.rear_axle_x);
  if (auto lim = r.Numeric("swarmnav/car/limits", 3)) {
    car.max_speed = (*lim)[0];
    car.max_yaw_rate = (*lim)[1];
    car.max_accel = (*lim)[2];
  }
  ReadScalars(keys, r, "swarmnav/control/",
              {{"heading_gain", &car.heading_gain}, {"min_speed_fraction", &car.min_speed_fraction},
               {"reverse_angle", &car.reverse_angle}, {"reverse_max_command", &car.reverse_max_command},
               {"reverse_max_distance", &car.reverse_max_distance}, {"max_reverse_speed", &car.max_reverse_speed},
               {"stop_speed", &car.stop_speed}});
  ValidateAckermannParams(car, keys.source + ": swarmnav/car, swarmnav/control");
  GoalApproachParams& a = c.approach;
  ReadScalars(keys, r, "swarmnav/approach/",
              {{"radius", &a.radius}, {"speed", &a.speed}, {"behind_angle", &a.behind_angle},
               {"drive_radius", &a.drive_radius}, {"drive_speed", &a.drive_speed}, {"clearance", &a.clearance},
               {"sweep", &a.sweep}, {"half_length", &a.half_length}});
  GoalApproach::Create(c.approach, car, c.rear_axle_x, keys.source + ": <custom> key swarmnav/approach");
  StuckEscapeParams& e = c.escape;
  ReadScalars(keys, r, "swarmnav/escape/",
              {{"stuck_time", &e.stuck_time}, {"progress", &e.progress}, {"escape_time", &e.escape_time},
               {"angle", &e.angle}, {"distance", &e.distance}, {"min_goal_distance", &e.min_goal_distance},
               {"clearance", &e.clearance}, {"min_free", &e.min_free}});
  StuckEscape::Create(c.escape, keys.source + ": <custom> key swarmnav/escape");
  KeepRightParams& k = c.keep_right;
  ReadScalars(keys, r, "swarmnav/keep_right/", {{"angle", &k.angle}, {"distance", &k.distance}, {"cone", &k.cone}});
  ValidateKeepRight(c.keep_right, keys.source + ": <custom> key swarmnav/keep_right");
  SafetyFilterParams& f = c.safety;
  ReadScalars(keys, r, "swarmnav/safety/",
              {{"range", &f.range}, {"margin", &f.margin}, {"half_length", &f.half_length},
               {"half_width", &f.half_width}, {"sample_time", &f.sample_time}, {"recovery_time", &f.recovery_time},
               {"recovery_speed", &f.recovery_speed}, {"mover_factor", &f.mover_factor},
               {"wheel_half_width", &f.wheel_half_width}, {"bridge_gap", &f.bridge_gap},
               {"bridge_spacing", &f.bridge_spacing}, {"bridge_range", &f.bridge_range},
               {"previous_scan", &f.previous_scan}});
  SafetyFilter::Create(c.safety, car, c.rear_axle_x, keys.source + ": <custom> key swarmnav/safety");

  // Perception.
  PerceptionParams& p = c.perception;
  CheckKnown(keys, "swarmnav/perception/",
             {"range_min", "break_distance", "break_factor", "line_tolerance", "line_max_gap", "min_fit_points", "min_radius", "max_radius",
              "segment_radius", "max_segment_discs", "gate", "alpha", "beta", "radius_gain", "velocity_gate", "max_misses",
              "static_speed", "move_distance", "max_speed", "classification", "robot_radius"});
  p.range_max = c.lidar_range;
  r.Scalar("swarmnav/perception/range_min", p.range_min);
  r.Scalar("swarmnav/perception/break_distance", p.break_distance);
  r.Scalar("swarmnav/perception/break_factor", p.break_factor);
  r.Scalar("swarmnav/perception/line_tolerance", p.line_tolerance);
  r.Scalar("swarmnav/perception/line_max_gap", p.line_max_gap);
  r.Integer("swarmnav/perception/min_fit_points", p.min_fit_points);
  r.Scalar("swarmnav/perception/min_radius", p.min_radius);
  r.Scalar("swarmnav/perception/max_radius", p.max_radius);
  r.Scalar("swarmnav/perception/segment_radius", p.segment_radius);
  r.Integer("swarmnav/perception/max_segment_discs", p.max_segment_discs);
  r.Scalar("swarmnav/perception/gate", p.gate);
  r.Scalar("swarmnav/perception/alpha", p.alpha);
  r.Scalar("swarmnav/perception/beta", p.beta);
  r.Scalar("swarmnav/perception/radius_gain", p.radius_gain);
  r.Scalar("swarmnav/perception/velocity_gate", p.velocity_gate);
  r.Integer("swarmnav/perception/max_misses", p.max_misses);
  r.Scalar("swarmnav/perception/static_speed", p.static_speed);
  r.Scalar("swarmnav/perception/move_distance", p.move_distance);
  r.Scalar("swarmnav/perception/max_speed", p.max_speed);
  if (const std::string* k = r.Text("swarmnav/perception/classification")) {
    if (*k == "non_reciprocal")
      p.classification = NeighborClassification::kNonReciprocal;
    else if (*k == "by_radius")
      p.classification = NeighborClassification::kByRadius;
    else
      throw InputError(r.Where("swarmnav/perception/classification") + " must be non_reciprocal or by_radius, not '" +
                       *k + "'");
  }
  if (auto rr = r.Numeric("swarmnav/perception/robot_radius", 2)) {
    p.robot_radius_min = (*rr)[0];
    p.robot_radius_max = (*rr)[1];
  }
  ValidatePerceptionParams(p, keys.source + ": swarmnav/perception");

  // Localisation.
  CheckKnown(keys, "swarmnav/localization/", {"rate", "latency", "position_sigma", "heading_sigma", "velocity_sigma"});
  r.Scalar("swarmnav/localization/rate", c.localization.rate);
  r.Scalar("swarmnav/localization/latency", c.localization.latency);
  r.Scalar("swarmnav/localization/position_sigma", c.localization.position_sigma);
  r.Scalar("swarmnav/localization/heading_sigma", c.localization.heading_sigma);
  r.Scalar("swarmnav/localization/velocity_sigma", c.localization.velocity_sigma);
  ValidateLocalizationParams(c.localization, keys.source + ": swarmnav/localization");

  // What the planner senses: Table I's m, r_max (= the LiDAR range), R_c, and the car's v_max.
  CheckKnown(keys, "swarmnav/sensing/", {"max_neighbors", "radius", "max_speed", "pref_perturbation", "self_velocity"});
  // Default: a learned policy is told its own previous command, the velocity it was trained with (the
  // 2-D world's robot moves at its last command; eq. (6) adds Δv to it); ORCA, RVO and PCA the measured
  // one (plugin/README.md, "Which velocity the planner is told", has both measured for both).
  c.self_velocity_command = IsLearnedMethod(c.planner);
  if (const std::string* k = r.Text("swarmnav/sensing/self_velocity")) {
    if (*k == "measured")
      c.self_velocity_command = false;
    else if (*k == "command")
      c.self_velocity_command = true;
    else
      throw InputError(r.Where("swarmnav/sensing/self_velocity") + " must be measured or command (got '" + *k + "')");
  }
  r.Scalar("swarmnav/sensing/pref_perturbation", c.pref_perturbation);
  if (!(c.pref_perturbation >= 0.0)) throw InputError(r.Where("swarmnav/sensing/pref_perturbation") + " must be >= 0");
  c.sensing = SensingParams::FromTable(c.planner_config.table);
  c.sensing.range = c.lidar_range;
  c.sensing.max_speed = car.max_speed;
  c.sensing.max_neighbors = 10;  // see plugin_config.h
  r.Integer("swarmnav/sensing/max_neighbors", c.sensing.max_neighbors);
  r.Scalar("swarmnav/sensing/radius", c.sensing.radius);
  r.Scalar("swarmnav/sensing/max_speed", c.sensing.max_speed);
  if (c.sensing.max_neighbors < 1) throw InputError(r.Where("swarmnav/sensing/max_neighbors") + " must be >= 1");
  if (!(c.sensing.radius > 0.0)) throw InputError(r.Where("swarmnav/sensing/radius") + " must be > 0");
  if (!(c.sensing.max_speed > 0.0)) throw InputError(r.Where("swarmnav/sensing/max_speed") + " must be > 0");
  CheckKnown(keys, "swarmnav/orca/", {"time_horizon", "time_horizon_obstacle"});
  r.Scalar("swarmnav/orca/time_horizon", c.orca_time_horizon);
  r.Scalar("swarmnav/orca/time_horizon_obstacle", c.orca_time_horizon_obstacle);
  c.planner_config.source = keys.source;
  c.planner_config.world.dt = 1.0 / c.control_rate;
  c.planner_config.table.r_max = c.sensing.range;
  c.planner_config.table.R_c = c.sensing.radius;
  c.planner_config.table.v_max = c.sensing.max_speed;
  c.planner_config.table.v_min = -c.sensing.max_speed;
  c.planner_config.table.R_goal = c.goal_radius;
  return c;
}

void ApplyOptions(const std::string& options, CustomKeys& keys) {
  std::istringstream in(options);
  for (std::string entry; std::getline(in, entry, ';');) {
    const size_t b = entry.find_first_not_of(" \t\n");
    if (b == std::string::npos) continue;
    entry = entry.substr(b, entry.find_last_not_of(" \t\n") - b + 1);
    const size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("options: entry '" + entry + "' is not key=value");
    std::string key = entry.substr(0, eq);
    const std::string value = entry.substr(eq + 1);
    key = "swarmnav/" + (key == "seed" ? std::string("run_seed") : key);
    // A list of numbers (spaces or commas) is numeric, anything else text.
    std::string spaced = value;
    for (char& ch : spaced)
      if (ch == ',') ch = ' ';
    std::istringstream nums(spaced);
    std::vector<double> v;
    double x;
    while (nums >> x) v.push_back(x);
    const bool numeric = !v.empty() && nums.eof();
    keys.from_options.insert(key);
    if (numeric) {
      keys.text.erase(key);
      keys.numeric[key] = v;
    } else {
      keys.numeric.erase(key);
      keys.text[key] = value;
    }
  }
}

}  // namespace swarmnav
