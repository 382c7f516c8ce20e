// libFuzzer target: the golden-file reader (regress ReadGolden: strict JSON, every field checked) and the
// tolerance-file reader (LoadTolerances: strict YAML) on arbitrary bytes. Every input must be read or
// refused with InputError. Run by scripts/fuzz.sh.
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/config.h"
#include "regress/compare.h"
#include "regress/golden.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string base = "/tmp/swarmnav_fuzz_golden_" + std::to_string(getpid());
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (const std::string& path : {base + ".json", base + ".yaml"}) {
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << bytes;
    }
    try {
      if (path.back() == 'n') swarmnav::regress::ReadGolden(path);
      else swarmnav::regress::LoadTolerances(path);
    } catch (const swarmnav::InputError&) {
    }
  }
  return 0;
}
