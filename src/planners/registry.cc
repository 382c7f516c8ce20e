#include "planners/registry.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>

namespace swarmnav {
namespace {

bool ValidName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
           c == '-';
  });
}

// Checks one entry against those before it; std::logic_error names the planner and the rule.
void CheckEntry(const PlannerInfo& p, const std::vector<PlannerInfo>& before) {
  auto fail = [&](const std::string& why) { throw std::logic_error("RegisterPlanner('" + p.name + "'): " + why); };
  if (!ValidName(p.name)) fail("a name is one or more of A-Z a-z 0-9 _ . -");
  for (const PlannerInfo& q : before)
    if (q.name == p.name) fail("a planner of that name is registered already");
  if (!p.make) fail("no factory (make)");
  if (p.learned && p.default_checkpoint.empty()) fail("a learned planner needs a default checkpoint");
  if (!p.learned && !p.default_checkpoint.empty()) fail("a default checkpoint is for a learned planner");
}

// The registered planners, starting with the built-in ones. Once read (`frozen`), the vector never
// changes again, so the pointers FindPlanner hands out stay valid for the life of the process.
struct Registry {
  Registry() {
    for (PlannerInfo& p : BuiltinPlanners()) {
      CheckEntry(p, planners);
      planners.push_back(std::move(p));
    }
  }
  std::shared_mutex mutex;
  std::vector<PlannerInfo> planners;
  std::atomic<bool> frozen{false};
};

Registry& TheRegistry() {
  static Registry r;
  return r;
}

// Shared access to the registered planners; the first one freezes the registry.
template <typename F>
auto Read(F&& f) {
  Registry& r = TheRegistry();
  std::shared_lock lock(r.mutex);
  r.frozen.store(true, std::memory_order_relaxed);
  return f(static_cast<const std::vector<PlannerInfo>&>(r.planners));
}

}  // namespace

void RegisterPlanner(PlannerInfo info) {
  Registry& r = TheRegistry();
  std::unique_lock lock(r.mutex);
  if (r.frozen.load(std::memory_order_relaxed))
    throw std::logic_error("RegisterPlanner('" + info.name +
                           "'): the planner registry was read already; register planners before anything uses them");
  CheckEntry(info, r.planners);
  r.planners.push_back(std::move(info));
}

const PlannerInfo* FindPlanner(std::string_view name) {
  return Read([&](const std::vector<PlannerInfo>& all) -> const PlannerInfo* {
    for (const PlannerInfo& p : all)
      if (p.name == name) return &p;
    return nullptr;
  });
}

std::vector<std::string> PlannerNames() {
  return Read([](const std::vector<PlannerInfo>& all) {
    std::vector<std::string> names;
    for (const PlannerInfo& p : all) names.push_back(p.name);
    return names;
  });
}

std::vector<std::string> PlannerNames(bool learned) {
  return Read([&](const std::vector<PlannerInfo>& all) {
    std::vector<std::string> names;
    for (const PlannerInfo& p : all)
      if (p.learned == learned) names.push_back(p.name);
    return names;
  });
}

std::string JoinNames(const std::vector<std::string>& names, std::string_view sep, std::string_view last) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? last : sep;
    out += names[i];
  }
  return out;
}

const PlannerInfo& RequirePlanner(std::string_view name, std::string_view option, std::string_view noun) {
  if (const PlannerInfo* p = FindPlanner(name)) return *p;
  throw InputError(std::string(option) + ": unknown " + std::string(noun) + " '" + std::string(name) + "' (expected " +
                   JoinNames(PlannerNames()) + ")");
}

void RefusePolicyUnlessLearned(std::string_view name, std::string_view option, std::string_view nouns) {
  const PlannerInfo* p = FindPlanner(name);
  if (p && p->learned) return;
  throw InputError("--policy and " + std::string(option) + " " + std::string(name) +
                   " cannot be combined: a checkpoint is for the learned " + std::string(nouns) + " (" +
                   JoinNames(PlannerNames(true), ", ", ", ") + ")");
}

std::string PlannerChoices(std::string_view sep) { return JoinNames(PlannerNames(), sep, sep); }

std::string PlannerHelp() {
  return Read([](const std::vector<PlannerInfo>& all) {
    size_t width = 0;
    for (const PlannerInfo& p : all) width = std::max(width, p.name.size());
    std::string out;
    for (const PlannerInfo& p : all) {
      out += "  " + p.name + std::string(width - p.name.size() + 2, ' ') + p.description;
      if (p.learned) out += "; default checkpoint " + p.default_checkpoint;
      out += "\n";
    }
    return out;
  });
}

}  // namespace swarmnav
