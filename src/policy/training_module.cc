#include "policy/training_module.h"

#include <dlfcn.h>

#include <string>
#include <vector>

#include "core/config.h"
#include "core/module_path.h"

namespace swarmnav {
namespace {

constexpr const char* kModule = "libswarmnav_train.so";
constexpr const char* kEntry = "swarmnav_run_training";      // src/policy/train_module_entry.cc
constexpr const char* kImport = "swarmnav_import_rl_rvo";    // src/policy/train_module_entry.cc

using Entry = void (*)(const TrainOptions*, TrainResult*);
using ImportEntry = void (*)(const ImportRlRvoOptions*);

std::string g_loaded_path;  // the module LoadSymbol loaded

void* LoadSymbol(const char* symbol) {
  static void* handle = nullptr;  // loaded once per process; dlclose never (torch registers at exit)
  if (!handle) {
    std::string tried;
    const std::string path = FindModule(kModule, "SWARMNAV_TRAIN_MODULE", reinterpret_cast<void*>(&LoadSymbol), tried);
    if (path.empty())
      throw InputError("training needs the module " + std::string(kModule) + ", which is not there (looked for " + tried +
                       "; SWARMNAV_TRAIN_MODULE names it)");
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw InputError(path + ": cannot load the training module: " + dlerror());
    g_loaded_path = path;
  }
  void* found = dlsym(handle, symbol);
  if (!found) throw InputError(g_loaded_path + ": not a SwarmNav training module (no " + symbol + ")");
  return found;
}

}  // namespace

std::string LoadTrainingModule() {
  LoadSymbol(kEntry);
  return g_loaded_path;
}

TrainResult RunTrainingModule(const TrainOptions& options) {
  const auto entry = reinterpret_cast<Entry>(LoadSymbol(kEntry));
  TrainResult result;
  entry(&options, &result);
  return result;
}

void ImportRlRvoModule(const ImportRlRvoOptions& options) {
  reinterpret_cast<ImportEntry>(LoadSymbol(kImport))(&options);
}

}  // namespace swarmnav
