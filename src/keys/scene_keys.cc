#include "keys/scene_keys.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "control/ackermann_params.h"
#include "core/config.h"
#include "onboard/goal_approach.h"
#include "onboard/keep_right.h"
#include "onboard/safety_filter.h"
#include "onboard/stuck_escape.h"
#include "perception/localization.h"
#include "perception/perception_params.h"
#include "planners/registry.h"
#include "onboard/keep_right.h"
#include "onboard/stuck_escape.h"

namespace swarmnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ranges.
KeyRange Any() { return {}; }
KeyRange AtLeast(double lo) { return {lo, kInf, false, false}; }
KeyRange Above(double lo) { return {lo, kInf, true, false}; }
KeyRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
KeyRange OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
KeyRange Open(double lo, double hi) { return {lo, hi, true, true}; }
KeyRange ClosedOpen(double lo, double hi) { return {lo, hi, false, true}; }

// Builders: one line per key below.
SceneKey Number(std::string name, std::string unit, std::optional<double> def, KeyRange range, std::string doc) {
  SceneKey k;
  k.name = std::move(name);
  k.type = KeyType::kNumber;
  k.unit = std::move(unit);
  k.default_number = def;
  k.range = range;
  k.doc = std::move(doc);
  return k;
}
SceneKey Integer(std::string name, std::optional<double> def, KeyRange range, std::string doc) {
  SceneKey k = Number(std::move(name), "", def, range, std::move(doc));
  k.type = KeyType::kInteger;
  return k;
}
SceneKey Derived(SceneKey k, std::string how) {  // a default computed from other keys or tables
  k.default_text = std::move(how);
  return k;
}
SceneKey Required(SceneKey k, std::string when) {
  k.required = std::move(when);
  return k;
}
SceneKey Numbers(std::string name, int size, std::string unit, KeyRange range, std::string def, std::string doc) {
  SceneKey k = Number(std::move(name), std::move(unit), std::nullopt, range, std::move(doc));
  k.type = KeyType::kNumbers;
  k.size = size;
  k.default_text = std::move(def);
  return k;
}
SceneKey Points(std::string name, std::string unit, std::string doc) {
  SceneKey k = Number(std::move(name), std::move(unit), std::nullopt, Any(), std::move(doc));
  k.type = KeyType::kPoints;
  k.size = -1;
  return k;
}
SceneKey Text(std::string name, std::string def, std::string doc) {
  SceneKey k;
  k.name = std::move(name);
  k.type = KeyType::kText;
  k.default_text = std::move(def);
  k.doc = std::move(doc);
  return k;
}
SceneKey Choice(std::string name, std::vector<std::string> choices, std::string def, std::string doc) {
  SceneKey k = Text(std::move(name), std::move(def), std::move(doc));
  k.type = KeyType::kChoice;
  k.choices = std::move(choices);
  return k;
}
SceneKey Names(std::string name, std::string doc) {
  SceneKey k = Text(std::move(name), "", std::move(doc));
  k.type = KeyType::kNames;
  return k;
}

std::vector<SceneKey> MakeTable() {
  const Config cfg;
  const AckermannParams car;
  const GoalApproachParams ap;
  const StuckEscapeParams es;
  const KeepRightParams kr;
  const SafetyFilterParams sf;
  const PerceptionParams pp;
  const LocalizationParams lp;
  const double pi = M_PI;
  std::vector<SceneKey> t = {
      // The run.
      Required(Names("agents", "the cars (name prefixes, models/cars/README.md), in order"), "scene"),
      Required(Numbers("goal/<car>", 2, "m", Any(), "", "goal x y of that car; within map_size / 2 + 1 m of the centre"),
               "each car"),
      Names("pedestrians", "pedestrian bodies driven by the host (absent: none)"),
      Names("static_obstacles", "static obstacle geoms (plots and videos draw them; absent: none)"),
      Choice("layout", {"circle", "random", "corridor", "custom"}, "",
             "how the generator placed the scene (`swarmnav scene`; `custom` for a spec or hand-written scene)"),
      Required(Number("map_size", "m", std::nullopt, OpenClosed(0, 1e4),
                      "arena side L; the arena is [-L/2, L/2]^2 (absent: goals are only checked against 10 km)"),
               "`random` pedestrians"),
      Integer("seed", 0, Closed(0, 9007199254740992.0), "the generator's seed (layout only; run seeds are the host's)"),
      Integer("run_seed", 0, Closed(0, 9007199254740992.0),
              "run seed: LiDAR and localisation noise, start jitter, pedestrian walks and speeds; option `seed=`"),
      Number("control_rate", "Hz", 10.0, OpenClosed(0, 1000), "perception, planner and controller rate"),
      Number("goal_radius", "m", cfg.table.R_goal, OpenClosed(0, 100), "R_goal of Table I: a car this close to its goal has arrived"),
      Number("time_limit", "s", std::nullopt, OpenClosed(0, 1e6),
             "a run lasts this long unless `--seconds` says otherwise (absent: 30 s; generated scenes: 4 x longest "
             "start-goal distance / v_max + 10)"),
      Choice("planner", PlannerNames(), "orca",
             "what each car runs (generated scenes write `swarmnav`); option `planner=` or `--planner` overrides it"),
      Text("policy", "",
           "checkpoint for a learned planner, relative to the repository root or the installed share/swarmnav "
           "(plugin/policy_factory.h)"),
      // Start-pose jitter.
      Number("start/position_sigma", "m", 0.0, Closed(0, 0.2),
             "each reset moves every car's start by N(0, sigma) in x and y, clipped to 3 sigma (generated scenes: 0.03)"),
      Number("start/heading_sigma", "rad", 0.0, Closed(0, 0.3),
             "each reset turns every car's start by N(0, sigma), clipped to 3 sigma (generated scenes: 0.05)"),
      // LiDAR.
      Integer("lidar/rays", 72, Closed(1, 1000), "rangefinders per car, `<car>_lidar_00` on (each one is read; a car with more is refused)"),
      Number("lidar/range", "m", cfg.table.r_max, OpenClosed(0, 100), "r_max: returns at or beyond it are no return"),
      Number("lidar/noise", "m", 0.0, Closed(0, 1), "Gaussian range noise std (generated scenes: 0.02, Livox Mid-360)"),
      Number("lidar/height", "m", std::nullopt, Any(), "scan plane height (written by the generator; informative)"),
      // Car geometry and limits (written by the generator from the URDF).
      Required(Number("car/wheelbase", "m", std::nullopt, Above(0), "L: rear axle to front axle"), "scene"),
      Required(Number("car/track", "m", std::nullopt, Above(0), "W: distance between the rear wheels' contact points"),
               "scene"),
      Derived(Number("car/front_track", "m", std::nullopt, Above(0), "W_f: distance between the knuckle pivots"),
              "car/track"),
      Required(Number("car/wheel_radius", "m", std::nullopt, Above(0), "r"), "scene"),
      Number("car/rear_axle_x", "m", 0.0, Any(), "rear axle x in the chassis frame"),
      Required(Number("car/steer_limit", "rad", std::nullopt, Open(0, pi / 2),
                      "knuckle limit of the inner wheel; the bicycle model's limit is the angle at which the inner "
                      "knuckle reaches it"),
               "scene"),
      Number("car/steer_rate", "rad/s", car.max_steer_rate, Above(0), "knuckle slew-rate limit for the controller"),
      Number("car/wheel_speed_limit", "rad/s", std::nullopt, Above(0), "drive actuators' limit (informative)"),
      Numbers("car/limits", 3, "m/s, rad/s, m/s^2", Above(0), "0.6 1.1 0.5", "v_max, omega_max, a_max (the paper's real cars)"),
      // Pedestrians.
      Required(Choice("ped/<ped>/mode", {"waypoints", "random"}, "",
                      "`waypoints`: back and forth along them; `random`: constant speed, headings re-drawn at "
                      "exponential intervals, reflecting at the arena edge"),
               "each pedestrian"),
      Required(Number("ped/<ped>/speed", "m/s", std::nullopt, OpenClosed(0, 10), "walking speed (Sec. V-C: 0.3)"),
               "each pedestrian"),
      Required(Points("ped/<ped>/waypoints", "m", "x0 y0 x1 y1 ..., visited cyclically (the generator writes them in both modes)"),
               "`waypoints` mode"),
      Number("ped/<ped>/turn_mean", "s", cfg.world.obstacle_turn_mean, Above(0),
             "mean time between heading re-draws (`random`)"),
      Number("ped/<ped>/speed_spread", "", 0.0, Closed(0, 0.5),
             "each run walks at speed x (1 + N(0, spread)), clipped to 0.5-1.5 x speed (generated scenes: 0.15)"),
      // Controller (control/ackermann_params.h).
      Number("control/heading_gain", "1/s", car.heading_gain, Above(0), "omega* = gain x heading error"),
      Number("control/min_speed_fraction", "", car.min_speed_fraction, Closed(0, 1),
             "forward speed >= this fraction of the command while turning"),
      Number("control/reverse_angle", "rad", car.reverse_angle, OpenClosed(pi / 2, pi),
             "reverse when the command is more than this behind"),
      Number("control/reverse_max_command", "m/s", car.reverse_max_command, AtLeast(0), "... and no faster than this"),
      Number("control/reverse_max_distance", "m", car.reverse_max_distance, AtLeast(0),
             "a reverse episode ends after this distance, the car then turns round forward (0: no limit)"),
      Number("control/max_reverse_speed", "m/s", car.max_reverse_speed, Above(0), "reverse speed limit"),
      Number("control/stop_speed", "m/s", car.stop_speed, AtLeast(0), "slower commands mean stop"),
      // GoalApproach (onboard/goal_approach.h).
      Integer("approach/enabled", 1, Closed(0, 1), "1: the goal-approach stage runs; 0: the planner's command goes to the controller as it is"),
      Number("approach/radius", "m", ap.radius, AtLeast(0), "GoalApproach acts this close to the goal (0 with drive_radius 0: off)"),
      Number("approach/speed", "m/s", ap.speed, Above(0),
             "speed of its reversing and turning manoeuvres (<= control/reverse_max_command)"),
      Number("approach/behind_angle", "rad", ap.behind_angle, Closed(0, pi),
             "reverse straight at a goal whose bearing exceeds this (>= control/reverse_angle)"),
      Number("approach/drive_radius", "m", ap.drive_radius, AtLeast(0), "drive straight at a reachable goal this close (<= radius)"),
      Number("approach/drive_speed", "m/s", ap.drive_speed, Above(0), "... this fast"),
      Number("approach/clearance", "m", ap.clearance, AtLeast(0),
             "a manoeuvre is skipped while an object is this close to the swept centre line (0: only one across it)"),
      Number("approach/sweep", "m", ap.sweep, AtLeast(0), "length of a back-out / pull-out checked for clearance"),
      Number("approach/half_length", "m", ap.half_length, AtLeast(0), "the car's half-length, added to the swept segment"),
      // StuckEscape (onboard/stuck_escape.h).
      Integer("escape/enabled", 1, Closed(0, 1), "1: the stuck-escape stage runs; 0: the planner always steers for the goal"),
      Number("escape/stuck_time", "s", es.stuck_time, AtLeast(0), "no `progress` towards the goal for this long: stuck (0: off)"),
      Number("escape/progress", "m", es.progress, Above(0), "what counts as progress towards the goal"),
      Number("escape/escape_time", "s", es.escape_time, Above(0), "how long a substitute goal is kept"),
      Number("escape/angle", "rad", es.angle, Open(0, pi), "its direction off the goal direction (right first, then alternating)"),
      Number("escape/distance", "m", es.distance, Above(0), "its distance from where the car was stuck"),
      Number("escape/min_goal_distance", "m", es.min_goal_distance, AtLeast(0), "no escapes this close to the goal"),
      Number("escape/clearance", "m", es.clearance, AtLeast(0), "a static return this close to a way out's line blocks it"),
      Number("escape/min_free", "m", es.min_free, AtLeast(0),
             "a way out blocked nearer than this is not taken (<= distance; 0: sides not checked)"),
      // KeepRight (onboard/keep_right.h).
      Integer("keep_right/enabled", 1, Closed(0, 1), "1: the keep-right stage runs; 0: the goal direction is never turned"),
      Number("keep_right/angle", "rad", kr.angle, ClosedOpen(0, pi / 2),
             "the goal direction turns this far right while an oncoming mover is ahead (0: off)"),
      Number("keep_right/distance", "m", kr.distance, Above(0), "... closer than this (and than the goal)"),
      Number("keep_right/cone", "rad", kr.cone, OpenClosed(0, pi), "... its bearing within this of the goal direction"),
      // SafetyFilter (onboard/safety_filter.h).
      Integer("safety/enabled", 1, Closed(0, 1), "1: the safety-filter stage runs; 0: the controller's command is applied unchecked"),
      Number("safety/range", "m", sf.range, AtLeast(0), "SafetyFilter checks scan returns this close to the chassis centre (0: off)"),
      Number("safety/margin", "m", sf.margin, AtLeast(0), "clearance kept around the car's rectangle"),
      Number("safety/half_length", "m", sf.half_length, Above(0), "the car's rectangle about the chassis centre: half-length"),
      Number("safety/half_width", "m", sf.half_width, Above(0), "... half-width"),
      Number("safety/sample_time", "s", sf.sample_time, Closed(1e-3, 1), "collision-check step along a predicted path"),
      Number("safety/recovery_time", "s", sf.recovery_time, Above(0), "a blocked, stopped car backs off this long"),
      Number("safety/recovery_speed", "m/s", sf.recovery_speed, Above(0),
             "... this fast (<= min(v_max, control/max_reverse_speed))"),
      Number("safety/mover_factor", "", sf.mover_factor, AtLeast(1),
             "returns on a moving track are also checked displaced towards the car by this x its own motion"),
      Number("safety/wheel_half_width", "m", sf.wheel_half_width, AtLeast(0),
             "the steered front wheels are checked too, as boxes this wide turned by their angles (0: chassis only)"),
      Number("safety/bridge_gap", "m", sf.bridge_gap, AtLeast(0),
             "ray-adjacent returns closer than this are joined by points (0: off)"),
      Number("safety/bridge_spacing", "m", sf.bridge_spacing, Above(0), "... every this far"),
      Number("safety/bridge_range", "m", sf.bridge_range, AtLeast(0), "... when the nearer return is within this of the LiDAR"),
      Integer("safety/previous_scan", sf.previous_scan, Closed(0, 1),
             "1: the previous scan's static returns, carried forward by the command since, are checked too; 0: off"),
      // Perception (perception/perception_params.h).
      Choice("perception/source", {"lidar", "truth"}, "lidar",
             "what the planner side sees: the LiDAR perception's tracks, or the true objects within the LiDAR range "
             "(a gap-study ablation; the safety filter always checks the scan)"),
      Number("perception/range_min", "m", pp.range_min, AtLeast(0), "returns closer than this are ignored (the car's own body)"),
      Number("perception/break_distance", "m", pp.break_distance, Above(0), "a cluster breaks where returns are further apart"),
      Number("perception/break_factor", "", pp.break_factor, AtLeast(0), "... or further than this x range x ray spacing"),
      Number("perception/line_tolerance", "m", pp.line_tolerance, AtLeast(0), "clusters on one straight line are merged (0: off)"),
      Number("perception/line_max_gap", "m", pp.line_max_gap, AtLeast(0), "... across gaps up to this"),
      Integer("perception/min_fit_points", pp.min_fit_points, AtLeast(3), "clusters with this many returns get a circle fit"),
      Number("perception/min_radius", "m", pp.min_radius, Above(0), "estimated radii are clamped to [min_radius, max_radius]"),
      Number("perception/max_radius", "m", pp.max_radius, Above(0), "clusters longer than 2 x this are static structures"),
      Number("perception/segment_radius", "m", pp.segment_radius, Above(0), "radius of the discs a structure is split into"),
      Integer("perception/max_segment_discs", pp.max_segment_discs, AtLeast(0), "discs reported per structure"),
      Number("perception/gate", "m", pp.gate, Above(0), "a detection further than this from a track's prediction is not it"),
      Number("perception/alpha", "", pp.alpha, OpenClosed(0, 1), "alpha-beta tracker: position gain"),
      Number("perception/beta", "", pp.beta, Open(0, 2), "... velocity gain"),
      Number("perception/radius_gain", "", pp.radius_gain, OpenClosed(0, 1), "exponential average of a track's radius"),
      Number("perception/velocity_gate", "m/s", pp.velocity_gate, AtLeast(0), "slower tracks keep a zero velocity estimate"),
      Integer("perception/max_misses", pp.max_misses, AtLeast(0), "a track not seen for more scans than this is dropped"),
      Number("perception/static_speed", "m/s", pp.static_speed, AtLeast(0), "a track slower than this is a static obstacle"),
      Number("perception/move_distance", "m", pp.move_distance, AtLeast(0), "... unless it has moved this far"),
      Number("perception/max_speed", "m/s", pp.max_speed, Above(0), "estimated speeds are clamped to this"),
      Choice("perception/classification", {"non_reciprocal", "by_radius"}, "non_reciprocal",
             "every track is a non-reciprocal obstacle, or tracks of a car's radius are robots"),
      Numbers("perception/robot_radius", 2, "m", AtLeast(0), "0.14 0.26", "min max radius of a robot (`by_radius`)"),
      // Localisation (perception/localization.h).
      Number("localization/rate", "Hz", lp.rate, Above(0), "pose samples per second"),
      Number("localization/latency", "s", lp.latency, AtLeast(0), "a sample taken at t is available at t + latency"),
      Number("localization/position_sigma", "m", lp.position_sigma, AtLeast(0), "per-axis position noise std (generated scenes: 0.01)"),
      Number("localization/heading_sigma", "rad", lp.heading_sigma, AtLeast(0), "heading noise std (generated scenes: 0.01)"),
      Number("localization/velocity_sigma", "m/s", lp.velocity_sigma, AtLeast(0), "per-axis velocity noise std"),
      // What the planner senses.
      Integer("sensing/max_neighbors", 10, Closed(1, 1000), "objects in the planner's view (a policy still reads Table I's m = 5)"),
      Derived(Number("sensing/radius", "m", std::nullopt, Above(0), "the virtual radius used for avoidance"),
              "R_c of Table I (0.3)"),
      Derived(Number("sensing/max_speed", "m/s", std::nullopt, Above(0), "the planner's speed limit"), "car/limits v_max"),
      Derived(Choice("sensing/self_velocity", {"measured", "command"}, "",
                     "the car's velocity the planner is told: the localiser's or its own previous command"),
              "`command` for swarmnav, rl-rvo and rl-rvo-ours, `measured` for orca, rvo, pca"),
      Number("sensing/pref_perturbation", "m/s", 0.05, AtLeast(0),
             "seeded random offset of v_pref per control step (breaks exact symmetry)"),
      // ORCA.
      Number("orca/time_horizon", "s", 0.0, Any(), "ORCA's tau for robots (<= 0: OrcaParams' 2 s)"),
      Number("orca/time_horizon_obstacle", "s", 0.0, Any(), "ORCA's tau for obstacles (<= 0: OrcaParams' 2 s)"),
  };
  // The reference shows what the code defaults to; the two-value defaults must agree with the structs.
  if (pp.robot_radius_min != 0.14 || pp.robot_radius_max != 0.26 || car.max_speed != 0.6 || car.max_yaw_rate != 1.1 ||
      car.max_accel != 0.5)
    throw std::logic_error("scene key table: a two-value default no longer matches its struct");
  return t;
}

std::vector<std::string> Segments(const std::string& s) {
  std::vector<std::string> out;
  size_t b = 0;
  for (;;) {
    const size_t e = s.find('/', b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return out;
    b = e + 1;
  }
}

}  // namespace

std::string KeyNumberText(double v) {
  char buf[32];
  if (std::fabs(v) >= 1e6) {
    for (int digits = 0; digits < 9; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*e", digits, v);
      if (std::strtod(buf, nullptr) == v) break;
    }
    std::string s = buf;
    const size_t e = s.find("e+");
    size_t d = e + 2;
    while (d + 1 < s.size() && s[d] == '0') ++d;
    return s.substr(0, e) + "e" + s.substr(d);
  }
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

namespace {

}  // namespace

bool KeyRange::Contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string KeyRange::Text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "any";
  auto show = [](double v) {
    if (std::fabs(v - M_PI) < 1e-12) return std::string("pi");
    if (std::fabs(v - M_PI / 2) < 1e-12) return std::string("pi/2");
    if (v == 9007199254740992.0) return std::string("2^53");
    return KeyNumberText(v);
  };
  if (!has_hi) return std::string(lo_open ? "> " : ">= ") + show(lo);
  if (!has_lo) return std::string(hi_open ? "< " : "<= ") + show(hi);
  return std::string(lo_open ? "(" : "[") + show(lo) + ", " + show(hi) + (hi_open ? ")" : "]");
}

std::string KeyRange::Requirement(const std::string& unit) const {
  const std::string r = Text();
  return (r[0] == '(' || r[0] == '[' ? "in " : "") + r + (unit.empty() ? "" : " " + unit);
}

bool SceneKey::numeric() const {
  return type == KeyType::kNumber || type == KeyType::kInteger || type == KeyType::kNumbers || type == KeyType::kPoints;
}

std::string SceneKey::Group() const {
  const size_t slash = name.find('/');
  if (slash == std::string::npos || name.compare(0, 5, "goal/") == 0) return "";
  return name.substr(0, slash + 1);
}

std::string SceneKey::DefaultText() const {
  if (default_number) return KeyNumberText(*default_number);
  if (type == KeyType::kChoice || type == KeyType::kText)
    return default_text.empty() ? "" : (choices.empty() || default_text.find(' ') != std::string::npos
                                            ? default_text
                                            : "`" + default_text + "`");
  return default_text;
}

std::string SceneKey::TypeText() const {
  switch (type) {
    case KeyType::kNumber: return "number";
    case KeyType::kInteger: return "integer";
    case KeyType::kNumbers: return std::to_string(size) + " numbers";
    case KeyType::kPoints: return "x y pairs";
    case KeyType::kText: return "text";
    case KeyType::kChoice: return "choice";
    case KeyType::kNames: return "names";
  }
  return "";
}

const std::vector<SceneKey>& SceneKeyTable() {
  static const std::vector<SceneKey> table = MakeTable();
  return table;
}

const SceneKey* FindSceneKey(const std::string& name, std::string* placeholder) {
  // Names without a placeholder are looked up directly; only the <car>/<ped> patterns are matched.
  static const std::map<std::string, const SceneKey*> exact = [] {
    std::map<std::string, const SceneKey*> m;
    for (const SceneKey& k : SceneKeyTable())
      if (k.name.find('<') == std::string::npos) m[k.name] = &k;
    return m;
  }();
  if (auto it = exact.find(name); it != exact.end()) {
    if (placeholder) placeholder->clear();
    return it->second;
  }
  const std::vector<std::string> want = Segments(name);
  for (const SceneKey& k : SceneKeyTable()) {
    const std::vector<std::string> have = Segments(k.name);
    if (have.size() != want.size()) continue;
    bool match = true;
    std::string stood;
    for (size_t i = 0; i < have.size() && match; ++i) {
      if (have[i].size() > 2 && have[i].front() == '<' && have[i].back() == '>') {
        match = !want[i].empty();
        stood = want[i];
      } else {
        match = have[i] == want[i];
      }
    }
    if (match) {
      if (placeholder) *placeholder = stood;
      return &k;
    }
  }
  return nullptr;
}

const SceneKey& DeclaredKey(const std::string& name) {
  const SceneKey* k = FindSceneKey(name);
  if (!k) throw std::logic_error("scene key '" + name + "' is read but not declared in keys/scene_keys.cc");
  return *k;
}

void CheckKeyValue(const std::string& name, double v, const std::string& where) {
  const SceneKey& k = DeclaredKey(name);
  if (!std::isfinite(v)) throw InputError(where + " must be finite");
  if (k.type == KeyType::kInteger && v != std::floor(v)) throw InputError(where + " must be an integer");
  if (!k.range.Contains(v)) throw InputError(where + " must be " + k.range.Requirement(k.unit) + " (got " + KeyNumberText(v) + ")");
}

std::string SceneKey::PluginAttribute() const {
  if (name.find('<') != std::string::npos || name == "seed") return "";
  return name == "run_seed" ? "seed" : name;
}

std::string SceneKeysMarkdown() {
  std::ostringstream os;
  os << "| Key | Type | Unit | Default | Allowed | Required | Plugin attribute | Meaning |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const SceneKey& k : SceneKeyTable()) {
    std::string allowed;
    if (k.type == KeyType::kChoice) {
      for (const std::string& c : k.choices) allowed += (allowed.empty() ? "`" : ", `") + c + "`";
    } else if (k.type == KeyType::kNumber || k.type == KeyType::kInteger || k.type == KeyType::kNumbers) {
      allowed = k.range.Text();
    }
    std::string name = k.name;
    for (char& c : name)
      if (c == '<' || c == '>') c = c == '<' ? '{' : '}';  // Markdown would eat <car> as a tag
    const std::string attribute = k.PluginAttribute();
    os << "| `" << name << "` | " << k.TypeText() << " | " << k.unit << " | " << k.DefaultText() << " | " << allowed
       << " | " << k.required << " | " << (attribute.empty() ? "" : "`" + attribute + "`") << " | " << k.doc << " |\n";
  }
  return os.str();
}

}  // namespace swarmnav
