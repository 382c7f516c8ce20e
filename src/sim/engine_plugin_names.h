// The names under which SwarmNav's MuJoCo engine plugin appears in MJCF (plugin/engine_plugin.h
// registers it; sim/scene.cc writes the <extension> block that turns it on).
#pragma once

namespace swarmnav {

inline constexpr char kEnginePluginName[] = "swarmnav.swarm";  // <plugin plugin="...">
inline constexpr char kEnginePluginInstance[] = "swarmnav";    // <instance name="..."> in shipped scenes

}  // namespace swarmnav
