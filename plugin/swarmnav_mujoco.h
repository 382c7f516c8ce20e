/* libswarmnav_mujoco.so: the SwarmNav plugin's C ABI for any MuJoCo 3.17 host.
 *
 *   char err[512];
 *   swarmnav_handle* h = swarmnav_attach(m, d, "planner=orca;seed=3", err, sizeof err);
 *   if (!h) { fprintf(stderr, "%s\n", err); ... }
 *   while (d->time < 30) swarmnav_step(h);      // replaces mj_step(m, d)
 *   swarmnav_detach(h);
 *
 * The scene's <custom> keys configure everything (models/scenes/README.md, plugin/README.md); the
 * options string overrides them ("key=value;..."). Each handle owns its own state: handles on
 * different models/data never interfere. m's opt.disableflags are toggled inside swarmnav_step (sensors
 * are evaluated at the control rate only) and restored before it returns. */
#ifndef SWARMNAV_MUJOCO_H_
#define SWARMNAV_MUJOCO_H_

#include <mujoco/mujoco.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct swarmnav_handle swarmnav_handle;

/* Reads the configuration, binds the cars' sensors and actuators and builds one planner (orca, rvo or
 * pca, or the learned policy for "swarmnav" / "rl-rvo" when the library was built with libtorch: the
 * checkpoint the scene's swarmnav/policy key names, relative paths looked up in the working directory,
 * then $SWARMNAV_ROOT, then the source tree). Returns NULL on failure with a message in error (naming
 * the file/key), which may be NULL. */
swarmnav_handle* swarmnav_attach(mjModel* m, mjData* d, const char* options, char* error, int error_size);

/* One physics step with the plugin in the loop (mj_step1, control when due, mj_step2).
 * Returns 0, or -1 after an error (message via swarmnav_error). */
int swarmnav_step(swarmnav_handle* h);

/* After mj_resetData (or any jump of d->time): reseed, forget tracks, control again from d->time. */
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

/* 1 once agent i has touched anything but the ground since attach or the last reset (checked after
 * every swarmnav_step), else 0. */
int swarmnav_collided(const swarmnav_handle* h, int i);

/* The run so far as one JSON object: {"schema": "swarmnav.capi.metrics", "schema_version": 1, "time",
 * "control_steps", "arrived", "collided", "agents": [{"name", "x", "y", "heading", "vx", "vy", "goal",
 * "at_goal", "collided"}]} (units as above). Valid until the next call on this handle. */
const char* swarmnav_metrics_json(swarmnav_handle* h);

void swarmnav_detach(swarmnav_handle* h);

#ifdef __cplusplus
}
#endif

#endif /* SWARMNAV_MUJOCO_H_ */
