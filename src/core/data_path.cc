#include "core/data_path.h"

#include <cstdlib>
#include <filesystem>

namespace swarmnav {

std::string ResolveDataPath(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute() || fs::exists(path)) return path;
  const char* roots[] = {std::getenv("SWARMNAV_ROOT"), SWARMNAV_SOURCE_DIR};
  for (const char* root : roots) {
    if (root == nullptr || *root == '\0') continue;
    const fs::path candidate = fs::path(root) / path;
    if (fs::exists(candidate)) return candidate.string();
  }
  return path;
}

}  // namespace swarmnav
