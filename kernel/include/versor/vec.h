// Plain 2D and 3D vectors of doubles. Values, no invariants.
#pragma once

#include <cmath>
#include <string>

namespace versor {

struct Vec2 {
  double x = 0, y = 0;
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
  friend constexpr bool operator==(Vec2, Vec2) = default;
};

constexpr double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}

// Throws Error(InvalidArgument): `i` is no index of a Vec3 (0, 1, 2).
[[noreturn]] void vec3_index_error(int i);

struct Vec3 {
  double x = 0, y = 0, z = 0;

  // x, y, z by index 0, 1, 2; any other index throws (vec3_index_error).
  constexpr double operator[](int i) const {
    return i == 0 ? x : i == 1 ? y : i == 2 ? z : (vec3_index_error(i), z);
  }
  constexpr double& operator[](int i) {
    return i == 0 ? x : i == 1 ? y : i == 2 ? z : (vec3_index_error(i), z);
  }

  friend constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
  friend constexpr Vec3 operator*(double k, Vec3 a) { return {k * a.x, k * a.y, k * a.z}; }
  friend constexpr Vec3 operator*(Vec3 a, double k) { return k * a; }
  friend constexpr Vec3 operator/(Vec3 a, double k) { return {a.x / k, a.y / k, a.z / k}; }
  friend constexpr bool operator==(Vec3, Vec3) = default;
};

constexpr double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// Component-wise product (scale factors).
constexpr Vec3 hadamard(Vec3 a, Vec3 b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
inline double norm(Vec3 a) {
  return std::hypot(a.x, a.y, a.z);
}
inline bool is_finite(Vec3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// The nearest float to v, as a double. Use this rather than a plain
// static_cast: GCC 12 (C++, -fexcess-precision=fast) folds
// (double)(float)v back to v at -O2, which silently skips the rounding.
double round_to_float(double v);
inline Vec3 round_to_float(Vec3 v) {
  return {round_to_float(v.x), round_to_float(v.y), round_to_float(v.z)};
}

// Fixed, locale-free text (std::to_chars, not printf): "(1, -0.57735, 2.5)",
// six significant digits as %.6g in the C locale, -0 shown as 0. The same
// numbers always print the same way, whatever the process's locale.
std::string to_string(Vec3 v);
std::string format_number(double v);

}  // namespace versor
