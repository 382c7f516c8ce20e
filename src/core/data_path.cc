#include "core/data_path.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace swarmnav {
namespace {

// <prefix>/share/swarmnav for the installed layout (<prefix>/bin/swarmnav, <prefix>/lib/libswarmnav_mujoco.so),
// from where the running binary and the object holding this code lie; "" when not found.
std::string InstalledRoot(const std::filesystem::path& object) {
  std::error_code ec;
  const std::filesystem::path root = object.parent_path().parent_path() / "share" / "swarmnav";
  return std::filesystem::is_directory(root, ec) ? root.string() : "";
}

std::string ExecutableRoot() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "" : InstalledRoot(exe);
}

std::string LibraryRoot() {
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&ResolveDataPath), &info) == 0 || info.dli_fname == nullptr) return "";
  std::error_code ec;
  const std::filesystem::path object = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? "" : InstalledRoot(object);
}

}  // namespace

std::string ResolveDataPath(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute() || fs::exists(path)) return path;
  static const std::string exe_root = ExecutableRoot(), lib_root = LibraryRoot();
  const char* env = std::getenv("SWARMNAV_ROOT");
  const std::string roots[] = {env ? env : "", exe_root, lib_root, SWARMNAV_SOURCE_DIR};
  for (const std::string& root : roots) {
    if (root.empty()) continue;
    const fs::path candidate = fs::path(root) / path;
    if (fs::exists(candidate)) return candidate.string();
  }
  return path;
}

}  // namespace swarmnav
