#include "policy/training_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config.h"

namespace swarmnav {
namespace {

constexpr const char* kModule = "libswarmnav_train.so";
constexpr const char* kEntry = "swarmnav_run_training";  // src/policy/train_module_entry.cc

using Entry = void (*)(const TrainOptions*, TrainResult*);

std::string g_loaded_path;  // the module LoadEntry loaded

Entry LoadEntry() {
  static Entry entry = nullptr;  // loaded once per process; dlclose never (torch registers at exit)
  if (entry) return entry;
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("SWARMNAV_TRAIN_MODULE"); env && *env) {
    candidates.emplace_back(env);
  } else {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&LoadEntry), &info) && info.dli_fname) {
      std::error_code ec;
      const fs::path self = fs::canonical(info.dli_fname, ec);
      const fs::path dir = ec ? fs::path(info.dli_fname).parent_path() : self.parent_path();
      candidates.push_back(dir / kModule);
      candidates.push_back(dir.parent_path() / "lib" / kModule);
      candidates.push_back(dir.parent_path() / SWARMNAV_INSTALL_LIBDIR / kModule);
    }
  }
  std::string tried;
  for (const fs::path& path : candidates) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path.string();
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw InputError(path.string() + ": cannot load the training module: " + dlerror());
    auto found = reinterpret_cast<Entry>(dlsym(handle, kEntry));
    if (!found) throw InputError(path.string() + ": not a SwarmNav training module (no " + kEntry + ")");
    entry = found;
    g_loaded_path = path.string();
    return entry;
  }
  throw InputError("training needs the module " + std::string(kModule) + ", which is not there (looked for " + tried +
                   "; SWARMNAV_TRAIN_MODULE names it)");
}

}  // namespace

std::string LoadTrainingModule() {
  LoadEntry();
  return g_loaded_path;
}

TrainResult RunTrainingModule(const TrainOptions& options) {
  const Entry entry = LoadEntry();
  TrainResult result;
  entry(&options, &result);
  return result;
}

}  // namespace swarmnav
