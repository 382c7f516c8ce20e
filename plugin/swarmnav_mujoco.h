/* libswarmnav_mujoco.so: SwarmNav as a MuJoCo engine plugin, and a small C ABI to query it.
 *
 * Loading the library registers the engine plugin swarmnav.swarm (plugin/engine_plugin.h); a scene
 * that declares it in its <extension> block runs SwarmNav inside plain mj_step:
 *
 *   mj_loadPluginLibrary("libswarmnav_mujoco.so");          // or link it, or mj_loadAllPluginLibraries
 *   mjModel* m = mj_loadXML("real_random.xml", NULL, err, sizeof err);
 *   mjData* d = mj_makeData(m);
 *   while (d->time < 30) mj_step(m, d);
 *
 * The functions below are a convenience over the plugin's state for C hosts: which agent is where,
 * at its goal, collided; the run as JSON. Each handle refers to one (mjModel, mjData); handles on
 * different data never interfere. */
#ifndef SWARMNAV_MUJOCO_H_
#define SWARMNAV_MUJOCO_H_

#include <mujoco/mujoco.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct swarmnav_handle swarmnav_handle;

/* A handle on d's swarmnav.swarm plugin instance. With options ("key=value;..." overrides of the
 * scene's keys and the plugin's <config>, e.g. "planner=orca;seed=3"; NULL or "" for none) the
 * instance's host is rebuilt with them and d is reset (mj_resetData). Returns NULL on failure with a
 * message in error (naming the file/key), which may be NULL: m has no swarmnav.swarm instance, or a
 * bad option. */
swarmnav_handle* swarmnav_attach(const mjModel* m, mjData* d, const char* options, char* error, int error_size);

/* Another seeded run: stores seed as the instance's run seed (its plugin_state) and resets d. */
void swarmnav_reset(swarmnav_handle* h, unsigned long long seed);

/* The last error of this handle ("" when none). */
const char* swarmnav_error(const swarmnav_handle* h);

/* Number of agents and whether agent i has reached its goal (1/0). */
int swarmnav_agents(const swarmnav_handle* h);
int swarmnav_at_goal(const swarmnav_handle* h, int i);

/* Agent i (0 <= i < swarmnav_agents): its name (the name prefix of its bodies, e.g. "car0"; NULL for a
 * bad index; valid while the handle lives); its true pose out[0..2] = x, y, heading [m, m, rad] and
 * velocity out[0..1] = vx, vy [m/s] of the chassis, world frame, from the current mjData; its goal
 * out[0..1] [m]. Each returns 0, or -1 for a null handle or a bad index (out untouched). */
const char* swarmnav_agent_name(const swarmnav_handle* h, int i);
int swarmnav_agent_pose(const swarmnav_handle* h, int i, double out[3]);
int swarmnav_agent_velocity(const swarmnav_handle* h, int i, double out[2]);
int swarmnav_agent_goal(const swarmnav_handle* h, int i, double out[2]);

/* 1 once agent i has touched anything but the ground since the last reset (checked at every step), else 0. */
int swarmnav_collided(const swarmnav_handle* h, int i);

/* The run so far as one JSON object: {"schema": "swarmnav.capi.metrics", "schema_version": 1, "time",
 * "control_steps", "arrived", "collided", "agents": [{"name", "x", "y", "heading", "vx", "vy", "goal",
 * "at_goal", "collided"}]} (units as above). Valid until the next call on this handle. */
const char* swarmnav_metrics_json(swarmnav_handle* h);

/* Frees the handle (the plugin instance and d are the host's: mj_deleteData frees them). */
void swarmnav_detach(swarmnav_handle* h);

#ifdef __cplusplus
}
#endif

#endif /* SWARMNAV_MUJOCO_H_ */
