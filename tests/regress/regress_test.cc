// swarmnav regress without MuJoCo runs: comparing metrics with tolerances (hand-computed limits),
// tolerance files, the golden file's round trip and its validation, stored paths, JUnit XML.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config.h"
#include "core/file_hash.h"
#include "regress/compare.h"
#include "regress/golden.h"
#include "regress/junit.h"
#include "../common/fresh_dir.h"

namespace swarmnav::regress {
namespace {

namespace fs = std::filesystem;

RunMetrics TwoCars() {
  RunMetrics m;
  m.success = true;
  m.agents = m.arrived = 2;
  m.cars = {"car0", "car1"};
  m.arrival_time_s = {10.0, 20.0};
  m.path_length_m = {5.0, 2.0};
  m.last_arrival_s = 20.0;
  m.min_separation_m = 0.5;
  m.safety_interventions = 10;
  return m;
}

bool Has(const std::vector<Finding>& f, const std::string& metric, bool hard) {
  for (const Finding& x : f)
    if (x.metric == metric && x.hard == hard) return true;
  return false;
}

void WriteText(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(RegressCompare, IdenticalRunsHold) { EXPECT_TRUE(Compare(TwoCars(), TwoCars(), Tolerances{}).empty()); }

TEST(RegressCompare, ToleranceIsTheLargerOfAbsoluteAndRelative) {
  const Tolerance t{0.05, 0.5};
  EXPECT_DOUBLE_EQ(t.Allowed(4.0), 0.5);    // 5 % of 4 s = 0.2 s < 0.5 s
  EXPECT_DOUBLE_EQ(t.Allowed(20.0), 1.0);   // 5 % of 20 s
  EXPECT_DOUBLE_EQ(t.Allowed(-20.0), 1.0);
}

TEST(RegressCompare, DriftsWithinTheDefaultsHold) {
  RunMetrics now = TwoCars();
  now.arrival_time_s = {10.5, 21.0};   // allowed: max(0.5, 0.5) = 0.5 s and max(0.5, 1.0) = 1.0 s
  now.path_length_m = {5.25, 1.8};     // allowed: max(0.2, 0.25) = 0.25 m and 0.2 m
  now.min_separation_m = 0.45;         // allowed decrease 0.05 m
  now.safety_interventions = 15;       // allowed increase max(5, 5) = 5
  EXPECT_TRUE(Compare(TwoCars(), now, Tolerances{}).empty());
}

TEST(RegressCompare, DriftsBeyondTheTolerancesAreNamedPerCar) {
  RunMetrics now = TwoCars();
  now.arrival_time_s = {10.0, 21.1};   // 1.1 s > 1.0 s
  now.path_length_m = {5.3, 2.0};      // 0.3 m > 0.25 m
  now.min_separation_m = 0.44;         // 0.06 m decrease > 0.05 m
  now.safety_interventions = 16;       // +6 > 5
  const std::vector<Finding> f = Compare(TwoCars(), now, Tolerances{});
  ASSERT_EQ(f.size(), 4u);
  EXPECT_TRUE(Has(f, "arrival_time[car1]", false));
  EXPECT_TRUE(Has(f, "path_length[car0]", false));
  EXPECT_TRUE(Has(f, "min_separation", false));
  EXPECT_TRUE(Has(f, "safety_interventions", false));
}

TEST(RegressCompare, OnlyADecreaseOfSeparationAndAnIncreaseOfInterventionsDrift) {
  RunMetrics now = TwoCars();
  now.min_separation_m = 2.0;
  now.safety_interventions = 0;
  EXPECT_TRUE(Compare(TwoCars(), now, Tolerances{}).empty());
}

TEST(RegressCompare, LostSuccessNewCollisionsFewerArrivalsAndBadHealthAreHard) {
  RunMetrics now = TwoCars();
  now.success = false;
  now.collisions = 1;
  now.arrived = 1;
  now.arrival_time_s = {10.0, -1.0};  // a car that no longer arrives: no arrival-time drift, the count says it
  now.health = "contact buffer overflow";
  const std::vector<Finding> f = Compare(TwoCars(), now, Tolerances{});
  EXPECT_EQ(f.size(), 4u);
  for (const char* m : {"success", "collisions", "arrived", "health"}) EXPECT_TRUE(Has(f, m, true)) << m;
}

TEST(RegressCompare, AFailedRecordOnlyFailsWhenItGetsWorse) {
  RunMetrics failed = TwoCars();
  failed.success = false;
  failed.collisions = 2;
  EXPECT_TRUE(Compare(failed, failed, Tolerances{}).empty());
  RunMetrics worse = failed;
  worse.collisions = 3;
  EXPECT_TRUE(Has(Compare(failed, worse, Tolerances{}), "collisions", true));
}

TEST(RegressTolerances, FileOverridesPerMetricAndKeepsTheOtherDefaults) {
  const fs::path d = test_support::FreshDir("regress_", "tol");
  WriteText(d / "t.yaml", "arrival_time: {relative: 0.1}\nmin_separation: {absolute: 0.2}\n");
  const Tolerances t = LoadTolerances((d / "t.yaml").string());
  EXPECT_DOUBLE_EQ(t.arrival_time.relative, 0.1);
  EXPECT_DOUBLE_EQ(t.arrival_time.absolute, 0.5);  // default kept
  EXPECT_DOUBLE_EQ(t.min_separation.absolute, 0.2);
  EXPECT_DOUBLE_EQ(t.path_length.relative, 0.05);
}

TEST(RegressTolerances, BadFilesNameTheFileAndKey) {
  const fs::path d = test_support::FreshDir("regress_", "tolbad");
  const std::pair<std::string, std::string> cases[] = {
      {"arrival_tme: {relative: 0.1}\n", "arrival_tme: unknown metric"},
      {"path_length: {relativ: 0.1}\n", "path_length.relativ: unknown key"},
      {"path_length: {absolute: -1}\n", "path_length.absolute: must be in [0, 1e6]"},
      {"path_length: {relative: .nan}\n", "path_length.relative: must be a finite number"},
      {"- 1\n", "expected a mapping"},
  };
  for (const auto& [text, message] : cases) {
    WriteText(d / "t.yaml", text);
    try {
      LoadTolerances((d / "t.yaml").string());
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find((d / "t.yaml").string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(LoadTolerances((d / "missing.yaml").string()), InputError);
}

GoldenFile Example() {
  GoldenFile g;
  g.swarmnav_version = "0.1.0";
  g.command = "swarmnav regress record --scenes s.xml --seeds 1 -o g.json";
  g.settings = {"orca", "", "lidar/noise=0.01", 0.0};
  g.scenes.push_back({"s", "s.xml", std::string(64, 'a'), "", ""});
  g.runs.push_back({"s", 7, TwoCars()});
  g.runs[0].metrics.arrival_time_s = {10.123456, 20.0};
  return g;
}

TEST(RegressGolden, RoundTripKeepsEveryFieldToATenthOfAMillimetre) {
  const fs::path d = test_support::FreshDir("regress_", "golden");
  const std::string path = (d / "g.json").string();
  WriteGolden(Example(), path);
  const GoldenFile g = ReadGolden(path);
  EXPECT_EQ(g.command, Example().command);
  EXPECT_EQ(g.settings.set, "lidar/noise=0.01");
  ASSERT_EQ(g.runs.size(), 1u);
  EXPECT_EQ(g.runs[0].seed, 7u);
  EXPECT_DOUBLE_EQ(g.runs[0].metrics.arrival_time_s[0], 10.1235);
  EXPECT_EQ(g.runs[0].metrics.cars, (std::vector<std::string>{"car0", "car1"}));
  EXPECT_TRUE(Compare(Example().runs[0].metrics, g.runs[0].metrics, Tolerances{}).empty());
  // One run per line: the run is the line after "runs": [
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.find("\"runs\"") == std::string::npos) {}
  std::getline(in, line);
  EXPECT_NE(line.find("\"seed\":7"), std::string::npos) << line;
  EXPECT_NE(line.find("\"arrival_time_s\":[10.1235,20.0]"), std::string::npos) << line;
}

TEST(RegressGolden, BadFilesNameTheField) {
  const fs::path d = test_support::FreshDir("regress_", "goldenbad");
  const std::string path = (d / "g.json").string();
  WriteGolden(Example(), path);
  std::ifstream in(path);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const std::pair<std::string, std::string> cases[] = {
      {"{", "not valid JSON"},
      {edited("\"settings\": {", "\"settings\": {\"a\": 1, \"a\": 2, "), "key 'a' appears twice"},
      {good + " {}", "not valid JSON"},
      {edited("\"swarmnav-regress-golden\"", "\"x\""), "schema: expected"},
      {edited("\"schema_version\": 1", "\"schema_version\": 9"), "schema_version: 9 is not supported"},
      {edited("\"seed\":7", "\"seed\":-7"), "runs[0].seed: must be in"},
      {edited("\"collisions\":0", "\"collisions\":\"0\""), "runs[0].metrics.collisions: expected an integer"},
      {edited("\"scene\":\"s\"", "\"scene\":\"t\""), "runs[0].scene: 't' is not one of the file's scenes"},
      {edited("10.1235,20.0]", "10.1235]"), "runs[0].metrics.arrival_time_s: expected an array of 2"},
      {edited("\"min_separation_m\":0.5", "\"min_separation_m\":1e999"), "not valid JSON"},
      {edited("\"min_separation_m\":0.5", "\"min_separation_m\":-3"), "runs[0].metrics.min_separation_m: must be"},
      {edited("\"arrived\":2", "\"arrived\":1"), "runs[0].metrics.success: true with arrived < agents"},
      {edited("\"settings\": {", "\"settingz\": {"), "settings: missing"},
  };
  for (const auto& [text, message] : cases) {
    WriteText(d / "bad.json", text);
    try {
      ReadGolden((d / "bad.json").string());
      ADD_FAILURE() << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(RegressGolden, PathsAreStoredRelativeToTheGoldenFolderOrKeptAsDataPaths) {
  const fs::path d = test_support::FreshDir("regress_", "paths");
  fs::create_directories(d / "scenes");
  fs::create_directories(d / "golden");
  WriteText(d / "scenes" / "a.xml", "<mujoco/>");
  const fs::path old = fs::current_path();
  fs::current_path(d);
  EXPECT_EQ(StorePath("scenes/a.xml", "golden"), "../scenes/a.xml");
  EXPECT_EQ(StorePath("models/scenes/real_random.xml", "golden"), "models/scenes/real_random.xml");  // not here
  EXPECT_EQ(LoadPath("../scenes/a.xml", "golden"), "scenes/a.xml");
  fs::current_path(old);
}

TEST(RegressJunit, OneTestcasePerRunAndAFailureForEachThatDidNotHold) {
  std::vector<CaseResult> cases = {{"a", 1, 0.5, {}}, {"a", 2, 0.25, {{"collisions", true, "0 -> 1 <new> & \"x\""}}}};
  const std::string xml = JunitXml("golden", cases);
  EXPECT_NE(xml.find("<testsuites name=\"swarmnav regress\" tests=\"2\" failures=\"1\" errors=\"0\" time=\"0.750\">"),
            std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"golden.a\" name=\"seed 1\" time=\"0.500\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure type=\"regression\" message=\"collisions: 0 -&gt; 1 &lt;new&gt; &amp; &quot;x&quot;\">"),
            std::string::npos) << xml;
}

TEST(FileHash, Sha256OfKnownBytes) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_THROW(Sha256File("/nonexistent/file"), InputError);
}

// The zip check value: the standard check string and the empty input (ISO 3309 CRC-32).
TEST(FileHash, Crc32OfKnownBytes) {
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(Crc32(""), 0u);
  EXPECT_EQ(Crc32("a"), 0xE8B7BE43u);
}

}  // namespace
}  // namespace swarmnav::regress
