// libFuzzer target: the YAML config reader (core LoadConfig + policy LoadPolicyConfig) on arbitrary
// bytes. Every input must either load or be refused with InputError; anything else (a crash, another
// exception, a sanitizer report) is a finding. Run by scripts/fuzz.sh.
#include <cstdint>

#include "core/config.h"
#include "policy/policy_config.h"
#include "tests/fuzz/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const swarmnav::fuzz::ScratchFile file("_config.yaml");
  const std::string& path = file.Write(data, size);
  try {
    swarmnav::LoadPolicyConfig(path);
  } catch (const swarmnav::InputError&) {
  }
  return 0;
}
