// libFuzzer target: the plugin's reader of a scene's <custom> keys (PluginConfigFromKeys, the key table), fed through
// the host-option syntax "key=value;..." (ApplyOptions) on top of a valid two-car scene's keys, so the
// fuzzer reaches every group. Every input must be read or refused with InputError. Run by scripts/fuzz.sh.
#include <cstdint>
#include <string>

#include "core/config.h"
#include "plugin/plugin_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  swarmnav::CustomKeys keys;
  keys.source = "fuzz.xml";
  keys.text["swarmnav/agents"] = "car0 car1";
  keys.numeric["swarmnav/goal/car0"] = {1.0, 0.0};
  keys.numeric["swarmnav/goal/car1"] = {-1.0, 0.0};
  keys.numeric["swarmnav/map_size"] = {5.0};
  keys.numeric["swarmnav/car/wheelbase"] = {0.2};
  keys.numeric["swarmnav/car/track"] = {0.17};
  keys.numeric["swarmnav/car/wheel_radius"] = {0.04};
  keys.numeric["swarmnav/car/steer_limit"] = {0.5};
  keys.numeric["swarmnav/car/limits"] = {0.6, 1.1, 0.5};
  keys.text["swarmnav/planner"] = "orca";
  try {
    swarmnav::ApplyOptions(std::string(reinterpret_cast<const char*>(data), size), keys);
    swarmnav::PluginConfigFromKeys(keys);
  } catch (const swarmnav::InputError&) {
  }
  return 0;
}
