#include "regress/golden.h"

#include "core/input_file.h"
#include "core/strict_json.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/data_path.h"
#include "eval/report.h"

namespace swarmnav::regress {
namespace fs = std::filesystem;
using nlohmann::json;

RunMetrics MetricsOf(const RolloutResult& r) {
  RunMetrics m;
  m.success = r.success;
  m.collisions = r.collisions;
  m.agents = static_cast<int>(r.agents.size());
  double last = 0.0;
  for (const AgentResult& a : r.agents) {
    m.arrived += a.reached;
    last = std::max(last, a.arrival_time);
    m.cars.push_back(a.name);
    m.arrival_time_s.push_back(a.reached ? a.arrival_time : -1.0);
    m.path_length_m.push_back(a.path_length);
    m.safety_interventions += a.safety_adjusted + a.safety_braking + a.safety_recovering;
  }
  m.last_arrival_s = m.arrived == m.agents ? last : -1.0;
  m.min_separation_m = std::isfinite(r.min_separation) ? r.min_separation : -1.0;
  m.health = r.health;
  return m;
}

namespace {

// Metres and seconds to 0.1 mm / 0.1 ms: readable, diff-friendly, far below any tolerance.
double Round4(double v) { return std::round(v * 1e4) / 1e4; }
std::vector<double> Round4(std::vector<double> v) {
  for (double& x : v) x = Round4(x);
  return v;
}

json ToJson(const RunMetrics& m) {
  return {{"success", m.success},
          {"collisions", m.collisions},
          {"arrived", m.arrived},
          {"agents", m.agents},
          {"last_arrival_s", Round4(m.last_arrival_s)},
          {"min_separation_m", Round4(m.min_separation_m)},
          {"cars", m.cars},
          {"arrival_time_s", Round4(m.arrival_time_s)},
          {"path_length_m", Round4(m.path_length_m)},
          {"safety_interventions", m.safety_interventions},
          {"health", m.health}};
}

// Field readers with messages "file: field: what".
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(file_ + ": " + field + ": " + what);
  }
  const json& Get(const json& j, const std::string& key, const std::string& field) const {
    if (!j.is_object()) Fail(field, "expected an object");
    auto it = j.find(key);
    if (it == j.end()) Fail(field + (field.empty() ? "" : ".") + key, "missing");
    return *it;
  }
  std::string Str(const json& j, const std::string& key, const std::string& field) const {
    const json& v = Get(j, key, field);
    if (!v.is_string()) Fail(Join(field, key), "expected a string");
    return v.get<std::string>();
  }
  bool Bool(const json& j, const std::string& key, const std::string& field) const {
    const json& v = Get(j, key, field);
    if (!v.is_boolean()) Fail(Join(field, key), "expected true or false");
    return v.get<bool>();
  }
  long long Int(const json& j, const std::string& key, const std::string& field, long long lo, long long hi) const {
    const json& v = Get(j, key, field);
    if (!v.is_number_integer()) Fail(Join(field, key), "expected an integer");
    if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
      Fail(Join(field, key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    const long long x = v.get<long long>();
    if (x < lo || x > hi) Fail(Join(field, key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  double Num(const json& v, const std::string& field, double lo, double hi) const {
    if (!v.is_number()) Fail(field, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) Fail(field, "must be a finite number in [" + Num6(lo) + ", " + Num6(hi) + "]");
    return x;
  }
  double Num(const json& j, const std::string& key, const std::string& field, double lo, double hi) const {
    return Num(Get(j, key, field), Join(field, key), lo, hi);
  }
  static std::string Join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

 private:
  static std::string Num6(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  std::string file_;
};

constexpr double kMaxSeconds = 1e6;
constexpr double kMaxMetres = 1e6;

RunMetrics ReadMetrics(const Reader& rd, const json& j, const std::string& f) {
  RunMetrics m;
  m.success = rd.Bool(j, "success", f);
  m.collisions = static_cast<int>(rd.Int(j, "collisions", f, 0, 1000000000));
  m.agents = static_cast<int>(rd.Int(j, "agents", f, 0, 100000));
  m.arrived = static_cast<int>(rd.Int(j, "arrived", f, 0, m.agents));
  m.last_arrival_s = rd.Num(j, "last_arrival_s", f, -1.0, kMaxSeconds);
  m.min_separation_m = rd.Num(j, "min_separation_m", f, -1.0, kMaxMetres);
  m.safety_interventions = static_cast<int>(rd.Int(j, "safety_interventions", f, 0, 1000000000));
  m.health = rd.Str(j, "health", f);
  const json& cars = rd.Get(j, "cars", f);
  const json& arrival = rd.Get(j, "arrival_time_s", f);
  const json& path = rd.Get(j, "path_length_m", f);
  for (const auto& [key, v] : {std::pair{"cars", &cars}, {"arrival_time_s", &arrival}, {"path_length_m", &path}})
    if (!v->is_array() || static_cast<int>(v->size()) != m.agents)
      rd.Fail(Reader::Join(f, key), "expected an array of " + std::to_string(m.agents) + " entries (agents)");
  for (int i = 0; i < m.agents; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    if (!cars[i].is_string()) rd.Fail(Reader::Join(f, "cars") + idx, "expected a string");
    m.cars.push_back(cars[i].get<std::string>());
    m.arrival_time_s.push_back(rd.Num(arrival[i], Reader::Join(f, "arrival_time_s") + idx, -1.0, kMaxSeconds));
    m.path_length_m.push_back(rd.Num(path[i], Reader::Join(f, "path_length_m") + idx, 0.0, kMaxMetres));
  }
  if (m.success && (m.arrived != m.agents || m.collisions != 0))
    rd.Fail(Reader::Join(f, "success"), "true with arrived < agents or collisions > 0");
  return m;
}

}  // namespace

GoldenFile ReadGolden(const std::string& path) {
  const std::string text = ReadInputFile(path, "golden file");
  const json j = ParseStrictJson(text, path);  // no trailing data, no key twice
  const Reader rd(path);
  if (rd.Str(j, "schema", "") != kGoldenSchema)
    rd.Fail("schema", std::string("expected \"") + kGoldenSchema + "\" (a golden file of swarmnav regress record)");
  const long long version = rd.Int(j, "schema_version", "", 0, 1000000);
  if (version != kGoldenSchemaVersion)
    rd.Fail("schema_version", std::to_string(version) + " is not supported (this build reads " +
                                  std::to_string(kGoldenSchemaVersion) + ")");
  GoldenFile g;
  g.swarmnav_version = rd.Str(j, "swarmnav_version", "");
  g.command = rd.Str(j, "command", "");
  const json& s = rd.Get(j, "settings", "");
  g.settings.planner = rd.Str(s, "planner", "settings");
  g.settings.policy = rd.Str(s, "policy", "settings");
  g.settings.set = rd.Str(s, "set", "settings");
  g.settings.seconds = rd.Num(s, "seconds", "settings", 0.0, kMaxSeconds);
  const json& scenes = rd.Get(j, "scenes", "");
  if (!scenes.is_array() || scenes.empty()) rd.Fail("scenes", "expected a non-empty array");
  std::set<std::string> names;
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string f = "scenes[" + std::to_string(i) + "]";
    GoldenScene sc;
    sc.name = rd.Str(scenes[i], "name", f);
    sc.path = rd.Str(scenes[i], "path", f);
    sc.sha256 = rd.Str(scenes[i], "sha256", f);
    sc.policy = rd.Str(scenes[i], "policy", f);
    sc.policy_sha256 = rd.Str(scenes[i], "policy_sha256", f);
    if (sc.path.empty()) rd.Fail(f + ".path", "empty");
    if (sc.sha256.size() != 64) rd.Fail(f + ".sha256", "expected 64 hex digits");
    if (!names.insert(sc.name).second) rd.Fail(f + ".name", "'" + sc.name + "' listed twice");
    g.scenes.push_back(std::move(sc));
  }
  const json& runs = rd.Get(j, "runs", "");
  if (!runs.is_array() || runs.empty()) rd.Fail("runs", "expected a non-empty array");
  std::set<std::pair<std::string, uint64_t>> seen;
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string f = "runs[" + std::to_string(i) + "]";
    GoldenRun run;
    run.scene = rd.Str(runs[i], "scene", f);
    if (!names.count(run.scene)) rd.Fail(f + ".scene", "'" + run.scene + "' is not one of the file's scenes");
    run.seed = static_cast<uint64_t>(rd.Int(runs[i], "seed", f, 0, std::numeric_limits<long long>::max()));
    if (!seen.insert({run.scene, run.seed}).second)
      rd.Fail(f, "scene " + run.scene + " seed " + std::to_string(run.seed) + " listed twice");
    run.metrics = ReadMetrics(rd, rd.Get(runs[i], "metrics", f), f + ".metrics");
    g.runs.push_back(std::move(run));
  }
  return g;
}

void WriteGolden(const GoldenFile& g, const std::string& path) {
  json j;
  j["schema"] = kGoldenSchema;
  j["schema_version"] = kGoldenSchemaVersion;
  j["swarmnav_version"] = g.swarmnav_version;
  j["command"] = g.command;
  j["settings"] = {{"planner", g.settings.planner},
                   {"policy", g.settings.policy},
                   {"set", g.settings.set},
                   {"seconds", g.settings.seconds}};
  j["scenes"] = json::array();
  for (const GoldenScene& s : g.scenes)
    j["scenes"].push_back(
        {{"name", s.name}, {"path", s.path}, {"sha256", s.sha256}, {"policy", s.policy}, {"policy_sha256", s.policy_sha256}});
  // One run per line (sorted keys): a changed run is one changed line in a diff.
  j["runs"] = json::array();
  std::string text = j.dump(2);
  std::string runs = "[\n";
  for (size_t i = 0; i < g.runs.size(); ++i) {
    const GoldenRun& r = g.runs[i];
    runs += "    " + json{{"scene", r.scene}, {"seed", r.seed}, {"metrics", ToJson(r.metrics)}}.dump() +
            (i + 1 < g.runs.size() ? ",\n" : "\n");
  }
  runs += "  ]";
  const std::string empty = "\"runs\": []";
  text.replace(text.find(empty), empty.size(), "\"runs\": " + runs);
  WriteFileAtomic(path, text + "\n");
}

std::string StorePath(const std::string& given, const std::string& golden_dir) {
  std::error_code ec;
  if (given.empty() || !fs::exists(given, ec)) return given;
  const fs::path abs = fs::absolute(given, ec);
  const fs::path base = fs::absolute(golden_dir.empty() ? "." : golden_dir, ec);
  const fs::path rel = abs.lexically_normal().lexically_relative(base.lexically_normal());
  return rel.empty() ? given : rel.generic_string();
}

std::string LoadPath(const std::string& stored, const std::string& golden_dir) {
  if (stored.empty() || fs::path(stored).is_absolute()) return stored;
  std::error_code ec;
  const fs::path local = fs::path(golden_dir.empty() ? "." : golden_dir) / stored;
  if (fs::exists(local, ec)) return local.lexically_normal().string();
  return ResolveDataPath(stored);
}

}  // namespace swarmnav::regress
