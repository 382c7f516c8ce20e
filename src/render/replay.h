// Replays a recorded trajectory CSV in a MuJoCo scene: each agent's free-jointed body is placed at its
// recorded (x, y, heading), interpolated linearly in time, so a finished rollout can be rendered again
// (another camera, size or frame rate) without re-running it. Rows of kind "pedestrian" move a
// pedestrian along its two slide joints instead (models/scenes/README.md). Wheels are not replayed;
// z and the body's tilt stay those of the model's initial pose.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace swarmnav::render {

class Replay {
 public:
  // Reads the CSV (columns time, agent, x, y and heading or yaw; src/plot/trajectory_csv.h). Agent
  // "NAME" drives body "NAME_chassis" when the model has it, else body "NAME"; that body must have a
  // free joint. A row whose `kind` column says "pedestrian" drives joints "NAME_x" and "NAME_y" (slides
  // along world x and y, qpos = displacement from body "NAME"'s start). Throws InputError naming the
  // file, agent or column.
  static Replay FromCsv(const mjModel* m, const std::string& path);

  double start_time() const { return t0_; }
  double end_time() const { return t1_; }
  int agents() const { return static_cast<int>(tracks_.size()); }

  // Sets every replayed body's free-joint (or slide-joint) qpos for time t (clamped to the recording),
  // d->time = t, and runs mj_forward.
  void Apply(double t, const mjModel* m, mjData* d) const;

 private:
  struct Track {
    std::string agent;
    int qpos = 0;  // address of the free joint's qpos (x y z qw qx qy qz)
    // A pedestrian: the qpos addresses of its x and y slides and its body's start (qpos = x − x0).
    bool pedestrian = false;
    int qpos_y = 0;
    double x0 = 0.0, y0 = 0.0;
    std::vector<double> t, x, y, heading;  // heading unwrapped
  };
  std::vector<Track> tracks_;
  double t0_ = 0.0, t1_ = 0.0;
};

}  // namespace swarmnav::render
