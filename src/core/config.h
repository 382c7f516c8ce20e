// Table I constants and the 2-D world settings, loaded from a YAML config (models/configs/*.yaml).
#pragma once

#include <stdexcept>
#include <string>

namespace swarmnav {

// Bad user input (config, checkpoint, scene, CLI value). The message names the file and the field;
// the CLI prints it and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The paper's Table I, every constant named as there.
struct TableI {
  // Reward, eq. (10).
  double a_1 = 0.3, a_2 = 0.3, b = 1.0, c_1 = 1.2, c_2 = 3.0, f = 0.2;
  double g = 6.0;  // eq. (13), (14)
  double h = 0.9;  // eq. (12)
  double D = 0.2;  // eq. (5)
  double K = 4.0;  // eq. (7)
  double R_c = 0.3, R_goal = 0.2, r_max = 4.0;
  double v_min = -1.5, v_max = 1.5, mu = 1.0;  // eq. (6)
  int m = 5;
  // Training (Sec. IV-F).
  double l_a = 2e-7, l_v = 5e-6;
  int e_1 = 1000, e_2 = 2000, n_1 = 4, n_2 = 10, n_3 = 5;
};

// The 2-D world's physical settings (Sec. V-A) that Table I does not list.
struct WorldParams {
  double dt = 0.1;                  // control and integration step [s]
  double robot_radius = 0.2;        // physical radius used for collisions [m]
  double obstacle_radius = 0.1;     // dynamic obstacle radius [m]
  double obstacle_speed_min = 0.1;  // dynamic obstacle speed is drawn from [min, max] [m/s]
  double obstacle_speed_max = 0.3;
  double obstacle_turn_mean = 2.0;  // mean of the exponential time between heading re-draws [s]
  // Standard deviation [m] of the Gaussian error on every position a robot senses (each neighbour's
  // centre, a box's closest point), drawn anew per step, observer and object; which neighbours are
  // seen is decided on the true positions. 0: exact sensing (the paper's world).
  double sensing_noise = 0.0;
  double time_limit_factor = 4.0;   // step limit = factor × (straight-line time at v_max) + slack
  double time_limit_slack = 10.0;   // [s]
  // true: a collision freezes the robots involved and fails the trial (the paper's metric).
  // false: overlaps are only counted (World::overlap_steps) and everyone keeps moving — for
  // benchmarks such as RVO2's 250-agent circle that report steps until all arrive.
  bool stop_on_collision = true;
  // A robot collides when a surface gap falls below this [m]. 0 is the paper's metric (contact) and the
  // only value evaluation uses; training may set a margin (training.collision_margin, per stage) so
  // that grazing passes end the episode with the collision penalty. Not read from the `world` section.
  double collision_margin = 0.0;
  // The same for a robot and an obstacle (dynamic or static) [m]; < 0: collision_margin. Training only
  // (stages' obstacle_margin), like collision_margin.
  double obstacle_margin = -1.0;
  double ObstacleMargin() const { return obstacle_margin >= 0 ? obstacle_margin : collision_margin; }
  // Robot dynamics. "holonomic" (the paper's 2-D world): a robot's velocity is its command (eq. 6
  // clamp). "ackermann": each robot is a kinematic bicycle driven by the plugin's AckermannController
  // (control/ackermann_controller.h) with the car's limits below, so policies can be trained and
  // evaluated under the MuJoCo cars' dynamics (speed ≤ car_max_speed, |ω| ≤ car_max_yaw_rate,
  // |a| ≤ car_max_accel, steering ≤ car_max_steer at car_max_steer_rate, no sideways motion).
  std::string dynamics = "holonomic";
  double car_max_speed = 0.6;      // [m/s]
  double car_max_yaw_rate = 1.1;   // [rad/s]
  double car_max_accel = 0.5;      // [m/s²]
  double car_wheelbase = 0.2;      // [m]
  double car_max_steer = 0.4173;   // bicycle-model steering limit of the shipped car [rad]
  double car_max_steer_rate = 3.0; // [rad/s]
  bool ackermann() const { return dynamics == "ackermann"; }
  // The robots' speed limit: table_i.v_max when holonomic, car_max_speed when ackermann.
  double MaxSpeed(double table_v_max) const { return ackermann() ? car_max_speed : table_v_max; }
};

struct Config {
  std::string source;  // file the config came from ("<defaults>" otherwise)
  TableI table;
  WorldParams world;
};

// Loads `path`. Unknown keys in the `table_i` and `world` sections, wrong types and out-of-range values
// raise InputError naming the file and the field. Other top-level sections (`training`, `network`,
// `stages`) belong to the policy layer and are left to it.
Config LoadConfig(const std::string& path);

// Checks ranges (positive radii, v_min < v_max, m ≥ 1, …); throws InputError naming `source`.
void ValidateConfig(const Config& config);

// The reference of the table_i and world keys (Markdown: a table per section, each key with its
// default, allowed values and meaning), from the tables the reader and ValidateConfig use.
std::string ConfigKeysMarkdown();

}  // namespace swarmnav
