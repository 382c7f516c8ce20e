/* A MuJoCo host in plain C: the scene's SwarmNav engine plugin (registered when libswarmnav_mujoco.so
 * is loaded; this program links it, mj_loadPluginLibrary would do the same) drives its cars inside plain
 * mj_step, and the library's C ABI reads their state.
 *   c_client SCENE.xml [SECONDS]
 * Steps the scene with the ORCA brain (seed 1, given through swarmnav_attach's options) until every car
 * is at its goal or SECONDS (default 40) have passed, prints each car's final pose and the run's metrics
 * JSON, and exits 0 when every car arrived without touching anything, 1 otherwise, 2 on a bad scene. */
#include <stdio.h>
#include <stdlib.h>

#include <mujoco/mujoco.h>
#include <swarmnav/swarmnav_mujoco.h>

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s SCENE.xml [SECONDS]\n", argv[0]);
    return 2;
  }
  const double seconds = argc > 2 ? atof(argv[2]) : 40.0;
  char err[1000];
  mjModel* m = mj_loadXML(argv[1], NULL, err, sizeof err);
  if (!m) {
    fprintf(stderr, "%s: %s\n", argv[1], err);
    return 2;
  }
  mjData* d = mj_makeData(m);
  swarmnav_handle* h = swarmnav_attach(m, d, "planner=orca;seed=1", err, sizeof err);
  if (!h) {
    fprintf(stderr, "%s\n", err);
    mj_deleteData(d);
    mj_deleteModel(m);
    return 2;
  }
  const int n = swarmnav_agents(h);
  int arrived = 0;
  while (d->time < seconds && arrived < n) {
    mj_step(m, d);
    arrived = 0;
    for (int i = 0; i < n; ++i) arrived += swarmnav_at_goal(h, i);
  }
  int collided = 0;
  for (int i = 0; i < n; ++i) {
    double pose[3], goal[2];
    swarmnav_agent_pose(h, i, pose);
    swarmnav_agent_goal(h, i, goal);
    collided += swarmnav_collided(h, i);
    printf("%s at (%.3f, %.3f) heading %.3f, goal (%.3f, %.3f)%s%s\n", swarmnav_agent_name(h, i), pose[0], pose[1],
           pose[2], goal[0], goal[1], swarmnav_at_goal(h, i) ? ", arrived" : "",
           swarmnav_collided(h, i) ? ", collided" : "");
  }
  printf("%s\n", swarmnav_metrics_json(h));
  swarmnav_detach(h);
  mj_deleteData(d);
  mj_deleteModel(m);
  return arrived == n && collided == 0 ? 0 : 1;
}
