// The bodies of the 2-D swarm world: holonomic disc robots, dynamic obstacles, static obstacles.
#pragma once

#include <string>
#include <vector>

#include "core/vec2.h"

namespace swarmnav {

struct Robot {
  Vec2 position, velocity;
  double heading = 0.0;  // direction of motion; kept while standing still
  Vec2 start, goal;
  double radius = 0.2;
  bool arrived = false;       // reached its goal; stays there, at rest
  bool collided = false;      // hit something; frozen where it hit
  double arrival_time = -1.0;
  double path_length = 0.0;
  bool active() const { return !arrived && !collided; }
};

// Moves at a constant speed along a heading re-drawn at exponential intervals, reflecting at the map
// edge, blind to the robots (Sec. V-B: "dynamic obstacles move randomly in an omnidirectional manner").
struct DynamicObstacle {
  Vec2 position, velocity;
  double radius = 0.1;
  double speed = 0.3;
  double next_turn = 0.0;  // world time of the next heading re-draw
  // Non-empty: a recorded walk instead (e.g. a MuJoCo pedestrian's, for a gap study): its position at
  // step k is track[k] (the last entry once the track ends), its velocity the step's displacement / dt.
  std::vector<Vec2> track;
};

struct StaticObstacle {
  enum class Shape { kDisc, kBox };
  Shape shape = Shape::kDisc;
  Vec2 center;
  double radius = 0.0;   // disc
  Vec2 half_extents;     // axis-aligned box
  // Closest point of the obstacle's surface (or interior) to p, and the distance to it (0 inside).
  Vec2 ClosestPoint(Vec2 p) const;
  double Distance(Vec2 p) const;
};

// A scenario fully describes the initial state of one trial.
struct Scenario {
  std::string layout;  // "circle", "random", …
  double map_size = 10.0;  // the map is the square [−L/2, L/2]²; dynamic obstacles reflect at its edge
  std::vector<Robot> robots;
  std::vector<DynamicObstacle> dynamic_obstacles;
  std::vector<StaticObstacle> static_obstacles;
  double time_limit = 60.0;  // [s]; a trial that has not finished by then is a timeout
};

}  // namespace swarmnav
