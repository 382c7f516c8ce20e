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
      // The object holding `anchor`. For the program itself the loader gives the name it was started
      // by: a bare "swarmnav" when a shell found it on $PATH, which says nothing of where it lies, so
      // the program's real location comes from /proc/self/exe then.
      std::error_code ec;
      const std::string name = info.dli_fname;
      const fs::path self = name.find('/') == std::string::npos ? fs::read_symlink("/proc/self/exe", ec)
                                                                 : fs::canonical(name, ec);
      const fs::path dir = ec ? fs::path(name).parent_path() : self.parent_path();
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
