// libFuzzer target: the checkpoint sidecar reader (ReadSidecar) on arbitrary bytes as <ckpt>.pt.json
// beside an empty <ckpt>.pt. Every input must be read or refused with InputError. Run by scripts/fuzz.sh.
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/config.h"
#include "policy/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string pt = [] {
    const std::string p = "/tmp/swarmnav_fuzz_sidecar_" + std::to_string(getpid()) + ".pt";
    std::ofstream(p) << "";
    return p;
  }();
  {
    std::ofstream out(pt + ".json", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    swarmnav::ReadSidecar(pt);
  } catch (const swarmnav::InputError&) {
  }
  return 0;
}
