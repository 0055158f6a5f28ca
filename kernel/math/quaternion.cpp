#include <versor/error.h>
#include <versor/matrix.h>
#include <versor/quaternion.h>

#include <cmath>
#include <numbers>

namespace versor {
namespace {

// sin and cos of an angle in degrees, exact at multiples of 45°.
void sincos_degrees(double degrees, double& s, double& c) {
  double r = std::fmod(degrees, 360.0);
  if (r < 0) r += 360.0;
  constexpr double h = std::numbers::sqrt2 / 2;
  struct Exact {
    double deg, s, c;
  };
  static constexpr Exact exact[] = {{0, 0, 1},    {45, h, h},    {90, 1, 0},   {135, h, -h},
                                    {180, 0, -1}, {225, -h, -h}, {270, -1, 0}, {315, -h, h}};
  for (const Exact& e : exact) {
    if (r == e.deg) {
      s = e.s;
      c = e.c;
      return;
    }
  }
  const double rad = r * std::numbers::pi / 180.0;
  s = std::sin(rad);
  c = std::cos(rad);
}

Vec3 unit_axis(Vec3 axis) {
  if (!is_finite(axis))
    fail(ErrorCode::InvalidArgument, "rotation axis is not finite: " + to_string(axis));
  const double n = norm(axis);
  if (!(n > 0)) fail(ErrorCode::InvalidArgument, "rotation axis is zero: " + to_string(axis));
  return axis / n;
}

}  // namespace

Quat Quat::from_axis_angle(Vec3 axis, double degrees) {
  if (!std::isfinite(degrees)) {
    fail(ErrorCode::InvalidArgument, "rotation angle is not finite: " + format_number(degrees));
  }
  const Vec3 u = unit_axis(axis);
  double s, c;
  sincos_degrees(degrees / 2, s, c);
  return {c, s * u.x, s * u.y, s * u.z};
}

Quat Quat::from_axis_angle_radians(Vec3 axis, double radians) {
  if (!std::isfinite(radians)) {
    fail(ErrorCode::InvalidArgument, "rotation angle is not finite: " + format_number(radians));
  }
  const Vec3 u = unit_axis(axis);
  const double s = std::sin(radians / 2), c = std::cos(radians / 2);
  return {c, s * u.x, s * u.y, s * u.z};
}

Quat Quat::from_rotation_matrix(const double m[3][3]) {
  Quat q;
  const double tr = m[0][0] + m[1][1] + m[2][2];
  if (tr > 0) {
    const double s = std::sqrt(tr + 1.0) * 2;
    q = {s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2;
    q = {(m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
  } else if (m[1][1] > m[2][2]) {
    const double s = std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2;
    q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s};
  } else {
    const double s = std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2;
    q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4};
  }
  q = q.normalized();
  if (q.w < 0) q = {-q.w, -q.x, -q.y, -q.z};
  return q;
}

double Quat::norm() const {
  return std::sqrt(w * w + x * x + y * y + z * z);
}

Quat Quat::normalized() const {
  const double n = norm();
  if (!std::isfinite(n) || !(n > 0)) {
    fail(ErrorCode::InvalidArgument, "quaternion cannot be normalised: " + to_string(*this));
  }
  return {w / n, x / n, y / n, z / n};
}

AxisAngle Quat::axis_angle() const {
  const double n = std::hypot(x, y, z);
  if (!(n > 0)) return {};  // identity: angle 0 about the default axis (0, 0, 1)
  AxisAngle r;
  r.radians = 2 * std::atan2(n, std::fabs(w));
  r.degrees = r.radians * (180.0 / std::numbers::pi);
  r.axis = Vec3{x, y, z} / n;
  if (w < 0) {
    r.axis = -r.axis;
  } else if (w == 0) {
    // 180°: about u and about -u are the same rotation; pick the axis whose
    // first nonzero component is positive so the readback is deterministic.
    const double first = r.axis.x != 0 ? r.axis.x : r.axis.y != 0 ? r.axis.y : r.axis.z;
    if (first < 0) r.axis = -r.axis;
  }
  return r;
}

Vec3 Quat::rotate(Vec3 p) const {
  // Through the rotation matrix, whose quarter turns are exact permutations,
  // so records and meshes agree on them bit for bit.
  return Mat4::rotation(*this).apply_direction(p);
}

Quat operator*(const Quat& a, const Quat& b) {
  // (s1, v1)(s2, v2) = (s1 s2 - v1·v2, s1 v2 + s2 v1 + v1 × v2)
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quat compose(const Quat& a, const Quat& b) {
  return (a.normalized() * b.normalized()).normalized();
}

Quat slerp(Quat a, Quat b, double t) {
  if (!std::isfinite(t)) fail(ErrorCode::InvalidArgument, "slerp parameter is not finite");
  a = a.normalized();
  b = b.normalized();
  if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0)
    b = {-b.w, -b.x, -b.y, -b.z};  // shorter way
  if (t == 0) return a;
  if (t == 1) return b;
  // The angle between a and b as 4-vectors from the chord and the sum:
  // accurate at every angle, where acos of the dot product loses half the
  // digits near 0 (a linear blend there is off by the cube of the angle).
  const Quat d{b.w - a.w, b.x - a.x, b.y - a.y, b.z - a.z};
  const Quat p{b.w + a.w, b.x + a.x, b.y + a.y, b.z + a.z};
  const double omega = 2 * std::atan2(d.norm(), p.norm());
  double ka = 1 - t, kb = t;
  if (omega > 1e-9) {
    const double s = std::sin(omega);
    ka = std::sin((1 - t) * omega) / s;
    kb = std::sin(t * omega) / s;
  }
  return Quat{ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z}
      .normalized();
}

std::string to_string(const Quat& q) {
  return "quat(" + format_number(q.w) + ", " + format_number(q.x) + ", " + format_number(q.y) +
         ", " + format_number(q.z) + ")";
}

Quat Quat::from_euler_xyz(Vec3 d) {
  return (from_axis_angle({0, 0, 1}, d.z) *
          (from_axis_angle({0, 1, 0}, d.y) * from_axis_angle({1, 0, 0}, d.x)))
      .normalized();
}

}  // namespace versor
