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
  if (m->geom_type[g] == mjGEOM_MESH) return mj_rayMesh(m, d, g, pnt, vec, nullptr);
  if (m->geom_type[g] == mjGEOM_HFIELD) return mj_rayHfield(m, d, g, pnt, vec, nullptr);
  return mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, pnt, vec, m->geom_type[g], nullptr);
}

// How far geom g reaches from its centre along the unit vector n (its support in +-n), for the shapes
// whose extent is exact; the bounding radius for the others.
mjtNum Reach(const mjModel* m, const mjData* d, int g, const mjtNum* n) {
  const mjtNum* x = d->geom_xmat + 9 * g;  // columns: the geom's axes
  const mjtNum* s = m->geom_size + 3 * g;
  mjtNum a[3];  // n in the geom's frame
  for (int k = 0; k < 3; ++k) a[k] = std::abs(n[0] * x[k] + n[1] * x[3 + k] + n[2] * x[6 + k]);
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return s[0];
    case mjGEOM_BOX: return a[0] * s[0] + a[1] * s[1] + a[2] * s[2];
    case mjGEOM_CAPSULE: return s[0] + a[2] * s[1];
    case mjGEOM_CYLINDER: return s[0] * std::sqrt(std::max<mjtNum>(0, 1 - a[2] * a[2])) + a[2] * s[1];
    case mjGEOM_ELLIPSOID: return std::sqrt(a[0] * a[0] * s[0] * s[0] + a[1] * a[1] * s[1] * s[1] + a[2] * a[2] * s[2] * s[2]);
    default: return m->geom_rbound[g];
  }
}

// The sphere a ray must pass through to hit a geom of bounding radius rb: widened far beyond the
// rounding (slack: 1e-9 of the coordinates' size), so a ray that misses it has no hit.
mjtNum WidenedRadius(mjtNum rb, mjtNum slack) { return rb + slack + 1e-9 * rb; }

// Whether the ray from a start along vec (vv = |vec|^2) misses the sphere of radius R whose centre lies
// at w from the start (ww = |w|^2): the centre's squared distance from the ray exceeds R^2.
bool MissesSphere(const mjtNum* w, mjtNum ww, const mjtNum* vec, mjtNum vv, mjtNum R) {
  const mjtNum wv = w[0] * vec[0] + w[1] * vec[1] + w[2] * vec[2];
  const mjtNum off2 = wv > 0 ? ww - wv * wv / vv : ww;
  return off2 > R * R;
}

}  // namespace

LidarCaster::LidarCaster(const mjModel* m, std::vector<std::vector<int>> rings, WorkerPool* pool)
    : rings_(std::move(rings)), ranges_(rings_.size()), order_(rings_.size()), pool_(pool) {
  for (size_t r = 0; r < rings_.size(); ++r) {
    for (int s : rings_[r])
      if (s < 0 || s >= m->nsite) throw InputError("LidarCaster: " + std::to_string(s) + " is not a site id");
    ranges_[r].assign(rings_[r].size(), -1);
  }
}

void LidarCaster::Cast(const mjModel* m, const mjData* d) {
  // mj_ray passes over invisible geoms: alpha 0 in their own colour, or in their material's (read each
  // step: a host may change colours).
  visible_.resize(m->ngeom);
  for (int g = 0; g < m->ngeom; ++g) {
    const int mat = m->geom_matid[g];
    visible_[g] = (mat < 0 ? m->geom_rgba[4 * g + 3] : m->mat_rgba[4 * mat + 3]) != 0;
  }
  long long rays = 0;
  for (const std::vector<int>& r : rings_) rays += static_cast<long long>(r.size());
  scratch_.resize(pool_ ? pool_->threads() : 1);
  RunBlocks(pool_, static_cast<int>(rings_.size()), [&](int begin, int end, int thread) {
    for (int ri = begin; ri < end; ++ri) CastRing(m, d, ri, scratch_[thread]);
  });
  rays_ += rays;
}

void LidarCaster::CastRing(const mjModel* m, const mjData* d, int ri, Scratch& scratch) {
  const std::vector<int>& r = rings_[ri];
  std::vector<Entry>& order = order_[ri];
  // The ring's geoms by how near their bounding spheres come to its first ray start (planes first):
  // a ray can stop at the first whose sphere lies beyond its nearest hit so far. Last step's order,
  // re-sorted by insertion (the scene moves little between control steps).
  const mjtNum* origin = d->site_xpos + 3 * r[0];
  mjtNum spread = 0, scale = 1;  // the farthest ray start from the first; the coordinates' size
  for (int s : r) {
    const mjtNum* p = d->site_xpos + 3 * s;
    spread = std::max(spread, std::sqrt((p[0] - origin[0]) * (p[0] - origin[0]) +
                                        (p[1] - origin[1]) * (p[1] - origin[1]) + (p[2] - origin[2]) * (p[2] - origin[2])));
    scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  }
  const mjtNum slack = 1e-9 * (scale + spread);
  if (spread == 0 && CastFlat(m, d, r, slack, scratch)) {
    std::copy(scratch.dist.begin(), scratch.dist.end(), ranges_[ri].begin());
    return;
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
  for (size_t ray = 0; ray < r.size(); ++ray) {
    const int site = r[ray];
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
        if (MissesSphere(w, ww, vec, vv, WidenedRadius(rb, slack))) continue;
      }
      const mjtNum t = RayGeom(m, d, g, pnt, vec);
      if (t >= 0 && (t < dist || dist < 0)) dist = t;
    }
    ranges_[ri][ray] = dist;
  }
}

bool LidarCaster::CastFlat(const mjModel* m, const mjData* d, const std::vector<int>& ring, mjtNum slack,
                           Scratch& sc) {
  const size_t n = ring.size();
  if (n < 3) return false;
  const int site0 = ring[0];
  const int body = m->site_bodyid[site0];
  const mjtNum* pnt = d->site_xpos + 3 * site0;  // every ray's start (the caller checked)
  auto vec_of = [&](size_t i) { return d->site_xmat + 9 * ring[i]; };  // z axis: [2], [5], [8]
  sc.unit.resize(3 * n);
  for (size_t i = 0; i < n; ++i) {
    if (m->site_bodyid[ring[i]] != body) return false;
    const mjtNum* x = vec_of(i);
    const mjtNum len = std::sqrt(x[2] * x[2] + x[5] * x[5] + x[8] * x[8]);
    if (!(len > 0)) return false;
    for (int k = 0; k < 3; ++k) sc.unit[3 * i + k] = x[2 + 3 * k] / len;
  }
  // The plane: the first ray and the ray most across it.
  const mjtNum* u0 = sc.unit.data();
  mjtNum nrm[3] = {0, 0, 0}, best = 0;
  for (size_t i = 1; i < n; ++i) {
    const mjtNum* u = &sc.unit[3 * i];
    const mjtNum c[3] = {u0[1] * u[2] - u0[2] * u[1], u0[2] * u[0] - u0[0] * u[2], u0[0] * u[1] - u0[1] * u[0]};
    const mjtNum cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (cc > best) best = cc, nrm[0] = c[0], nrm[1] = c[1], nrm[2] = c[2];
  }
  if (best < 0.01) return false;  // the rays span less than about 6 degrees
  for (mjtNum& c : nrm) c /= std::sqrt(best);
  mjtNum off_plane = 0;  // the largest |sin| of a ray's angle with the plane
  for (size_t i = 0; i < n; ++i) {
    const mjtNum* u = &sc.unit[3 * i];
    off_plane = std::max(off_plane, std::abs(u[0] * nrm[0] + u[1] * nrm[1] + u[2] * nrm[2]));
  }
  if (off_plane > 1e-3) return false;  // not flat
  off_plane += 1e-12;
  // In-plane axes: e1 along the first ray, e2 = n x e1; each ray's bearing from e1.
  mjtNum e2[3] = {nrm[1] * u0[2] - nrm[2] * u0[1], nrm[2] * u0[0] - nrm[0] * u0[2], nrm[0] * u0[1] - nrm[1] * u0[0]};
  const mjtNum e2n = std::sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
  for (mjtNum& c : e2) c /= e2n;
  sc.bearing.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const mjtNum* u = &sc.unit[3 * i];
    sc.bearing[i] = std::atan2(u[0] * e2[0] + u[1] * e2[1] + u[2] * e2[2], u[0] * u0[0] + u[1] * u0[1] + u[2] * u0[2]);
  }
  sc.by_bearing.resize(n);
  for (size_t i = 0; i < n; ++i) sc.by_bearing[i] = static_cast<int>(i);
  std::sort(sc.by_bearing.begin(), sc.by_bearing.end(), [&](int a, int b) { return sc.bearing[a] < sc.bearing[b]; });
  sc.sorted.resize(n);
  for (size_t k = 0; k < n; ++k) sc.sorted[k] = sc.bearing[sc.by_bearing[k]];

  sc.dist.assign(n, -1);
  // Ray i against geom g: the fallback's sphere test (the same widening), then the geom's own.
  auto test = [&](size_t i, int g, const mjtNum* w, mjtNum ww, mjtNum R) {
    const mjtNum* x = vec_of(i);
    const mjtNum vec[3] = {x[2], x[5], x[8]};
    if (R > 0 && MissesSphere(w, ww, vec, vec[0] * vec[0] + vec[1] * vec[1] + vec[2] * vec[2], R)) return;
    const mjtNum t = RayGeom(m, d, g, pnt, vec);
    if (t >= 0 && (t < sc.dist[i] || sc.dist[i] < 0)) sc.dist[i] = t;
  };
  auto visit = [&](mjtNum lo, mjtNum hi, int g, const mjtNum* w, mjtNum ww, mjtNum R) {
    for (size_t k = std::lower_bound(sc.sorted.begin(), sc.sorted.end(), lo) - sc.sorted.begin(); k < n && sc.sorted[k] <= hi; ++k)
      test(static_cast<size_t>(sc.by_bearing[k]), g, w, ww, R);
  };
  for (int g = 0; g < m->ngeom; ++g) {
    if (!visible_[g] || m->geom_bodyid[g] == body) continue;
    const mjtNum rb = m->geom_rbound[g];
    const mjtNum* c = d->geom_xpos + 3 * g;
    const mjtNum w[3] = {c[0] - pnt[0], c[1] - pnt[1], c[2] - pnt[2]};
    const mjtNum ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    if (rb <= 0) {  // planes: every ray
      for (size_t i = 0; i < n; ++i) test(i, g, w, ww, 0);
      continue;
    }
    const mjtNum R = WidenedRadius(rb, slack);  // the fallback's sphere
    const mjtNum Rw = R * (1 + 1e-7) + slack;  // and a little more for the bounds below
    // A ray point at distance s from the start lies within s * off_plane of the plane, and one inside
    // the sphere has s <= |w| + R: a geom reaching less than that from the plane meets no ray (its reach
    // along the normal: a box's or a cylinder's own, a car's flat marker above the ring passed over).
    const mjtNum h = w[0] * nrm[0] + w[1] * nrm[1] + w[2] * nrm[2];
    const mjtNum reach = std::min(Rw, Reach(m, d, g, nrm) * (1 + 1e-7) + slack);
    if (std::abs(h) > reach + (std::sqrt(ww) + Rw) * off_plane) continue;
    // In the plane, a ray that enters the sphere passes within R of the centre's projection (the
    // projection shortens distances): its bearing is within asin(R / q) of the centre's.
    const mjtNum px = w[0] * u0[0] + w[1] * u0[1] + w[2] * u0[2], py = w[0] * e2[0] + w[1] * e2[1] + w[2] * e2[2];
    const mjtNum q = std::sqrt(px * px + py * py);
    if (q <= 2 * Rw) {  // near or around the start: every ray
      for (size_t i = 0; i < n; ++i) test(i, g, w, ww, R);
      continue;
    }
    const mjtNum th = std::atan2(py, px), half = std::asin(Rw / q) + 1e-9;
    const mjtNum lo = th - half, hi = th + half;  // within (-3pi/2, 3pi/2), less than pi/3 wide
    visit(lo, hi, g, w, ww, R);
    if (lo < -M_PI) visit(lo + 2 * M_PI, 4, g, w, ww, R);
    if (hi > M_PI) visit(-4, hi - 2 * M_PI, g, w, ww, R);
  }
  return true;
}

}  // namespace swarmnav
