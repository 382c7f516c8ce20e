#include "world/spatial_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

namespace swarmnav {
namespace {

TEST(SpatialGrid, MatchesBruteForce) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-50, 50);
  std::vector<Vec2> pts(2000);
  for (auto& p : pts) p = {u(rng), u(rng)};
  SpatialGrid g(4.0);
  g.Build(pts);
  for (int q = 0; q < 50; ++q) {
    const Vec2 c{u(rng), u(rng)};
    std::vector<int> got;
    g.Query(c, 4.0, got);
    std::sort(got.begin(), got.end());
    std::vector<int> want;
    for (int i = 0; i < 2000; ++i)
      if (NormSq(pts[i] - c) <= 16.0) want.push_back(i);
    EXPECT_EQ(got, want);
  }
}

TEST(SpatialGrid, BoundaryAndNegativeCells) {
  SpatialGrid g(1.0);
  const std::vector<Vec2> pts = {{-0.5, -0.5}, {0.5, 0.5}, {2.0, 0.0}};
  g.Build(pts);
  std::vector<int> got;
  g.Query({0, 0}, 2.0, got);  // distances 0.707, 0.707, 2.0 (on the boundary: included)
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<int>{0, 1, 2}));
}

// Brute force: every point in range but `skip`, sorted by (distance², index), the first k.
std::vector<std::pair<double, int>> NearestByBruteForce(const std::vector<Vec2>& pts, Vec2 c, double radius, int k,
                                                        int skip) {
  std::vector<std::pair<double, int>> all;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    if (i != skip && NormSq(pts[i] - c) <= radius * radius) all.emplace_back(NormSq(pts[i] - c), i);
  std::sort(all.begin(), all.end());
  if (static_cast<int>(all.size()) > k) all.resize(k);
  return all;
}

TEST(SpatialGrid, NearestMatchesBruteForceOnRandomPointsAndLatticeTies) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-30, 30);
  for (int world = 0; world < 40; ++world) {
    std::vector<Vec2> pts;
    if (world % 2 == 0) {
      for (int i = 0; i < 600; ++i) pts.push_back({u(rng), u(rng)});
    } else {  // a lattice (every query has many exact ties), some points doubled
      for (int x = -12; x <= 12; ++x)
        for (int y = -12; y <= 12; ++y) pts.push_back({x * 1.5, y * 1.5});
      for (int i = 0; i < 40; ++i) pts.push_back(pts[static_cast<size_t>(rng() % pts.size())]);
    }
    const double cell = world % 4 < 2 ? 4.0 : 1.5;
    SpatialGrid g(cell);
    g.Build(pts);
    for (int q = 0; q < 60; ++q) {
      const int skip = static_cast<int>(rng() % pts.size());
      const Vec2 c = q % 3 == 0 ? pts[skip] : Vec2{u(rng), u(rng)};  // from a point, or anywhere
      const double radius = q % 4 == 0 ? 100.0 : 1.0 + 10.0 * (q % 5) / 4.0;
      const int k = 1 + q % 12;
      std::vector<std::pair<double, int>> got;
      g.Nearest(c, radius, k, skip, got);
      ASSERT_EQ(got, NearestByBruteForce(pts, c, radius, k, skip)) << "world " << world << " query " << q;
    }
  }
}

TEST(SpatialGrid, NearestBreaksTiesByIndexAndStopsAtTheRadius) {
  SpatialGrid g(1.0);
  // Around the origin: points 1, 2, 3 all at distance 1, point 0 at 0.5, point 4 at 3.
  const std::vector<Vec2> pts = {{0.5, 0}, {0, 1}, {-1, 0}, {0, -1}, {3, 0}};
  g.Build(pts);
  std::vector<std::pair<double, int>> got;
  g.Nearest({0, 0}, 2.0, 3, -1, got);
  EXPECT_EQ(got, (std::vector<std::pair<double, int>>{{0.25, 0}, {1.0, 1}, {1.0, 2}}));
  g.Nearest({0, 0}, 2.0, 10, 1, got);  // skipping point 1; point 4 lies beyond the radius
  EXPECT_EQ(got, (std::vector<std::pair<double, int>>{{0.25, 0}, {1.0, 2}, {1.0, 3}}));
  g.Nearest({0, 0}, 1.0, 10, -1, got);  // distance exactly the radius: included
  EXPECT_EQ(got.size(), 4u);
}

// A hint never changes the answer: on random points and lattices with exact ties, for hints that are the
// answer before the points moved, a random subset of indices (with `skip`, with points out of range, too
// few or too many), or all points.
TEST(SpatialGrid, NearestWithAHintMatchesBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-30, 30), step(-0.6, 0.6);
  int bounded = 0;
  for (int world = 0; world < 40; ++world) {
    std::vector<Vec2> pts;
    if (world % 2 == 0) {
      for (int i = 0; i < 600; ++i) pts.push_back({u(rng), u(rng)});
    } else {  // a lattice, some points doubled; they move by whole lattice steps, so ties stay exact
      for (int x = -12; x <= 12; ++x)
        for (int y = -12; y <= 12; ++y) pts.push_back({x * 1.5, y * 1.5});
      for (int i = 0; i < 40; ++i) pts.push_back(pts[static_cast<size_t>(rng() % pts.size())]);
    }
    std::vector<Vec2> moved = pts;
    for (Vec2& p : moved)
      p += world % 2 == 0 ? Vec2{step(rng), step(rng)} : Vec2{1.5 * static_cast<double>(rng() % 3) - 1.5, 0.0};
    const double cell = world % 4 < 2 ? 4.0 : 1.5;
    SpatialGrid before(cell), g(cell);
    before.Build(pts);
    g.Build(moved);
    for (int q = 0; q < 60; ++q) {
      const int skip = static_cast<int>(rng() % pts.size());
      const Vec2 c = q % 3 == 0 ? moved[skip] : Vec2{u(rng), u(rng)};
      const double radius = q % 4 == 0 ? 100.0 : 1.0 + 10.0 * (q % 5) / 4.0;
      const int k = 1 + q % 12;
      std::vector<int> hint;
      if (q % 4 == 0) {  // all points
        for (int i = 0; i < static_cast<int>(pts.size()); ++i) hint.push_back(i);
      } else if (q % 4 == 1) {  // random distinct indices, skip among them
        for (int i = 0; i < static_cast<int>(pts.size()); ++i)
          if (i == skip || rng() % 50 == 0) hint.push_back(i);
      } else {  // the answer before the move (from the point's old position when it is a point's query)
        std::vector<std::pair<double, int>> old;
        before.Nearest(q % 3 == 0 ? pts[skip] : c, radius, q % 4 == 2 ? k : k + 2, skip, old);
        for (const auto& [d2, i] : old) hint.push_back(i);
      }
      int in_range = 0;
      for (int i : hint) in_range += i != skip && NormSq(moved[i] - c) <= radius * radius;
      bounded += in_range >= k;
      std::vector<std::pair<double, int>> got;
      g.Nearest(c, radius, k, skip, got, hint);
      ASSERT_EQ(got, NearestByBruteForce(moved, c, radius, k, skip)) << "world " << world << " query " << q;
    }
  }
  EXPECT_GT(bounded, 1000);  // most queries take the bounded search
}

TEST(SpatialGrid, NearestHintBoundKeepsTiesAtTheBound) {
  SpatialGrid g(1.0);
  // Around the origin: point 0 at 0.5, points 1, 2, 3 at distance 1, point 4 at 3.
  const std::vector<Vec2> pts = {{0.5, 0}, {0, 1}, {-1, 0}, {0, -1}, {3, 0}};
  g.Build(pts);
  std::vector<std::pair<double, int>> got;
  // Hint {3, 0}: bound distance² 1, the tie at the bound goes to the lowest index (1), not the hinted 3.
  g.Nearest({0, 0}, 2.0, 2, -1, got, std::vector<int>{3, 0});
  EXPECT_EQ(got, (std::vector<std::pair<double, int>>{{0.25, 0}, {1.0, 1}}));
  // Hint {4, 3}: point 4 lies beyond the radius, so only one hinted point counts: no bound, same answer.
  g.Nearest({0, 0}, 2.0, 2, -1, got, std::vector<int>{4, 3});
  EXPECT_EQ(got, (std::vector<std::pair<double, int>>{{0.25, 0}, {1.0, 1}}));
  // Hint {1, 2} with skip 1: point 1 does not count; {2} alone bounds nothing for k = 2.
  g.Nearest({0, 0}, 2.0, 2, 1, got, std::vector<int>{1, 2});
  EXPECT_EQ(got, (std::vector<std::pair<double, int>>{{0.25, 0}, {1.0, 2}}));
  // Hint {4, 0, 2} with radius 5, k 3: bound 9 (point 4), the three nearest are 0, 1, 2.
  g.Nearest({0, 0}, 5.0, 3, -1, got, std::vector<int>{4, 0, 2});
  EXPECT_EQ(got, (std::vector<std::pair<double, int>>{{0.25, 0}, {1.0, 1}, {1.0, 2}}));
}

// Every pair i < j with NormSq(pts[j] - pts[i]) <= cutoff², as (i, j, d2), sorted.
std::vector<std::tuple<int, int, double>> PairsByBruteForce(const std::vector<Vec2>& pts, double cutoff) {
  std::vector<std::tuple<int, int, double>> all;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(pts.size()); ++j)
      if (NormSq(pts[j] - pts[i]) <= cutoff * cutoff) all.emplace_back(i, j, NormSq(pts[j] - pts[i]));
  return all;
}

TEST(SpatialGrid, ForEachPairVisitsEveryPairWithinTheCutoffOnce) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-20, 20);
  // Random points and a lattice whose spacing is the cutoff (pairs exactly at it count), each with cells
  // as wide as the cutoff, narrower (a wider stencil) and wider; then a sparse swarm whose grid coarsens.
  for (int world = 0; world < 12; ++world) {
    std::vector<Vec2> pts;
    if (world % 2 == 0) {
      for (int i = 0; i < 500; ++i) pts.push_back({u(rng), u(rng)});
    } else {
      for (int x = -8; x <= 8; ++x)
        for (int y = -8; y <= 8; ++y) pts.push_back({x * 2.0, y * 2.0});
      pts.push_back({0.0, 0.0});  // a doubled point: distance 0
    }
    const double cutoff = 2.0;
    for (double cell : {2.0, 0.7, 5.0}) {
      SpatialGrid g(cell);
      g.Build(pts);
      std::vector<std::tuple<int, int, double>> got;
      g.ForEachPair(cutoff, [&](int i, int j, double d2) { got.emplace_back(i, j, d2); });
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, PairsByBruteForce(pts, cutoff)) << "world " << world << " cell " << cell;
    }
  }
  const std::vector<Vec2> sparse = {{-5000, -5000}, {5000, 5000}, {4999, 5000}, {5000, 4998.5}};
  SpatialGrid g(1.0);
  g.Build(sparse);
  std::vector<std::tuple<int, int, double>> got;
  g.ForEachPair(1.5, [&](int i, int j, double d2) { got.emplace_back(i, j, d2); });
  std::sort(got.begin(), got.end());
  // Hand-computed: (1, 2) at 1 m, (1, 3) at 1.5 m, (2, 3) at sqrt(1 + 2.25) > 1.5 m.
  EXPECT_EQ(got, (std::vector<std::tuple<int, int, double>>{{1, 2, 1.0}, {1, 3, 2.25}}));
}

TEST(SpatialGrid, SparsePointsOverAHugeMapFallBackToAScan) {
  SpatialGrid g(1.0);
  const std::vector<Vec2> pts = {{-5000, -5000}, {5000, 5000}, {4999, 5000}};
  g.Build(pts);
  std::vector<std::pair<double, int>> got;
  g.Nearest({5000, 5000}, 10.0, 5, 1, got);
  EXPECT_EQ(got, (std::vector<std::pair<double, int>>{{1.0, 2}}));
  std::vector<int> in;
  g.Query({0, 0}, 1e5, in);
  std::sort(in.begin(), in.end());
  EXPECT_EQ(in, (std::vector<int>{0, 1, 2}));
}

}  // namespace
}  // namespace swarmnav
