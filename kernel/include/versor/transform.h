// The transform record of the origin paper, done right.
//
// A record holds translation t, per-axis scale s (> 0, in the object's own
// frame), one rotation q (unit quaternion, read back as angle + axis) and a
// center c. It maps an object point p to the world as
//
//     M = T(t) · T(c) · R(q) · S(s) · T(-c)
//
// i.e. scale about the center, rotate about it, then translate. In the world
// the center sits at t + c.
//
// Every step returns a new record whose matrix() equals the step's matrix
// times the old matrix() (up to rounding); tests/transform_test.cpp checks each
// rule against 4×4 products. A step that no record can hold — a world-frame
// non-uniform scale of a rotated object (a shear), a mirror, a general matrix —
// answers std::nullopt ("not representable"): the caller wraps the shape in a
// node of its own instead of losing information.
#pragma once

#include <optional>
#include <string>

#include <versor/matrix.h>
#include <versor/quaternion.h>
#include <versor/vec.h>

namespace versor {

// One elementary world-frame step: the unit shared by the three transform
// styles (explicit matrices, the matrix stack, object records), so that all
// three replay the same record rules.
struct Step {
  enum class Kind { Translate, Rotate, Scale, Matrix };
  Kind kind = Kind::Translate;
  Vec3 offset{};          // Translate
  Quat rotation{};        // Rotate
  Vec3 factors{1, 1, 1};  // Scale (any sign; <= 0 is not representable)
  Vec3 pivot{};           // Rotate and Scale act about this world point
  Mat4 general{};         // Matrix

  static Step translate(Vec3 offset);
  static Step rotate(const Quat& q, Vec3 pivot = {});
  static Step scale(Vec3 factors, Vec3 pivot = {});
  static Step matrix(const Mat4& m);  // must be affine and finite

  Mat4 to_matrix() const;
};

class Transform {
 public:
  Transform() = default;  // identity, center at the origin
  // Throws Error(InvalidArgument) unless every field is finite, scale > 0 and
  // q is nonzero (it is normalised).
  Transform(Vec3 translate, Vec3 scale, const Quat& rotation, Vec3 center);

  Vec3 translation() const { return t_; }
  Vec3 scale() const { return s_; }
  const Quat& rotation() const { return q_; }
  Vec3 center() const { return c_; }
  AxisAngle axis_angle() const { return q_.axis_angle(); }
  bool is_identity() const;

  // @name Steps that every record can hold
  Transform translated(Vec3 d) const;      // t += d
  Transform rotated(const Quat& r) const;  // about the center as placed: q <- r·q
  Transform rotated_about(const Quat& r, Vec3 pivot) const;  // about a world point
  Transform scaled(Vec3 k) const;                            // own frame, about the center; k > 0
  Transform scaled_world(double k, Vec3 pivot = {}) const;   // uniform, about a world point
  Transform with_center(Vec3 c) const;                       // the object does not move

  // @name Steps a record may not hold (std::nullopt = not representable)
  // Non-uniform world scale: representable when the factors are positive and
  // either uniform or the rotation maps coordinate axes onto coordinate axes
  // (to 1e-12), in which case the factors are permuted onto the own frame.
  std::optional<Transform> scaled_world(Vec3 k, Vec3 pivot = {}) const;
  // A general affine matrix applied in the world: representable when
  // its product with this record is a rotation times a positive diagonal
  // scale in the own frame, to 1e-12 relative (mirrors and shears are not).
  std::optional<Transform> transformed(const Mat4& m) const;
  std::optional<Transform> then(const Step& step) const;

  Mat4 matrix() const;
  Vec3 apply(Vec3 p) const { return matrix().apply_point(p); }

  friend bool operator==(const Transform&, const Transform&) = default;

 private:
  Vec3 t_{};
  Vec3 s_{1, 1, 1};
  Quat q_{};
  Vec3 c_{};
};

// "translate (1, 2, 3) scale (1, 1, 1) rotate 120° about (0.57735, -0.57735, 0.57735) center (0, 0,
// 0)"
std::string to_string(const Transform& t);

}  // namespace versor
