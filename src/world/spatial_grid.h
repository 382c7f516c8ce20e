// A uniform grid over points, rebuilt every step: radius and k-nearest queries in O(k) for swarms of
// 1000+. Cells are squares anchored at the origin (cell (ix, iy) holds the points with
// floor(x / cell) = ix, floor(y / cell) = iy), stored densely over the points' bounding box with each
// cell's points in index order (counting sort), so a query visits cells in a fixed order and never
// hashes. The cell is `cell_size`, or a power-of-two multiple of it when the points are spread so thin
// that the dense storage would exceed 8 cells per point; query results never depend on it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <span>
#include <utility>
#include <vector>

#include "core/vec2.h"

namespace swarmnav {

class SpatialGrid {
 public:
  explicit SpatialGrid(double cell_size = 4.0) : base_cell_(cell_size), cell_(cell_size) {}
  void Build(std::span<const Vec2> points);
  // Appends to `out` the indices of points within `radius` of `p` (distance² <= radius²), cell by cell
  // (x, then y), each cell in index order.
  void Query(Vec2 p, double radius, std::vector<int>& out) const;
  // Calls visit(index, point) for the points Query(p, radius, ·) lists, in the same order, without the
  // list: each column's cells as one run of the cell-ordered points.
  template <typename Visit>
  void ForEachWithin(Vec2 p, double radius, Visit&& visit) const;
  // The (at most) k points nearest to `p` within `radius` (distance² <= radius²), other than `skip`, as
  // (distance², index) pairs in increasing order (ties by index): exactly the first k of every point in
  // range sorted that way. Searches ring by ring around p's cell and stops once no unvisited cell can
  // hold a nearer point. `out` is overwritten.
  //
  // `hint`: distinct point indices that are likely near p (e.g. the answer for a point of the last Build
  // that has moved since). When at least k of them other than `skip` lie within the radius, the farthest
  // of those is an upper bound on the k-th distance², so only the cells overlapping the disc through it
  // are searched (exact: the answer is the same with or without a hint, whatever it holds).
  void Nearest(Vec2 p, double radius, int k, int skip, std::vector<std::pair<double, int>>& out,
               std::span<const int> hint = {}) const;
  // Calls visit(i, j, d2) once for every pair of points i < j whose distance² d2 = NormSq(points[j] −
  // points[i]) is <= cutoff², in no particular order (the caller's result must not depend on it). Cell by
  // cell against the cells ahead of it (half the stencil), so each pair is measured once and no query
  // pays a division: cheapest when the cell is about the cutoff.
  template <typename Visit>
  void ForEachPair(double cutoff, Visit&& visit) const;
  double cell_size() const { return cell_; }  // of the last Build

 private:
  // floor(v) as an integer, the value of static_cast<long long>(std::floor(v)) for every v that fits,
  // without the call into libm that std::floor is on baseline x86-64 (no rounding instruction before
  // SSE4.1): a query makes several.
  static long long FloorInt(double v) {
    const long long t = static_cast<long long>(v);  // towards zero
    return t - (static_cast<double>(t) > v);
  }
  long long CellX(double x) const { return FloorInt(x / cell_) - x0_; }
  long long CellY(double y) const { return FloorInt(y / cell_) - y0_; }
  // Visits the points of dense cell (cx, cy) (relative to x0_, y0_), if it lies in the grid.
  template <typename Visit>
  void ForCell(long long cx, long long cy, Visit&& visit) const;  // Query's

  double base_cell_, cell_;
  long long x0_ = 0, y0_ = 0;  // the first cell's (ix, iy)
  long long nx_ = 0, ny_ = 0;  // cells along x and y
  std::vector<int> start_;     // cell c's points are order_[start_[c] .. start_[c + 1]), c = cx * ny_ + cy
  std::vector<int> order_;
  std::vector<Vec2> points_;          // the points of the last Build, by index
  std::vector<Vec2> sorted_;          // points_[order_[k]]: each cell's points contiguous
  std::vector<int> cell_of_, fill_;  // Build's scratch
};

template <typename Visit>
void SpatialGrid::ForEachWithin(Vec2 p, double radius, Visit&& visit) const {
  if (nx_ == 0) return;  // no points
  const double r2 = radius * radius;
  const long long x0 = std::max(0LL, CellX(p.x - radius)), x1 = std::min(nx_ - 1, CellX(p.x + radius));
  const long long y0 = std::max(0LL, CellY(p.y - radius)), y1 = std::min(ny_ - 1, CellY(p.y + radius));
  if (y0 > y1) return;
  for (long long cx = x0; cx <= x1; ++cx) {
    const int end = start_[static_cast<size_t>(cx * ny_ + y1) + 1];
    for (int t = start_[static_cast<size_t>(cx * ny_ + y0)]; t < end; ++t)
      if (NormSq(sorted_[t] - p) <= r2) visit(order_[t], sorted_[t]);
  }
}

template <typename Visit>
void SpatialGrid::ForEachPair(double cutoff, Visit&& visit) const {
  if (nx_ == 0 || !(cutoff >= 0.0)) return;
  const double c2 = cutoff * cutoff;
  // Cells a pair can lie apart: the cutoff over the cell, widened by far more than the rounding of
  // floor(x / cell) at these coordinates.
  const double extent = cell_ * static_cast<double>(std::max({std::abs(x0_), std::abs(x0_ + nx_), std::abs(y0_),
                                                             std::abs(y0_ + ny_)}));
  const long long s = static_cast<long long>(std::ceil((cutoff + 1e-9 * (1.0 + extent)) / cell_));
  auto pair = [&](int t, int u) {
    const double d2 = NormSq(sorted_[u] - sorted_[t]);  // the same bits as NormSq(sorted_[t] - sorted_[u])
    if (!(d2 <= c2)) return;
    const int a = order_[t], b = order_[u];
    if (a < b) visit(a, b, d2);
    else visit(b, a, d2);
  };
  for (long long cx = 0; cx < nx_; ++cx) {
    for (long long cy = 0; cy < ny_; ++cy) {
      const size_t c = static_cast<size_t>(cx * ny_ + cy);
      const int begin = start_[c], end = start_[c + 1];
      if (begin == end) continue;
      // The cell's own pairs, then the cells above it in its column, then the next s columns' cells
      // within s rows (each a contiguous run of sorted_).
      const int above = start_[static_cast<size_t>(cx * ny_ + std::min(cy + s, ny_ - 1)) + 1];
      for (int t = begin; t < end; ++t)
        for (int u = t + 1; u < above; ++u) pair(t, u);
      const long long y0 = std::max(0LL, cy - s), y1 = std::min(ny_ - 1, cy + s);
      for (long long dx = 1; dx <= s && cx + dx < nx_; ++dx) {
        const int from = start_[static_cast<size_t>((cx + dx) * ny_ + y0)];
        const int to = start_[static_cast<size_t>((cx + dx) * ny_ + y1) + 1];
        for (int t = begin; t < end; ++t)
          for (int u = from; u < to; ++u) pair(t, u);
      }
    }
  }
}

}  // namespace swarmnav
