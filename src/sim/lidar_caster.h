// The cars' LiDAR rays cast by SwarmNav instead of by MuJoCo's rangefinder sensors, with the values
// mj_sensorPos writes (what mj_ray returns: the nearest hit along the site's z axis of any geom but
// those of the site's body and invisible ones, or -1; then the sensor's cutoff). mj_ray tests every
// geom of the scene with its exact shape; here the geoms go nearest first (by their bounding spheres'
// distance from the ring), a ray stops at the first sphere beyond its nearest hit so far, and a geom is
// tested with its shape only when the ray passes through its sphere. The spheres are widened far
// beyond the rounding, so a geom passed over has no hit, or none nearer: the same distance, ray for ray
// (test LidarCaster.WritesWhatMujocosRangefindersWrite).
//
// A flat ring (every ray from one point on one body, the directions in one plane: a car's LiDAR) goes
// the other way round: each geom is tested only by the rays whose bearing in the ring's plane lies
// within its sphere's angular half-width asin(R/q) of the centre's bearing, and not at all when its
// sphere lies farther from the plane than R (widened by how far the rays leave the plane); the nearest
// hit per ray is the minimum over the geoms tested, the same value in any order.
//
// The rays start at sites and run along each site's z axis, as a site rangefinder's does: a car's ring
// is its sites <car>_lidar_NN (the car has no rangefinder sensors, so that MuJoCo casts nothing at the
// physics rate); the engine plugin casts them at the control rate.
#pragma once

#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/worker_pool.h"

namespace swarmnav {

class LidarCaster {
 public:
  // Each ring: the site ids its rays start from. Throws InputError for an id that is not a site.
  // With a pool, the rings are cast on its threads (the same values: each ring's rays are its own);
  // the pool must outlive the caster.
  LidarCaster(const mjModel* m, std::vector<std::vector<int>> rings, WorkerPool* pool = nullptr);

  // Casts every ring on d's current positions (kinematics computed: mj_kinematics or a step's first stage).
  void Cast(const mjModel* m, const mjData* d);
  // Ring r's distances from the last Cast, ray for ray what mj_ray returns from the site along its z
  // axis (geoms of the site's body excluded): in units of the axis' length, -1 when nothing is hit.
  const std::vector<mjtNum>& ranges(int ring) const { return ranges_[ring]; }
  long long rays() const { return rays_; }  // cast so far

 private:
  // A thread's buffers for CastFlat, per ray of the ring in hand: unit direction, bearing, nearest hit;
  // the rays by bearing.
  struct Scratch {
    std::vector<mjtNum> unit, bearing, sorted, dist;
    std::vector<int> by_bearing;
  };
  void CastRing(const mjModel* m, const mjData* d, int ring, Scratch& scratch);
  // The ring's rays cast the flat ring's way into scratch.dist; false when the ring is not flat.
  bool CastFlat(const mjModel* m, const mjData* d, const std::vector<int>& ring, mjtNum slack, Scratch& scratch);
  std::vector<std::vector<int>> rings_;
  std::vector<std::vector<mjtNum>> ranges_;  // per ring, per ray
  // Per ring, the geoms by the distance from its first ray start to their bounding spheres (kept
  // between steps: the next sort starts from it), with the centre's offset from that start.
  struct Entry {
    mjtNum near;
    int geom;
    mjtNum w[3], ww;
  };
  std::vector<char> visible_;  // per geom, this step: not alpha 0 (mj_ray passes over those)
  std::vector<std::vector<Entry>> order_;
  WorkerPool* pool_ = nullptr;
  std::vector<Scratch> scratch_;  // one per thread
  long long rays_ = 0;
};

}  // namespace swarmnav
