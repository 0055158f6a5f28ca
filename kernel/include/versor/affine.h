// Affine maps for the explicit-matrix and matrix-stack styles.
//
// An Affine is a 4×4 matrix that also remembers the Steps that built it, in
// the order they act on a point. Placing a shape under an Affine replays those
// steps on the shape's record with the same rules the object style uses, so
// all three styles give the same records. Past kMaxSteps steps an Affine keeps
// only its matrix (one Matrix step), which bounds memory for long loops.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <versor/matrix.h>
#include <versor/transform.h>

namespace versor {

class Affine {
 public:
  static constexpr std::size_t kMaxSteps = 1024;

  Affine() = default;  // identity
  explicit Affine(const Step& step);

  const Mat4& matrix() const { return m_; }
  std::span<const Step> steps() const { return steps_; }  // first acts first
  Vec3 apply(Vec3 p) const { return m_.apply_point(p); }

  // a * b: first b, then a (as matrices).
  friend Affine operator*(const Affine& a, const Affine& b);

 private:
  Mat4 m_{};
  std::vector<Step> steps_;
};

// The implicit style, as OpenGL's glPushMatrix/glTranslate/...: each call
// multiplies onto the current map from the right, so the last call made acts
// first on a shape placed afterwards.
class MatrixStack {
 public:
  void push();
  void pop();  // throws Error(InvalidArgument) when nothing was pushed
  void translate(Vec3 d);
  void rotate(const Quat& q);
  void scale(Vec3 k);
  void multiply(const Affine& a);
  const Affine& current() const { return current_; }
  std::size_t depth() const { return saved_.size(); }

 private:
  Affine current_;
  std::vector<Affine> saved_;
};

}  // namespace versor
