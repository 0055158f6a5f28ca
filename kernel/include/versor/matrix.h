// 4×4 matrices of doubles acting on column vectors: p' = M p. Affine maps keep
// the last row (0, 0, 0, 1); the functions below assume it except product().
#pragma once

#include <versor/quaternion.h>
#include <versor/vec.h>

namespace versor {

struct Mat4 {
  double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};  // m[row][col]

  static Mat4 identity() { return {}; }
  static Mat4 translation(Vec3 t);
  static Mat4 scaling(Vec3 s);
  static Mat4 rotation(const Quat& q);  // q must be unit
  // The reflection in the plane through the origin normal to n (nonzero):
  // I - 2 n nᵀ / |n|², exact for axis normals.
  static Mat4 reflection(Vec3 n);

  // Apply to a point (w = 1) or to a direction (w = 0, translation ignored).
  Vec3 apply_point(Vec3 p) const;
  Vec3 apply_direction(Vec3 d) const;
  double determinant3() const;  // of the linear 3×3 part
  // Whether each coordinate of the image depends on one coordinate only (a
  // move, a scale along the axes, quarter turns, mirrors in axis planes).
  bool axis_aligned() const;
  // Inverse of an affine matrix; throws Error(InvalidArgument) when singular.
  Mat4 inverse() const;
  bool is_affine() const;
  bool is_finite() const;

  friend Mat4 operator*(const Mat4& a, const Mat4& b);  // first b, then a
  friend bool operator==(const Mat4&, const Mat4&) = default;
};

// Largest absolute difference of the entries.
double max_abs_difference(const Mat4& a, const Mat4& b);

std::string to_string(const Mat4& m);

}  // namespace versor
