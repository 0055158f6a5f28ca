#include <versor/error.h>
#include <versor/eval.h>
#include <versor/shape.h>

#include <algorithm>
#include <cmath>

#include "model/node.h"

namespace versor {
namespace {

// A 2D shape's map must keep the z = 0 plane: z depends on nothing and is 0.
void require_planar(const Mat4& m, const std::string& what) {
  constexpr double eps = 1e-12;
  const double scale = std::max({1.0, std::fabs(m.m[0][3]), std::fabs(m.m[1][3])});
  if (std::fabs(m.m[2][0]) > eps || std::fabs(m.m[2][1]) > eps ||
      std::fabs(m.m[2][3]) > eps * scale) {
    fail(ErrorCode::InvalidArgument, what +
                                         " would leave the z = 0 plane; a 2D shape can only move "
                                         "in its plane (extrude it first)");
  }
}

std::string dims(Vec3 v) {
  return format_number(v.x) + "×" + format_number(v.y) + "×" + format_number(v.z);
}

}  // namespace

// ---- nodes ------------------------------------------------------------------

CubeNode::CubeNode(Vec3 size, bool center) : size_(size), center_(center) {
  if (!is_finite(size) || !(size.x > 0 && size.y > 0 && size.z > 0)) {
    fail(ErrorCode::InvalidArgument, "cube size must be positive, got " + to_string(size));
  }
}

std::string CubeNode::kind() const {
  return "cube " + dims(size_) + (center_ ? " centered" : "");
}

CircleNode::CircleNode(double r, int segments) : r_(r), segments_(segments) {
  if (!std::isfinite(r) || !(r > 0)) {
    fail(ErrorCode::InvalidArgument, "circle radius must be positive, got " + format_number(r));
  }
}

std::string CircleNode::kind() const {
  return "circle r=" + format_number(r_) + " fn=" + std::to_string(segments_);
}

LinearExtrudeNode::LinearExtrudeNode(Shape child, const LinearExtrude& options)
    : child_(std::move(child)), options_(options) {
  if (child_.dim() != Dim::Two)
    fail(ErrorCode::InvalidArgument, "linear_extrude needs a 2D shape, got " + child_.kind());
  if (!std::isfinite(options.height) || !(options.height > 0)) {
    fail(ErrorCode::InvalidArgument,
         "linear_extrude height must be positive, got " + format_number(options.height));
  }
}

std::string LinearExtrudeNode::kind() const {
  return "linear_extrude h=" + format_number(options_.height) + " of (" + child_.describe() + ")";
}

Mesh LinearExtrudeNode::mesh() const {
  return linear_extrude(to_polygon(child_), options_);
}

Mesh MatrixNode::mesh() const {
  return transformed(to_mesh(child_), m_);
}

Polygon2 MatrixNode::polygon() const {
  return transformed(to_polygon(child_), m_);
}

// ---- Shape ------------------------------------------------------------------

Shape::Shape(std::shared_ptr<const Node> node, const Transform& record)
    : node_(std::move(node)), record_(record) {}

Shape Shape::cube(Vec3 size, bool center) {
  return {std::make_shared<CubeNode>(size, center), {}};
}

Shape Shape::circle(double r, const Resolution& res, Vec2 center) {
  auto node = std::make_shared<CircleNode>(r, circle_segments(r, res));
  return {std::move(node), Transform().translated({center.x, center.y, 0})};
}

Shape Shape::linear_extrude(const LinearExtrude& options) const {
  return {std::make_shared<LinearExtrudeNode>(*this, options), {}};
}

Shape Shape::with_record(const Transform& record) const {
  if (dim() == Dim::Two) require_planar(record.matrix(), "this step");
  return {node_, record};
}

Shape Shape::translated(Vec3 d) const {
  return with_record(record_.translated(d));
}
Shape Shape::rotated(const Quat& q) const {
  return with_record(record_.rotated(q));
}
Shape Shape::rotated_about(const Quat& q, Vec3 pivot) const {
  return with_record(record_.rotated_about(q, pivot));
}
Shape Shape::scaled(Vec3 k) const {
  return with_record(record_.scaled(k));
}
Shape Shape::with_center(Vec3 c) const {
  return with_record(record_.with_center(c));
}

Shape Shape::then(const Step& step) const {
  if (auto r = record_.then(step)) return with_record(*r);
  const Mat4 m = step.to_matrix();
  if (dim() == Dim::Two) require_planar(m, "this step");
  return {std::make_shared<MatrixNode>(*this, m), {}};
}

Shape Shape::placed(const Affine& a) const {
  Shape s = *this;
  for (const Step& step : a.steps()) s = s.then(step);
  return s;
}

Dim Shape::dim() const {
  return node_->dim();
}
std::string Shape::kind() const {
  return node_->kind();
}

std::string Shape::describe() const {
  const AxisAngle aa = record_.axis_angle();
  std::string s = kind() + " @ t=" + to_string(record_.translation()) + " rot " +
                  format_number(aa.degrees) + "° about " + to_string(aa.axis);
  if (record_.scale() != Vec3{1, 1, 1}) s += " scale " + to_string(record_.scale());
  if (record_.center() != Vec3{}) s += " center " + to_string(record_.center());
  return s;
}

// ---- evaluation ---------------------------------------------------------------

Mesh to_mesh(const Shape& s) {
  if (s.dim() != Dim::Three)
    fail(ErrorCode::InvalidArgument, s.kind() + " is 2D; extrude it to get a solid");
  return transformed(s.node().mesh(), s.transform().matrix());
}

Polygon2 to_polygon(const Shape& s) {
  if (s.dim() != Dim::Two) fail(ErrorCode::InvalidArgument, s.kind() + " is 3D, not 2D");
  return transformed(s.node().polygon(), s.transform().matrix());
}

}  // namespace versor
