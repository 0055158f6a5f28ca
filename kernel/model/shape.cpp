// Shapes (versor/shape.h): the factories that make nodes, record steps and
// attributes, descriptions.
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/shape.h>
#include <versor/text.h>

#include <algorithm>
#include <cmath>

#include <versor/clip.h>

#include "csg/minkowski.h"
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

std::string res_text(int segments) {
  return " fn=" + std::to_string(segments);
}

}  // namespace

Shape::Shape(std::shared_ptr<const Node> node, const Transform& record)
    : node_(std::move(node)), record_(record) {}

// The primitives are made through shared_primitive (model/node.h): placing
// a thousand copies of one sphere holds one mesh.
Shape Shape::cube(Vec3 size, bool center) {
  return {shared_primitive(primitive_key("cube", {size.x, size.y, size.z, center ? 1.0 : 0.0}),
                           [&] {
                             return std::make_shared<MeshNode>(
                                 "cube " + dims(size) + (center ? " centered" : ""),
                                 cube_mesh(size, center), true, cube_faces());
                           }),
          {}};
}

Shape Shape::sphere(double r, const Resolution& res) {
  const int n = circle_segments(r, res);
  return {shared_primitive(primitive_key("sphere", {r, double(n)}),
                           [&] {
                             return std::make_shared<MeshNode>(
                                 "sphere r=" + format_number(r) + res_text(n), sphere_mesh(r, n),
                                 true);
                           }),
          {}};
}

Shape Shape::cylinder(double h, double r1, double r2, const Resolution& res, bool center) {
  const int n = circle_segments(std::max(r1, r2), res);
  return {shared_primitive(primitive_key("cylinder", {h, r1, r2, double(n), center ? 1.0 : 0.0}),
                           [&] {
                             std::string kind = "cylinder h=" + format_number(h) +
                                                (r1 == r2 ? " r=" + format_number(r1)
                                                          : " r1=" + format_number(r1) +
                                                                " r2=" + format_number(r2)) +
                                                res_text(n) + (center ? " centered" : "");
                             return std::make_shared<MeshNode>(
                                 std::move(kind), cylinder_mesh(h, r1, r2, n, center), true,
                                 r1 > 0 && r2 > 0 ? cylinder_faces(n) : PlanarFaces{});
                           }),
          {}};
}

Shape Shape::torus(double R, double r, const Resolution& res) {
  const int major = circle_segments(R + r, res), minor = circle_segments(r, res);
  return {shared_primitive(primitive_key("torus", {R, r, double(major), double(minor)}),
                           [&] {
                             return std::make_shared<MeshNode>(
                                 "torus R=" + format_number(R) + " r=" + format_number(r) +
                                     " fn=" + std::to_string(major) + "×" + std::to_string(minor),
                                 torus_mesh(R, r, major, minor), true);
                           }),
          {}};
}

Shape Shape::polyhedron(const std::vector<Vec3>& points,
                        const std::vector<std::vector<std::uint32_t>>& faces,
                        const Budget& budget) {
  Mesh m = polyhedron_mesh(points, faces, budget);
  return {std::make_shared<MeshNode>("polyhedron " + std::to_string(points.size()) + " points " +
                                         std::to_string(faces.size()) + " faces",
                                     std::move(m)),
          {}};
}

Shape Shape::from_mesh(Mesh mesh, const std::string& name) {
  validate_solid(mesh, name);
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

Shape Shape::polygon(const Polygon2& p, const Budget& budget) {
  if (p.rings.empty()) fail(ErrorCode::Geometry, "polygon has no points");
  Polygon2 n = normalized(p, budget);
  std::string kind = "polygon " + std::to_string(point_count(n)) + " points" +
                     (n.rings.size() > 1 ? " " + std::to_string(n.rings.size()) + " rings" : "");
  return {std::make_shared<PolygonNode>(std::move(kind), std::move(n)), {}};
}

Shape Shape::text(const TextLayout& layout) {
  TextOutlines t = text_outlines(layout);
  std::string kind = "text \"" +
                     (layout.text.size() > 40 ? layout.text.substr(0, 40) + "..." : layout.text) +
                     "\" (" + t.family + ")";
  return {std::make_shared<PolygonNode>(std::move(kind), boolean2d(t.glyphs, BoolOp::Union)), {}};
}

Shape Shape::outline(const std::vector<Polygon2>& polygons, const std::string& name) {
  Polygon2 p = boolean2d(polygons, BoolOp::Union);
  if (p.rings.empty()) fail(ErrorCode::Geometry, name + ": no closed outline in the drawing");
  return {std::make_shared<PolygonNode>("import " + name, std::move(p)), {}};
}

Shape Shape::linear_extrude(const LinearExtrude& o, const Budget& budget) const {
  if (dim() != Dim::Two)
    fail(ErrorCode::InvalidArgument, "linear_extrude needs a 2D shape, got " + kind());
  std::string kind = "linear_extrude h=" + format_number(o.height);
  if (o.twist != 0) kind += " twist=" + format_number(o.twist);
  if (o.scale.x != 1 || o.scale.y != 1) {
    kind += " scale=(" + format_number(o.scale.x) + ", " + format_number(o.scale.y) + ")";
  }
  kind += " of (" + describe() + ")";
  return {std::make_shared<MeshNode>(std::move(kind),
                                     versor::linear_extrude(to_polygon(*this, budget), o, budget)),
          {}};
}

Shape Shape::rotate_extrude(const RotateExtrude& o, const Budget& budget) const {
  if (dim() != Dim::Two)
    fail(ErrorCode::InvalidArgument, "rotate_extrude needs a 2D shape, got " + kind());
  std::string kind = "rotate_extrude";
  if (o.angle != 360) kind += " angle=" + format_number(o.angle);
  kind += " of (" + describe() + ")";
  return {std::make_shared<MeshNode>(std::move(kind),
                                     versor::rotate_extrude(to_polygon(*this, budget), o, budget)),
          {}};
}

Shape Shape::sweep(const std::vector<Vec3>& path, const Sweep& o, const Budget& budget) const {
  if (dim() != Dim::Two)
    fail(ErrorCode::InvalidArgument, "sweep needs a 2D profile, got " + kind());
  static constexpr const char* kinds[] = {"rmf", "frenet", "fixed"};
  std::string kind = std::string("sweep ") + kinds[static_cast<int>(o.frames)] + " along " +
                     std::to_string(path.size()) + " points" + (o.closed ? " closed" : "");
  if (o.twist != 0) kind += " twist=" + format_number(o.twist);
  kind += " of (" + describe() + ")";
  // Checked for self-intersection when made, so it is trusted.
  return {std::make_shared<MeshNode>(
              std::move(kind), versor::sweep(to_polygon(*this, budget), path, o, budget), true),
          {}};
}

Shape Shape::boolean(BoolOp op, const std::vector<Shape>& operands, const Budget& budget) {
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
    regions.push_back(to_polygon(s, budget));
  }
  return {std::make_shared<PolygonNode>(
              std::string(name_of(op)) + " of " + std::to_string(operands.size()) + " (2D)",
              boolean2d(regions, op)),
          {}};
}

Shape Shape::minkowski(const std::vector<Shape>& shapes, const Budget& budget) {
  if (shapes.empty()) fail(ErrorCode::InvalidArgument, "minkowski needs at least one shape");
  if (shapes.front().dim() == Dim::Two) {
    Polygon2 sum = to_polygon(shapes.front(), budget);
    for (std::size_t k = 1; k < shapes.size(); ++k) {
      if (shapes[k].dim() != Dim::Two) {
        fail(ErrorCode::InvalidArgument,
             "cannot mix 2D and 3D shapes in one minkowski (" + shapes[k].kind() + ")");
      }
      sum = minkowski2d(sum, to_polygon(shapes[k], budget));
    }
    return {std::make_shared<PolygonNode>(
                "minkowski of " + std::to_string(shapes.size()) + " shapes (2D)", std::move(sum)),
            {}};
  }
  std::vector<Mesh> meshes;
  std::vector<std::string> names;
  for (const Shape& s : shapes) {
    if (s.dim() != Dim::Three) {
      fail(ErrorCode::InvalidArgument,
           "cannot mix 2D and 3D shapes in one minkowski (" + s.kind() + ")");
    }
    meshes.push_back(to_mesh(s, budget));
    names.push_back(s.kind());
  }
  return {std::make_shared<MeshNode>("minkowski of " + std::to_string(shapes.size()) + " shapes",
                                     versor::minkowski(meshes, names, budget), true),
          {}};
}

Shape Shape::offset(Offset o, const Resolution& res, const Budget& budget) const {
  if (dim() != Dim::Two) fail(ErrorCode::InvalidArgument, "offset needs a 2D shape, got " + kind());
  if (o.join == Join::Round && o.segments == 0)
    o.segments = circle_segments(std::fabs(o.delta), res);
  const char* join = o.join == Join::Round ? "r" : o.join == Join::Miter ? "delta" : "chamfer";
  return {std::make_shared<PolygonNode>("offset " + std::string(join) + "=" +
                                            format_number(o.delta) + " of (" + describe() + ")",
                                        offset2d(to_polygon(*this, budget), o)),
          {}};
}

Shape Shape::mesh_operation(const std::string& what, Mesh m) const {
  validate_solid(m, what + " of " + kind());
  Shape s{std::make_shared<MeshNode>(what + " of (" + describe() + ")", std::move(m)), {}};
  s.color_ = color_;
  s.name_ = name_;
  return s;
}

Shape Shape::subdivided(const Subdivide& o, const Budget& budget) const {
  return mesh_operation(std::string(name_of(o.method)) + " subdivision",
                        subdivide(to_mesh(*this, budget), o, budget));
}

Shape Shape::decimated(const Decimate& o, const Budget& budget) const {
  return mesh_operation("decimation", decimate(to_mesh(*this, budget), o, budget));
}

Shape Shape::smoothed(const Smooth& o, const Budget& budget) const {
  return mesh_operation("smoothing", smooth(to_mesh(*this, budget), o, budget));
}

Shape Shape::repaired(const Repair& o, RepairReport* report, const Budget& budget) const {
  Repaired r = repair(to_mesh(*this, budget), o);
  if (report) *report = r.report;
  return mesh_operation("repair", std::move(r.mesh));
}

Shape Shape::hull(const std::vector<Shape>& shapes, const std::vector<Vec3>& points,
                  const Budget& budget) {
  // 2D shapes (and points in z = 0) give a 2D hull, as in OpenSCAD.
  const bool flat = !shapes.empty() &&
                    std::all_of(shapes.begin(), shapes.end(),
                                [](const Shape& s) { return s.dim() == Dim::Two; }) &&
                    std::all_of(points.begin(), points.end(), [](Vec3 p) { return p.z == 0; });
  if (flat) {
    std::vector<Vec2> all;
    for (Vec3 p : points) all.push_back({p.x, p.y});
    for (const Shape& s : shapes)
      for (const auto& ring : to_polygon(s, budget).rings)
        all.insert(all.end(), ring.begin(), ring.end());
    return {std::make_shared<PolygonNode>(
                "hull of " + std::to_string(shapes.size()) + " 2D shapes" +
                    (points.empty() ? "" : " and " + std::to_string(points.size()) + " points"),
                convex_hull_2d(all)),
            {}};
  }
  std::vector<Vec3> all = points;
  for (const Shape& s : shapes) {
    if (s.dim() == Dim::Two) {
      for (const auto& ring : to_polygon(s, budget).rings)
        for (Vec2 v : ring) all.push_back({v.x, v.y, 0});
    } else {
      const Mesh m = to_mesh(s, budget);
      all.insert(all.end(), m.vertices.begin(), m.vertices.end());
    }
  }
  Mesh m = convex_hull(all);
  return {std::make_shared<MeshNode>(
              "hull of " + std::to_string(shapes.size()) + " shapes" +
                  (points.empty() ? "" : " and " + std::to_string(points.size()) + " points"),
              std::move(m), true),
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
  // A new node: its site is the step's (the front end sets it), not this one's.
  Shape wrapped{std::make_shared<MatrixNode>(*this, m), {}};
  wrapped.color_ = color_;
  wrapped.name_ = name_;
  return wrapped;
}

Shape Shape::resized(Vec3 size, std::array<bool, 3> autosize, const Budget& budget) const {
  const int axes = dim() == Dim::Two ? 2 : 3;
  Vec3 extent;
  if (dim() == Dim::Two) {
    const Box2 b = bounds(to_polygon(*this, budget));
    extent = b.empty ? Vec3{} : Vec3{b.max.x - b.min.x, b.max.y - b.min.y, 0};
  } else {
    const Box b = bounds(to_mesh(*this, budget));
    extent = b.empty ? Vec3{} : b.max - b.min;
  }
  const char* names = "xyz";
  int largest = 0;
  for (int i = 0; i < axes; ++i) {
    if (!std::isfinite(size[i]) || size[i] < 0) {
      fail(ErrorCode::InvalidArgument, std::string("resize: the ") + names[i] +
                                           " size must be a number >= 0 (0 keeps it), got " +
                                           format_number(size[i]));
    }
    if (size[i] > 0 && !(extent[i] > 0)) {
      fail(ErrorCode::InvalidArgument, std::string("resize: the shape has no extent in ") +
                                           names[i] + ", so it cannot be resized to " +
                                           format_number(size[i]) + " there");
    }
    if (size[i] > size[largest]) largest = i;
  }
  Vec3 k{1, 1, 1};
  for (int i = 0; i < axes; ++i)
    if (size[i] > 0) k[i] = size[i] / extent[i];
  const double proportional = k[largest];
  for (int i = 0; i < axes; ++i)
    if (autosize[i] && size[i] == 0) k[i] = proportional;
  if (k == Vec3{1, 1, 1}) return *this;
  return then(Step::scale(k));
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

Shape Shape::placed(const Transform& r) const {
  if (record_.is_identity()) return with_record(r);  // the center alone does not move it
  // T(t) T(c) R S T(-c) as world steps: scale about c, rotate about c, translate.
  return then(Step::scale(r.scale(), r.center()))
      .then(Step::rotate(r.rotation(), r.center()))
      .then(Step::translate(r.translation()));
}

Shape Shape::with_site(std::string site) const {
  Shape s = *this;
  s.site_ = std::move(site);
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
  if (color_) s += " color " + to_hex(*color_);
  if (!name_.empty()) s += " name \"" + name_ + "\"";
  return s;
}

}  // namespace versor
