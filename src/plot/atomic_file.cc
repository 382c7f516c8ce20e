#include "plot/atomic_file.h"

#include "core/output_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace swarmnav::plot {

namespace {

// Removes "<path>.partial-<pid>" (and "….log") left by a run that was killed: its pid no longer runs.
void RemoveStalePartials(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".partial-";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const size_t digits = rest.find_first_not_of("0123456789");
    const std::string pid_text = rest.substr(0, digits);
    if (pid_text.empty() || pid_text.size() > 9) continue;
    const long pid = std::stol(pid_text);
    if (pid == static_cast<long>(getpid()) || (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)) continue;
    std::error_code rm;
    if (fs::remove(it->path(), rm))
      std::fprintf(stderr, "swarmnav: removed %s, left by an interrupted run (pid %ld)\n", it->path().c_str(), pid);
  }
}

}  // namespace

std::string TempPathFor(const std::string& path) {
  // Where the file really goes (core/output_file.h): a link's target; a device's bytes are gathered in
  // the system's temporary directory and copied into it at the commit.
  const OutputPath out = ResolveOutput(path);
  const std::string pid = std::to_string(static_cast<long>(getpid()));
  if (out.direct) {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
    return ((ec ? std::filesystem::path("/tmp") : dir) /
            ("swarmnav-" + std::filesystem::path(out.target).filename().string() + ".partial-" + pid))
        .string();
  }
  RemoveStalePartials(out.target);
  return out.target + ".partial-" + pid;
}

void CommitTempFile(const std::string& tmp, const std::string& path) {
  const OutputPath out = ResolveOutput(path);
  if (out.direct) {
    std::ifstream in(tmp, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    std::remove(tmp.c_str());
    WriteOutput(out, bytes);
    return;
  }
  if (std::rename(tmp.c_str(), out.target.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + why);
  }
}

}  // namespace swarmnav::plot
