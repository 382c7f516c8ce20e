#include "keys/scene_keys.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "core/config.h"
#include "keys/key_reader.h"
#include "keys/scene_settings.h"
#include "planners/factory.h"
#include "planners/registry.h"

namespace swarmnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = M_PI;
constexpr double k2To53 = 9007199254740992.0;  // the largest integer every double below it holds exactly

// Ranges.
KeyRange Any() { return {}; }
KeyRange AtLeast(double lo) { return {lo, kInf, false, false}; }
KeyRange Above(double lo) { return {lo, kInf, true, false}; }
KeyRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
KeyRange OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
KeyRange Open(double lo, double hi) { return {lo, hi, true, true}; }
KeyRange ClosedOpen(double lo, double hi) { return {lo, hi, false, true}; }

using S = SceneSettings;
using P = PedestrianKeys;

// A member of an owner (SceneSettings or PedestrianKeys), possibly inside one of its parameter structs.
template <class Owner, class T>
struct At {
  std::function<T&(Owner&)> ref;
  std::function<const T&(const Owner&)> cref;
};
template <class C>
using OwnerOf = std::conditional_t<std::is_base_of_v<C, S>, S, P>;
template <class C, class T>
At<OwnerOf<C>, T> M(T C::*m) {
  return {[m](OwnerOf<C>& o) -> T& { return o.*m; }, [m](const OwnerOf<C>& o) -> const T& { return o.*m; }};
}
template <class C, class Part, class T>
At<S, T> M(Part C::*part, T Part::*m) {
  return {[part, m](S& s) -> T& { return (s.*part).*m; }, [part, m](const S& s) -> const T& { return (s.*part).*m; }};
}

std::string JoinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// A value of the key's kind into a member of type T, and back.
template <class T>
void Assign(T& member, const KeyValue& v) {
  if constexpr (std::is_same_v<T, std::string>) {
    member = v.text;
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    member = SplitWords(v.text);
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    member = v.numbers;
  } else if constexpr (std::is_same_v<T, bool>) {
    member = v.numbers.at(0) != 0.0;
  } else {
    member = static_cast<T>(v.numbers.at(0));
  }
}
template <class T>
KeyValue ValueOfMember(const T& member) {
  if constexpr (std::is_same_v<T, std::string>) {
    return {{}, member};
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    return {{}, JoinWords(member)};
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    return {member, ""};
  } else {
    return {{static_cast<double>(member)}, ""};
  }
}

template <class Owner, class T>
std::shared_ptr<KeyField<Owner>> FieldOf(At<Owner, T> at) {
  auto f = std::make_shared<KeyField<Owner>>();
  f->set = [at](Owner& o, const KeyValue& v) { Assign(at.ref(o), v); };
  f->get = [at](const Owner& o) { return ValueOfMember(at.cref(o)); };
  f->address = [at](const Owner& o) -> const void* { return &at.cref(o); };
  return f;
}

// Several numbers of one key, each into its member (car/limits: v_max, omega_max, a_max).
std::shared_ptr<KeyField<S>> FieldOf(std::vector<At<S, double>> ats) {
  auto f = std::make_shared<KeyField<S>>();
  f->set = [ats](S& s, const KeyValue& v) {
    for (size_t i = 0; i < ats.size(); ++i) ats[i].ref(s) = v.numbers.at(i);
  };
  f->get = [ats](const S& s) {
    KeyValue v;
    for (const auto& at : ats) v.numbers.push_back(at.cref(s));
    return v;
  };
  f->address = [ats](const S& s) -> const void* { return &ats.front().cref(s); };
  return f;
}

// A choice key whose member holds one value per choice (perception/source: false for `lidar`, true for
// `truth`).
template <class T>
struct Pick {
  At<S, T> at;
  std::vector<std::pair<std::string, T>> choices;
};
template <class T>
std::shared_ptr<KeyField<S>> FieldOf(Pick<T> pick) {
  auto f = std::make_shared<KeyField<S>>();
  f->set = [pick](S& s, const KeyValue& v) {
    for (const auto& [text, value] : pick.choices)
      if (text == v.text) pick.at.ref(s) = value;
  };
  f->get = [pick](const S& s) {
    for (const auto& [text, value] : pick.choices)
      if (pick.at.cref(s) == value) return KeyValue{{}, text};
    throw std::logic_error("scene key table: a member holds no choice's value");
  };
  f->address = [pick](const S& s) -> const void* { return &pick.at.cref(s); };
  return f;
}

// A row being declared: the key and, while the table is built, its fields (a derived default is added
// to them). Builders below make one per key; the methods add what some keys have.
struct Row : SceneKey {
  std::shared_ptr<KeyField<S>> s_field;
  std::shared_ptr<KeyField<P>> p_field;

  void Bind(std::shared_ptr<KeyField<S>> f) { setting = s_field = std::move(f); }
  void Bind(std::shared_ptr<KeyField<P>> f) { pedestrian = p_field = std::move(f); }
  // The member's default becomes the key's (none for a required or derived key, see below).
  void TakeDefault() {
    const KeyValue v = s_field ? s_field->get(SettingsProbe()) : p_field->get(PedestrianProbe());
    if (type == KeyType::kNumber || type == KeyType::kInteger) {
      default_number = v.numbers.at(0);
    } else if (type == KeyType::kNumbers) {
      for (double x : v.numbers) default_text += (default_text.empty() ? "" : " ") + KeyNumberText(x);
    } else if (type == KeyType::kText || type == KeyType::kChoice) {
      default_text = v.text;
    }
  }

  Row&& Required(std::string when) && {
    required = std::move(when);
    return std::move(*this).NoDefault();
  }
  // Absent means something the code says (map_size: no arena check), or the key is informative.
  Row&& NoDefault() && {
    default_number.reset();
    default_text.clear();
    return std::move(*this);
  }
  // A default computed from other keys or tables when the key is absent; `how` says which.
  Row&& Derived(std::string how, std::function<void(S&)> derive) && {
    default_number.reset();
    default_text = std::move(how);
    s_field->derive = std::move(derive);
    return std::move(*this);
  }
  // The spec field that sets it: the key's own name with '/' -> '.' unless given.
  Row&& Spec(std::string field = "") && {
    if (field.empty())
      for (char c : name) field += c == '/' ? '.' : c;
    spec_field = std::move(field);
    return std::move(*this);
  }
  Row&& SpecNote(std::string why) && {
    spec_note = std::move(why);
    return std::move(*this);
  }
  Row&& GeneratorMax(double hi) && {
    generator_max = hi;
    return std::move(*this);
  }
  Row&& Size(int values) && {
    size = values;
    return std::move(*this);
  }
  Row&& Flag(std::string option) && {
    flag = std::move(option);
    return std::move(*this);
  }
};

const char* const kFromUrdf = "it is the car's, from its URDF (swarmnav scene --car), not a spec field";

// Builders: one line per key below.
Row Key(std::string name, KeyType type, std::string unit, KeyRange range, std::string doc) {
  Row k;
  k.name = std::move(name);
  k.type = type;
  k.unit = std::move(unit);
  k.range = range;
  k.doc = std::move(doc);
  return k;
}
template <class Owner, class T>
Row Number(std::string name, std::string unit, At<Owner, T> at, KeyRange range, std::string doc) {
  Row k = Key(std::move(name), KeyType::kNumber, std::move(unit), range, std::move(doc));
  k.Bind(FieldOf(std::move(at)));
  k.TakeDefault();
  return k;
}
template <class Owner, class T>
Row Integer(std::string name, At<Owner, T> at, KeyRange range, std::string doc) {
  Row k = Key(std::move(name), KeyType::kInteger, "", range, std::move(doc));
  k.Bind(FieldOf(std::move(at)));
  k.TakeDefault();
  return k;
}
Row Numbers(std::string name, std::string unit, KeyRange range, std::vector<At<S, double>> ats, std::string doc) {
  Row k = Key(std::move(name), KeyType::kNumbers, std::move(unit), range, std::move(doc));
  k.size = static_cast<int>(ats.size());
  k.Bind(FieldOf(std::move(ats)));
  k.TakeDefault();
  return k;
}
Row Points(std::string name, std::string unit, At<P, std::vector<double>> at, std::string doc) {
  Row k = Key(std::move(name), KeyType::kPoints, std::move(unit), Any(), std::move(doc));
  k.size = -1;
  k.Bind(FieldOf(std::move(at)));
  return k;
}
Row Text(std::string name, At<S, std::string> at, std::string doc) {
  Row k = Key(std::move(name), KeyType::kText, "", Any(), std::move(doc));
  k.Bind(FieldOf(std::move(at)));
  k.TakeDefault();
  return k;
}
template <class Owner>
Row Choice(std::string name, std::vector<std::string> choices, At<Owner, std::string> at, std::string doc) {
  Row k = Key(std::move(name), KeyType::kChoice, "", Any(), std::move(doc));
  k.choices = std::move(choices);
  k.Bind(FieldOf(std::move(at)));
  k.TakeDefault();
  return k;
}
template <class T>
Row Choice(std::string name, Pick<T> pick, std::string doc) {
  Row k = Key(std::move(name), KeyType::kChoice, "", Any(), std::move(doc));
  for (const auto& choice : pick.choices) k.choices.push_back(choice.first);
  k.Bind(FieldOf(std::move(pick)));
  k.TakeDefault();
  return k;
}
Row Names(std::string name, At<S, std::vector<std::string>> at, std::string doc) {
  Row k = Key(std::move(name), KeyType::kNames, "", Any(), std::move(doc));
  k.Bind(FieldOf(std::move(at)));
  return k;
}

// The keys, section by section (the order `swarmnav keys` and docs/scene-keys.md show).
std::vector<Row> RunKeys() {
  return {
      // The run. The car list and the goals are no member of the settings: ReadAgents reads them.
      Key("agents", KeyType::kNames, "", Any(), "the cars (name prefixes, models/cars/README.md), in order")
          .Required(kRequiredByScene).Spec("cars"),
      Key("goal/<car>", KeyType::kNumbers, "m", Any(), "goal x y of that car; within map_size / 2 + 1 m of the centre")
          .Size(2).Required("each car").Spec("cars[].goal"),
      Names("pedestrians", M(&S::pedestrians), "pedestrian bodies driven by the host (absent: none)").Spec(),
      Names("static_obstacles", M(&S::static_obstacles),
            "static obstacle geoms (plots and videos draw them; absent: none)").Spec("obstacles"),
      Choice("layout", {"circle", "random", "corridor", "custom"}, M(&S::layout),
             "how the generator placed the scene (`swarmnav scene`; `custom` for a spec or hand-written scene)")
          .Spec().Flag("--layout"),
      Number("map_size", "m", M(&S::map_size), OpenClosed(0, 1e4),
             "arena side L; the arena is [-L/2, L/2]^2 (absent: goals are only checked against 10 km)")
          .Required("`random` pedestrians").Spec("map").Flag("--map"),
      Integer("seed", M(&S::layout_seed), Closed(0, k2To53),
              "the generator's seed (layout only; run seeds are the host's)").Spec().Flag("--seed"),
      Integer("run_seed", M(&S::seed), Closed(0, k2To53),
              "run seed: LiDAR and localisation noise, start jitter, pedestrian walks and speeds; option `seed=`"),
      Number("control_rate", "Hz", M(&S::control_rate), OpenClosed(0, 1000), "perception, planner and controller rate")
          .Spec().Flag("--control-rate"),
      Number("goal_radius", "m", M(&S::goal_radius), OpenClosed(0, 100),
             "R_goal of Table I: a car this close to its goal has arrived")
          .SpecNote("every scene has R_goal = 0.2 m (Table I), not a spec field"),
      Number("time_limit", "s", M(&S::time_limit), OpenClosed(0, 1e6),
             "a run lasts this long unless `--seconds` says otherwise (absent: 30 s; generated scenes: 4 x longest "
             "start-goal distance / v_max + 10)")
          .NoDefault().Spec(),
      Choice("planner", PlannerNames(), M(&S::planner),
             "what each car runs (generated scenes write `swarmnav`); option `planner=` or `--planner` overrides it")
          .Spec().Flag("--planner"),
      Text("policy", M(&S::policy),
           "checkpoint for a learned planner, relative to the repository root or the installed share/swarmnav "
           "(plugin/policy_factory.h)")
          .Spec().Flag("--policy"),
  };
}

std::vector<Row> StartLidarAndCarKeys() {
  return {
      // Start-pose jitter.
      Number("start/position_sigma", "m", M(&S::start_position_sigma), Closed(0, 0.2),
             "each reset moves every car's start by N(0, sigma) in x and y, clipped to 3 sigma (generated scenes: 0.03)")
          .Spec("noise.start_position").Flag("--start-jitter"),
      Number("start/heading_sigma", "rad", M(&S::start_heading_sigma), Closed(0, 0.3),
             "each reset turns every car's start by N(0, sigma), clipped to 3 sigma (generated scenes: 0.05)")
          .Spec("noise.start_heading").Flag("--start-heading-jitter"),
      // LiDAR.
      Integer("lidar/rays", M(&S::lidar_rays), Closed(1, 1000),
              "rangefinders per car, `<car>_lidar_00` on (each one is read; a car with more is refused)")
          .Spec().Flag("--rays"),
      Number("lidar/range", "m", M(&S::lidar_range), OpenClosed(0, 100), "r_max: returns at or beyond it are no return")
          .Spec().Flag("--range"),
      Number("lidar/noise", "m", M(&S::lidar_noise), Closed(0, 1), "Gaussian range noise std (generated scenes: 0.02, Livox Mid-360)")
          .Spec().Flag("--noise"),
      Number("lidar/height", "m", M(&S::lidar_height), Any(), "scan plane height (written by the generator; informative)")
          .NoDefault().SpecNote(kFromUrdf),
      // Car geometry and limits (written by the generator from the URDF).
      Number("car/wheelbase", "m", M(&S::car, &AckermannParams::wheelbase), Above(0), "L: rear axle to front axle")
          .Required(kRequiredByScene).SpecNote(kFromUrdf),
      Number("car/track", "m", M(&S::car, &AckermannParams::track), Above(0), "W: distance between the rear wheels' contact points")
          .Required(kRequiredByScene).SpecNote(kFromUrdf),
      Number("car/front_track", "m", M(&S::car, &AckermannParams::front_track), Above(0), "W_f: distance between the knuckle pivots")
          .Derived("car/track", [](S& s) { s.car.front_track = s.car.track; }).SpecNote(kFromUrdf),
      Number("car/wheel_radius", "m", M(&S::car, &AckermannParams::wheel_radius), Above(0), "r")
          .Required(kRequiredByScene).SpecNote(kFromUrdf),
      Number("car/rear_axle_x", "m", M(&S::rear_axle_x), Any(), "rear axle x in the chassis frame").SpecNote(kFromUrdf),
      Number("car/steer_limit", "rad", M(&S::steer_limit), Open(0, kPi / 2),
             "knuckle limit of the inner wheel; the bicycle model's limit is the angle at which the inner "
             "knuckle reaches it")
          .Required(kRequiredByScene).SpecNote(kFromUrdf),
      Number("car/steer_rate", "rad/s", M(&S::car, &AckermannParams::max_steer_rate), Above(0),
             "knuckle slew-rate limit for the controller")
          .SpecNote(kFromUrdf),
      Number("car/wheel_speed_limit", "rad/s", M(&S::wheel_speed_limit), Above(0), "drive actuators' limit (informative)")
          .NoDefault().SpecNote(kFromUrdf),
      Numbers("car/limits", "m/s, rad/s, m/s^2", Above(0),
              {M(&S::car, &AckermannParams::max_speed), M(&S::car, &AckermannParams::max_yaw_rate),
               M(&S::car, &AckermannParams::max_accel)},
              "v_max, omega_max, a_max: the paper's real cars' (0.6, 1.1, 0.5), lowered by the generator to "
              "what the URDF's car can do (wheel speed limit x wheel radius; the yaw rate of its tightest turn)"),
  };
}

std::vector<Row> PedestrianAndControlKeys() {
  using Car = AckermannParams;
  return {
      // Pedestrians.
      Choice("ped/<ped>/mode", {"waypoints", "random"}, M(&P::mode),
             "`waypoints`: back and forth along them; `random`: constant speed, headings re-drawn at "
             "exponential intervals, reflecting at the arena edge")
          .Required(kRequiredByPedestrian).Spec("pedestrians[].mode"),
      Number("ped/<ped>/speed", "m/s", M(&P::speed), OpenClosed(0, 10), "walking speed (Sec. V-C: 0.3)")
          .Required(kRequiredByPedestrian).Spec("pedestrians[].speed"),
      Points("ped/<ped>/waypoints", "m", M(&P::waypoints),
             "x0 y0 x1 y1 ..., visited cyclically (the generator writes them in both modes)")
          .Required("`waypoints` mode").Spec("pedestrians[].waypoints"),
      Number("ped/<ped>/turn_mean", "s", M(&P::turn_mean), Above(0), "mean time between heading re-draws (`random`)")
          .SpecNote("the generator sets it for each of the spec's pedestrians"),
      Number("ped/<ped>/speed_spread", "", M(&P::speed_spread), Closed(0, 0.5),
             "each run walks at speed x (1 + N(0, spread)), clipped to 0.5-1.5 x speed (generated scenes: 0.15)")
          .Spec("noise.pedestrian_speed_spread").Flag("--pedestrian-speed-spread"),
      // Controller (control/ackermann_params.h).
      Number("control/heading_gain", "1/s", M(&S::car, &Car::heading_gain), Above(0), "omega* = gain x heading error"),
      Number("control/min_speed_fraction", "", M(&S::car, &Car::min_speed_fraction), Closed(0, 1),
             "forward speed >= this fraction of the command while turning"),
      Number("control/reverse_angle", "rad", M(&S::car, &Car::reverse_angle), OpenClosed(kPi / 2, kPi),
             "reverse when the command is more than this behind"),
      Number("control/reverse_max_command", "m/s", M(&S::car, &Car::reverse_max_command), AtLeast(0), "... and no faster than this"),
      Number("control/reverse_max_distance", "m", M(&S::car, &Car::reverse_max_distance), AtLeast(0),
             "a reverse episode ends after this distance, the car then turns round forward (0: no limit)"),
      Number("control/max_reverse_speed", "m/s", M(&S::car, &Car::max_reverse_speed), Above(0), "reverse speed limit"),
      Number("control/stop_speed", "m/s", M(&S::car, &Car::stop_speed), AtLeast(0), "slower commands mean stop"),
  };
}

std::vector<Row> ApproachEscapeAndKeepRightKeys() {
  using A = GoalApproachParams;
  using E = StuckEscapeParams;
  using K = KeepRightParams;
  return {
      // GoalApproach (onboard/goal_approach.h).
      Integer("approach/enabled", M(&S::stages, &OnboardStages::goal_approach), Closed(0, 1),
              "1: the goal-approach stage runs; 0: the planner's command goes to the controller as it is"),
      Number("approach/radius", "m", M(&S::approach, &A::radius), AtLeast(0),
             "GoalApproach acts this close to the goal (0 with drive_radius 0: off)"),
      Number("approach/speed", "m/s", M(&S::approach, &A::speed), Above(0),
             "speed of its reversing and turning manoeuvres (<= control/reverse_max_command)"),
      Number("approach/behind_angle", "rad", M(&S::approach, &A::behind_angle), Closed(0, kPi),
             "reverse straight at a goal whose bearing exceeds this (>= control/reverse_angle)"),
      Number("approach/drive_radius", "m", M(&S::approach, &A::drive_radius), AtLeast(0),
             "drive straight at a reachable goal this close (<= radius)"),
      Number("approach/drive_speed", "m/s", M(&S::approach, &A::drive_speed), Above(0), "... this fast"),
      Number("approach/clearance", "m", M(&S::approach, &A::clearance), AtLeast(0),
             "a manoeuvre is skipped while an object is this close to the swept centre line (0: only one across it)"),
      Number("approach/sweep", "m", M(&S::approach, &A::sweep), AtLeast(0), "length of a back-out / pull-out checked for clearance"),
      Number("approach/half_length", "m", M(&S::approach, &A::half_length), AtLeast(0),
             "the car's half-length, added to the swept segment (the generator writes the car's outline)"),
      // StuckEscape (onboard/stuck_escape.h).
      Integer("escape/enabled", M(&S::stages, &OnboardStages::stuck_escape), Closed(0, 1),
              "1: the stuck-escape stage runs; 0: the planner always steers for the goal"),
      Number("escape/stuck_time", "s", M(&S::escape, &E::stuck_time), AtLeast(0),
             "no `progress` towards the goal for this long: stuck (0: off)"),
      Number("escape/progress", "m", M(&S::escape, &E::progress), Above(0), "what counts as progress towards the goal"),
      Number("escape/escape_time", "s", M(&S::escape, &E::escape_time), Above(0), "how long a substitute goal is kept"),
      Number("escape/angle", "rad", M(&S::escape, &E::angle), Open(0, kPi),
             "its direction off the goal direction (right first, then alternating)"),
      Number("escape/distance", "m", M(&S::escape, &E::distance), Above(0), "its distance from where the car was stuck"),
      Number("escape/min_goal_distance", "m", M(&S::escape, &E::min_goal_distance), AtLeast(0), "no escapes this close to the goal"),
      Number("escape/clearance", "m", M(&S::escape, &E::clearance), AtLeast(0),
             "a static return this close to a way out's line blocks it"),
      Number("escape/min_free", "m", M(&S::escape, &E::min_free), AtLeast(0),
             "a way out blocked nearer than this is not taken (<= distance; 0: sides not checked)"),
      // KeepRight (onboard/keep_right.h).
      Integer("keep_right/enabled", M(&S::stages, &OnboardStages::keep_right), Closed(0, 1),
              "1: the keep-right stage runs; 0: the goal direction is never turned"),
      Number("keep_right/angle", "rad", M(&S::keep_right, &K::angle), ClosedOpen(0, kPi / 2),
             "the goal direction turns this far right while an oncoming mover is ahead (0: off)"),
      Number("keep_right/distance", "m", M(&S::keep_right, &K::distance), Above(0), "... closer than this (and than the goal)"),
      Number("keep_right/cone", "rad", M(&S::keep_right, &K::cone), OpenClosed(0, kPi), "... its bearing within this of the goal direction"),
  };
}

std::vector<Row> SafetyKeys() {
  using F = SafetyFilterParams;
  return {
      // SafetyFilter (onboard/safety_filter.h).
      Integer("safety/enabled", M(&S::stages, &OnboardStages::safety_filter), Closed(0, 1),
              "1: the safety-filter stage runs; 0: the controller's command is applied unchecked"),
      Number("safety/range", "m", M(&S::safety, &F::range), AtLeast(0),
             "SafetyFilter checks scan returns this close to the chassis centre (0: off)"),
      Number("safety/margin", "m", M(&S::safety, &F::margin), AtLeast(0), "clearance kept around the car's rectangle"),
      Number("safety/half_length", "m", M(&S::safety, &F::half_length), Above(0),
             "the car's rectangle about the chassis centre, shell and wheels (the generator writes the car's "
             "outline): half-length"),
      Number("safety/half_width", "m", M(&S::safety, &F::half_width), Above(0), "... half-width"),
      Number("safety/sample_time", "s", M(&S::safety, &F::sample_time), Closed(1e-3, 1), "collision-check step along a predicted path"),
      Number("safety/recovery_time", "s", M(&S::safety, &F::recovery_time), Above(0), "a blocked, stopped car backs off this long"),
      Number("safety/recovery_speed", "m/s", M(&S::safety, &F::recovery_speed), Above(0),
             "... this fast (<= min(v_max, control/max_reverse_speed))"),
      Number("safety/mover_factor", "", M(&S::safety, &F::mover_factor), AtLeast(1),
             "returns on a moving track are also checked displaced towards the car by this x its own motion"),
      Number("safety/wheel_half_width", "m", M(&S::safety, &F::wheel_half_width), AtLeast(0),
             "the steered front wheels are checked too, as boxes this wide turned by their angles (0: chassis only)"),
      Number("safety/bridge_gap", "m", M(&S::safety, &F::bridge_gap), AtLeast(0),
             "ray-adjacent returns closer than this are joined by points (0: off)"),
      Number("safety/bridge_spacing", "m", M(&S::safety, &F::bridge_spacing), Above(0), "... every this far"),
      Number("safety/bridge_range", "m", M(&S::safety, &F::bridge_range), AtLeast(0),
             "... when the nearer return is within this of the LiDAR"),
      Integer("safety/previous_scan", M(&S::safety, &F::previous_scan), Closed(0, 1),
              "1: the previous scan's static returns, carried forward by the command since, are checked too; 0: off"),
  };
}

std::vector<Row> PerceptionKeys() {
  using Q = PerceptionParams;
  return {
      // Perception (perception/perception_params.h).
      Choice("perception/source", Pick<bool>{M(&S::truth_neighbors), {{"lidar", false}, {"truth", true}}},
             "what the planner side sees: the LiDAR perception's tracks, or the true objects within the LiDAR range "
             "(a gap-study ablation; the safety filter always checks the scan)"),
      Number("perception/range_min", "m", M(&S::perception, &Q::range_min), AtLeast(0),
             "returns closer than this are ignored (the car's own body)"),
      Number("perception/break_distance", "m", M(&S::perception, &Q::break_distance), Above(0),
             "a cluster breaks where returns are further apart"),
      Number("perception/break_factor", "", M(&S::perception, &Q::break_factor), AtLeast(0),
             "... or further than this x range x ray spacing"),
      Number("perception/line_tolerance", "m", M(&S::perception, &Q::line_tolerance), AtLeast(0),
             "clusters on one straight line are merged (0: off)"),
      Number("perception/line_max_gap", "m", M(&S::perception, &Q::line_max_gap), AtLeast(0), "... across gaps up to this"),
      Integer("perception/min_fit_points", M(&S::perception, &Q::min_fit_points), AtLeast(3),
              "clusters with this many returns get a circle fit"),
      Number("perception/min_radius", "m", M(&S::perception, &Q::min_radius), Above(0),
             "estimated radii are clamped to [min_radius, max_radius]"),
      Number("perception/max_radius", "m", M(&S::perception, &Q::max_radius), Above(0),
             "clusters longer than 2 x this are static structures"),
      Number("perception/segment_radius", "m", M(&S::perception, &Q::segment_radius), Above(0),
             "radius of the discs a structure is split into"),
      Integer("perception/max_segment_discs", M(&S::perception, &Q::max_segment_discs), AtLeast(0), "discs reported per structure"),
      Number("perception/gate", "m", M(&S::perception, &Q::gate), Above(0),
             "a detection further than this from a track's prediction is not it"),
      Number("perception/alpha", "", M(&S::perception, &Q::alpha), OpenClosed(0, 1), "alpha-beta tracker: position gain"),
      Number("perception/beta", "", M(&S::perception, &Q::beta), Open(0, 2), "... velocity gain"),
      Number("perception/radius_gain", "", M(&S::perception, &Q::radius_gain), OpenClosed(0, 1),
             "exponential average of a track's radius"),
      Number("perception/velocity_gate", "m/s", M(&S::perception, &Q::velocity_gate), AtLeast(0),
             "slower tracks keep a zero velocity estimate"),
      Integer("perception/max_misses", M(&S::perception, &Q::max_misses), AtLeast(0),
              "a track not seen for more scans than this is dropped"),
      Number("perception/static_speed", "m/s", M(&S::perception, &Q::static_speed), AtLeast(0),
             "a track slower than this is a static obstacle"),
      Number("perception/move_distance", "m", M(&S::perception, &Q::move_distance), AtLeast(0), "... unless it has moved this far"),
      Number("perception/max_speed", "m/s", M(&S::perception, &Q::max_speed), Above(0), "estimated speeds are clamped to this"),
      Choice("perception/classification",
             Pick<NeighborClassification>{M(&S::perception, &Q::classification),
                                          {{"non_reciprocal", NeighborClassification::kNonReciprocal},
                                           {"by_radius", NeighborClassification::kByRadius}}},
             "every track is a non-reciprocal obstacle, or tracks of a car's radius are robots"),
      Numbers("perception/robot_radius", "m", AtLeast(0),
              {M(&S::perception, &Q::robot_radius_min), M(&S::perception, &Q::robot_radius_max)},
              "min max radius of a robot (`by_radius`)"),
  };
}

std::vector<Row> LocalizationSensingAndOrcaKeys() {
  using L = LocalizationParams;
  return {
      // Localisation (perception/localization.h).
      Number("localization/rate", "Hz", M(&S::localization, &L::rate), Above(0), "pose samples per second"),
      Number("localization/latency", "s", M(&S::localization, &L::latency), AtLeast(0),
             "a sample taken at t is available at t + latency"),
      Number("localization/position_sigma", "m", M(&S::localization, &L::position_sigma), AtLeast(0),
             "per-axis position noise std (generated scenes: 0.01)")
          .Spec("noise.position").GeneratorMax(0.5).Flag("--position-noise"),
      Number("localization/heading_sigma", "rad", M(&S::localization, &L::heading_sigma), AtLeast(0),
             "heading noise std (generated scenes: 0.01)")
          .Spec("noise.heading").GeneratorMax(0.5).Flag("--heading-noise"),
      Number("localization/velocity_sigma", "m/s", M(&S::localization, &L::velocity_sigma), AtLeast(0), "per-axis velocity noise std"),
      // What the planner senses.
      Integer("sensing/max_neighbors", M(&S::sensing, &SensingParams::max_neighbors), Closed(1, 1000),
              "objects in the planner's view (a policy still reads Table I's m = 5)"),
      Number("sensing/radius", "m", M(&S::sensing, &SensingParams::radius), Above(0),
             "the virtual radius used for avoidance (the generator writes R_c plus the growth of the car's "
             "circumscribed radius beyond the shipped car's)")
          .Derived("R_c of Table I (0.3)", [](S& s) { s.sensing.radius = TableI{}.R_c; }),
      Number("sensing/max_speed", "m/s", M(&S::sensing, &SensingParams::max_speed), Above(0), "the planner's speed limit")
          .Derived("car/limits v_max", [](S& s) { s.sensing.max_speed = s.car.max_speed; }),
      Choice("sensing/self_velocity", Pick<bool>{M(&S::self_velocity_command), {{"measured", false}, {"command", true}}},
             "the car's velocity the planner is told: the localiser's or its own previous command")
          .Derived("`command` for swarmnav, rl-rvo and rl-rvo-ours, `measured` for orca, rvo, pca",
                   [](S& s) { s.self_velocity_command = IsLearnedMethod(s.planner); }),
      Number("sensing/pref_perturbation", "m/s", M(&S::pref_perturbation), AtLeast(0),
             "seeded random offset of v_pref per control step (breaks exact symmetry)"),
      // ORCA.
      Number("orca/time_horizon", "s", M(&S::orca_time_horizon), Any(), "ORCA's tau for robots (<= 0: OrcaParams' 2 s)"),
      Number("orca/time_horizon_obstacle", "s", M(&S::orca_time_horizon_obstacle), Any(),
             "ORCA's tau for obstacles (<= 0: OrcaParams' 2 s)"),
  };
}

std::vector<SceneKey> MakeTable() {
  std::vector<SceneKey> t;
  for (auto section : {RunKeys, StartLidarAndCarKeys, PedestrianAndControlKeys, ApproachEscapeAndKeepRightKeys,
                       SafetyKeys, PerceptionKeys, LocalizationSensingAndOrcaKeys})
    for (Row& k : section()) t.push_back(std::move(k));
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
    if (v == k2To53) return std::string("2^53");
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

std::string SceneKey::Instance(const std::string& entity) const {
  const size_t open = name.find('<');
  if (open == std::string::npos) return name;
  return name.substr(0, open) + entity + name.substr(name.find('>', open) + 1);
}

std::string SceneKey::Full(const std::string& entity) const { return "swarmnav/" + Instance(entity); }

KeyRange SceneKey::GeneratorRange() const {
  KeyRange r = range;
  if (generator_max && *generator_max < r.hi) {
    r.hi = *generator_max;
    r.hi_open = false;
  }
  return r;
}

std::string OptionKeyName(const std::string& option) {
  for (const SceneKey& k : SceneKeyTable())
    if (k.PluginAttribute() == option) return k.name;
  return option;
}

const SceneKey& AgentsKey() { return DeclaredKey("agents"); }
const SceneKey& GoalKey() { return DeclaredKey("goal/<car>"); }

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
