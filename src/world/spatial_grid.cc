#include "world/spatial_grid.h"

#include <algorithm>
#include <cmath>

namespace swarmnav {

namespace {

// The most cells a grid of n points keeps: max(kMinCells, kCellsPerPoint · n); a sparse swarm (few
// points far apart) gets coarser cells instead.
constexpr long long kCellsPerPoint = 8;
constexpr long long kMinCells = 256;

}  // namespace

void SpatialGrid::Build(std::span<const Vec2> points) {
  const int n = static_cast<int>(points.size());
  nx_ = ny_ = 0;
  start_.assign(1, 0);
  order_.clear();
  if (n == 0) return;
  // The points' bounding box; cells of `cell_` unless that makes more than the budget of cells (a
  // sparse swarm over a big map), then of 2, 4, ... times it: queries are exact at any cell size.
  double xmin = points[0].x, xmax = xmin, ymin = points[0].y, ymax = ymin;
  for (const Vec2& q : points) {
    xmin = std::min(xmin, q.x);
    xmax = std::max(xmax, q.x);
    ymin = std::min(ymin, q.y);
    ymax = std::max(ymax, q.y);
  }
  const double budget = static_cast<double>(std::max(kMinCells, kCellsPerPoint * n));
  cell_ = base_cell_;
  while (((xmax - xmin) / cell_ + 2.0) * ((ymax - ymin) / cell_ + 2.0) > budget) cell_ *= 2.0;
  x0_ = FloorInt(xmin / cell_);
  y0_ = FloorInt(ymin / cell_);
  nx_ = FloorInt(xmax / cell_) - x0_ + 1;
  ny_ = FloorInt(ymax / cell_) - y0_ + 1;
  const size_t cells = static_cast<size_t>(nx_ * ny_);
  start_.assign(cells + 1, 0);
  cell_of_.resize(n);
  for (int i = 0; i < n; ++i) {
    cell_of_[i] = static_cast<int>(CellX(points[i].x) * ny_ + CellY(points[i].y));
    ++start_[cell_of_[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(n);
  fill_.assign(start_.begin(), start_.end() - 1);
  for (int i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = i;  // index order within each cell
  points_.assign(points.begin(), points.end());
  sorted_.resize(n);
  for (int k = 0; k < n; ++k) sorted_[k] = points[order_[k]];
}

template <typename Visit>
void SpatialGrid::ForCell(long long cx, long long cy, Visit&& visit) const {
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return;
  const size_t c = static_cast<size_t>(cx * ny_ + cy);
  for (int k = start_[c]; k < start_[c + 1]; ++k) visit(order_[k], sorted_[k]);
}

void SpatialGrid::Query(Vec2 p, double radius, std::vector<int>& out) const {
  const double r2 = radius * radius;
  if (nx_ == 0) return;  // no points
  const long long x0 = std::max(0LL, CellX(p.x - radius)), x1 = std::min(nx_ - 1, CellX(p.x + radius));
  const long long y0 = std::max(0LL, CellY(p.y - radius)), y1 = std::min(ny_ - 1, CellY(p.y + radius));
  for (long long cx = x0; cx <= x1; ++cx)
    for (long long cy = y0; cy <= y1; ++cy)
      ForCell(cx, cy, [&](int i, Vec2 q) {
        if (NormSq(q - p) <= r2) out.push_back(i);
      });
}

void SpatialGrid::Nearest(Vec2 p, double radius, int k, int skip, std::vector<std::pair<double, int>>& out,
                          std::span<const int> hint) const {
  out.clear();
  if (k <= 0 || nx_ == 0) return;
  using Item = std::pair<double, int>;
  const double r2 = radius * radius;
  // The hint's bound: the largest distance² of its points in range, once k of them are (k points other
  // than `skip` lie that near, so the k-th nearest does too). The same arithmetic as `offer` below, so
  // the k-th nearest's own distance² is never above it.
  double bound = r2;
  int in_range = 0;
  double farthest = 0.0;
  for (int h : hint) {
    if (h == skip || h < 0 || h >= static_cast<int>(points_.size())) continue;
    const double d2 = NormSq(points_[h] - p);
    if (!(d2 <= r2)) continue;
    ++in_range;
    farthest = std::max(farthest, d2);
  }
  if (in_range >= k) bound = farthest;
  // out[0 .. held) stays sorted by (distance², index) and holds at most k entries; `worst` is the bound a
  // point must not exceed to enter (the radius or the hint's bound until k are held, then the k-th).
  const size_t cap = std::min(static_cast<size_t>(k), points_.size());
  out.resize(cap);
  Item* const best = out.data();
  size_t held = 0;
  double worst = bound;
  // The points of cells (cx, cy0 .. cy1), one contiguous run of sorted_ (c = cx · ny_ + cy).
  auto offer_run = [&](long long cx, long long cy0, long long cy1) {
    if (cx < 0 || cx >= nx_) return;
    cy0 = std::max(cy0, 0LL);
    cy1 = std::min(cy1, ny_ - 1);
    if (cy0 > cy1) return;
    const int end = start_[static_cast<size_t>(cx * ny_ + cy1) + 1];
    for (int t = start_[static_cast<size_t>(cx * ny_ + cy0)]; t < end; ++t) {
      const double d2 = NormSq(sorted_[t] - p);
      if (d2 > worst) continue;
      const int i = order_[t];
      if (i == skip) continue;
      // (d2, i) < (a, b) as pairs compare, spelled out.
      auto before = [&](const Item& o) { return d2 < o.first || (d2 == o.first && i < o.second); };
      size_t at;
      if (held == cap) {
        if (!before(best[held - 1])) continue;
        at = held - 1;
      } else {
        at = held++;
      }
      while (at > 0 && before(best[at - 1])) {  // insertion from the back: usually among the farthest
        best[at] = best[at - 1];
        --at;
      }
      best[at] = {d2, i};
      if (held == cap && held == static_cast<size_t>(k)) worst = best[held - 1].first;
    }
  };
  if (in_range >= k) {
    // Every cell that overlaps the square around the disc of squared radius `bound` (widened by far
    // more than the rounding of distance², square root and floor(x / cell)), in any order: the same k
    // are kept whatever the order.
    const double reach = std::sqrt(bound) * (1.0 + 1e-9) + 1e-9 * (1.0 + std::abs(p.x) + std::abs(p.y));
    const long long x0 = std::max(0LL, CellX(p.x - reach)), x1 = std::min(nx_ - 1, CellX(p.x + reach));
    const long long y0 = CellY(p.y - reach), y1 = CellY(p.y + reach);
    for (long long cx = x0; cx <= x1; ++cx) offer_run(cx, y0, y1);
    out.resize(held);
    return;
  }
  const long long pcx = CellX(p.x), pcy = CellY(p.y);
  // Rings of cells around p's cell, nearest first, until the k-th nearest is closer than any cell not
  // yet visited or the radius lies within. Every point not yet visited lies at least
  // `inner` + ring · cell from p (`inner`: p's distance to the edge of its cell, less a margin for the
  // rounding of floor(x / cell)).
  const double fx = p.x / cell_ - static_cast<double>(FloorInt(p.x / cell_)),
               fy = p.y / cell_ - static_cast<double>(FloorInt(p.y / cell_));
  const double inner = std::max(0.0, std::min({fx, 1.0 - fx, fy, 1.0 - fy}) * cell_ - 1e-9 * (1.0 + cell_));
  const long long max_ring = std::max({pcx, nx_ - 1 - pcx, pcy, ny_ - 1 - pcy});  // beyond: outside the grid
  for (long long ring = 0; ring <= max_ring; ++ring) {
    // The ring's left and right columns whole, the columns between: their top and bottom cells.
    offer_run(pcx - ring, pcy - ring, pcy + ring);
    if (ring > 0) {
      offer_run(pcx + ring, pcy - ring, pcy + ring);
      for (long long cx = pcx - ring + 1; cx <= pcx + ring - 1; ++cx) {
        offer_run(cx, pcy - ring, pcy - ring);
        offer_run(cx, pcy + ring, pcy + ring);
      }
    }
    const double reach = inner + static_cast<double>(ring) * cell_;
    const double reach2 = reach * reach;
    if (reach2 > r2) break;                                                          // the radius lies within
    if (held == static_cast<size_t>(k) && best[held - 1].first < reach2) break;  // none can be nearer
  }
  out.resize(held);
}

}  // namespace swarmnav
