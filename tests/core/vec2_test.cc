#include "core/vec2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace swarmnav {
namespace {

// ClampNorm as it reads without its shortcut: the rule the shortcut must reproduce bit for bit.
Vec2 ClampNormByRoot(Vec2 a, double max_norm) {
  const double n = Norm(a);
  return n > max_norm && n > 0.0 ? a * (max_norm / n) : a;
}

TEST(Vec2, ClampNormKeepsShortVectorsAndScalesLongOnes) {
  EXPECT_EQ(ClampNorm({3.0, 4.0}, 5.0), (Vec2{3.0, 4.0}));  // |a| = 5: on the bound, unchanged
  EXPECT_EQ(ClampNorm({0.3, 0.4}, 5.0), (Vec2{0.3, 0.4}));
  const Vec2 c = ClampNorm({3.0, 4.0}, 2.5);  // halved: (1.5, 2)
  EXPECT_DOUBLE_EQ(c.x, 1.5);
  EXPECT_DOUBLE_EQ(c.y, 2.0);
  EXPECT_EQ(ClampNorm({0.0, 0.0}, 0.0), (Vec2{0.0, 0.0}));
  // A negative bound flips a vector through the rule (n > max_norm): the shortcut must not take it.
  const Vec2 f = ClampNorm({0.3, 0.4}, -1.0);
  EXPECT_DOUBLE_EQ(f.x, -0.6);
  EXPECT_DOUBLE_EQ(f.y, -0.8);
}

TEST(Vec2, ClampNormEqualsTheRootRuleNearTheBoundAndAtExtremeScales) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rel(-1e-11, 1e-11);
  for (double max_norm : {2.0, 1.5, 1e-3, 1e-149, 1e-151, 1e149, 1e151, 0.0, -2.0}) {
    for (int k = 0; k < 20000; ++k) {
      // |a| within a few parts in 1e11 of the bound (where the shortcut's margin matters), or anywhere.
      const double r = (k % 2 ? std::abs(max_norm) * (1.0 + rel(rng)) : std::abs(max_norm) * (k % 7) * 0.3);
      const Vec2 a = FromPolar(r, angle(rng));
      const Vec2 got = ClampNorm(a, max_norm), want = ClampNormByRoot(a, max_norm);
      ASSERT_EQ(got, want) << "max_norm " << max_norm << " a (" << a.x << ", " << a.y << ")";
    }
  }
  const double nan = std::nan("");
  EXPECT_TRUE(std::isnan(ClampNorm({nan, 1.0}, 2.0).x));
  EXPECT_EQ(ClampNorm({1.0, 1.0}, kInfinity), (Vec2{1.0, 1.0}));
}

}  // namespace
}  // namespace swarmnav
