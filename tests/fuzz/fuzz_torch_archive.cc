// libFuzzer target: the torch-free checkpoint reader (ReadTorchArchive) on arbitrary bytes as a .pt file.
// Every input must be read or refused with std::runtime_error (what LoadPolicyWeights turns into an
// InputError naming the file). Run by scripts/fuzz.sh.
#include <cstdint>
#include <stdexcept>

#include "policy/torch_archive.h"
#include "tests/fuzz/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const swarmnav::fuzz::ScratchFile pt("_torch_archive.pt");
  try {
    swarmnav::ReadTorchArchive(pt.Write(data, size));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
