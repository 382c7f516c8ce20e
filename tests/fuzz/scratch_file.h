// The file a fuzz target hands its reader (the readers take paths): one per process under the system's
// temporary directory, rewritten for each input and removed when the process exits.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace swarmnav::fuzz {

class ScratchFile {
 public:
  // "<tmp>/swarmnav_fuzz_<pid><suffix>", e.g. suffix "_config.yaml".
  explicit ScratchFile(const std::string& suffix)
      : path_((std::filesystem::temp_directory_path() / ("swarmnav_fuzz_" + std::to_string(getpid()) + suffix)).string()) {}
  ~ScratchFile() { std::remove(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  // Replaces the file's content with `size` bytes at `data`; returns its path.
  const std::string& Write(const uint8_t* data, size_t size) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace swarmnav::fuzz
