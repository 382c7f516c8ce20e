// The scene-key table and its reader: placeholders, ranges, every kind of refusal with the message
// naming the file and key, defaults equal to the parameter structs', options typed by the table.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "onboard/safety_filter.h"
#include "core/config.h"
#include "keys/key_reader.h"
#include "keys/scene_keys.h"
#include "perception/perception_params.h"
#include "onboard/stuck_escape.h"

namespace swarmnav {
namespace {

CustomKeys Scene() {
  CustomKeys k;
  k.source = "s.xml";
  k.text["swarmnav/agents"] = "car0 car1";
  k.numeric["swarmnav/goal/car0"] = {1, 2};
  k.numeric["swarmnav/goal/car1"] = {-1, -2};
  k.text["swarmnav/pedestrians"] = "ped0";
  k.text["swarmnav/ped/ped0/mode"] = "random";
  return k;
}

std::string Refusal(const CustomKeys& k) {
  try {
    ValidateKeys(k);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SceneKeys, PlaceholdersMatchOneSegment) {
  std::string stood;
  const SceneKey* g = FindSceneKey("goal/car7", &stood);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->name, "goal/<car>");
  EXPECT_EQ(stood, "car7");
  const SceneKey* p = FindSceneKey("ped/walker/speed", &stood);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->name, "ped/<ped>/speed");
  EXPECT_EQ(stood, "walker");
  EXPECT_EQ(FindSceneKey("goal"), nullptr);
  EXPECT_EQ(FindSceneKey("goal/car0/x"), nullptr);
  EXPECT_EQ(FindSceneKey("ped//speed"), nullptr);
  EXPECT_EQ(FindSceneKey("safety/rang"), nullptr);
  EXPECT_THROW(DeclaredKey("safety/rang"), std::logic_error);
}

TEST(SceneKeys, RangesPrintAsIntervals) {
  EXPECT_EQ(DeclaredKey("map_size").range.Text(), "(0, 10000]");
  EXPECT_EQ(DeclaredKey("time_limit").range.Text(), "(0, 1e6]");
  EXPECT_EQ(DeclaredKey("safety/range").range.Text(), ">= 0");
  EXPECT_EQ(DeclaredKey("escape/angle").range.Text(), "(0, pi)");
  EXPECT_EQ(DeclaredKey("orca/time_horizon").range.Text(), "any");
  EXPECT_TRUE(DeclaredKey("perception/alpha").range.Contains(1.0));
  EXPECT_FALSE(DeclaredKey("perception/alpha").range.Contains(0.0));
}

// Each declaration is whole: unique names, a doc, a default inside its own range, choices for a
// choice key, and the group names the reference shows.
TEST(SceneKeys, TableIsConsistent) {
  std::set<std::string> names;
  for (const SceneKey& k : SceneKeyTable()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_FALSE(k.doc.empty()) << k.name;
    if (k.default_number) {
      EXPECT_TRUE(k.range.Contains(*k.default_number)) << k.name;
    }
    if (k.type == KeyType::kChoice) {
      EXPECT_FALSE(k.choices.empty()) << k.name;
      if (!k.default_text.empty() && k.default_text.find(' ') == std::string::npos) {
        EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), k.default_text), k.choices.end()) << k.name;
      }
    }
    EXPECT_FALSE(k.default_number && !k.required.empty()) << k.name << ": a required key has no default";
  }
  EXPECT_GT(names.size(), 100u);
}

TEST(SceneKeys, DefaultsAreTheStructs) {
  const CustomKeys k = Scene();
  const KeyReader r(k);
  EXPECT_EQ(r.Number("safety/range"), 1.5);  // SafetyFilterParams::range
  EXPECT_EQ(r.Number("safety/range"), SafetyFilterParams{}.range);
  EXPECT_EQ(r.Number("escape/stuck_time"), 4.0);
  EXPECT_EQ(r.Integer("perception/min_fit_points"), 4);
  EXPECT_EQ(r.Integer("perception/min_fit_points"), PerceptionParams{}.min_fit_points);
  EXPECT_EQ(r.Number("goal_radius"), 0.2);  // Table I's R_goal
  EXPECT_EQ(r.Integer("lidar/rays"), 72);
  EXPECT_EQ(r.Text("planner"), "orca");
  EXPECT_EQ(r.Names("static_obstacles"), std::vector<std::string>{});
  EXPECT_EQ(r.Names("agents"), (std::vector<std::string>{"car0", "car1"}));
  EXPECT_FALSE(r.FindNumber("map_size").has_value());
  EXPECT_THROW(r.Number("map_size"), std::logic_error);  // no default: the code must say what absent means
  try {
    r.RequireNumber("car/wheelbase");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.xml: <custom> has no <numeric name=\"swarmnav/car/wheelbase\">");
  }
}

TEST(SceneKeys, RefusesEveryKindOfBadKeyNamingFileAndKey) {
  CustomKeys k = Scene();
  EXPECT_EQ(Refusal(k), "accepted");
  k.numeric["swarmnav/goal_raduis"] = {0.2};
  EXPECT_EQ(Refusal(k).rfind("s.xml: <custom> key \"swarmnav/goal_raduis\": unknown key (known: agents, goal/<car>, "
                             "pedestrians,", 0),
            0u)
      << Refusal(k);
  k = Scene();
  k.numeric["swarmnav/lidar/nois"] = {0.1};
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/lidar/nois\": unknown key (known under swarmnav/lidar/: rays, "
                        "range, noise, height)");
  k = Scene();
  k.numeric["swarmnav/goal/car9"] = {0, 0};
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/goal/car9\": unknown key ('car9' is not in swarmnav/agents)");
  k = Scene();
  k.numeric["swarmnav/ped/ped1/speed"] = {0.3};
  EXPECT_EQ(Refusal(k),
            "s.xml: <custom> key \"swarmnav/ped/ped1/speed\": unknown key ('ped1' is not in swarmnav/pedestrians)");
  k = Scene();
  k.numeric["swarmnav/ped/ped0/sped"] = {0.3};
  EXPECT_NE(Refusal(k).find("known under swarmnav/ped/<ped>/: mode, speed, waypoints, turn_mean, speed_spread"),
            std::string::npos)
      << Refusal(k);
  k = Scene();
  k.text["swarmnav/lidar/noise"] = "abc";
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/lidar/noise\" must be a number, got 'abc'");
  k = Scene();
  k.numeric["swarmnav/planner"] = {1};
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/planner\" must be text (a <text> element), not numbers");
  k = Scene();
  k.numeric["swarmnav/goal/car0"] = {1, 2, 3};
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/goal/car0\" must hold 2 value(s), has 3");
  k = Scene();
  k.numeric["swarmnav/lidar/rays"] = {7.5};
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/lidar/rays\" must be an integer, got 7.5");
  k = Scene();
  k.numeric["swarmnav/map_size"] = {-5};
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/map_size\" must be in (0, 10000] m, got -5");
  k = Scene();
  k.numeric["swarmnav/safety/range"] = {NAN};
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/safety/range\" must be finite");
  k = Scene();
  k.text["swarmnav/layout"] = "room";
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/layout\" must be circle, random, corridor or custom, not 'room'");
  k = Scene();
  k.text["swarmnav/agents"] = "car0 car1 car0";
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/agents\" lists 'car0' twice (each name once)");
  k = Scene();
  k.numeric["swarmnav/ped/ped0/waypoints"] = {0, 1, 2};
  EXPECT_EQ(Refusal(k), "s.xml: <custom> key \"swarmnav/ped/ped0/waypoints\" must hold x y pairs (an even number of "
                        "values, at least 2), has 3");
  // Keys outside swarmnav/ belong to someone else.
  k = Scene();
  k.numeric["other/anything"] = {1};
  EXPECT_EQ(Refusal(k), "accepted");
}

TEST(SceneKeys, OptionsAreTypedByTheTableAndNamedAsOptions) {
  CustomKeys k = Scene();
  ApplyOptions("seed=5; policy=123 ;safety/range=0.5, ;perception/robot_radius=0.1,0.3", k);
  EXPECT_EQ(k.numeric.at("swarmnav/run_seed"), std::vector<double>{5});
  EXPECT_EQ(k.text.at("swarmnav/policy"), "123");  // a text key stays text
  EXPECT_EQ(k.numeric.at("swarmnav/perception/robot_radius"), (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(Refusal(k), "accepted");
  ApplyOptions("seed=abc", k);
  EXPECT_EQ(Refusal(k), "s.xml: option \"seed\" (--set or the host's options) must be a number, got 'abc'");
  k = Scene();
  ApplyOptions("plannr=orca", k);
  EXPECT_EQ(Refusal(k).rfind("s.xml: option \"plannr\" (--set or the host's options): unknown key (known: agents,", 0), 0u);
  EXPECT_THROW(ApplyOptions("noequals", k), InputError);
}

TEST(SceneKeys, CheckKeyValueUsesTheKeysRange) {
  EXPECT_NO_THROW(CheckKeyValue("lidar/rays", 72, "--rays"));
  try {
    CheckKeyValue("lidar/rays", 0, "car.urdf: lidar rays (--rays)");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "car.urdf: lidar rays (--rays) must be in [1, 1000] (got 0)");
  }
  EXPECT_THROW(CheckKeyValue("lidar/noise", INFINITY, "--noise"), InputError);
  EXPECT_THROW(CheckKeyValue("lidar/rays", 2.5, "--rays"), InputError);
}

TEST(SceneKeys, MarkdownHasOneRowPerKey) {
  const std::string md = SceneKeysMarkdown();
  size_t rows = 0;
  for (size_t p = md.find('\n'); p != std::string::npos; p = md.find('\n', p + 1)) ++rows;
  EXPECT_EQ(rows, SceneKeyTable().size() + 2);  // header and rule
  EXPECT_NE(md.find("| `safety/range` | number | m | 1.5 | >= 0 |  | "), std::string::npos);
  EXPECT_NE(md.find("| `goal/{car}` | 2 numbers | m |  | any | each car | "), std::string::npos);
}

}  // namespace
}  // namespace swarmnav
