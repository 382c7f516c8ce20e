// libFuzzer target: the golden-file reader (regress ReadGolden: strict JSON, every field checked) and the
// tolerance-file reader (LoadTolerances: strict YAML) on arbitrary bytes. Every input must be read or
// refused with InputError. Run by scripts/fuzz.sh.
#include <cstdint>

#include "core/config.h"
#include "regress/compare.h"
#include "regress/golden.h"
#include "tests/fuzz/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const swarmnav::fuzz::ScratchFile golden("_golden.json"), tolerances("_golden.yaml");
  try {
    swarmnav::regress::ReadGolden(golden.Write(data, size));
  } catch (const swarmnav::InputError&) {
  }
  try {
    swarmnav::regress::LoadTolerances(tolerances.Write(data, size));
  } catch (const swarmnav::InputError&) {
  }
  return 0;
}
