#include "core/crash_point.h"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

namespace swarmnav {

namespace {

struct Target {
  std::string name;  // empty: no crash point armed
  long pass = 1;
};

Target ReadTarget() {
  Target t;
  const char* env = std::getenv("SWARMNAV_CRASH_AT");
  if (!env || !*env) return t;
  std::string spec(env);
  const auto colon = spec.find(':');
  if (colon != std::string::npos) {
    t.pass = std::strtol(spec.c_str() + colon + 1, nullptr, 10);
    spec.resize(colon);
  }
  t.name = spec;
  return t;
}

}  // namespace

void CrashPoint(const char* name) {
  static const Target target = ReadTarget();
  if (target.name.empty() || target.name != name) return;
  static std::atomic<long> passes{0};
  if (++passes == target.pass) std::raise(SIGKILL);
}

}  // namespace swarmnav
