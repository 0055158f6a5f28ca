#include <versor/error.h>
#include <versor/matrix.h>

#include <algorithm>
#include <cmath>

namespace versor {

Mat4 Mat4::translation(Vec3 t) {
  Mat4 r;
  r.m[0][3] = t.x;
  r.m[1][3] = t.y;
  r.m[2][3] = t.z;
  return r;
}

Mat4 Mat4::scaling(Vec3 s) {
  Mat4 r;
  r.m[0][0] = s.x;
  r.m[1][1] = s.y;
  r.m[2][2] = s.z;
  return r;
}

Mat4 Mat4::rotation(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  Mat4 r;
  r.m[0][0] = 1 - 2 * (y * y + z * z);
  r.m[0][1] = 2 * (x * y - w * z);
  r.m[0][2] = 2 * (x * z + w * y);
  r.m[1][0] = 2 * (x * y + w * z);
  r.m[1][1] = 1 - 2 * (x * x + z * z);
  r.m[1][2] = 2 * (y * z - w * x);
  r.m[2][0] = 2 * (x * z - w * y);
  r.m[2][1] = 2 * (y * z + w * x);
  r.m[2][2] = 1 - 2 * (x * x + y * y);
  // Quarter turns: sin 45° squared is not exactly ½ in doubles, which leaves
  // residues like -2.2e-16 where the matrix has 0 and 1.0000000000000002
  // where it has 1. Snapping entries that close to -1, 0 or 1 makes every
  // rotation by a multiple of 90° an exact permutation, so faces that should
  // be coplanar after it are, and booleans see exact contacts.
  constexpr double kSnap = 0x1p-50;  // about 8.9e-16
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double near = std::round(r.m[i][j]);
      if (std::fabs(r.m[i][j] - near) < kSnap) r.m[i][j] = near;
    }
  }
  return r;
}

Vec3 Mat4::apply_point(Vec3 p) const {
  return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
          m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
          m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
}

Vec3 Mat4::apply_direction(Vec3 d) const {
  return {m[0][0] * d.x + m[0][1] * d.y + m[0][2] * d.z,
          m[1][0] * d.x + m[1][1] * d.y + m[1][2] * d.z,
          m[2][0] * d.x + m[2][1] * d.y + m[2][2] * d.z};
}

bool Mat4::axis_aligned() const {
  for (int i = 0; i < 3; ++i) {
    int terms = 0;
    for (int j = 0; j < 3; ++j) terms += m[i][j] != 0;
    if (terms != 1) return false;
  }
  return true;
}

double Mat4::determinant3() const {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

bool Mat4::is_affine() const {
  return m[3][0] == 0 && m[3][1] == 0 && m[3][2] == 0 && m[3][3] == 1;
}

bool Mat4::is_finite() const {
  for (const auto& row : m)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

Mat4 Mat4::inverse() const {
  if (!is_affine()) fail(ErrorCode::InvalidArgument, "only affine matrices can be inverted");
  const double det = determinant3();
  if (!std::isfinite(det) || det == 0) {
    fail(ErrorCode::InvalidArgument, "matrix is singular (determinant " + format_number(det) + ")");
  }
  Mat4 r;
  // The inverse of the 3×3 part is its adjugate over the determinant.
  r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  const Vec3 t = r.apply_direction({m[0][3], m[1][3], m[2][3]});
  r.m[0][3] = -t.x;
  r.m[1][3] = -t.y;
  r.m[2][3] = -t.z;
  return r;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  }
  return r;
}

double max_abs_difference(const Mat4& a, const Mat4& b) {
  double d = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) d = std::max(d, std::fabs(a.m[i][j] - b.m[i][j]));
  return d;
}

std::string to_string(const Mat4& m) {
  std::string s = "matrix{";
  for (int i = 0; i < 4; ++i) {
    s += i ? ", {" : "{";
    for (int j = 0; j < 4; ++j) s += (j ? ", " : "") + format_number(m.m[i][j]);
    s += "}";
  }
  return s + "}";
}

Mat4 Mat4::reflection(Vec3 n) {
  const double len2 = dot(n, n);
  if (!(len2 > 0) || !std::isfinite(len2))
    fail(ErrorCode::InvalidArgument,
         "a mirror needs a nonzero, finite normal, got " + to_string(n));
  Mat4 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[i][j] -= 2 * n[i] * n[j] / len2;
  return m;
}

}  // namespace versor
