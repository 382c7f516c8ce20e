#include "sim/engine_plugin_names.h"
#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "core/config.h"
#include "core/vec2.h"
#include "planners/registry.h"
#include "sim/car_mjcf.h"
#include "sim/car_names.h"
#include "sim/mjcf_text.h"
#include "world/scenario.h"

namespace swarmnav {
namespace {

constexpr double kObstacleHeight = 0.5;    // static obstacles are 0.5 m tall
constexpr double kPedestrianHeight = 1.7;  // [m]
constexpr double kPedestrianMass = 70.0;   // [kg]
constexpr double kCorridorWidth = 1.2;     // [m], inner width
constexpr double kWallThickness = 0.1;     // [m]
constexpr double kGoalRadius = kSceneGoalRadius;

// The radius of the circle around an obstacle (Clear's distance rule).
double Reach(const SceneObstacle& o) {
  return o.shape == SceneObstacle::Shape::kBox ? std::hypot(o.half.x, o.half.y) : o.radius;
}

bool Clear(Vec2 p, double r, const std::vector<Vec2>& points, const std::vector<SceneObstacle>& obs, double gap) {
  for (Vec2 q : points)
    if (Norm(p - q) < r + gap) return false;
  for (const SceneObstacle& o : obs)
    if (Norm(p - o.center) < r + Reach(o) + gap) return false;
  return true;
}

// Static discs of radius 0.2-0.4 m drawn in the disc of radius `region` (circle) or the arena (random),
// at least 3 robot radii (0.6 m) from starts, goals and each other; the last draw is kept after 1000 tries.
void PlaceDiscs(SceneLayout& lay, int count, double half, bool in_disc, double region, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> rad(0.2, 0.4), unit(0.0, 1.0);
  std::vector<Vec2> taken;
  for (const SceneCar& c : lay.cars) taken.push_back(c.start);
  for (const SceneCar& c : lay.cars) taken.push_back(c.goal);
  for (const ScenePedestrian& p : lay.pedestrians) taken.push_back(p.start);
  for (int i = 0; i < count; ++i) {
    SceneObstacle o;
    o.radius = rad(rng);
    for (int tries = 0; tries < 1000; ++tries) {
      if (in_disc) {
        o.center = FromPolar(region * std::sqrt(unit(rng)), 2.0 * M_PI * unit(rng));
      } else {
        o.center = {(2 * unit(rng) - 1) * (half - o.radius), (2 * unit(rng) - 1) * (half - o.radius)};
      }
      if (Clear(o.center, o.radius, taken, lay.obstacles, 0.6)) break;
    }
    lay.obstacles.push_back(o);
  }
}

std::vector<Vec2> Waypoints(Vec2 start, Vec2 mirrored) {
  if (Norm(mirrored - start) < 0.5) mirrored = start + Vec2{1.0, 0.0};  // a start at the centre walks 1 m
  return {start, mirrored};
}

std::string CarName(size_t i) { return "car" + std::to_string(i); }

ScenePedestrian Walker(const SceneSpec& spec, size_t i, Vec2 start, Vec2 mirrored) {
  return {"ped" + std::to_string(i), start, spec.walk, Waypoints(start, mirrored), spec.pedestrian_speed};
}

SceneLayout MakeCorridor(const SceneSpec& spec, std::mt19937_64& rng) {
  SceneLayout lay;
  const double half = spec.map_size / 2;
  const int left = (spec.cars + 1) / 2, right = spec.cars / 2;
  // Lanes across the corridor, rows of at most 3 cars 0.5 m apart along x, 0.4 m in from the arena ends.
  auto place = [&](int k, int n, double x_end, double dir) {
    const int per_row = std::min(n, 3), row = k / 3, col = k % 3;
    const int in_row = std::min(per_row, n - row * 3);
    const double lane = kCorridorWidth - 0.5;
    const double y = -lane / 2 + lane * (col + 0.5) / in_row;
    return Vec2{x_end + dir * 0.5 * row, y};
  };
  int li = 0, ri = 0;
  for (int i = 0; i < spec.cars; ++i) {
    if (i % 2 == 0) {
      const Vec2 s = place(li++, left, -half + 0.4, +1.0);
      lay.cars.push_back({CarName(i), s, 0.0, {-s.x, s.y}});
    } else {
      const Vec2 s = place(ri++, right, half - 0.4, -1.0);
      lay.cars.push_back({CarName(i), s, M_PI, {-s.x, s.y}});
    }
  }
  // Walls: ceil(S/2) boxes along y = +(W/2 + t/2), floor(S/2) along y = -(W/2 + t/2), each side's
  // boxes evenly over x in [-0.3 L, 0.3 L] with 0.2 m gaps.
  const int top = (spec.static_obstacles + 1) / 2, bottom = spec.static_obstacles / 2;
  const double span = 0.6 * spec.map_size;
  for (const auto& [count, sign] : {std::pair{top, 1.0}, std::pair{bottom, -1.0}}) {
    for (int k = 0; k < count; ++k) {
      const double len = span / count - 0.2;
      SceneObstacle o;
      o.shape = SceneObstacle::Shape::kBox;
      o.center = {-span / 2 + span * (k + 0.5) / count, sign * (kCorridorWidth / 2 + kWallThickness / 2)};
      o.half = {len / 2, kWallThickness / 2};
      lay.obstacles.push_back(o);
    }
  }
  std::uniform_real_distribution<double> ux(-span / 2, span / 2),
      uy(-kCorridorWidth / 2 + spec.pedestrian_radius, kCorridorWidth / 2 - spec.pedestrian_radius);
  for (int i = 0; i < spec.pedestrians; ++i) {
    const Vec2 start{ux(rng), uy(rng)};
    lay.pedestrians.push_back(Walker(spec, i, start, {-start.x, start.y}));
  }
  return lay;
}

SceneLayout PlacePaperLayout(const SceneSpec& spec) {
  std::mt19937_64 rng(spec.seed ^ 0x5357524d4e4156ULL);  // stream for what world/scenario.h does not place
  if (spec.layout == "corridor") return MakeCorridor(spec, rng);
  ScenarioSpec ss;
  ss.layout = spec.layout;
  ss.map_size = spec.map_size;
  ss.robots = spec.cars;
  ss.dynamic_obstacles = spec.pedestrians;
  ss.static_obstacles = spec.layout == "random" ? spec.static_obstacles : 0;
  const Scenario sc = MakeScenario(ss, Config{}, spec.seed);
  SceneLayout lay;
  for (const Robot& r : sc.robots) lay.cars.push_back({CarName(lay.cars.size()), r.start, r.heading, r.goal});
  for (const StaticObstacle& s : sc.static_obstacles) {
    SceneObstacle o;
    o.center = s.center;
    o.radius = s.radius;
    lay.obstacles.push_back(o);
  }
  for (const DynamicObstacle& d : sc.dynamic_obstacles)
    lay.pedestrians.push_back(Walker(spec, lay.pedestrians.size(), d.position, -d.position));
  if (spec.layout == "circle") PlaceDiscs(lay, spec.static_obstacles, spec.map_size / 2, true, 0.6 * spec.map_size / 2, rng);
  return lay;
}

void WritePedestrianDefaults(std::ostream& os) {
  // contype 2 / conaffinity 2: pedestrians touch cars and obstacles (conaffinity 3) and each other, not
  // the floor (contype 1 / conaffinity 1); with slide x/y joints only they neither fall nor tip.
  os << "    <default class=\"swarmnav_pedestrian\">\n"
     << "      <joint type=\"slide\" damping=\"0\"/>\n"
     << "      <geom type=\"capsule\" contype=\"2\" conaffinity=\"2\" condim=\"3\" friction=\"0.5 0.005 0.0001\" "
        "rgba=\"0.85 0.45 0.2 1\"/>\n"
     << "      <site type=\"sphere\" size=\"0.02\" rgba=\"0.9 0.9 0.1 1\" group=\"4\"/>\n"
     << "    </default>\n"
     << "    <default class=\"swarmnav_obstacle\">\n"
     << "      <geom contype=\"1\" conaffinity=\"3\" condim=\"3\" rgba=\"0.55 0.55 0.5 1\"/>\n"
     << "    </default>\n";
}

void WritePedestrianBody(std::ostream& os, const std::string& name, Vec2 p, double radius) {
  os << "    <body name=\"" << name << "\" pos=\"" << Nums({p.x, p.y, 0}) << "\" childclass=\"swarmnav_pedestrian\">\n"
     << "      <joint name=\"" << name << "_x\" axis=\"1 0 0\"/>\n"
     << "      <joint name=\"" << name << "_y\" axis=\"0 1 0\"/>\n"
     << "      <geom name=\"" << name << "_geom\" fromto=\"" << Nums({0, 0, radius, 0, 0, kPedestrianHeight - radius})
     << "\" size=\"" << Num(radius) << "\" mass=\"" << Num(kPedestrianMass) << "\"/>\n"
     << "      <site name=\"" << name << "_site\" pos=\"0 0 1\"/>\n"
     << "    </body>\n";
}

void WritePedestrianActuators(std::ostream& os, const std::string& name) {
  // Velocity servo: kv = 10 x mass gives a 0.1 s time constant; 300 N caps the push.
  for (const char* axis : {"x", "y"})
    os << "    <velocity name=\"" << name << "_v" << axis << "\" joint=\"" << name << "_" << axis << "\" kv=\""
       << Num(10 * kPedestrianMass) << "\" ctrllimited=\"true\" ctrlrange=\"-1.5 1.5\" forcelimited=\"true\" "
          "forcerange=\"-300 300\"/>\n";
}

void WritePedestrianSensors(std::ostream& os, const std::string& name) {
  os << "    <framepos name=\"" << name << "_pos\" objtype=\"site\" objname=\"" << name << "_site\"/>\n"
     << "    <framelinvel name=\"" << name << "_vel\" objtype=\"site\" objname=\"" << name << "_site\"/>\n";
}

void WritePedestrianCustom(std::ostream& os, const std::string& name, const std::string& mode, double speed,
                           double speed_spread, const std::vector<Vec2>& waypoints) {
  PedestrianKeys keys;  // turn_mean: the key's default (the 2-D world's)
  keys.mode = mode;
  keys.speed = speed;
  for (Vec2 w : waypoints) keys.waypoints.insert(keys.waypoints.end(), {w.x, w.y});
  keys.speed_spread = speed_spread;
  WritePedestrianKeys(os, keys, name);
}

std::string JoinNums(const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : " ") + Num(v);
  return out;
}

std::string Join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ' ';
    out += w;
  }
  return out;
}

// The <custom> run configuration of a generated scene: the settings, the cars and their goals, the car's
// keys, the obstacles and pedestrians, the noise, then the spec's extra keys.
void WriteSceneCustom(std::ostream& os, const SceneSpec& spec, const SceneLayout& lay, const CarSpec& car,
                      double time_limit) {
  using S = SceneSettings;
  std::vector<std::string> cars, peds, obstacles;
  for (const SceneCar& c : lay.cars) cars.push_back(c.name);
  for (const ScenePedestrian& p : lay.pedestrians) peds.push_back(p.name);
  for (size_t i = 0; i < lay.obstacles.size(); ++i) obstacles.push_back("obstacle" + std::to_string(i));
  WriteCustomKey(os, KeyOf(&S::layout), spec.layout);
  WriteCustomKey(os, KeyOf(&S::map_size), Num(spec.map_size));
  WriteCustomKey(os, KeyOf(&S::layout_seed), std::to_string(spec.seed));
  WriteCustomKey(os, KeyOf(&S::control_rate), Num(spec.control_rate));
  WriteCustomKey(os, KeyOf(&S::time_limit), Num(time_limit));
  WriteCustomKey(os, KeyOf(&S::goal_radius), Num(kGoalRadius));
  WriteCustomKey(os, KeyOf(&S::planner), spec.planner);
  WriteCustomKey(os, KeyOf(&S::policy), spec.policy);
  WriteCustomKey(os, AgentsKey(), Join(cars));
  for (const SceneCar& c : lay.cars) WriteCustomKey(os, GoalKey(), Nums({c.goal.x, c.goal.y}), c.name);
  std::vector<std::string> spec_keys;  // a spec's own value of a car key replaces the car's
  for (const ExtraKey& k : spec.keys) spec_keys.push_back(k.name);
  WriteCarCustom(os, car, spec_keys);
  if (!obstacles.empty()) WriteCustomKey(os, KeyOf(&S::static_obstacles), Join(obstacles));
  if (!peds.empty()) {
    WriteCustomKey(os, KeyOf(&S::pedestrians), Join(peds));
    for (const ScenePedestrian& p : lay.pedestrians)
      WritePedestrianCustom(os, p.name, p.mode, p.speed, spec.pedestrian_speed_spread, p.waypoints);
  }
  WriteCustomKey(os, KeyOf(&S::localization, &LocalizationParams::position_sigma), Num(spec.localization_position_sigma));
  WriteCustomKey(os, KeyOf(&S::localization, &LocalizationParams::heading_sigma), Num(spec.localization_heading_sigma));
  WriteCustomKey(os, KeyOf(&S::start_position_sigma), Num(spec.start_position_sigma));
  WriteCustomKey(os, KeyOf(&S::start_heading_sigma), Num(spec.start_heading_sigma));
  for (const ExtraKey& k : spec.keys) {
    std::string data = k.text;
    if (!k.is_text) data = JoinNums(k.numbers);
    WriteCustomElement(os, !k.is_text, "swarmnav/" + k.name, data);
  }
}

}  // namespace

void ValidateSceneSpec(const SceneSpec& s) {
  if (s.cars < 1) throw InputError("--cars: must be >= 1 (got " + std::to_string(s.cars) + ")");
  // A MuJoCo scene of more cars is far beyond what steps in reasonable time (each car: ~90 sensors).
  if (s.cars > 1000) throw InputError("--cars: must be <= 1000 (got " + std::to_string(s.cars) + ")");
  if (s.pedestrians > 1000) throw InputError("--pedestrians: must be <= 1000");
  if (s.static_obstacles > 1000) throw InputError("--static-obstacles: must be <= 1000");
  if (s.pedestrians < 0) throw InputError("--pedestrians: must be >= 0");
  if (s.static_obstacles < 0) throw InputError("--static-obstacles: must be >= 0");
  if (!(s.map_size > 0.0)) throw InputError("--map: must be > 0");
  if (s.layout != "circle" && s.layout != "random" && s.layout != "corridor")
    throw InputError("--layout: unknown layout '" + s.layout + "' (expected circle, random or corridor)");
  using S = SceneSettings;
  RequirePlanner(s.planner, KeyOf(&S::planner).flag);
  if (s.walk != "random" && s.walk != "waypoints")
    throw InputError("--walk: unknown mode '" + s.walk + "' (expected random or waypoints)");
  // The noise settings: each within its key's range (below the generator's bound, where it has one).
  for (const auto& [value, key] : std::initializer_list<std::pair<double, const SceneKey&>>{
           {s.localization_position_sigma, KeyOf(&S::localization, &LocalizationParams::position_sigma)},
           {s.localization_heading_sigma, KeyOf(&S::localization, &LocalizationParams::heading_sigma)},
           {s.start_position_sigma, KeyOf(&S::start_position_sigma)},
           {s.start_heading_sigma, KeyOf(&S::start_heading_sigma)},
           {s.pedestrian_speed_spread, KeyOf(&PedestrianKeys::speed_spread)}}) {
    const KeyRange range = key.GeneratorRange();
    if (!(std::isfinite(value) && range.Contains(value)))
      throw InputError(key.flag + ": must be " + range.Requirement(key.unit));
  }
  if (!(s.pedestrian_speed > 0.0)) throw InputError("--pedestrian-speed: must be > 0");
  if (!(s.pedestrian_radius > 0.0 && s.pedestrian_radius < kPedestrianHeight / 2))
    throw InputError("--pedestrian-radius: must be in (0, 0.85)");
  if (!(s.control_rate > 0.0)) throw InputError("--control-rate: must be > 0");
  if (s.layout == "corridor" && s.map_size < 2.0) throw InputError("--map: the corridor layout needs L >= 2 m");
}

SceneLayout MakeLayout(const SceneSpec& spec) {
  ValidateSceneSpec(spec);
  return PlacePaperLayout(spec);
}

double CarFootprint(const CarSpec& car) {
  return std::hypot(car.wheelbase + 2.0 * car.wheel_radius, car.track + car.wheel_width);
}

double DefaultTimeLimit(const SceneLayout& layout, const CarSpec& car) {
  double longest = 0.0;
  for (const SceneCar& c : layout.cars) longest = std::max(longest, Norm(c.goal - c.start));
  const WorldParams world = Config{}.world;
  return world.time_limit_factor * longest / car.v_max + world.time_limit_slack;
}

std::string SceneXml(const SceneSpec& spec, const CarSpec& car) {
  ValidateSceneSpec(spec);
  ValidateCarSpec(car);
  const SceneLayout lay = MakeLayout(spec);
  // Cars whose starts are closer than a car's footprint would start inside each other.
  const double footprint = CarFootprint(car);
  for (size_t i = 0; i < lay.cars.size(); ++i)
    for (size_t j = i + 1; j < lay.cars.size(); ++j) {
      const double apart = Norm(lay.cars[i].start - lay.cars[j].start);
      if (apart < footprint)
        throw InputError("--cars: " + std::to_string(spec.cars) + " cars do not fit the " + Num(spec.map_size) +
                         " m map: two starts are " + Num(apart) + " m apart, a car needs " + Num(footprint) +
                         " m (use a larger --map or fewer --cars)");
    }
  return SceneXml(spec, lay, car);
}

std::string SceneXml(const SceneSpec& spec, const SceneLayout& lay, const CarSpec& car) {
  if (lay.cars.empty()) throw InputError("scene: the layout has no cars");
  std::vector<std::string> cars, peds, obstacles;
  for (const SceneCar& c : lay.cars) cars.push_back(c.name);
  for (const ScenePedestrian& p : lay.pedestrians) peds.push_back(p.name);
  for (size_t i = 0; i < lay.obstacles.size(); ++i) obstacles.push_back("obstacle" + std::to_string(i));
  const double time_limit = spec.time_limit > 0.0 ? spec.time_limit : DefaultTimeLimit(lay, car);
  const double half = spec.map_size / 2;

  std::ostringstream os;
  os << "<!-- SwarmNav scene, generated by `" << XmlEscape(spec.command.empty() ? "swarmnav scene" : spec.command)
     << "`.\n     Layout " << spec.layout << ", " << cars.size() << " cars, " << peds.size() << " pedestrians, "
     << lay.obstacles.size() << " static obstacles, " << Num(spec.map_size) << " x " << Num(spec.map_size)
     << " m arena, seed " << spec.seed << ". Keys and names: models/scenes/README.md. -->\n"
     << "<mujoco model=\"swarmnav_" << spec.layout << "\">\n"
     << "  <compiler angle=\"radian\"/>\n"
     // The engine plugin that runs the cars inside mj_step (plugin/engine_plugin.h): a host loads
     // libswarmnav_mujoco.so before the scene. Its settings are the <custom> keys below; an attribute
     // in <config key="..." value="..."/> overrides the key of that name.
     << "  <extension>\n    <plugin plugin=\"" << kEnginePluginName << "\">\n      <instance name=\""
     << kEnginePluginInstance << "\"/>\n    </plugin>\n  </extension>\n";
  WriteOption(os);
  WriteSize(os, static_cast<int>(cars.size()), static_cast<int>(peds.size()));
  os << "  <statistic center=\"0 0 0.3\" extent=\"" << Num(spec.map_size) << "\"/>\n";
  WriteArenaAssets(os);
  os << "  <default>\n";
  WriteCarDefaults(os, car);
  WritePedestrianDefaults(os);
  os << "  </default>\n  <custom>\n";
  WriteSceneCustom(os, spec, lay, car, time_limit);
  os << "  </custom>\n  <worldbody>\n";
  WriteFloor(os, spec.map_size);
  // Arena border: flat visual strips on the floor, below every scan plane (no contacts, no ray hits).
  for (int k = 0; k < 4; ++k) {
    const bool horizontal = k < 2;
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    const Vec2 c = horizontal ? Vec2{0, sign * half} : Vec2{sign * half, 0};
    const Vec2 h = horizontal ? Vec2{half + 0.01, 0.01} : Vec2{0.01, half + 0.01};
    os << "    <geom name=\"arena_border" << k << "\" type=\"box\" pos=\"" << Nums({c.x, c.y, 0.001}) << "\" size=\""
       << Nums({h.x, h.y, 0.001}) << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.9 0.9 0.9 1\"/>\n";
  }
  for (size_t i = 0; i < lay.obstacles.size(); ++i) {
    const SceneObstacle& o = lay.obstacles[i];
    const bool box = o.shape == SceneObstacle::Shape::kBox;
    os << "    <geom name=\"" << obstacles[i] << "\" class=\"swarmnav_obstacle\" type=\"" << (box ? "box" : "cylinder")
       << "\" pos=\"" << Nums({o.center.x, o.center.y, kObstacleHeight / 2}) << "\" size=\""
       << (box ? Nums({o.half.x, o.half.y, kObstacleHeight / 2}) : Nums({o.radius, kObstacleHeight / 2})) << "\"/>\n";
  }
  for (const SceneCar& c : lay.cars)
    os << "    <site name=\"" << c.name << "_goal\" type=\"cylinder\" pos=\"" << Nums({c.goal.x, c.goal.y, 0.002})
       << "\" size=\"" << Nums({kGoalRadius, 0.002}) << "\" rgba=\"0.2 0.8 0.3 0.6\"/>\n";
  for (const SceneCar& c : lay.cars) WriteCarBody(os, car, c.name, c.start.x, c.start.y, c.yaw);
  for (const ScenePedestrian& p : lay.pedestrians) WritePedestrianBody(os, p.name, p.start, spec.pedestrian_radius);
  os << "  </worldbody>\n  <contact>\n";
  for (const std::string& c : cars) WriteCarExcludes(os, c);
  os << "  </contact>\n  <actuator>\n";
  for (const std::string& c : cars) WriteCarActuators(os, car, c);
  for (const std::string& p : peds) WritePedestrianActuators(os, p);
  os << "  </actuator>\n  <sensor>\n";
  for (const std::string& c : cars) WriteCarSensors(os, car, c);
  for (const std::string& p : peds) WritePedestrianSensors(os, p);
  os << "  </sensor>\n</mujoco>\n";
  return os.str();
}

std::string SceneCommand(const SceneSpec& s) {
  using S = SceneSettings;
  std::string cmd = "swarmnav scene " + KeyOf(&S::layout).flag + " " + s.layout + " --cars " + std::to_string(s.cars) +
                    " --pedestrians " + std::to_string(s.pedestrians) + " --static-obstacles " +
                    std::to_string(s.static_obstacles) + " " + KeyOf(&S::map_size).flag + " " + Num(s.map_size) + " " +
                    KeyOf(&S::layout_seed).flag + " " + std::to_string(s.seed);
  if (s.pedestrians > 0) cmd += " --walk " + s.walk;
  return cmd;
}

std::string PedestrianModelXml(double radius, double speed) {
  std::ostringstream os;
  os << "<!-- SwarmNav pedestrian, generated by `swarmnav scene --pedestrian-model`. A capsule on slide x/y\n"
        "     joints with velocity servos; walks 1 m back and forth along x at the speed below when driven by\n"
        "     sim/pedestrian_driver.h. Names: models/scenes/README.md. -->\n"
     << "<mujoco model=\"swarmnav_pedestrian\">\n"
     << "  <compiler angle=\"radian\"/>\n";
  WriteOption(os);
  WriteArenaAssets(os);
  os << "  <default>\n";
  WritePedestrianDefaults(os);
  os << "  </default>\n  <custom>\n";
  WriteCustomKey(os, KeyOf(&SceneSettings::map_size), "10");
  WriteCustomKey(os, KeyOf(&SceneSettings::pedestrians), "ped0");
  WritePedestrianCustom(os, "ped0", "waypoints", speed, 0.0, {{0, 0}, {1, 0}});
  os << "  </custom>\n  <worldbody>\n";
  WriteFloor(os, 10.0);
  WritePedestrianBody(os, "ped0", {0, 0}, radius);
  os << "  </worldbody>\n  <actuator>\n";
  WritePedestrianActuators(os, "ped0");
  os << "  </actuator>\n  <sensor>\n";
  WritePedestrianSensors(os, "ped0");
  os << "  </sensor>\n</mujoco>\n";
  return os.str();
}

}  // namespace swarmnav
