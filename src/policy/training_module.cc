#include "policy/training_module.h"

#include <dlfcn.h>

#include <string>
#include <vector>

#include "core/config.h"
#include "core/module_path.h"

namespace swarmnav {
namespace {

constexpr const char* kModule = "libswarmnav_train.so";
constexpr const char* kEntry = "swarmnav_run_training";  // src/policy/train_module_entry.cc

using Entry = void (*)(const TrainOptions*, TrainResult*);

std::string g_loaded_path;  // the module LoadEntry loaded

Entry LoadEntry() {
  static Entry entry = nullptr;  // loaded once per process; dlclose never (torch registers at exit)
  if (entry) return entry;
  std::string tried;
  const std::string path = FindModule(kModule, "SWARMNAV_TRAIN_MODULE", reinterpret_cast<void*>(&LoadEntry), tried);
  if (!path.empty()) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw InputError(path + ": cannot load the training module: " + dlerror());
    auto found = reinterpret_cast<Entry>(dlsym(handle, kEntry));
    if (!found) throw InputError(path + ": not a SwarmNav training module (no " + kEntry + ")");
    entry = found;
    g_loaded_path = path;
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
