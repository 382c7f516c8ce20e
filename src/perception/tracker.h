// Step 3 of perception: follow compact objects from scan to scan and estimate their velocity.
#pragma once

#include <vector>

#include "core/vec2.h"
#include "perception/object_fit.h"
#include "perception/perception_params.h"

namespace swarmnav {

struct Track {
  int id = 0;
  Vec2 position;       // filtered disc centre, world frame [m]
  Vec2 velocity;       // filtered velocity [m/s]; 0 until the track has been seen twice
  double radius = 0.0; // exponentially averaged radius [m]
  int hits = 0;        // scans the object was seen in
  int misses = 0;      // consecutive scans it was not seen in
  double stamp = 0.0;  // time of the last update [s]
  Vec2 origin;         // where the track was first seen [m]
  bool moved = false;  // latched once the filtered centre has left `origin` by more than move_distance
};

// Greedy nearest-neighbour association with a gate, then a constant-velocity alpha-beta filter.
// Per scan at time t (dt = t − previous scan time):
//   predict  x̂ = x + v·dt for every track;
//   associate: all (track, detection) pairs with |x̂ − z| ≤ gate, taken in ascending distance, each track
//             and each detection used once;
//   update   second sighting: v = (z − x)/dt (two-point initiation), x = z;
//            later:           ε = z − x̂, x = x̂ + α ε, v = v + (β/dt) ε;   r ← r + γ (r_z − r);
//            when |ε| (or |z − x| at the second sighting) exceeds velocity_gate, v is left unchanged;
//   moved    latched once |x − origin| > move_distance (origin = first detection);
//   unmatched detections start tracks (v = 0); tracks missed more than max_misses scans are dropped
//   (the others coast on their prediction).
class Tracker {
 public:
  explicit Tracker(const PerceptionParams& params) : params_(params) {}
  void Reset();
  void Update(const std::vector<Disc>& detections, double time);
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  PerceptionParams params_;
  std::vector<Track> tracks_;
  int next_id_ = 0;
  double time_ = 0.0;
  bool started_ = false;
};

}  // namespace swarmnav
