// The key table's bindings: each key found by its member, its spellings (name, <custom> name, YAML spec
// field, `swarmnav scene` option) from its one row, every member read from a scene's keys with the
// table's defaults and derived defaults, and the required keys refused by name.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "core/config.h"
#include "keys/key_reader.h"
#include "keys/scene_settings.h"
#include "planners/registry.h"

namespace swarmnav {
namespace {

using S = SceneSettings;

CustomKeys Scene() {
  CustomKeys k;
  k.source = "s.xml";
  k.text["swarmnav/agents"] = "car0 car1";
  k.numeric["swarmnav/goal/car0"] = {1, 2};
  k.numeric["swarmnav/goal/car1"] = {-1, -2};
  return k;
}

std::string Refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SceneSettings, EachKeyIsFoundByItsMember) {
  EXPECT_EQ(KeyOf(&S::lidar_rays).name, "lidar/rays");
  EXPECT_EQ(KeyOf(&S::seed).name, "run_seed");
  EXPECT_EQ(KeyOf(&S::layout_seed).name, "seed");
  EXPECT_EQ(KeyOf(&S::goal_radius).name, "goal_radius");  // a member of OnboardSettings
  EXPECT_EQ(KeyOf(&S::car, &AckermannParams::wheelbase).name, "car/wheelbase");
  EXPECT_EQ(KeyOf(&S::car, &AckermannParams::max_steer_rate).name, "car/steer_rate");
  EXPECT_EQ(KeyOf(&S::stages, &OnboardStages::safety_filter).name, "safety/enabled");
  EXPECT_EQ(KeyOf(&S::car, &AckermannParams::max_speed).name, "car/limits");  // a 3-value key: its first member
  EXPECT_EQ(KeyOf(&PedestrianKeys::speed).Instance("walker"), "ped/walker/speed");
  EXPECT_EQ(KeyOf(&PedestrianKeys::speed).Full("walker"), "swarmnav/ped/walker/speed");
  EXPECT_EQ(GoalKey().Instance("car3"), "goal/car3");
  // car.max_steer is derived from car/steer_limit, car.max_yaw_rate is the second value of car/limits.
  EXPECT_THROW(KeyOf(&S::car, &AckermannParams::max_steer), std::logic_error);
  EXPECT_THROW(KeyOf(&S::car, &AckermannParams::max_yaw_rate), std::logic_error);
}

// Every key but the car list and the goals is bound to one member, no two keys to the same one.
TEST(SceneSettings, EveryKeyHasItsOwnMember) {
  std::set<const void*> members;
  int unbound = 0;
  for (const SceneKey& k : SceneKeyTable()) {
    ASSERT_FALSE(k.setting && k.pedestrian) << k.name;
    if (k.setting) {
      EXPECT_TRUE(members.insert(k.setting->address(SettingsProbe())).second) << k.name;
    } else if (k.pedestrian) {
      EXPECT_TRUE(members.insert(k.pedestrian->address(PedestrianProbe())).second) << k.name;
      EXPECT_EQ(k.Group(), "ped/") << k.name;
    } else {
      ++unbound;
      EXPECT_TRUE(&k == &AgentsKey() || &k == &GoalKey()) << k.name;
    }
  }
  EXPECT_EQ(unbound, 2);
}

// One row gives a key's every spelling: the YAML field is the name with '/' -> '.' unless the row
// names another, the option is the row's.
TEST(SceneSettings, SpellingsComeFromTheRow) {
  const SceneKey& rays = KeyOf(&S::lidar_rays);
  EXPECT_EQ(rays.Full(), "swarmnav/lidar/rays");
  EXPECT_EQ(rays.spec_field, "lidar.rays");
  EXPECT_EQ(rays.flag, "--rays");
  EXPECT_EQ(KeyOf(&S::map_size).spec_field, "map");
  EXPECT_EQ(KeyOf(&S::map_size).flag, "--map");
  EXPECT_EQ(KeyOf(&S::start_position_sigma).spec_field, "noise.start_position");
  EXPECT_EQ(KeyOf(&S::start_position_sigma).flag, "--start-jitter");
  EXPECT_EQ(AgentsKey().spec_field, "cars");
  EXPECT_EQ(KeyOf(&S::car, &AckermannParams::track).spec_field, "");  // the URDF's
  EXPECT_NE(KeyOf(&S::car, &AckermannParams::track).spec_note.find("URDF"), std::string::npos);
  EXPECT_EQ(KeyOf(&S::seed).PluginAttribute(), "seed");
  EXPECT_EQ(OptionKeyName("seed"), "run_seed");
  EXPECT_EQ(OptionKeyName("safety/range"), "safety/range");
  // The generator's bound on the localisation noise is below the key's.
  const SceneKey& noise = KeyOf(&S::localization, &LocalizationParams::position_sigma);
  EXPECT_EQ(noise.range.Text(), ">= 0");
  EXPECT_EQ(noise.GeneratorRange().Text(), "[0, 0.5]");
  EXPECT_EQ(rays.GeneratorRange().Text(), "[1, 1000]");
}

// A key's default is its member's in a default SceneSettings (the parameter structs' own defaults).
TEST(SceneSettings, DefaultsAreTheMembers) {
  const SceneSettings d;
  EXPECT_EQ(KeyOf(&S::lidar_rays).default_number, 72.0);
  EXPECT_EQ(d.lidar_rays, 72);
  EXPECT_EQ(KeyOf(&S::lidar_range).default_number, TableI{}.r_max);
  EXPECT_EQ(KeyOf(&S::sensing, &SensingParams::max_neighbors).default_number, 10.0);
  EXPECT_EQ(KeyOf(&S::pref_perturbation).default_number, 0.05);
  EXPECT_EQ(KeyOf(&S::safety, &SafetyFilterParams::range).default_number, SafetyFilterParams{}.range);
  EXPECT_EQ(KeyOf(&S::stages, &OnboardStages::keep_right).default_number, 1.0);
  EXPECT_EQ(KeyOf(&S::planner).default_text, "orca");
  EXPECT_EQ(KeyOf(&S::truth_neighbors).default_text, "lidar");
  EXPECT_EQ(KeyOf(&S::perception, &PerceptionParams::classification).default_text, "non_reciprocal");
  EXPECT_EQ(KeyOf(&S::car, &AckermannParams::max_speed).default_text, "0.6 1.1 0.5");
  EXPECT_EQ(KeyOf(&PedestrianKeys::turn_mean).default_number, WorldParams{}.obstacle_turn_mean);
  // Required, derived and absent-means-something keys show none.
  EXPECT_FALSE(KeyOf(&S::car, &AckermannParams::wheelbase).default_number.has_value());
  EXPECT_FALSE(KeyOf(&S::car, &AckermannParams::front_track).default_number.has_value());
  EXPECT_EQ(KeyOf(&S::car, &AckermannParams::front_track).default_text, "car/track");
  EXPECT_FALSE(KeyOf(&S::time_limit).default_number.has_value());
}

TEST(SceneSettings, ReadsEveryKeyIntoItsMember) {
  CustomKeys k = Scene();
  k.numeric["swarmnav/lidar/rays"] = {36};
  k.numeric["swarmnav/run_seed"] = {7};
  k.numeric["swarmnav/car/track"] = {0.17};
  k.numeric["swarmnav/car/limits"] = {0.5, 1.0, 0.4};
  k.numeric["swarmnav/approach/enabled"] = {0};
  k.numeric["swarmnav/perception/robot_radius"] = {0.1, 0.2};
  k.text["swarmnav/perception/classification"] = "by_radius";
  k.text["swarmnav/perception/source"] = "truth";
  k.text["swarmnav/planner"] = "swarmnav";
  k.text["swarmnav/pedestrians"] = "ped0 ped1";
  const SceneSettings s = ReadSceneSettings(KeyReader(k));
  EXPECT_EQ(s.lidar_rays, 36);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.car.track, 0.17);
  EXPECT_EQ(s.car.max_speed, 0.5);
  EXPECT_EQ(s.car.max_yaw_rate, 1.0);
  EXPECT_EQ(s.car.max_accel, 0.4);
  EXPECT_FALSE(s.stages.goal_approach);
  EXPECT_TRUE(s.stages.safety_filter);
  EXPECT_EQ(s.perception.robot_radius_min, 0.1);
  EXPECT_EQ(s.perception.robot_radius_max, 0.2);
  EXPECT_EQ(s.perception.classification, NeighborClassification::kByRadius);
  EXPECT_TRUE(s.truth_neighbors);
  EXPECT_EQ(s.pedestrians, (std::vector<std::string>{"ped0", "ped1"}));
  // Absent: the table's defaults ...
  EXPECT_EQ(s.control_rate, 10.0);
  EXPECT_EQ(s.sensing.max_neighbors, 10);
  EXPECT_EQ(s.map_size, 0.0);  // absent: no arena
  // ... and the derived ones, from the keys read: W_f = W, the planner's limit v_max, a learned planner
  // told its own command, R_c of Table I.
  EXPECT_EQ(s.car.front_track, 0.17);
  EXPECT_EQ(s.sensing.max_speed, 0.5);
  EXPECT_TRUE(s.self_velocity_command);
  EXPECT_EQ(s.sensing.radius, 0.3);
  k.text["swarmnav/planner"] = "orca";
  k.text["swarmnav/sensing/self_velocity"] = "command";  // given: not derived
  k.numeric["swarmnav/sensing/max_speed"] = {0.4};
  const SceneSettings o = ReadSceneSettings(KeyReader(k));
  EXPECT_TRUE(o.self_velocity_command);
  EXPECT_EQ(o.sensing.max_speed, 0.4);
  k.text.erase("swarmnav/sensing/self_velocity");
  EXPECT_FALSE(ReadSceneSettings(KeyReader(k)).self_velocity_command);  // orca: the measured velocity
}

TEST(SceneSettings, ReadsAPedestriansKeys) {
  CustomKeys k = Scene();
  k.text["swarmnav/pedestrians"] = "walker";
  k.text["swarmnav/ped/walker/mode"] = "waypoints";
  k.numeric["swarmnav/ped/walker/speed"] = {0.4};
  k.numeric["swarmnav/ped/walker/waypoints"] = {0, 0, 1, 1};
  const KeyReader r(k);
  const PedestrianKeys p = ReadPedestrianKeys(r, "walker");
  EXPECT_EQ(p.mode, "waypoints");
  EXPECT_EQ(p.speed, 0.4);
  EXPECT_EQ(p.waypoints, (std::vector<double>{0, 0, 1, 1}));
  EXPECT_EQ(p.turn_mean, WorldParams{}.obstacle_turn_mean);
  EXPECT_EQ(p.speed_spread, 0.0);
  EXPECT_EQ(ValueOf(KeyOf(&PedestrianKeys::waypoints), p).numbers, (std::vector<double>{0, 0, 1, 1}));
  EXPECT_EQ(ValueOf(KeyOf(&PedestrianKeys::mode), p).text, "waypoints");
  EXPECT_EQ(Refusal([&] { RequireKeys(r, kRequiredByPedestrian, "walker"); }), "accepted");
  k.numeric.erase("swarmnav/ped/walker/speed");
  EXPECT_EQ(Refusal([&] { RequireKeys(KeyReader(k), kRequiredByPedestrian, "walker"); }),
            "s.xml: <custom> has no <numeric name=\"swarmnav/ped/walker/speed\">");
}

TEST(SceneSettings, RequiredKeysAreRefusedByNameInTableOrder) {
  CustomKeys k = Scene();
  EXPECT_EQ(Refusal([&] { RequireKeys(KeyReader(k), kRequiredByScene); }),
            "s.xml: <custom> has no <numeric name=\"swarmnav/car/wheelbase\">");
  k.numeric["swarmnav/car/wheelbase"] = {0.2};
  k.numeric["swarmnav/car/wheel_radius"] = {0.04};
  EXPECT_EQ(Refusal([&] { RequireKeys(KeyReader(k), kRequiredByScene); }),
            "s.xml: <custom> has no <numeric name=\"swarmnav/car/track\">");
  k.numeric["swarmnav/car/track"] = {0.17};
  k.numeric["swarmnav/car/steer_limit"] = {0.5};
  EXPECT_EQ(Refusal([&] { RequireKeys(KeyReader(k), kRequiredByScene); }), "accepted");
  k.text["swarmnav/agents"] = "car0 car1 car2";
  EXPECT_EQ(Refusal([&] { ReadAgents(KeyReader(k)); }), "s.xml: <custom> has no <numeric name=\"swarmnav/goal/car2\">");
  CustomKeys none;
  none.source = "s.xml";
  EXPECT_EQ(Refusal([&] { ReadAgents(KeyReader(none)); }), "s.xml: <custom> has no <text name=\"swarmnav/agents\"> listing them");
}

TEST(SceneSettings, ReadsTheCarsInOrder) {
  const CustomKeys k = Scene();
  std::vector<std::string> seen;
  const std::vector<AgentKeys> cars = ReadAgents(KeyReader(k), [&](const AgentKeys& a) { seen.push_back(a.name); });
  ASSERT_EQ(cars.size(), 2u);
  EXPECT_EQ(cars[1].name, "car1");
  EXPECT_EQ(cars[1].goal.x, -1.0);
  EXPECT_EQ(cars[1].goal.y, -2.0);
  EXPECT_EQ(seen, (std::vector<std::string>{"car0", "car1"}));
}

// A planner names the scene keys it reads (PlannerInfo::keys, below the keys library); the plugin hands
// it their values from SceneSettings, so each is a declared numeric key bound there.
TEST(SceneSettings, PlannersReadDeclaredKeys) {
  int keys = 0;
  for (const std::string& name : PlannerNames())
    for (const std::string& key : FindPlanner(name)->keys) {
      const SceneKey* k = FindSceneKey(key);
      ASSERT_NE(k, nullptr) << name << ": " << key;
      EXPECT_TRUE(k->setting) << name << ": " << key;
      EXPECT_TRUE(k->type == KeyType::kNumber || k->type == KeyType::kInteger) << name << ": " << key;
      ++keys;
    }
  EXPECT_EQ(keys, 2);  // ORCA's two time horizons
  EXPECT_EQ(FindPlanner("orca")->keys.front(), KeyOf(&S::orca_time_horizon).name);
}

}  // namespace
}  // namespace swarmnav
