// libFuzzer target: the torch-free checkpoint reader (ReadTorchArchive) on arbitrary bytes as a .pt file.
// Every input must be read or refused with std::runtime_error (what LoadPolicyWeights turns into an
// InputError naming the file). Run by scripts/fuzz.sh.
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "policy/torch_archive.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string pt = "/tmp/swarmnav_fuzz_torch_archive_" + std::to_string(getpid()) + ".pt";
  {
    std::ofstream out(pt, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    swarmnav::ReadTorchArchive(pt);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
