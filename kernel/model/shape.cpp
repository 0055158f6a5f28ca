#include <versor/context.h>
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/shape.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <new>

#include <versor/clip.h>

#include "csg/parallel.h"
#include "model/node.h"
#include "model/validate.h"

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

std::string res_text(int segments) {
  return " fn=" + std::to_string(segments);
}

}  // namespace

// ---- nodes ------------------------------------------------------------------

Solid MeshNode::solid() const {
  std::call_once(once_, [this] {
    Solid s = Solid::from_mesh(*mesh_);
    const SelfIntersections si = find_self_intersections(*mesh_);
    if (si.pairs > 0) {
      fail(ErrorCode::Geometry,
           kind_ + " intersects itself (" + std::to_string(si.pairs) +
               " pairs of triangles cross, first near " + to_string(si.sample) +
               "), so it has no inside a boolean could use; untangle it in a mesh tool "
               "(repair() welds and orients, it does not remove crossings)");
    }
    solid_ = std::move(s);
  });
  return *solid_;
}

BooleanNode::BooleanNode(BoolOp op, std::vector<Shape> operands)
    : op_(op), operands_(std::move(operands)) {
  if (operands_.empty()) fail(ErrorCode::InvalidArgument, "a boolean needs at least one shape");
  for (const Shape& s : operands_) {
    if (s.dim() != Dim::Three) {
      fail(ErrorCode::InvalidArgument,
           "cannot mix 2D and 3D shapes in one boolean (" + s.kind() + ")");
    }
  }
}

std::string BooleanNode::kind() const {
  return std::string(name_of(op_)) + " of " + std::to_string(operands_.size());
}

// A script's `a + b + c + d` is ((a + b) + c) + d: evaluated as written it
// is the left-to-right chain the plan exists to avoid. An operand that is an
// unplaced, not yet evaluated boolean of the same kind contributes its
// operands instead (a union's to a union, an intersection's to an
// intersection; a difference's first operand leads, and its subtrahends
// join ours, as do the operands of a union we subtract). Explicitly, without
// recursion, as chains can be thousands long.
std::vector<Shape> BooleanNode::flattened() const {
  std::vector<Shape> out;
  // (shape, whether it is this difference's leading operand)
  std::vector<std::pair<Shape, bool>> todo;
  for (std::size_t i = operands_.size(); i-- > 0;)
    todo.emplace_back(operands_[i], op_ == BoolOp::Difference && i == 0);
  while (!todo.empty()) {
    auto [s, lead] = std::move(todo.back());
    todo.pop_back();
    const auto* inner = dynamic_cast<const BooleanNode*>(&s.node());
    // (An evaluated one is kept whole, unless it has parts meeting at a
    // point only, which no later boolean takes.)
    const bool open = inner && s.transform().is_identity() && !s.color() && s.name().empty() &&
                      (!inner->evaluated_.load() || inner->result_->pinch());
    BoolOp want = op_;
    if (op_ == BoolOp::Difference) want = lead ? BoolOp::Difference : BoolOp::Union;
    if (!open || inner->op_ != want) {
      out.push_back(std::move(s));
      continue;
    }
    const auto& ops = inner->operands_;
    for (std::size_t i = ops.size(); i-- > 0;) todo.emplace_back(ops[i], lead && i == 0);
  }
  return out;
}

Solid BooleanNode::solid() const {
  std::call_once(once_, [this] {
    // An operand that repeats an earlier one (the same node with the same
    // record) is evaluated once and, as union and intersection are
    // idempotent, used once; a difference subtracting its first operand
    // again is empty.
    const std::vector<Shape> operands = flattened();
    std::vector<Shape> distinct;
    for (const Shape& s : operands) {
      const bool repeat = std::any_of(distinct.begin(), distinct.end(), [&](const Shape& d) {
        return &d.node() == &s.node() && d.transform() == s.transform();
      });
      if (!repeat) {
        distinct.push_back(s);
      } else if (op_ == BoolOp::Difference && &s.node() == &operands.front().node() &&
                 s.transform() == operands.front().transform()) {
        result_ = Solid();
        return;
      }
    }
    // Operands (exact placements, nested booleans) are independent.
    std::vector<Solid> parts(distinct.size());
    parallel_for(parts.size(), [&](std::size_t i) { parts[i] = to_solid(distinct[i]); });
    switch (op_) {
      case BoolOp::Union:
        result_ = unite_all(std::move(parts));
        break;
      case BoolOp::Intersection:
        result_ = intersect_all(std::move(parts));
        break;
      case BoolOp::Difference: {
        const Solid first = parts.front();
        parts.erase(parts.begin());
        result_ = subtract_all(first, std::move(parts));
        break;
      }
    }
    evaluated_ = true;
  });
  return *result_;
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
  return {std::make_shared<MeshNode>("cube " + dims(size) + (center ? " centered" : ""),
                                     cube_mesh(size, center)),
          {}};
}

Shape Shape::sphere(double r, const Resolution& res) {
  const int n = circle_segments(r, res);
  return {
      std::make_shared<MeshNode>("sphere r=" + format_number(r) + res_text(n), sphere_mesh(r, n)),
      {}};
}

Shape Shape::cylinder(double h, double r1, double r2, const Resolution& res, bool center) {
  const int n = circle_segments(std::max(r1, r2), res);
  std::string kind = "cylinder h=" + format_number(h) +
                     (r1 == r2 ? " r=" + format_number(r1)
                               : " r1=" + format_number(r1) + " r2=" + format_number(r2)) +
                     res_text(n) + (center ? " centered" : "");
  return {std::make_shared<MeshNode>(std::move(kind), cylinder_mesh(h, r1, r2, n, center)), {}};
}

Shape Shape::torus(double R, double r, const Resolution& res) {
  const int major = circle_segments(R + r, res), minor = circle_segments(r, res);
  return {
      std::make_shared<MeshNode>("torus R=" + format_number(R) + " r=" + format_number(r) +
                                     " fn=" + std::to_string(major) + "×" + std::to_string(minor),
                                 torus_mesh(R, r, major, minor)),
      {}};
}

Shape Shape::polyhedron(const std::vector<Vec3>& points,
                        const std::vector<std::vector<std::uint32_t>>& faces) {
  Mesh m = polyhedron_mesh(points, faces);
  return {std::make_shared<MeshNode>("polyhedron " + std::to_string(points.size()) + " points " +
                                         std::to_string(faces.size()) + " faces",
                                     std::move(m)),
          {}};
}

Shape Shape::from_mesh(Mesh mesh, const std::string& name) {
  const ManifoldReport r = check_manifold(mesh);
  if (!r.ok()) fail(ErrorCode::Geometry, name + " is not a closed solid: " + r.describe());
  const double v = volume(mesh);
  if (!(v > 0)) {
    fail(ErrorCode::Geometry,
         name + (v < 0 ? " is inside out (its faces wind inward)" : " is flat (zero volume)"));
  }
  std::string kind =
      "import " + name + " (" + std::to_string(mesh.triangles.size()) + " triangles)";
  return {std::make_shared<MeshNode>(std::move(kind), std::move(mesh)), {}};
}

Shape Shape::circle(double r, const Resolution& res, Vec2 center, Fit fit) {
  const int n = circle_segments(r, res);
  std::string kind =
      "circle r=" + format_number(r) + res_text(n) + (fit == Fit::Outer ? " outer" : "");
  return {std::make_shared<PolygonNode>(std::move(kind), circle_polygon(r, n, fit)),
          Transform().translated({center.x, center.y, 0})};
}

Shape Shape::square(Vec2 size, bool center) {
  return {std::make_shared<PolygonNode>("square " + format_number(size.x) + "×" +
                                            format_number(size.y) + (center ? " centered" : ""),
                                        square_polygon(size, center)),
          {}};
}

Shape Shape::polygon(const Polygon2& p) {
  if (p.rings.empty()) fail(ErrorCode::Geometry, "polygon has no points");
  Polygon2 n = normalized(p);
  std::string kind = "polygon " + std::to_string(point_count(n)) + " points" +
                     (n.rings.size() > 1 ? " " + std::to_string(n.rings.size()) + " rings" : "");
  return {std::make_shared<PolygonNode>(std::move(kind), std::move(n)), {}};
}

Shape Shape::linear_extrude(const LinearExtrude& o) const {
  if (dim() != Dim::Two)
    fail(ErrorCode::InvalidArgument, "linear_extrude needs a 2D shape, got " + kind());
  std::string kind = "linear_extrude h=" + format_number(o.height);
  if (o.twist != 0) kind += " twist=" + format_number(o.twist);
  if (o.scale.x != 1 || o.scale.y != 1) {
    kind += " scale=(" + format_number(o.scale.x) + ", " + format_number(o.scale.y) + ")";
  }
  kind += " of (" + describe() + ")";
  return {std::make_shared<MeshNode>(std::move(kind), versor::linear_extrude(to_polygon(*this), o)),
          {}};
}

Shape Shape::rotate_extrude(const RotateExtrude& o) const {
  if (dim() != Dim::Two)
    fail(ErrorCode::InvalidArgument, "rotate_extrude needs a 2D shape, got " + kind());
  std::string kind = "rotate_extrude";
  if (o.angle != 360) kind += " angle=" + format_number(o.angle);
  kind += " of (" + describe() + ")";
  return {std::make_shared<MeshNode>(std::move(kind), versor::rotate_extrude(to_polygon(*this), o)),
          {}};
}

Shape Shape::boolean(BoolOp op, const std::vector<Shape>& operands) {
  if (operands.size() == 1) return operands.front();
  const bool flat = !operands.empty() && operands.front().dim() == Dim::Two;
  if (!flat) return {std::make_shared<BooleanNode>(op, operands), {}};
  // 2D: Clipper on the placed polygons, at once (cheap, and errors land here).
  std::vector<Polygon2> regions;
  for (const Shape& s : operands) {
    if (s.dim() != Dim::Two) {
      fail(ErrorCode::InvalidArgument,
           "cannot mix 2D and 3D shapes in one boolean (" + s.kind() + ")");
    }
    regions.push_back(to_polygon(s));
  }
  return {std::make_shared<PolygonNode>(
              std::string(name_of(op)) + " of " + std::to_string(operands.size()) + " (2D)",
              boolean2d(regions, op)),
          {}};
}

namespace {

// The sums of every point of `a` with every point of `b`.
std::vector<Vec3> pairwise_sums(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::vector<Vec3> out;
  out.reserve(a.size() * b.size());
  for (const Vec3& p : a)
    for (const Vec3& q : b) out.push_back(p + q);
  return out;
}

// Convex exactly when the hull adds no volume (to 1e-9 relative).
bool is_convex(const Mesh& m, const Mesh& hull) {
  const double v = volume(m), hv = volume(hull);
  return std::fabs(hv - v) <= 1e-9 * std::max(1.0, std::fabs(hv));
}

std::vector<Vec3> corners_of(const Mesh& m, const Triangle& t) {
  return {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
}

// A ⊕ C for a closed A and a convex C is (A + c) ∪ ⋃ hull(f ⊕ C) over the
// triangles f of A, for any point c of C: a point a + b of the sum either
// lies in A + c, or the segment from a + b - c to a crosses the boundary of
// A in some face f at a', and a + b = a' + (a point of the segment from c
// to b, which is in C). The union is exact (unite_all).
Mesh sum_with_convex(const Mesh& a, const std::vector<Vec3>& convex) {
  const Vec3 c = convex.front();
  std::vector<Solid> pieces;
  pieces.reserve(a.triangles.size() + 1);
  pieces.push_back(Solid::from_mesh(transformed(a, Mat4::translation(c))));
  for (const Triangle& t : a.triangles) {
    poll();
    pieces.push_back(Solid::from_mesh(convex_hull(pairwise_sums(corners_of(a, t), convex))));
  }
  return unite_all(std::move(pieces)).to_mesh();
}

}  // namespace

Shape Shape::minkowski(const std::vector<Shape>& shapes) {
  if (shapes.empty()) fail(ErrorCode::InvalidArgument, "minkowski needs at least one shape");
  if (shapes.front().dim() == Dim::Two) {
    Polygon2 sum = to_polygon(shapes.front());
    for (std::size_t k = 1; k < shapes.size(); ++k) {
      if (shapes[k].dim() != Dim::Two) {
        fail(ErrorCode::InvalidArgument,
             "cannot mix 2D and 3D shapes in one minkowski (" + shapes[k].kind() + ")");
      }
      sum = minkowski2d(sum, to_polygon(shapes[k]));
    }
    return {std::make_shared<PolygonNode>(
                "minkowski of " + std::to_string(shapes.size()) + " shapes (2D)", std::move(sum)),
            {}};
  }
  // Convex operands sum to one convex set (the hull of the vertex sums); at
  // most one operand may be non-convex.
  std::vector<Vec3> convex{{0, 0, 0}};
  std::optional<Mesh> other;
  std::string other_kind;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Shape& s = shapes[k];
    if (s.dim() != Dim::Three) {
      fail(ErrorCode::InvalidArgument,
           "cannot mix 2D and 3D shapes in one minkowski (" + s.kind() + ")");
    }
    Mesh m = to_mesh(s);
    const Mesh h = convex_hull(m.vertices);
    if (is_convex(m, h)) {
      convex = convex_hull(pairwise_sums(convex, h.vertices)).vertices;
    } else if (!other) {
      other = std::move(m);
      other_kind = s.kind();
    } else {
      // Summing two non-convex solids means uniting thousands of pieces that
      // touch each other along edges and at points, where CGAL's
      // corefinement can loop forever (seen in append_patches_to_triangle_
      // mesh): refused until the sum avoids such contacts.
      fail(ErrorCode::Geometry, "minkowski: operands " + other_kind + " and " + s.kind() +
                                    " (operand " + std::to_string(k + 1) +
                                    ") are both non-convex; at most one operand may be");
    }
  }
  const std::string kind = "minkowski of " + std::to_string(shapes.size()) + " shapes";
  if (!other) return {std::make_shared<MeshNode>(kind, convex_hull(convex)), {}};
  if (convex.size() == 1) return {std::make_shared<MeshNode>(kind, *other), {}};  // A ⊕ {0}
  return {std::make_shared<MeshNode>(kind, sum_with_convex(*other, convex)), {}};
}

Shape Shape::offset(const Offset& o) const {
  if (dim() != Dim::Two) fail(ErrorCode::InvalidArgument, "offset needs a 2D shape, got " + kind());
  const char* join = o.join == Join::Round ? "r" : o.join == Join::Miter ? "delta" : "chamfer";
  return {std::make_shared<PolygonNode>("offset " + std::string(join) + "=" +
                                            format_number(o.delta) + " of (" + describe() + ")",
                                        offset2d(to_polygon(*this), o)),
          {}};
}

Shape Shape::hull(const std::vector<Shape>& shapes, const std::vector<Vec3>& points) {
  std::vector<Vec3> all = points;
  for (const Shape& s : shapes) {
    if (s.dim() == Dim::Two) {
      for (const auto& ring : to_polygon(s).rings)
        for (Vec2 v : ring) all.push_back({v.x, v.y, 0});
    } else {
      const Mesh m = to_mesh(s);
      all.insert(all.end(), m.vertices.begin(), m.vertices.end());
    }
  }
  Mesh m = convex_hull(all);
  return {std::make_shared<MeshNode>(
              "hull of " + std::to_string(shapes.size()) + " shapes" +
                  (points.empty() ? "" : " and " + std::to_string(points.size()) + " points"),
              std::move(m)),
          {}};
}

Shape Shape::with_record(const Transform& record) const {
  if (dim() == Dim::Two) require_planar(record.matrix(), "this step");
  Shape s = *this;
  s.record_ = record;
  return s;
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
  Shape wrapped{std::make_shared<MatrixNode>(*this, m), {}};
  wrapped.color_ = color_;
  wrapped.name_ = name_;
  return wrapped;
}

Shape Shape::mirrored(Vec3 n) const {
  return then(Step::matrix(Mat4::reflection(n)));
}

Shape Shape::multmatrix(const Affine& a) const {
  const double det = a.matrix().determinant3();
  if (!(std::fabs(det) > 1e-300)) {
    fail(ErrorCode::InvalidArgument, "multmatrix: the matrix is singular (determinant " +
                                         format_number(det) + "), so the image would be flat");
  }
  return placed(a);
}

Shape Shape::with_color(const Color& c) const {
  Shape s = *this;
  s.color_ = checked_color(c.r, c.g, c.b, c.a);
  return s;
}

Shape Shape::with_name(std::string name) const {
  Shape s = *this;
  s.name_ = std::move(name);
  return s;
}

Shape Shape::placed(const Affine& a) const {
  Shape s = *this;
  for (const Step& step : a.steps()) s = s.then(step);
  return s;
}

const std::string& Shape::site() const {
  return node_->site();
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
  if (color_) s += " color " + to_hex(*color_);
  if (!name_.empty()) s += " name \"" + name_ + "\"";
  return s;
}

// ---- evaluation ---------------------------------------------------------------

namespace {

// Runs f; an Error without a site gets the site of the node that failed, so
// that a failure found at export names the script line that made the shape.
template <class F>
auto at_site(const Node& n, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error& e) {
    if (!e.site().empty() || n.site().empty()) throw;
    throw Error(e.code(), e.what(), n.site());
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    // A library's own exception (CGAL's preconditions, ...): still one Error.
    throw Error(ErrorCode::Geometry, n.kind() + " failed: " + e.what(), n.site());
  }
}

}  // namespace

Mesh to_mesh(const Shape& s) {
  if (s.dim() != Dim::Three)
    fail(ErrorCode::InvalidArgument, s.kind() + " is 2D; extrude it to get a solid");
  return transformed(at_site(s.node(), [&] { return s.node().mesh(); }), s.transform().matrix());
}

namespace {

// Whether each coordinate of the image depends on one coordinate only.
bool axis_aligned(const Mat4& m) {
  for (int i = 0; i < 3; ++i) {
    int terms = 0;
    for (int j = 0; j < 3; ++j) terms += m.m[i][j] != 0;
    if (terms != 1) return false;
  }
  return true;
}

// Whether every patch of `exact` covering more than 1/16 of the surface lies
// in one patch of `rounded` (both per face of `m`, in its triangle order).
bool keeps_large_faces_flat(const Mesh& m, const std::vector<std::uint32_t>& exact,
                            const std::vector<std::uint32_t>& rounded) {
  if (exact.size() != m.triangles.size() || rounded.size() != exact.size()) return false;
  std::uint32_t count = 0;
  for (const std::uint32_t id : exact) count = std::max(count, id + 1);
  std::vector<double> patch_area(count, 0);
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> image(count, kNone);
  std::vector<char> bent(count, 0);
  double total = 0;
  for (std::size_t f = 0; f < exact.size(); ++f) {
    const Triangle& t = m.triangles[f];
    const double a =
        norm(cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]])) / 2;
    total += a;
    patch_area[exact[f]] += a;
    std::uint32_t& to = image[exact[f]];
    if (to == kNone) to = rounded[f];
    if (to != rounded[f]) bent[exact[f]] = 1;
  }
  for (std::uint32_t p = 0; p < count; ++p)
    if (bent[p] && patch_area[p] > total / 16) return false;
  return true;
}

}  // namespace

Solid to_solid(const Shape& s) {
  if (s.dim() != Dim::Three)
    fail(ErrorCode::InvalidArgument, s.kind() + " is 2D; extrude it to get a solid");
  const Solid own = at_site(s.node(), [&] { return s.node().solid(); });
  if (s.transform().is_identity()) return own;
  const Mat4 m = s.transform().matrix();
  const auto* leaf = dynamic_cast<const MeshNode*>(&s.node());
  if (leaf && axis_aligned(m)) {
    // A primitive moved, scaled or turned by quarter turns is placed at the
    // nearest doubles, as it would be exported on its own, unless that bends
    // one of its large flat faces or makes it self-intersect (or a face
    // degenerate). Booleans on 53-bit coordinates cost about half as much as
    // on the longer exact images (bench/run plate_holes, sphere_grid).
    // Other maps keep the exact image: a turned box's faces stay flat, and
    // slivers between slightly turned solids keep the shapes the float
    // rounding at export is known to repair.
    try {
      Mesh placed = transformed(leaf->mesh(), m);
      Solid rounded = Solid::from_mesh(placed);
      if (keeps_large_faces_flat(placed, own.face_patches(), rounded.face_patches()) &&
          find_self_intersections(placed).pairs == 0)
        return rounded;
    } catch (const Error&) {
      // rounding broke it: the exact image below
    }
  }
  // The record of a boolean result is applied exactly, so nested booleans
  // never round in between.
  return own.transformed(m);
}

Polygon2 to_polygon(const Shape& s) {
  if (s.dim() != Dim::Two) fail(ErrorCode::InvalidArgument, s.kind() + " is 3D, not 2D");
  return transformed(at_site(s.node(), [&] { return s.node().polygon(); }), s.transform().matrix());
}

}  // namespace versor
