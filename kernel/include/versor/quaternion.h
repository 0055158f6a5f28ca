// Unit quaternions for rotations: q = (w, x, y, z) = w + xi + yj + zk.
//
// Convention: a point p rotates as p' = q p q*, so the product a * b means
// "first b, then a". This is the order the origin paper's listing gets wrong;
// tests/quaternion_test.cpp pins it on a non-coaxial pair.
//
// Hazards: the product of two unit quaternions drifts from unit length by a few
// ulps; callers that compose many rotations (Transform does) renormalise.
#pragma once

#include <versor/vec.h>

namespace versor {

struct AxisAngle {
  double degrees = 0;  // in [0, 180]
  double radians = 0;  // the same angle, computed directly (no degree round trip)
  Vec3 axis{0, 0, 1};  // unit; (0, 0, 1) for the identity
};

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;

  static constexpr Quat identity() { return {}; }

  // Rotation by `degrees` about `axis` (any nonzero length). Multiples of 90°
  // use exact sines and cosines, so 90° about z is exactly (√½, 0, 0, √½).
  // Throws Error(InvalidArgument) for a zero, NaN or infinite axis or angle.
  static Quat from_axis_angle(Vec3 axis, double degrees);
  static Quat from_axis_angle_radians(Vec3 axis, double radians);

  // The rotation taking the columns of an orthonormal, right-handed 3×3
  // matrix (row-major m[r][c]); Shepperd's method, stable for every angle.
  static Quat from_rotation_matrix(const double m[3][3]);
  // OpenSCAD's rotate([x, y, z]): about x, then y, then z (degrees).
  static Quat from_euler_xyz(Vec3 degrees);

  Vec3 vector() const { return {x, y, z}; }
  double norm() const;
  Quat conjugate() const { return {w, -x, -y, -z}; }
  Quat normalized() const;  // throws Error for a zero or non-finite quaternion

  // One angle and axis, from 2·atan2(|v|, |w|): accurate near 0 and 180°,
  // axis flipped when w < 0 (q and -q are the same rotation), identity gives
  // angle 0 about (0, 0, 1).
  AxisAngle axis_angle() const;

  Vec3 rotate(Vec3 p) const;  // q p q*, for a unit q

  friend Quat operator*(const Quat& a, const Quat& b);  // first b, then a
  friend constexpr bool operator==(const Quat&, const Quat&) = default;
};

// The rotation "first b, then a" as a unit quaternion: a * b of the
// normalised factors, renormalised (the product alone drifts by ulps).
Quat compose(const Quat& a, const Quat& b);

// Shortest-path spherical interpolation between unit quaternions, t in [0, 1].
Quat slerp(Quat a, Quat b, double t);

std::string to_string(const Quat& q);

}  // namespace versor
