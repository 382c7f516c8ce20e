// The 2-D swarm world: holonomic disc robots (eq. 6), dynamic and static obstacles, sensing and events.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "control/ackermann_controller.h"
#include "core/config.h"
#include "core/observation.h"
#include "dist/bytes.h"
#include "world/entities.h"
#include "world/spatial_grid.h"

namespace swarmnav {

// What happened to each robot during one Step.
struct StepEvents {
  std::vector<int> arrived;    // robots that reached their goal this step
  std::vector<int> collided;   // robots that collided this step
};

enum class TrialStatus { kRunning, kSuccess, kCollision, kTimeout };

// What a robot hit, for failure analysis (eval JSON's per-trial failure reason).
enum class HitKind { kRobot, kDynamicObstacle, kStaticObstacle };
const char* HitKindName(HitKind k);  // "robot", "dynamic_obstacle", "static_obstacle"

// One robot's collision: when, where, at which speed, and what it hit. When a robot overlaps several
// things in one step, the deepest overlap is recorded.
struct CollisionRecord {
  double time = 0.0;
  int robot = -1;
  HitKind other_kind = HitKind::kRobot;
  int other = -1;        // index of the other robot / obstacle in its list
  Vec2 position;         // the robot's position at the collision
  double speed = 0.0;    // its speed during the step that ended in the collision [m/s]
  double depth = 0.0;    // overlap, -gap [m]
  // Rank (0 = nearest) of the object it hit among everything within r_max of the robot by centre
  // distance one step earlier (positions moved back by velocity·dt): the robot's last observation held
  // the object only if rank < m (eq. 4's m nearest). -1 when the object was beyond r_max then.
  int rank_before = -1;
};

class World {
 public:
  World(Scenario scenario, Config config, uint64_t seed);

  const Scenario& scenario() const { return s_; }
  const std::vector<Robot>& robots() const { return s_.robots; }
  const std::vector<DynamicObstacle>& dynamic_obstacles() const { return s_.dynamic_obstacles; }
  const std::vector<StaticObstacle>& static_obstacles() const { return s_.static_obstacles; }
  const Config& config() const { return config_; }
  double time() const { return time_; }
  int steps() const { return steps_; }

  // Robot i's own state as eq. (4) sees it.
  SelfState Self(int i) const;

  // Robot i's exteroception: every other robot, dynamic obstacle and static obstacle whose centre (for
  // boxes: closest point, as a disc of radius 0) lies within `range` (r_max by default). Static objects
  // have zero velocity; arrived and collided robots are at rest and reported as static obstacles (they
  // no longer react, so reciprocal avoidance would leave them half of a manoeuvre they never make).
  void Perceive(int i, std::vector<Neighbor>& out, double range = -1.0) const;

  // The k nearest of what Perceive(i, out, range) lists, nearest first by centre distance (for boxes:
  // closest point), ties in Perceive's order: exactly the first k of Perceive's list stably sorted by
  // distance, found without gathering everything in range (SpatialGrid::Nearest for the robots). What
  // every planner (MakeLocalView) and the policy's observation (eq. 4's m nearest) keep of Perceive.
  void PerceiveNearest(int i, int k, std::vector<Neighbor>& out, double range = -1.0) const;

  // One step of dt. `velocities[i]` is robot i's commanded velocity v^{t+1}; it is clamped per component
  // to [v_min, v_max] and in norm to v_max (eq. 6), ignored for inactive robots. Under
  // world.dynamics = ackermann the command goes through the robot's AckermannController instead and
  // the robot moves as a kinematic bicycle (heading = the car's yaw, velocity along it, reversing
  // allowed). Then every body moves,
  // collisions (centre distance < sum of physical radii + world.collision_margin, 0 outside training)
  // freeze the robots involved, and robots within
  // R_goal of their goal arrive and stop.
  StepEvents Step(std::span<const Vec2> velocities);

  // Puts robot i back on its start, at rest and facing its goal, as a fresh robot (collided and arrived
  // cleared; path length and arrival time reset). Training only (RL-RVO's code restarts a robot that
  // collided, training.on_collision = restart); the trial's collision, once recorded, stays recorded.
  void Respawn(int i);

  // The whole evolving state (the scenario as it stands, the RNG, clock, counters, collision records and
  // the cars' controllers) as bytes, and back into a World built with the same config: the restored
  // world goes on exactly as this one would (training's mid-stage --resume). LoadState throws
  // std::runtime_error on bytes it cannot read or counts beyond the scenario limits (callers name the file).
  void SaveState(dist::ByteWriter& out) const;
  void LoadState(dist::ByteReader& in);

  // Clamp of eq. (6): per component to [v_min, v_max], then in norm to v_max.
  static Vec2 ClampVelocity(Vec2 v, const TableI& t);

  // kSuccess once every robot arrived with none collided; kCollision at the first collision;
  // kTimeout past the scenario's time limit.
  TrialStatus status() const;
  bool done() const { return status() != TrialStatus::kRunning; }

  // Smallest surface gap seen so far between two robots or a robot and an obstacle [m].
  double min_separation() const { return min_separation_; }
  // Robot-steps spent overlapping something (counted in both modes of WorldParams::stop_on_collision).
  long long overlap_steps() const { return overlap_steps_; }
  // Every robot collision so far, in the order they happened (robots in index order within a step).
  const std::vector<CollisionRecord>& collisions() const { return collisions_; }

 private:
  AckermannController MakeCar() const;  // world.dynamics = ackermann: one robot's controller, at rest
  void MoveObstacles(double dt);
  void DetectEvents(StepEvents& ev);
  int RankBefore(int robot, HitKind kind, int other) const;
  // What Perceive and PerceiveNearest report for robot j, dynamic obstacle d, static obstacle s seen from p.
  Neighbor RobotNeighbor(int j) const;
  Neighbor DynamicNeighbor(int d) const;
  Neighbor StaticNeighbor(int s, Vec2 p) const;
  // world.sensing_noise > 0: adds robot i's sensing error for the object with Perceive key `key` (robot
  // j: j, dynamic obstacle d: n + d, static s: n + D + s) to `nb`, a function of (noise key, step, i, key)
  // only, so it needs no state of its own and is the same whichever Perceive path asked.
  void AddSensingNoise(int i, int key, Neighbor& nb) const;

  Scenario s_;
  Config config_;
  std::mt19937_64 rng_;
  uint64_t noise_key_ = 0;  // world.sensing_noise: from the seed (SaveState keeps it when noise is on)
  double time_ = 0.0;
  int steps_ = 0;
  bool any_collision_ = false;
  double min_separation_ = kInfinity;
  long long overlap_steps_ = 0;
  std::vector<CollisionRecord> collisions_;
  std::vector<CollisionRecord> deepest_;  // DetectEvents' per-robot scratch
  std::vector<char> hit_;                 // DetectEvents' per-robot hit flags
  SpatialGrid grid_;
  SpatialGrid contact_grid_;       // DetectEvents': cells as wide as the robot-pair reach,
  double contact_cutoff_ = -1.0;  // which is this (set on first use)
  std::vector<Vec2> robot_pos_;
  std::vector<AckermannController> cars_;  // one per robot under world.dynamics = ackermann
  mutable std::vector<int> query_;
  mutable std::vector<std::pair<double, int>> nearest_;  // PerceiveNearest's scratch: (distance², key)
  // Each robot's nearest robots at its last PerceiveNearest (robot i's at last_nearest_[i·s ..] with the
  // stride s = min(k, robots), count last_count_[i]), the next call's hint to SpatialGrid::Nearest: robots
  // move little in a step. Kept for one (k, range) at a time: a call with others starts afresh. Speed
  // only, never the answer.
  mutable std::vector<int> last_nearest_, last_count_;
  mutable int last_k_ = 0;
  mutable double last_range_ = 0.0;
};

}  // namespace swarmnav
