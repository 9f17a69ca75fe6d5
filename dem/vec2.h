// dem/vec2.h
// A tiny 2D vector for the engine (Box2D b2Vec2 style): plain aggregate, constexpr free functions,
// no dependencies. Eigen is used only at the calibration boundary, never inside dem/.
#pragma once

#include <cmath>

namespace dem {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
constexpr Vec2& operator+=(Vec2& a, Vec2 b) {
  a.x += b.x;
  a.y += b.y;
  return a;
}
constexpr Vec2& operator-=(Vec2& a, Vec2 b) {
  a.x -= b.x;
  a.y -= b.y;
  return a;
}
constexpr bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

constexpr double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
// Counter-clockwise perpendicular: t = perp(n) = (-n_y, n_x). Used as the contact tangent.
constexpr Vec2 Perp(Vec2 a) { return {-a.y, a.x}; }
constexpr double LengthSquared(Vec2 a) { return Dot(a, a); }
inline double Length(Vec2 a) { return std::sqrt(Dot(a, a)); }
// Rotation of a by the angle theta [rad], counter-clockwise.
inline Vec2 Rotate(Vec2 a, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

}  // namespace dem
