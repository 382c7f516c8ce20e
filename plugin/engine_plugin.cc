// swarmnav.swarm, the MuJoCo engine plugin (see engine_plugin.h): MuJoCo's callbacks around MujocoHost.
#include "plugin/engine_plugin.h"

#include <cstdint>
#include <exception>
#include <memory>
#include <stdexcept>

#include "core/config.h"
#include "keys/scene_keys.h"
#include "sim/mj_model.h"

namespace swarmnav {
namespace {

// The run seed lives in the instance's one plugin_state value (it survives mj_resetData).
constexpr int kStateSize = 1;

MujocoHost* HostOf(const mjData* d, int instance) { return reinterpret_cast<MujocoHost*>(d->plugin_data[instance]); }

// The planner factory the plugin was registered with (process-wide, like MuJoCo's plugin registry).
PluginPlannerFactory& Planners() {
  static PluginPlannerFactory f = MakeDefaultPlanner;
  return f;
}

// MakeEngineData's options for the plugin's init on this thread (none for any other host), and the
// error its init met, handed back to MakeEngineData.
struct Pending {
  const HostOptions* options = nullptr;
  std::exception_ptr error;
};
thread_local Pending pending;

std::string InstanceSource(const mjModel* m, int instance) {
  const char* name = mj_id2name(m, mjOBJ_PLUGIN, instance);
  return std::string("plugin ") + kEnginePluginName + " instance '" + (name && *name ? name : std::to_string(instance)) + "'";
}

int FindInstance(const mjModel* m) { return EnginePluginInstance(m); }

InputError NoInstance(const std::string& source) {
  return InputError(source + ": the scene has no " + kEnginePluginName + " plugin instance (add <extension><plugin plugin=\"" +
                    kEnginePluginName + "\"><instance name=\"" + kEnginePluginInstance +
                    "\"/></plugin></extension>; models/scenes/README.md)");
}

// The <config> attributes given, as the host's options ("key=value;...").
std::string ConfigOptions(const mjModel* m, int instance) {
  std::string options;
  for (const std::string& name : EnginePluginAttributes()) {
    const char* value = mj_getPluginConfig(m, instance, name.c_str());
    if (value && *value) options += name + "=" + value + ";";
  }
  return options;
}

int Init(const mjModel* m, mjData* d, int instance) {
  try {
    HostOptions opt;
    opt.source = InstanceSource(m, instance);
    opt.planner_factory = Planners();
    if (pending.options) opt = *pending.options;
    opt.options = ConfigOptions(m, instance) + opt.options;  // a C++ host's overrides after the <config>
    std::unique_ptr<MujocoHost> host = MujocoHost::Attach(m, d, opt);
    d->plugin_state[m->plugin_stateadr[instance]] = static_cast<mjtNum>(host->config().seed);
    d->plugin_data[instance] = reinterpret_cast<uintptr_t>(host.release());
    return 0;
  } catch (const std::exception& e) {
    // MuJoCo's error channel, with the message that names the attribute or key (the host's handler
    // decides: an exception in Python, the default handler prints it and exits). MakeEngineData gets
    // the exception itself back.
    if (pending.options) pending.error = std::current_exception();
    const std::string source = InstanceSource(m, instance), what = e.what();
    const std::string msg = what.rfind(source, 0) == 0 ? what : source + ": " + what;
    mju_error("%s", msg.c_str());
    return -1;
  }
}

}  // namespace

int EnginePluginInstance(const mjModel* m) {
  int slot = -1;
  if (!mjp_getPlugin(kEnginePluginName, &slot)) return -1;
  for (int i = 0; i < m->nplugin; ++i)
    if (m->plugin[i] == slot) return i;
  return -1;
}

const std::vector<std::string>& EnginePluginAttributes() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const SceneKey& k : SceneKeyTable())
      if (!k.PluginAttribute().empty()) out.push_back(k.PluginAttribute());
    return out;
  }();
  return names;
}

void RegisterEnginePlugin(PluginPlannerFactory planners) {
  Planners() = std::move(planners);  // also when registered already (by this library's load)
  RegisterEnginePluginOnce();
}

void RegisterEnginePluginOnce() {
  if (mjp_getPlugin(kEnginePluginName, nullptr)) return;
  static std::vector<const char*> attributes;
  attributes.clear();
  for (const std::string& a : EnginePluginAttributes()) attributes.push_back(a.c_str());
  mjpPlugin p;
  mjp_defaultPlugin(&p);
  p.name = kEnginePluginName;
  p.capabilityflags |= mjPLUGIN_PASSIVE;  // compute in mj_passive: after the positions and velocities, before ctrl is read
  p.nattribute = static_cast<int>(attributes.size());
  p.attributes = attributes.data();
  p.nstate = +[](const mjModel*, int) { return kStateSize; };
  p.init = Init;
  p.destroy = +[](mjData* d, int instance) {
    delete HostOf(d, instance);
    d->plugin_data[instance] = 0;
  };
  p.reset = +[](const mjModel*, mjtNum* state, void* data, int) {
    if (!data) return;
    try {
      reinterpret_cast<MujocoHost*>(data)->Reset(static_cast<uint64_t>(state[0]));
    } catch (const std::exception& e) {
      mju_error("%s", e.what());
    }
  };
  p.compute = +[](const mjModel*, mjData* d, int instance, int) {
    try {
      HostOf(d, instance)->Compute();
    } catch (const std::exception& e) {
      mju_error("%s", e.what());
    }
  };
  mjp_registerPlugin(&p);
}

MujocoHost* EnginePluginHost(const mjModel* m, const mjData* d) {
  const int i = FindInstance(m);
  return i < 0 ? nullptr : HostOf(d, i);
}

namespace {

// f() with `options` pending for the plugin's init on this thread; an init's InputError comes back as
// itself (not as MuJoCo's error that carried it).
template <class F>
auto WithPendingOptions(const HostOptions& options, F f) {
  pending = {&options, nullptr};
  try {
    auto result = f();
    pending = {};
    return result;
  } catch (...) {
    const std::exception_ptr error = pending.error;
    pending = {};
    if (error) std::rethrow_exception(error);
    throw;
  }
}

}  // namespace

MjDataPtr MakeEngineData(const mjModel* m, const HostOptions& options) {
  if (FindInstance(m) < 0)
    throw NoInstance(options.source);
  return WithPendingOptions(options, [&] { return MakeData(m); });
}

MjModelPtr LoadEngineModel(const std::string& path, const HostOptions& options) {
  return WithPendingOptions(options, [&] { return LoadModel(path); });
}

MjModelPtr LoadEngineModelFromString(const std::string& xml, const HostOptions& options) {
  return WithPendingOptions(options, [&] { return LoadModelFromString(xml, options.source); });
}

MujocoHost& ConfigureEngineHost(const mjModel* m, mjData* d, HostOptions options) {
  const int i = FindInstance(m);
  if (i < 0)
    throw NoInstance(options.source);
  const std::string config = ConfigOptions(m, i);
  options.options = config + options.options;  // the caller's overrides last
  std::unique_ptr<MujocoHost> host = MujocoHost::Attach(m, d, options);
  const uint64_t seed = host->config().seed;
  delete HostOf(d, i);
  d->plugin_data[i] = reinterpret_cast<uintptr_t>(host.release());
  d->plugin_state[m->plugin_stateadr[i]] = static_cast<mjtNum>(seed);
  mj_resetData(m, d);
  return *HostOf(d, i);
}

void ResetEngineRun(const mjModel* m, mjData* d, uint64_t seed) {
  const int i = FindInstance(m);
  if (i < 0) throw NoInstance("the model");
  d->plugin_state[m->plugin_stateadr[i]] = static_cast<mjtNum>(seed);
  mj_resetData(m, d);
}

}  // namespace swarmnav

namespace {
// Linked into a program (the CLI, the tests), the plugin is there before any scene is loaded; the
// program may register again with the learned policy's planners.
const bool kRegistered = (swarmnav::RegisterEnginePluginOnce(), true);
}  // namespace
