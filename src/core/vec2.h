// A 2-D vector value type: the only geometry primitive of the core layer.
#pragma once

#include <cmath>
#include <limits>

namespace swarmnav {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr Vec2 operator*(double s, Vec2 v) { return v * s; }
constexpr double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
// The 2-D cross product a × b = a.x b.y − a.y b.x (> 0 when b is counter-clockwise of a).
constexpr double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
constexpr double NormSq(Vec2 a) { return Dot(a, a); }
inline double Norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double Angle(Vec2 a) { return std::atan2(a.y, a.x); }
inline Vec2 Normalized(Vec2 a) {
  const double n = Norm(a);
  return n > 0.0 ? a / n : Vec2{};
}
inline Vec2 FromPolar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }
// Counter-clockwise rotation by `angle` radians.
inline Vec2 Rotated(Vec2 a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
// Clamps the norm to at most `max_norm`.
inline Vec2 ClampNorm(Vec2 a, double max_norm) {
  // Well inside (|a|² below max_norm² by far more than the rounding of either, max_norm² neither
  // under- nor overflowing): `a` itself, as below, without the square root.
  if (max_norm > 1e-150 && max_norm < 1e150 && NormSq(a) < max_norm * max_norm * (1.0 - 1e-12)) return a;
  const double n = Norm(a);
  return n > max_norm && n > 0.0 ? a * (max_norm / n) : a;
}
// Wraps an angle to (−π, π].
inline double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace swarmnav
