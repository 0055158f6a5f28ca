// Shapes: immutable values, a node of the shape tree plus a transform record.
//
// Copying a Shape is cheap (shared structure). Every operation returns a new
// Shape and leaves the old one unchanged. Booleans are evaluated lazily, when
// a mesh is asked for (eval.h); operations that need their operands' geometry
// at once (2D booleans, hulls, minkowski sums, offsets, extrusions) take the
// budget to evaluate them under (versor/budget.h; the default limits nothing).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <versor/affine.h>
#include <versor/budget.h>
#include <versor/clip.h>
#include <versor/color.h>
#include <versor/csg.h>
#include <versor/geometry.h>
#include <versor/meshops.h>
#include <versor/sweep.h>
#include <versor/transform.h>

namespace versor {

struct TextLayout;  // versor/text.h

enum class Dim { Two = 2, Three = 3 };

class Node;  // model/node.h: private

class Shape {
 public:
  // @name 3D primitives (parameters are validated here: a bad one throws)
  static Shape cube(Vec3 size, bool center = false);
  static Shape sphere(double r, const Resolution& res = {});
  static Shape cylinder(double h, double r1, double r2, const Resolution& res = {},
                        bool center = false);
  // Segments: around the axis from R + r, around the tube from r.
  static Shape torus(double R, double r, const Resolution& res = {});
  // 0-based indices; see polyhedron_mesh for the validation (under the budget).
  static Shape polyhedron(const std::vector<Vec3>& points,
                          const std::vector<std::vector<std::uint32_t>>& faces,
                          const Budget& budget = {});
  // An imported mesh; it must be a closed, outward-oriented 2-manifold.
  // `name` (the file) appears in messages and in kind().
  static Shape from_mesh(Mesh mesh, const std::string& name);

  // @name 2D primitives (in the z = 0 plane)
  // The circle's record starts translated to `center`, so rotate() spins it
  // about its own center, as in the origin paper.
  static Shape circle(double r, const Resolution& res = {}, Vec2 center = {}, Fit fit = Fit::Inner);
  static Shape square(Vec2 size, bool center = false);
  // Rings normalised (outer counter-clockwise, holes clockwise); crossing or
  // touching rings are an error (checked under the budget).
  static Shape polygon(const Polygon2& p, const Budget& budget = {});
  // text(): the glyphs of text_outlines (versor/text.h), united.
  static Shape text(const TextLayout& layout);
  // A 2D shape of drawn outlines (an SVG's elements, a DXF's rings): the
  // union of the polygons, each even-odd; `name` is the file, for messages.
  static Shape outline(const std::vector<Polygon2>& polygons, const std::string& name);

  // @name 2D -> 3D. The 2D shape's record is applied first; the solid's own
  // record starts fresh.
  Shape linear_extrude(const LinearExtrude& options, const Budget& budget = {}) const;
  Shape rotate_extrude(const RotateExtrude& options, const Budget& budget = {}) const;
  // The 2D shape swept along a path (sweep.h), its record applied first.
  Shape sweep(const std::vector<Vec3>& path, const Sweep& options, const Budget& budget = {}) const;

  // @name Booleans, hulls, offsets
  // Union and intersection of all operands; difference: the first minus the
  // rest. All operands 3D (evaluated exactly, when a mesh is asked for:
  // csg.h) or all 2D (Clipper, at once: clip.h).
  static Shape boolean(BoolOp op, const std::vector<Shape>& operands, const Budget& budget = {});
  // Convex hull of shapes (their vertices) and extra points.
  static Shape hull(const std::vector<Shape>& shapes, const std::vector<Vec3>& points = {},
                    const Budget& budget = {});
  // Minkowski sum of 3D shapes: convex operands through the hull of their
  // vertex sums; one non-convex operand A with the convex rest C as
  // (A + c) ∪ ⋃ hull(f ⊕ C) over A's triangles, united exactly. Two
  // non-convex operands are an error naming them.
  static Shape minkowski(const std::vector<Shape>& shapes, const Budget& budget = {});
  // A 2D shape grown (delta > 0) or shrunk by |delta| (clip.h). Round joins
  // with o.segments = 0 get the segments of a circle of radius |delta| at
  // `res` (circle_segments).
  Shape offset(Offset o, const Resolution& res = {}, const Budget& budget = {}) const;

  // @name Mesh operations (meshops.h) on the shape's solid as placed: a new
  // solid with a fresh record that keeps the colour and name (it is still
  // the same part). Errors name the operation and the shape.
  Shape subdivided(const Subdivide& options, const Budget& budget = {}) const;
  Shape decimated(const Decimate& options, const Budget& budget = {}) const;
  Shape smoothed(const Smooth& options, const Budget& budget = {}) const;
  // What repair() changed goes to `report` when one is given.
  Shape repaired(const Repair& options, RepairReport* report = nullptr,
                 const Budget& budget = {}) const;

  // @name Record steps (see transform.h for the rules)
  Shape translated(Vec3 d) const;
  Shape rotated(const Quat& q) const;  // about the record's center as placed
  Shape rotated_about(const Quat& q, Vec3 pivot) const;
  Shape scaled(Vec3 k) const;  // own frame, about the center; k > 0
  Shape with_center(Vec3 c) const;
  // A world-frame step. When the record cannot hold it, the shape is wrapped
  // in a matrix node and a fresh record starts above it: nothing is lost.
  Shape then(const Step& step) const;
  // The shape under an explicit matrix or the matrix stack: its steps in order.
  Shape placed(const Affine& a) const;
  // The shape moved by a record (keyframes.h): r.matrix() after the shape's
  // own record. A shape whose record does not move it takes r itself, so a
  // part placed by k.at(t) carries exactly the interpolated record.
  Shape placed(const Transform& r) const;
  // Reflection in the plane through the origin with this normal (nonzero).
  Shape mirrored(Vec3 normal) const;
  // Any affine map with a nonzero determinant (a flat image has no volume),
  // its steps replayed as placed() does.
  Shape multmatrix(const Affine& a) const;
  // OpenSCAD's projection of a solid: its shadow on z = 0 (the union of its
  // faces projected), or with `cut` its section by the plane z = 0; a 2D shape.
  Shape projection(bool cut, const Budget& budget = {}) const;
  // OpenSCAD's resize: scaled about the origin (a world-frame step) so that
  // its bounding box has `size`. A 0 keeps that extent, or, where `autosize`
  // is set, scales it by the factor of the largest size given (auto = keep
  // proportions). A 2D shape ignores z. Evaluates the shape for its bounds.
  Shape resized(Vec3 size, std::array<bool, 3> autosize, const Budget& budget = {}) const;

  // @name Attributes: kept by transforms, dropped by booleans and other
  // operations that make a new solid from several shapes.
  Shape with_color(const Color& c) const;
  Shape with_name(std::string name) const;
  const std::optional<Color>& color() const { return color_; }
  const std::string& name() const { return name_; }
  // Where a script made the shape ("file.lua:7"), for messages about it
  // found later (evaluation, export: eval.h). A front end sets it on each
  // shape an operation makes (one without a site); record steps and
  // attributes keep it, and it takes no part in ==.
  Shape with_site(std::string site) const;
  const std::string& site() const { return site_; }

  // @name Inspection
  Dim dim() const;
  const Transform& transform() const { return record_; }
  std::string kind() const;      // "cube 10×20×30", "circle r=5 fn=64", ...
  std::string describe() const;  // kind plus the record, for people
  const Node& node() const { return *node_; }
  // The same node under the same record and attributes (not geometric
  // equality: two separately made cubes differ).
  friend bool operator==(const Shape& a, const Shape& b) {
    return a.node_ == b.node_ && a.record_ == b.record_ && a.color_ == b.color_ &&
           a.name_ == b.name_;
  }

 private:
  Shape(std::shared_ptr<const Node> node, const Transform& record);
  Shape with_record(const Transform& record) const;
  // The result of a mesh operation called `what` on this shape, checked.
  Shape mesh_operation(const std::string& what, Mesh m) const;

  friend class BooleanNode;  // lets go of results only it holds

  std::shared_ptr<const Node> node_;
  Transform record_;
  std::optional<Color> color_;
  std::string name_;
  std::string site_;
};

// The memory the shapes of one script hold (their leaves' meshes and the
// nodes of their trees), against a limit. A front end makes one a run and
// installs it, with a GeometryScope, on the thread that runs the script:
// a shape made there beyond the limit throws Error(Limit) naming `hint`.
struct GeometryMemory {
  std::atomic<std::size_t> used{0};
  std::size_t limit = SIZE_MAX;
  std::string hint;  // "raise it with --max-geometry"
  // Called once before a shape is refused, on the thread that makes it: a
  // front end frees what its garbage still holds.
  std::function<void()> reclaim;
  // Bytes of boolean results computed since the front end last looked. They
  // are not counted in `used` (a result is made at evaluation, not by the
  // call that made the shape), but a front end with a garbage collector
  // should collect at their pace: a result held only by an evaluated boolean
  // is let go of once no garbage holds its shape (BooleanNode).
  std::atomic<std::size_t> made{0};
};

class GeometryScope {
 public:
  explicit GeometryScope(std::shared_ptr<GeometryMemory> memory);
  ~GeometryScope();
  GeometryScope(const GeometryScope&) = delete;
  GeometryScope& operator=(const GeometryScope&) = delete;

 private:
  std::shared_ptr<GeometryMemory> saved_;
};

}  // namespace versor
