#include <versor/error.h>
#include <versor/transform.h>

#include <cmath>

namespace versor {
namespace {

void require_finite(Vec3 v, const char* what) {
  if (!is_finite(v))
    fail(ErrorCode::InvalidArgument, std::string(what) + " is not finite: " + to_string(v));
}

void require_positive_scale(Vec3 k, const char* what) {
  require_finite(k, what);
  if (k.x == 0 || k.y == 0 || k.z == 0) {
    fail(ErrorCode::InvalidArgument,
         std::string(what) + " has a zero factor, which flattens the shape: " + to_string(k));
  }
  if (k.x < 0 || k.y < 0 || k.z < 0) {
    fail(
        ErrorCode::InvalidArgument,
        std::string(what) + " must be positive here (use mirror for reflections): " + to_string(k));
  }
}

// Columns of R(q)·S(s): the linear part of a record.
void linear_part(const Quat& q, Vec3 s, double l[3][3]) {
  const Mat4 r = Mat4::rotation(q);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l[i][j] = r.m[i][j] * s[j];
}

Vec3 apply3(const double l[3][3], Vec3 v) {
  return {l[0][0] * v.x + l[0][1] * v.y + l[0][2] * v.z,
          l[1][0] * v.x + l[1][1] * v.y + l[1][2] * v.z,
          l[2][0] * v.x + l[2][1] * v.y + l[2][2] * v.z};
}

constexpr double kTolerance = 1e-12;  // relative, for "is this still a record?"

}  // namespace

// ---- Step -------------------------------------------------------------------

Step Step::translate(Vec3 offset) {
  require_finite(offset, "translation");
  Step s;
  s.kind = Kind::Translate;
  s.offset = offset;
  return s;
}

Step Step::rotate(const Quat& q, Vec3 pivot) {
  require_finite(pivot, "rotation pivot");
  Step s;
  (void)q.normalized();  // validates only: the record normalises when it applies the
                         // step, as a direct rotate does, so both give the same bits
  s.kind = Kind::Rotate;
  s.rotation = q;
  s.pivot = pivot;
  return s;
}

Step Step::scale(Vec3 factors, Vec3 pivot) {
  require_finite(factors, "scale");
  require_finite(pivot, "scale pivot");
  if (factors.x == 0 || factors.y == 0 || factors.z == 0) {
    fail(ErrorCode::InvalidArgument,
         "scale has a zero factor, which flattens the shape: " + to_string(factors));
  }
  Step s;
  s.kind = Kind::Scale;
  s.factors = factors;
  s.pivot = pivot;
  return s;
}

Step Step::matrix(const Mat4& m) {
  if (!m.is_finite()) fail(ErrorCode::InvalidArgument, "matrix has a non-finite entry");
  if (!m.is_affine())
    fail(ErrorCode::InvalidArgument, "matrix is not affine (last row must be 0, 0, 0, 1)");
  if (m.determinant3() == 0) fail(ErrorCode::InvalidArgument, "matrix is singular (determinant 0)");
  Step s;
  s.kind = Kind::Matrix;
  s.general = m;
  return s;
}

Mat4 Step::to_matrix() const {
  switch (kind) {
    case Kind::Translate:
      return Mat4::translation(offset);
    case Kind::Rotate:
      return Mat4::translation(pivot) * Mat4::rotation(rotation.normalized()) *
             Mat4::translation(-pivot);
    case Kind::Scale:
      return Mat4::translation(pivot) * Mat4::scaling(factors) * Mat4::translation(-pivot);
    case Kind::Matrix:
      return general;
  }
  return general;
}

// ---- Transform --------------------------------------------------------------

Transform::Transform(Vec3 translate, Vec3 scale, const Quat& rotation, Vec3 center)
    : t_(translate), s_(scale), q_(rotation.normalized()), c_(center) {
  require_finite(translate, "translation");
  require_finite(center, "center");
  require_positive_scale(scale, "scale");
}

bool Transform::is_identity() const {
  return t_ == Vec3{} && s_ == Vec3{1, 1, 1} && q_.axis_angle().radians == 0;
}

Transform Transform::translated(Vec3 d) const {
  require_finite(d, "translation");
  Transform r = *this;
  r.t_ = t_ + d;
  return r;
}

Transform Transform::rotated(const Quat& q) const {
  // About the world center w = t + c:  T(w) R(q) T(-w) · T(w) R(q0) S T(-c) = T(w) R(q q0) S T(-c).
  Transform r = *this;
  r.q_ = compose(q, q_);
  return r;
}

Transform Transform::rotated_about(const Quat& q, Vec3 pivot) const {
  require_finite(pivot, "rotation pivot");
  // T(p) R T(-p) T(t + c) R0 S T(-c) = T(p + R(t + c - p)) R R0 S T(-c), so t' = p + R(t + c - p) -
  // c.
  const Quat u = q.normalized();
  Transform r = *this;
  r.t_ = pivot + u.rotate(t_ + c_ - pivot) - c_;
  r.q_ = (u * q_).normalized();
  return r;
}

Transform Transform::scaled(Vec3 k) const {
  require_positive_scale(k, "scale");
  // M · T(c) S(k) T(-c) = T(t) T(c) R S S(k) T(-c).
  Transform r = *this;
  r.s_ = hadamard(s_, k);
  return r;
}

Transform Transform::scaled_world(double k, Vec3 pivot) const {
  require_positive_scale({k, k, k}, "scale");
  require_finite(pivot, "scale pivot");
  // T(p) S(k) T(-p) T(w) R S T(-c) = T(p + k(w - p)) R S(k s) T(-c), with w = t + c.
  Transform r = *this;
  r.t_ = pivot + k * (t_ + c_ - pivot) - c_;
  r.s_ = k * s_;
  return r;
}

std::optional<Transform> Transform::scaled_world(Vec3 k, Vec3 pivot) const {
  require_finite(k, "scale");
  require_finite(pivot, "scale pivot");
  if (k.x == 0 || k.y == 0 || k.z == 0) {
    fail(ErrorCode::InvalidArgument,
         "scale has a zero factor, which flattens the shape: " + to_string(k));
  }
  if (k.x < 0 || k.y < 0 || k.z < 0) return std::nullopt;  // a mirror
  if (k.x == k.y && k.y == k.z) return scaled_world(k.x, pivot);
  // S(k) R = R S(k') when R sends each own axis j onto a world axis pi(j);
  // then k'_j = k_pi(j) and the rotation is untouched.
  const Mat4 rm = Mat4::rotation(q_);
  Vec3 own{};
  for (int j = 0; j < 3; ++j) {
    int hit = -1;
    for (int i = 0; i < 3; ++i) {
      const double a = std::fabs(rm.m[i][j]);
      if (a > 1 - kTolerance) {
        hit = i;
      } else if (a > kTolerance) {
        return std::nullopt;  // a shear: no record holds it
      }
    }
    if (hit < 0) return std::nullopt;
    own[j] = k[hit];
  }
  Transform r = *this;
  r.t_ = pivot + hadamard(k, t_ + c_ - pivot) - c_;
  r.s_ = hadamard(s_, own);
  return r;
}

std::optional<Transform> Transform::transformed(const Mat4& m) const {
  const Step step = Step::matrix(m);  // validates
  // W · T(t + c) L T(-c) = T(W(t + c)) (W_lin L) T(-c); a record again iff
  // W_lin L = R' S' with R' a rotation and S' a positive diagonal.
  double l[3][3];
  linear_part(q_, s_, l);
  double n[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      n[i][j] = m.m[i][0] * l[0][j] + m.m[i][1] * l[1][j] + m.m[i][2] * l[2][j];
  Vec3 col[3], len;
  for (int j = 0; j < 3; ++j) {
    col[j] = {n[0][j], n[1][j], n[2][j]};
    len[j] = norm(col[j]);
    if (!(len[j] > 0)) return std::nullopt;
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      if (std::fabs(dot(col[a], col[b])) > kTolerance * len[a] * len[b]) return std::nullopt;
  if (dot(cross(col[0], col[1]), col[2]) <= 0) return std::nullopt;  // a mirror
  double rot[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rot[i][j] = n[i][j] / len[j];
  Transform r = *this;
  r.q_ = Quat::from_rotation_matrix(rot);
  r.s_ = len;
  r.t_ = step.general.apply_point(t_ + c_) - c_;
  return r;
}

std::optional<Transform> Transform::then(const Step& step) const {
  switch (step.kind) {
    case Step::Kind::Translate:
      return translated(step.offset);
    case Step::Kind::Rotate:
      return rotated_about(step.rotation, step.pivot);
    case Step::Kind::Scale:
      return scaled_world(step.factors, step.pivot);
    case Step::Kind::Matrix:
      return transformed(step.general);
  }
  return std::nullopt;
}

Transform Transform::with_center(Vec3 c) const {
  require_finite(c, "center");
  // Same linear part L; keep t + c - L c fixed: t' = t + (c - c') - L (c - c').
  double l[3][3];
  linear_part(q_, s_, l);
  const Vec3 d = c_ - c;
  Transform r = *this;
  r.t_ = t_ + d - apply3(l, d);
  r.c_ = c;
  return r;
}

Mat4 Transform::matrix() const {
  double l[3][3];
  linear_part(q_, s_, l);
  Mat4 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = l[i][j];
  const Vec3 o = t_ + c_ - apply3(l, c_);
  r.m[0][3] = o.x;
  r.m[1][3] = o.y;
  r.m[2][3] = o.z;
  return r;
}

std::string to_string(const Transform& t) {
  const AxisAngle aa = t.axis_angle();
  return "translate " + to_string(t.translation()) + " scale " + to_string(t.scale()) + " rotate " +
         format_number(aa.degrees) + "° about " + to_string(aa.axis) + " center " +
         to_string(t.center());
}

}  // namespace versor
