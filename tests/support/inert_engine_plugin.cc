// The shipped scenes declare SwarmNav's engine plugin (swarmnav.swarm). These tests are of the layers
// below it (models, LiDAR, loader): they register an inert plugin of that name, so the scenes load and
// step as models alone (no brain drives the cars; the tests drive them). plugin/engine_plugin.h is the
// real one.
#include <mujoco/mujoco.h>

#include "sim/engine_plugin_names.h"

namespace {

const bool kRegistered = [] {
  if (mjp_getPlugin(swarmnav::kEnginePluginName, nullptr)) return true;
  mjpPlugin p;
  mjp_defaultPlugin(&p);
  p.name = swarmnav::kEnginePluginName;
  p.capabilityflags |= mjPLUGIN_PASSIVE;
  p.nstate = +[](const mjModel*, int) { return 1; };
  p.init = +[](const mjModel*, mjData*, int) { return 0; };
  p.reset = +[](const mjModel*, mjtNum*, void*, int) {};
  p.compute = +[](const mjModel*, mjData*, int, int) {};
  mjp_registerPlugin(&p);
  return true;
}();

}  // namespace
