#include "sim/lidar_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/config.h"

namespace swarmnav {
namespace {

// mj_ray's own test of one geom (mesh and height field by their functions, the rest by mju_rayGeom).
mjtNum RayGeom(const mjModel* m, const mjData* d, int g, const mjtNum* pnt, const mjtNum* vec) {
  if (m->geom_type[g] == mjGEOM_MESH) return mj_rayMesh(m, d, g, pnt, vec);
  if (m->geom_type[g] == mjGEOM_HFIELD) return mj_rayHfield(m, d, g, pnt, vec);
  return mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, pnt, vec, m->geom_type[g]);
}

// What mj_sensorPos does to a sensor's value after computing it: its cutoff.
mjtNum Cutoff(const mjModel* m, int s, mjtNum v) {
  const mjtNum c = m->sensor_cutoff[s];
  if (c <= 0) return v;
  if (m->sensor_datatype[s] == mjDATATYPE_REAL) return std::min(c, std::max(-c, v));
  if (m->sensor_datatype[s] == mjDATATYPE_POSITIVE) return std::min(c, v);
  return v;
}

}  // namespace

LidarCaster::LidarCaster(const mjModel* m, std::vector<std::vector<int>> rings)
    : rings_(std::move(rings)), order_(rings_.size()) {
  for (const std::vector<int>& r : rings_) {
    for (int s : r)
      if (s < 0 || s >= m->nsensor || m->sensor_type[s] != mjSENS_RANGEFINDER || m->sensor_objtype[s] != mjOBJ_SITE)
        throw InputError("LidarCaster: sensor " + std::to_string(s) + " is not a rangefinder on a site");
  }
}

void LidarCaster::SensorPos(mjModel* m, mjData* d) {
  auto set = [&](int type) {
    for (const std::vector<int>& r : rings_)
      for (int s : r) m->sensor_type[s] = type;
  };
  set(mjSENS_USER);
  try {
    mj_sensorPos(m, d);
  } catch (...) {  // MuJoCo's errors, when a handler turns them into exceptions
    set(mjSENS_RANGEFINDER);
    throw;
  }
  set(mjSENS_RANGEFINDER);
  Cast(m, d);
}

void LidarCaster::Cast(const mjModel* m, mjData* d) {
  // mj_ray passes over invisible geoms: alpha 0 in their own colour, or in their material's (read each
  // step: a host may change colours).
  visible_.resize(m->ngeom);
  for (int g = 0; g < m->ngeom; ++g) {
    const int mat = m->geom_matid[g];
    visible_[g] = (mat < 0 ? m->geom_rgba[4 * g + 3] : m->mat_rgba[4 * mat + 3]) != 0;
  }
  for (size_t ri = 0; ri < rings_.size(); ++ri) {
    const std::vector<int>& r = rings_[ri];
    std::vector<Entry>& order = order_[ri];
    // The ring's geoms by how near their bounding spheres come to its first ray start (planes first):
    // a ray can stop at the first whose sphere lies beyond its nearest hit so far. Last step's order,
    // re-sorted by insertion (the scene moves little between control steps).
    const mjtNum* origin = d->site_xpos + 3 * m->sensor_objid[r[0]];
    mjtNum spread = 0, scale = 1;  // the farthest ray start from the first; the coordinates' size
    for (int s : r) {
      const mjtNum* p = d->site_xpos + 3 * m->sensor_objid[s];
      spread = std::max(spread, std::sqrt((p[0] - origin[0]) * (p[0] - origin[0]) +
                                          (p[1] - origin[1]) * (p[1] - origin[1]) + (p[2] - origin[2]) * (p[2] - origin[2])));
      scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
    }
    if (order.empty())
      for (int g = 0; g < m->ngeom; ++g) order.push_back({0, g, {0, 0, 0}, 0});
    for (Entry& e : order) {
      const mjtNum rb = m->geom_rbound[e.geom];
      const mjtNum* c = d->geom_xpos + 3 * e.geom;
      for (int k = 0; k < 3; ++k) e.w[k] = c[k] - origin[k];
      e.ww = e.w[0] * e.w[0] + e.w[1] * e.w[1] + e.w[2] * e.w[2];
      e.near = rb > 0 ? std::sqrt(e.ww) - rb : -std::numeric_limits<mjtNum>::infinity();
    }
    for (size_t i = 1; i < order.size(); ++i)
      for (size_t j = i; j > 0 && order[j].near < order[j - 1].near; --j) std::swap(order[j], order[j - 1]);
    const mjtNum slack = 1e-9 * (scale + spread);
    for (int s : r) {
      const int site = m->sensor_objid[s];
      const int exclude = m->site_bodyid[site];
      const mjtNum* pnt = d->site_xpos + 3 * site;
      const bool at_origin = pnt[0] == origin[0] && pnt[1] == origin[1] && pnt[2] == origin[2];
      const mjtNum vec[3] = {d->site_xmat[9 * site + 2], d->site_xmat[9 * site + 5], d->site_xmat[9 * site + 8]};
      const mjtNum vv = vec[0] * vec[0] + vec[1] * vec[1] + vec[2] * vec[2], vlen = std::sqrt(vv);
      mjtNum dist = -1;  // mj_ray's: in units of |vec| along the ray
      for (const Entry& e : order) {
        // Every geom from here on lies at least near - spread from this start: none can be nearer.
        if (dist >= 0 && e.near - spread - slack > dist * vlen) break;
        const int g = e.geom;
        if (!visible_[g] || m->geom_bodyid[g] == exclude) continue;
        const mjtNum rb = m->geom_rbound[g];
        if (rb > 0) {
          // The ray misses the geom's bounding sphere (widened far beyond the rounding): no hit.
          mjtNum w[3] = {e.w[0], e.w[1], e.w[2]}, ww = e.ww;  // from this ray's start
          if (!at_origin) {
            const mjtNum* c = d->geom_xpos + 3 * g;
            for (int k = 0; k < 3; ++k) w[k] = c[k] - pnt[k];
            ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
          }
          const mjtNum wv = w[0] * vec[0] + w[1] * vec[1] + w[2] * vec[2];
          const mjtNum R = rb + slack + 1e-9 * rb;
          const mjtNum off2 = wv > 0 ? ww - wv * wv / vv : ww;  // squared distance from the centre to the ray
          if (off2 > R * R) continue;
        }
        const mjtNum t = RayGeom(m, d, g, pnt, vec);
        if (t >= 0 && (t < dist || dist < 0)) dist = t;
      }
      ++rays_;
      d->sensordata[m->sensor_adr[s]] = Cutoff(m, s, dist);
    }
  }
}

}  // namespace swarmnav
