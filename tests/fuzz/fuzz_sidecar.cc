// libFuzzer target: the checkpoint sidecar reader (ReadSidecar) on arbitrary bytes as <ckpt>.pt.json
// beside an empty <ckpt>.pt. Every input must be read or refused with InputError. Run by scripts/fuzz.sh.
#include <cstdint>

#include "core/config.h"
#include "policy/checkpoint.h"
#include "tests/fuzz/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const swarmnav::fuzz::ScratchFile pt("_sidecar.pt"), sidecar("_sidecar.pt.json");
  pt.Write(data, 0);  // an empty checkpoint beside the sidecar
  sidecar.Write(data, size);
  try {
    swarmnav::ReadSidecar(pt.path());
  } catch (const swarmnav::InputError&) {
  }
  return 0;
}
