#include "core/module_path.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace swarmnav {

std::string FindModule(const char* file, const char* env_var, const void* anchor, std::string& tried) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv(env_var); env && *env) {
    candidates.emplace_back(env);
  } else {
    Dl_info info{};
    if (dladdr(anchor, &info) && info.dli_fname) {
      std::error_code ec;
      const fs::path self = fs::canonical(info.dli_fname, ec);
      const fs::path dir = ec ? fs::path(info.dli_fname).parent_path() : self.parent_path();
      candidates.push_back(dir / file);
      candidates.push_back(dir.parent_path() / "lib" / file);
      candidates.push_back(dir.parent_path() / SWARMNAV_INSTALL_LIBDIR / file);
    }
  }
  tried.clear();
  for (const fs::path& path : candidates) {
    std::error_code ec;
    if (fs::exists(path, ec)) return path.string();
    tried += (tried.empty() ? "" : ", ") + path.string();
  }
  return "";
}

}  // namespace swarmnav
