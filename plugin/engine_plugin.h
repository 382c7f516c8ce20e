// SwarmNav as a MuJoCo engine plugin: `swarmnav.swarm`, registered with mjp_registerPlugin when
// libswarmnav_mujoco.so is loaded (mj_loadPluginLibrary / mj_loadAllPluginLibraries, or linked). A
// scene turns it on in MJCF alone:
//
//   <extension>
//     <plugin plugin="swarmnav.swarm">
//       <instance name="swarmnav"><config key="planner" value="orca"/></instance>
//     </plugin>
//   </extension>
//
// and any host runs it with plain mj_step. Each mjData gets its own MujocoHost (plugin_data), so
// several mjData of one mjModel run independently, also on threads. Its one state value
// (plugin_state) is the run seed: set it and call mj_resetData for another seeded run.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "plugin/mujoco_host.h"
#include "sim/engine_plugin_names.h"
#include "sim/mj_model.h"

namespace swarmnav {

// Registers swarmnav.swarm once per process (later calls do nothing). `planners` makes each host's
// planner from its configuration (the learned policy needs the policy layer: libswarmnav_mujoco.so and
// the CLI pass MakePolicyOrDefaultPlanner; the default makes orca, rvo and pca). The library registers
// when it is loaded.
void RegisterEnginePlugin(PluginPlannerFactory planners = MakeDefaultPlanner);
// The same without touching the planners (the default, or those of an earlier RegisterEnginePlugin).
void RegisterEnginePluginOnce();

// The plugin's configuration attributes: every scene key of the key table that is not per car or per
// pedestrian (keys/scene_keys.h), by its name without "swarmnav/". An attribute given in <config>
// overrides the scene's <custom> key of that name.
const std::vector<std::string>& EnginePluginAttributes();

// m's first swarmnav.swarm plugin instance, or -1 (none, or the plugin is not registered).
int EnginePluginInstance(const mjModel* m);

// The host the plugin made for d (its first swarmnav.swarm instance), or nullptr when m has none.
MujocoHost* EnginePluginHost(const mjModel* m, const mjData* d);

// The C++ hosts' mj_makeData: makes m's data with `options` given to every swarmnav.swarm instance as
// MuJoCo creates its host (the plugin's init): options.options after the instance's <config>, the
// planner factory, threads; options.source names the scene in messages. So a caller's overrides
// (`swarmnav rollout --planner orca --set ...`) hold from the start, and a bad one is an InputError
// naming options.source (not MuJoCo's generic init failure). The run seed is options' "seed=".
MjDataPtr MakeEngineData(const mjModel* m, const HostOptions& options);
// LoadModel / LoadModelFromString with the same options for the plugin's hosts: MuJoCo's compiler
// creates an mjData of its own (so the plugin's init runs at load, and a bad configuration fails there).
MjModelPtr LoadEngineModel(const std::string& path, const HostOptions& options);
MjModelPtr LoadEngineModelFromString(const std::string& xml, const HostOptions& options);

// The C++ API's way to configure d's host beyond the scene (a caller's overrides, as `swarmnav rollout
// --set/--planner/--seed` give): replaces the host of d's swarmnav.swarm instance by one made from the
// scene's keys, the instance's <config> and then options.options, with options' planner factory and
// threads; stores its run seed in the instance's plugin_state and resets d (mj_resetData). Throws
// InputError naming options.source when m has no swarmnav.swarm instance or the configuration is bad.
MujocoHost& ConfigureEngineHost(const mjModel* m, mjData* d, HostOptions options);

// Another seeded run of d: the seed into d's swarmnav.swarm instance's plugin_state (its run seed), then
// mj_resetData (the plugin's reset reseeds the host). InputError when m has no instance.
void ResetEngineRun(const mjModel* m, mjData* d, uint64_t seed);

}  // namespace swarmnav
