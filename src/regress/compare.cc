#include "core/strict_yaml.h"
#include "regress/compare.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/yaml_fields.h"

namespace swarmnav::regress {

double Tolerance::Allowed(double golden) const { return std::max(absolute, relative * std::fabs(golden)); }

Tolerances LoadTolerances(const std::string& path) {
  namespace yf = yaml_fields;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": tolerance file not found (or not a file)");
  const YAML::Node root = LoadStrictYamlFile(path);
  Tolerances t;
  if (root.IsNull()) return t;
  if (!root.IsMap()) yf::Fail(path, "(top level)", "expected a mapping of metric: {relative, absolute}");
  auto reader = [&](Tolerance& tol) {
    return [&tol, &path](const YAML::Node& node, const std::string& field) {
      yf::ReadMap(node, path, field,
                  {{"relative", [&](const YAML::Node& v, const std::string& f) {
                      tol.relative = yf::As<double>(v, path, f);
                      if (tol.relative < 0.0 || tol.relative > 10.0) yf::Fail(path, f, "must be in [0, 10]");
                    }},
                   {"absolute", [&](const YAML::Node& v, const std::string& f) {
                      tol.absolute = yf::As<double>(v, path, f);
                      if (tol.absolute < 0.0 || tol.absolute > 1e6) yf::Fail(path, f, "must be in [0, 1e6]");
                    }}});
    };
  };
  const yf::Fields fields{{"arrival_time", reader(t.arrival_time)},
                          {"path_length", reader(t.path_length)},
                          {"min_separation", reader(t.min_separation)},
                          {"safety_interventions", reader(t.safety_interventions)}};
  for (const auto& kv : root) {
    const std::string key = yf::KeyOf(kv.first, path, "");
    auto it = fields.find(key);
    if (it == fields.end())
      yf::Fail(path, key, "unknown metric (arrival_time, path_length, min_separation, safety_interventions)");
    it->second(kv.second, key);
  }
  return t;
}

namespace {

std::string Fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

std::vector<Finding> Compare(const RunMetrics& g, const RunMetrics& n, const Tolerances& tol) {
  std::vector<Finding> out;
  auto hard = [&](const std::string& metric, const std::string& msg) { out.push_back({metric, true, msg}); };
  auto drift = [&](const std::string& metric, const std::string& msg) { out.push_back({metric, false, msg}); };
  if (g.agents != n.agents || g.cars != n.cars) {
    hard("agents", std::to_string(g.agents) + " cars recorded, " + std::to_string(n.agents) + " now");
    return out;
  }
  if (g.success && !n.success) hard("success", "true -> false (success lost)");
  if (n.collisions > g.collisions)
    hard("collisions", std::to_string(g.collisions) + " -> " + std::to_string(n.collisions) + " (a new collision)");
  if (n.arrived < g.arrived)
    hard("arrived", std::to_string(g.arrived) + " -> " + std::to_string(n.arrived) + " cars at their goal");
  if (g.health.empty() && !n.health.empty()) hard("health", "simulation unhealthy: " + n.health);
  for (int i = 0; i < g.agents; ++i) {
    const std::string car = "[" + g.cars[i] + "]";
    const double ga = g.arrival_time_s[i], na = n.arrival_time_s[i];
    if (ga >= 0.0 && na >= 0.0 && std::fabs(na - ga) > tol.arrival_time.Allowed(ga))
      drift("arrival_time" + car, Fmt(ga) + " s -> " + Fmt(na) + " s (tolerance ±" + Fmt(tol.arrival_time.Allowed(ga)) + " s)");
    const double gp = g.path_length_m[i], np = n.path_length_m[i];
    if (std::fabs(np - gp) > tol.path_length.Allowed(gp))
      drift("path_length" + car, Fmt(gp) + " m -> " + Fmt(np) + " m (tolerance ±" + Fmt(tol.path_length.Allowed(gp)) + " m)");
  }
  if (g.min_separation_m >= 0.0 && n.min_separation_m >= 0.0 &&
      g.min_separation_m - n.min_separation_m > tol.min_separation.Allowed(g.min_separation_m))
    drift("min_separation", Fmt(g.min_separation_m) + " m -> " + Fmt(n.min_separation_m) + " m (tolerance -" +
                                Fmt(tol.min_separation.Allowed(g.min_separation_m)) + " m)");
  const double gs = g.safety_interventions, ns = n.safety_interventions;
  if (ns - gs > tol.safety_interventions.Allowed(gs))
    drift("safety_interventions", std::to_string(g.safety_interventions) + " -> " + std::to_string(n.safety_interventions) +
                                      " control steps (tolerance +" + Fmt(tol.safety_interventions.Allowed(gs)) + ")");
  return out;
}

}  // namespace swarmnav::regress
