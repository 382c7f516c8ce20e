#include "core/input_file.h"
#include "core/strict_yaml.h"
#include "sim/scene_spec_yaml.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/yaml_fields.h"
#include "keys/scene_keys.h"
#include "sim/mjcf_text.h"

namespace swarmnav {
namespace {

using yaml_fields::Fail;

constexpr int kMaxItems = 1000;  // cars, obstacles, pedestrians, waypoints per pedestrian, keys

// "cars[2]" + ".goal" -> "cars[2].goal"; "" + "map" -> "map".
std::string Join(const std::string& parent, const std::string& key) { return parent.empty() ? key : parent + "." + key; }

std::string Indexed(const std::string& list, size_t i) { return list + "[" + std::to_string(i) + "]"; }

// Letters, digits and underscores (a car's name is the prefix of all its MJCF names, sim/car_names.h).
bool ValidName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// Distance from p to the obstacle's outline (0 inside it).
double Distance(Vec2 p, const SceneObstacle& o) {
  if (o.shape == SceneObstacle::Shape::kCylinder) return std::max(0.0, Norm(p - o.center) - o.radius);
  const double dx = std::max(0.0, std::fabs(p.x - o.center.x) - o.half.x);
  const double dy = std::max(0.0, std::fabs(p.y - o.center.y) - o.half.y);
  return std::hypot(dx, dy);
}

// For a `keys:` name the generator writes itself: how a spec sets it (its row's spec field or note; ""
// for a key the generator does not write).
std::string HowTheSpecSets(const std::string& name) {
  const SceneKey* k = FindSceneKey(name);
  if (!k) return "";
  if (!k->spec_field.empty()) return "set it with the spec field " + k->spec_field;
  return k->spec_note;
}

// A key's spec field inside its group, and the group ("lidar.rays": "rays", "lidar").
std::string SubField(const SceneKey& k) { return k.spec_field.substr(k.spec_field.find('.') + 1); }
std::string SpecGroup(const SceneKey& k) { return k.spec_field.substr(0, k.spec_field.find('.')); }

// "(0, 10000]" with the spec's number format.
std::string RangeText(const KeyRange& r) {
  return (r.lo_open ? "(" : "[") + Num(r.lo) + ", " + Num(r.hi) + (r.hi_open ? ")" : "]");
}

// "a, b or c"
std::string OrList(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

using S = SceneSettings;

// The spec's lists: the fields of the keys the generator writes from them.
const std::string& CarsField() { return AgentsKey().spec_field; }
const std::string& ObstaclesField() { return KeyOf(&S::static_obstacles).spec_field; }
const std::string& PedestriansField() { return KeyOf(&S::pedestrians).spec_field; }
// The spec's groups: lidar (the car's ring) and noise (a run's variation).
std::string LidarGroup() { return SpecGroup(KeyOf(&S::lidar_rays)); }
std::string NoiseGroup() { return SpecGroup(KeyOf(&S::start_position_sigma)); }

class SpecReader {
 public:
  SpecReader(std::string source, const CarSpec& car) : src_(std::move(source)) { out_.car = car; }

  SceneSpecFile Read(const YAML::Node& root) {
    if (!root.IsMap()) Fail(src_, "(top level)", "expected a YAML mapping (map:, cars:, ...)");
    const SceneKey &map = KeyOf(&S::map_size), &layout = KeyOf(&S::layout), &seed = KeyOf(&S::layout_seed),
                   &rate = KeyOf(&S::control_rate), &time_limit = KeyOf(&S::time_limit),
                   &planner = KeyOf(&S::planner), &policy = KeyOf(&S::policy);
    std::map<std::string, YAML::Node> top =
        Fields(root, "", {map.spec_field, layout.spec_field, seed.spec_field, rate.spec_field, time_limit.spec_field,
                          planner.spec_field, policy.spec_field, LidarGroup(), NoiseGroup(), "pedestrian_radius",
                          CarsField(), ObstaclesField(), PedestriansField(), "keys"});
    SceneSpec& s = out_.settings;
    s.layout = "custom";
    if (!top.count(map.spec_field)) Fail(src_, map.spec_field, "required: the arena side L [m]");
    s.map_size = Number(top[map.spec_field], map.spec_field);
    if (!map.range.Contains(s.map_size))
      Fail(src_, map.spec_field, "must be a finite size in " + RangeText(map.range) + " " + map.unit);
    half_ = s.map_size / 2;
    if (top.count(layout.spec_field)) s.layout = Choice(top[layout.spec_field], layout);
    if (top.count(seed.spec_field)) s.seed = Seed(top[seed.spec_field], seed.spec_field);
    if (top.count(rate.spec_field)) s.control_rate = KeyNumber(top[rate.spec_field], rate);
    if (top.count(time_limit.spec_field)) s.time_limit = KeyNumber(top[time_limit.spec_field], time_limit);
    if (top.count(planner.spec_field)) s.planner = Choice(top[planner.spec_field], planner);
    if (top.count(policy.spec_field)) {
      s.policy = Text(top[policy.spec_field], policy.spec_field);
      if (s.policy.empty()) Fail(src_, policy.spec_field, "must name a policy file");
    }
    if (top.count("pedestrian_radius"))
      s.pedestrian_radius = InRange(top["pedestrian_radius"], "pedestrian_radius", 0, 0.85, "m", true, false);
    if (top.count(LidarGroup())) ReadLidar(top[LidarGroup()]);
    if (top.count(NoiseGroup())) ReadNoise(top[NoiseGroup()]);
    if (!top.count(CarsField())) Fail(src_, CarsField(), "required: a list of cars ({start: [x, y], goal: [x, y]})");
    const YAML::Node& cars = top[CarsField()];
    ListOf(cars, CarsField(), 1);
    for (size_t i = 0; i < cars.size(); ++i) ReadCar(cars[i], Indexed(CarsField(), i));
    if (top.count(ObstaclesField())) {
      const YAML::Node& obs = top[ObstaclesField()];
      ListOf(obs, ObstaclesField(), 0);
      for (size_t i = 0; i < obs.size(); ++i) ReadObstacle(obs[i], Indexed(ObstaclesField(), i));
    }
    if (top.count(PedestriansField())) {
      const YAML::Node& peds = top[PedestriansField()];
      ListOf(peds, PedestriansField(), 0);
      for (size_t i = 0; i < peds.size(); ++i) ReadPedestrian(peds[i], Indexed(PedestriansField(), i));
    }
    CheckPlacement();
    if (top.count("keys")) ReadKeys(top["keys"]);
    return out_;
  }

 private:
  // The entries of mapping `node` (named `field`), each from `known` (LoadStrictYaml refused repeated keys).
  std::map<std::string, YAML::Node> Fields(const YAML::Node& node, const std::string& field,
                                           const std::vector<std::string>& known) {
    if (!node.IsMap()) Fail(src_, field.empty() ? "(top level)" : field, "expected a mapping");
    std::map<std::string, YAML::Node> out;
    for (const auto& kv : node) {
      const std::string key = yaml_fields::KeyOf(kv.first, src_, field);
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        Fail(src_, Join(field, key), "unknown field (known" + (field.empty() ? std::string() : " in " + field) +
                                         ": " + list + ")");
      }
      out.emplace(key, kv.second);
    }
    return out;
  }

  double Number(const YAML::Node& n, const std::string& field) {
    if (!n.IsScalar()) Fail(src_, field, "expected a number");
    return yaml_fields::As<double>(n, src_, field);
  }

  double InRange(const YAML::Node& n, const std::string& field, double lo, double hi, const std::string& unit,
                 bool lo_open, bool hi_closed = true) {
    const double v = Number(n, field);
    const bool ok = (lo_open ? v > lo : v >= lo) && (hi_closed ? v <= hi : v < hi);
    if (!ok)
      Fail(src_, field, "must be in " + std::string(lo_open ? "(" : "[") + Num(lo) + ", " + Num(hi) +
                            (hi_closed ? "]" : ")") + (unit.empty() ? "" : " " + unit) + " (got " + Num(v) + ")");
    return v;
  }

  std::string Text(const YAML::Node& n, const std::string& field) {
    if (!n.IsScalar()) Fail(src_, field, "expected text");
    return n.Scalar();
  }

  uint64_t Seed(const YAML::Node& n, const std::string& field) {
    const std::string t = n.IsScalar() ? n.Scalar() : "";
    errno = 0;
    const unsigned long long v = t.empty() ? 0 : std::strtoull(t.c_str(), nullptr, 10);
    if (t.empty() || t.size() > 20 || t.find_first_not_of("0123456789") != std::string::npos || errno == ERANGE)
      Fail(src_, field, "must be a non-negative integer (decimal digits)");
    return v;
  }

  int Integer(const YAML::Node& n, const std::string& field, int lo, int hi) {
    if (!n.IsScalar()) Fail(src_, field, "expected an integer");
    const int v = yaml_fields::As<int>(n, src_, field);
    if (v < lo || v > hi) Fail(src_, field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }

  Vec2 Point(const YAML::Node& n, const std::string& field) {
    auto bad = [&]() { Fail(src_, field, "must be a list of 2 finite numbers"); };
    if (!n.IsSequence() || n.size() != 2) bad();
    double v[2];
    for (size_t i = 0; i < 2; ++i) {
      if (!n[i].IsScalar()) bad();
      try {
        v[i] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        bad();
      }
      if (!std::isfinite(v[i])) bad();
    }
    return {v[0], v[1]};
  }

  // Inside the arena shrunk by `margin` on each side.
  void InArena(Vec2 p, const std::string& field, double margin = 0.0, const std::string& why = "") {
    const double lim = half_ - margin;
    if (!(std::fabs(p.x) <= lim && std::fabs(p.y) <= lim))
      Fail(src_, field, "(" + Nums({p.x, p.y}) + ") lies outside the " + Num(2 * half_) + " x " + Num(2 * half_) +
                            " m arena: |x| and |y| must be <= " + Num(lim) + " m" + why);
  }

  void ListOf(const YAML::Node& n, const std::string& field, size_t min) {
    if (!n.IsSequence() || n.size() < min || n.size() > static_cast<size_t>(kMaxItems))
      Fail(src_, field, "must be a list of " + std::to_string(min) + " to " + std::to_string(kMaxItems) + " entries");
  }

  std::string Name(const YAML::Node& n, const std::string& field) {
    const std::string name = Text(n, field);
    if (!ValidName(name)) Fail(src_, field, "'" + name + "' is not a valid name (1 to 64 letters, digits or _)");
    if (auto it = names_.find(name); it != names_.end())
      Fail(src_, field, "'" + name + "' is already the name of " + it->second);
    return name;
  }

  // A spec field that sets a numeric key: within the key's range (below the generator's bound).
  double KeyNumber(const YAML::Node& n, const SceneKey& k) {
    const KeyRange r = k.GeneratorRange();
    if (k.type == KeyType::kInteger) return Integer(n, k.spec_field, static_cast<int>(r.lo), static_cast<int>(r.hi));
    return InRange(n, k.spec_field, r.lo, r.hi, k.unit, r.lo_open, !r.hi_open);
  }

  // A spec field that sets a choice key: one of its choices.
  std::string Choice(const YAML::Node& n, const SceneKey& k) {
    const std::string v = Text(n, k.spec_field);
    if (std::find(k.choices.begin(), k.choices.end(), v) == k.choices.end())
      Fail(src_, k.spec_field, "must be " + OrList(k.choices) + ", not '" + v + "'");
    return v;
  }

  // lidar: the car's ring (its rays, range and noise keys).
  void ReadLidar(const YAML::Node& n) {
    const SceneKey &rays = KeyOf(&S::lidar_rays), &range = KeyOf(&S::lidar_range), &noise = KeyOf(&S::lidar_noise);
    auto f = Fields(n, LidarGroup(), {SubField(rays), SubField(range), SubField(noise)});
    CarSpec& c = out_.car;
    if (f.count(SubField(rays))) c.lidar_rays = static_cast<int>(KeyNumber(f[SubField(rays)], rays));
    if (f.count(SubField(range))) c.lidar_range = KeyNumber(f[SubField(range)], range);
    if (f.count(SubField(noise))) c.lidar_noise = KeyNumber(f[SubField(noise)], noise);
  }

  // noise: the localisation noise, the start jitter and the pedestrians' speed spread.
  void ReadNoise(const YAML::Node& n) {
    SceneSpec& s = out_.settings;
    const std::pair<const SceneKey&, double*> kNoise[] = {
        {KeyOf(&S::localization, &LocalizationParams::position_sigma), &s.localization_position_sigma},
        {KeyOf(&S::localization, &LocalizationParams::heading_sigma), &s.localization_heading_sigma},
        {KeyOf(&S::start_position_sigma), &s.start_position_sigma},
        {KeyOf(&S::start_heading_sigma), &s.start_heading_sigma},
        {KeyOf(&PedestrianKeys::speed_spread), &s.pedestrian_speed_spread}};
    std::vector<std::string> known;
    for (const auto& [key, dst] : kNoise) known.push_back(SubField(key));
    auto f = Fields(n, NoiseGroup(), known);
    for (const auto& [key, dst] : kNoise)
      if (f.count(SubField(key))) *dst = KeyNumber(f[SubField(key)], key);
  }

  void ReadCar(const YAML::Node& n, const std::string& field) {
    auto f = Fields(n, field, {"name", "start", "goal", "heading"});
    SceneCar c;
    c.name = f.count("name") ? Name(f["name"], field + ".name") : "car" + std::to_string(out_.layout.cars.size());
    if (!f.count("name") && names_.count(c.name))
      Fail(src_, field, "its default name '" + c.name + "' is already the name of " + names_[c.name] + " (give it a name:)");
    names_[c.name] = field;
    if (!f.count("start")) Fail(src_, field + ".start", "required: [x, y] [m]");
    if (!f.count("goal")) Fail(src_, field + ".goal", "required: [x, y] [m]");
    c.start = Point(f["start"], field + ".start");
    c.goal = Point(f["goal"], field + ".goal");
    InArena(c.start, field + ".start");
    InArena(c.goal, field + ".goal");
    if (Norm(c.goal - c.start) < kSceneGoalRadius)
      Fail(src_, field + ".goal", "lies within the goal radius (" + Num(kSceneGoalRadius) + " m) of the start");
    c.yaw = f.count("heading") ? InRange(f["heading"], field + ".heading", -2 * M_PI, 2 * M_PI, "rad", false)
                               : Angle(c.goal - c.start);
    out_.layout.cars.push_back(c);
  }

  void ReadObstacle(const YAML::Node& n, const std::string& field) {
    const std::string usage = "must be {box: {pos: [x, y], size: [half_x, half_y]}} or {cylinder: {pos: [x, y], radius: r}}";
    if (!n.IsMap() || n.size() != 1) Fail(src_, field, usage);
    auto f = Fields(n, field, {"box", "cylinder"});
    SceneObstacle o;
    if (f.count("box")) {
      const std::string at = field + ".box";
      auto b = Fields(f["box"], at, {"pos", "size"});
      if (!b.count("pos") || !b.count("size")) Fail(src_, at, usage);
      o.shape = SceneObstacle::Shape::kBox;
      o.center = Point(b["pos"], at + ".pos");
      o.half = Point(b["size"], at + ".size");
      if (!(o.half.x > 0.0 && o.half.y > 0.0)) Fail(src_, at + ".size", "half extents must be > 0");
      if (!(std::fabs(o.center.x) + o.half.x <= half_ && std::fabs(o.center.y) + o.half.y <= half_))
        Fail(src_, at, "reaches outside the " + Num(2 * half_) + " x " + Num(2 * half_) +
                           " m arena: |pos| + size must be <= " + Num(half_) + " m on both axes");
    } else {
      const std::string at = field + ".cylinder";
      auto c = Fields(f["cylinder"], at, {"pos", "radius"});
      if (!c.count("pos") || !c.count("radius")) Fail(src_, at, usage);
      o.shape = SceneObstacle::Shape::kCylinder;
      o.center = Point(c["pos"], at + ".pos");
      o.radius = InRange(c["radius"], at + ".radius", 0, half_, "m", true);
      if (!(std::fabs(o.center.x) + o.radius <= half_ && std::fabs(o.center.y) + o.radius <= half_))
        Fail(src_, at, "reaches outside the " + Num(2 * half_) + " x " + Num(2 * half_) +
                           " m arena: |pos| + radius must be <= " + Num(half_) + " m on both axes");
    }
    out_.layout.obstacles.push_back(o);
  }

  void ReadPedestrian(const YAML::Node& n, const std::string& field) {
    auto f = Fields(n, field, {"name", "start", "mode", "waypoints", "speed"});
    ScenePedestrian p;
    p.name = f.count("name") ? Name(f["name"], field + ".name") : "ped" + std::to_string(out_.layout.pedestrians.size());
    if (!f.count("name") && names_.count(p.name))
      Fail(src_, field, "its default name '" + p.name + "' is already the name of " + names_[p.name] + " (give it a name:)");
    names_[p.name] = field;
    const double r = out_.settings.pedestrian_radius;
    const std::string why = " (the arena less the pedestrian radius, " + Num(r) + " m)";
    if (!f.count("start")) Fail(src_, field + ".start", "required: [x, y] [m]");
    p.start = Point(f["start"], field + ".start");
    InArena(p.start, field + ".start", r, why);
    p.mode = f.count("mode") ? Text(f["mode"], field + ".mode") : SceneSpec{}.walk;
    if (p.mode != "random" && p.mode != "waypoints")
      Fail(src_, field + ".mode", "must be random or waypoints, not '" + p.mode + "'");
    if (f.count("waypoints")) {
      const std::string at = field + ".waypoints";
      if (p.mode != "waypoints") Fail(src_, at, "given, but mode is " + p.mode + " (set mode: waypoints)");
      ListOf(f["waypoints"], at, 1);
      for (size_t i = 0; i < f["waypoints"].size(); ++i) {
        p.waypoints.push_back(Point(f["waypoints"][i], Indexed(at, i)));
        InArena(p.waypoints.back(), Indexed(at, i), r, why);
      }
    } else if (p.mode == "waypoints") {
      Fail(src_, field + ".waypoints", "required in mode waypoints: a list of [x, y] points [m]");
    } else {
      p.waypoints = {p.start};  // written in both modes (the driver reads them); unused by a random walk
    }
    if (f.count("speed")) p.speed = InRange(f["speed"], field + ".speed", 0, 1.5, "m/s", true);
    else p.speed = SceneSpec{}.pedestrian_speed;
    out_.layout.pedestrians.push_back(p);
  }

  // Cars apart from each other, nothing starting inside an obstacle, goals outside obstacles.
  void CheckPlacement() {
    const SceneLayout& l = out_.layout;
    const double footprint = CarFootprint(out_.car), r_ped = out_.settings.pedestrian_radius;
    for (size_t i = 0; i < l.cars.size(); ++i) {
      const std::string at = Indexed(CarsField(), i);
      for (size_t j = 0; j < i; ++j) {
        const double apart = Norm(l.cars[i].start - l.cars[j].start);
        if (apart < footprint)
          Fail(src_, at + ".start", "overlaps " + Indexed(CarsField(), j) + ": the starts are " + Num(apart) +
                                        " m apart, a car needs " + Num(footprint) + " m (its footprint)");
      }
      for (size_t k = 0; k < l.obstacles.size(); ++k) {
        if (Distance(l.cars[i].start, l.obstacles[k]) < footprint / 2)
          Fail(src_, at + ".start", "the car (a circle of radius " + Num(footprint / 2) + " m) overlaps " +
                                        Indexed(ObstaclesField(), k));
        if (Distance(l.cars[i].goal, l.obstacles[k]) <= 0.0)
          Fail(src_, at + ".goal", "lies inside " + Indexed(ObstaclesField(), k));
      }
    }
    for (size_t i = 0; i < l.pedestrians.size(); ++i) {
      const std::string at = Indexed(PedestriansField(), i) + ".start";
      const Vec2 p = l.pedestrians[i].start;
      for (size_t k = 0; k < l.obstacles.size(); ++k)
        if (Distance(p, l.obstacles[k]) < r_ped) Fail(src_, at, "overlaps " + Indexed(ObstaclesField(), k));
      for (size_t j = 0; j < l.cars.size(); ++j)
        if (Norm(p - l.cars[j].start) < r_ped + footprint / 2) Fail(src_, at, "overlaps " + Indexed(CarsField(), j) + "'s start");
      for (size_t j = 0; j < i; ++j)
        if (Norm(p - l.pedestrians[j].start) < 2 * r_ped) Fail(src_, at, "overlaps " + Indexed(PedestriansField(), j));
    }
  }

  void ReadKeys(const YAML::Node& n) {
    if (!n.IsMap() || n.size() > static_cast<size_t>(kMaxItems))
      Fail(src_, "keys", "must be a mapping of up to " + std::to_string(kMaxItems) + " plugin keys (safety/range: 1.0)");
    for (const auto& kv : n) {
      const std::string name = yaml_fields::KeyOf(kv.first, src_, "keys");
      const std::string at = "keys." + name;
      if (name.rfind("swarmnav/", 0) == 0) Fail(src_, at, "write the key without the swarmnav/ prefix");
      bool ok = !name.empty() && name.front() != '/' && name.back() != '/' && name.find("//") == std::string::npos;
      for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/');
      if (!ok) Fail(src_, at, "not a plugin key name (letters, digits, _ and /, e.g. safety/range)");
      const std::string how = HowTheSpecSets(name);
      if (!how.empty()) Fail(src_, at, "the generator writes swarmnav/" + name + "; " + how);
      const swarmnav::SceneKey* declared = FindSceneKey(name);
      if (!declared) Fail(src_, at, "unknown plugin key (`swarmnav keys` lists them)");
      ExtraKey k = KeyValue(name, kv.second, at);
      const bool numeric = declared->numeric();
      const std::string kind = declared->type == KeyType::kNumber    ? "a number"
                               : declared->type == KeyType::kInteger ? "an integer"
                               : numeric                             ? declared->TypeText()
                                                                     : "text";
      if (numeric == k.is_text) Fail(src_, at, "must be " + kind);
      if (numeric)
        for (double x : k.numbers) CheckKeyValue(name, x, src_ + ": " + at);  // each value's range (key table)
      out_.settings.keys.push_back(std::move(k));
    }
  }

  // A scalar number or a list of numbers is a <numeric> key; other text (and a quoted scalar) a <text> key.
  ExtraKey KeyValue(const std::string& name, const YAML::Node& v, const std::string& at) {
    const std::string usage = "must be a number, a list of numbers or text";
    ExtraKey k;
    k.name = name;
    if (v.IsScalar()) {
      double x = 0.0;
      if (v.Tag() != "!" && YAML::convert<double>::decode(v, x)) {
        if (!std::isfinite(x)) Fail(src_, at, "must be a finite number");
        k.numbers = {x};
      } else {
        k.is_text = true;
        k.text = v.Scalar();
        if (k.text.empty()) Fail(src_, at, usage);
        for (char c : k.text)
          if (static_cast<unsigned char>(c) < 0x20) Fail(src_, at, "text must be one line without control characters");
      }
      return k;
    }
    if (!v.IsSequence() || v.size() == 0 || v.size() > 10000) Fail(src_, at, usage);
    for (size_t i = 0; i < v.size(); ++i) {
      double x = 0.0;
      if (!v[i].IsScalar() || v[i].Tag() == "!" || !YAML::convert<double>::decode(v[i], x) || !std::isfinite(x))
        Fail(src_, Indexed(at, i), "must be a finite number");
      k.numbers.push_back(x);
    }
    return k;
  }

  std::string src_;
  SceneSpecFile out_;
  double half_ = 0.0;
  std::map<std::string, std::string> names_;  // car and pedestrian name -> the entry that has it
};

}  // namespace

SceneSpecFile ParseSceneSpec(const std::string& yaml, const std::string& source, const CarSpec& car) {
  const YAML::Node root = LoadStrictYaml(yaml, source);
  try {
    return SpecReader(source, car).Read(root);
  } catch (const YAML::Exception& e) {  // a structure the field readers did not foresee
    throw InputError(source + ": " + e.what());
  }
}

SceneSpecFile ReadSceneSpecFile(const std::string& path, const CarSpec& car) {
  return ParseSceneSpec(ReadInputFile(path, "scene spec file"), path, car);
}

}  // namespace swarmnav
