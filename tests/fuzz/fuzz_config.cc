// libFuzzer target: the YAML config reader (core LoadConfig + policy LoadPolicyConfig) on arbitrary
// bytes. Every input must either load or be refused with InputError; anything else (a crash, another
// exception, a sanitizer report) is a finding. Run by scripts/fuzz.sh.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/config.h"
#include "policy/policy_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/swarmnav_fuzz_config_" + std::to_string(getpid()) + ".yaml";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    swarmnav::LoadPolicyConfig(path);
  } catch (const swarmnav::InputError&) {
  }
  return 0;
}
