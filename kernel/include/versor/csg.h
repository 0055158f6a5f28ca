// Exact solids and the boolean operations on them (CGAL corefinement with
// exact constructions behind a pimpl: no CGAL type appears here).
//
// A Solid is a closed, outward-oriented triangle mesh whose coordinates are
// exact numbers. Booleans on Solids are exact, so chains of them stay valid;
// rounding happens once, in to_mesh(). Solids are immutable values that share
// their data, and may be shared between threads (Epeck objects may be since
// CGAL 5.4 when the rational type is GMPXX's mpq_class, as the build defines
// CGAL_USE_GMPXX: reference counts are atomic and a lazy value is made exact
// under std::call_once). Operations run under a Budget (versor/budget.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <versor/budget.h>
#include <versor/matrix.h>
#include <versor/mesh.h>
#include <versor/polygon.h>

namespace versor {

enum class BoolOp { Union, Difference, Intersection };
// "union", "difference", "intersection" (for messages and descriptions).
constexpr const char* name_of(BoolOp op) {
  return op == BoolOp::Union ? "union" : op == BoolOp::Difference ? "difference" : "intersection";
}

class Solid {
 public:
  Solid();  // empty
  // The mesh must be a closed, outward 2-manifold (Error(Geometry) otherwise).
  static Solid from_mesh(const Mesh& m);

  bool empty() const;
  std::size_t triangles() const;
  Box bounds() const;  // of the coordinates rounded to double
  // A point where parts of the solid meet at a point only (a union of
  // solids touching at a corner), which later booleans refuse; none when
  // there is none.
  std::optional<Vec3> pinch() const;
  // The plane patch of each face (maximal edge-connected sets of faces in
  // one plane), numbered from 0; faces in the order of from_mesh's triangles.
  const std::vector<std::uint32_t>& face_patches() const;
  // Coordinates rounded to the nearest double.
  Mesh to_mesh() const;
  // The same under a budget: a large result of the plane engine takes
  // seconds to cut into triangles, and the deadline is checked meanwhile.
  Mesh to_mesh(const Budget& budget) const;
  // Exact image under an affine map (its entries are taken as exact).
  Solid transformed(const Mat4& m) const;

  // Several solids with pairwise disjoint bounding boxes, as one: their
  // union, made without any corefinement.
  static Solid disjoint_union(const std::vector<Solid>& parts);

  struct Impl;
  explicit Solid(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

// One exact boolean operation. Throws Error(Geometry) when CGAL cannot
// produce a closed 2-manifold result (e.g. an operand intersects itself).
Solid boolean(const Solid& a, const Solid& b, BoolOp op, const Budget& budget = {});
// The same, but none when the result would not be a 2-manifold or would
// have parts meeting at a point only (operands that touch along an edge or
// at a point): in an n-ary union another order may still get there. Both
// refuse an operand with parts meeting at a point (Error(Geometry)): only a
// final result may have them.
std::optional<Solid> try_boolean(const Solid& a, const Solid& b, BoolOp op,
                                 const Budget& budget = {});

// N-ary operations, never evaluated left to right: operands whose bounding
// boxes touch no other are joined without corefinement; the rest are
// combined in a balanced tree ordered along a space-filling curve, so that
// near operands meet first. difference(first, rest) subtracts the union of
// the rest.
Solid unite_all(std::vector<Solid> operands, const Budget& budget = {});
Solid intersect_all(std::vector<Solid> operands, const Budget& budget = {});
Solid subtract_all(const Solid& from, std::vector<Solid> subtrahends, const Budget& budget = {});

// Convex hull of points (CGAL convex_hull_3); Error(Geometry) when the points
// are all coplanar (no volume).
Mesh convex_hull(const std::vector<Vec3>& points);
// Convex hull of points in the plane, one counter-clockwise ring without
// collinear corners; Error(Geometry) when they all lie on one line.
Polygon2 convex_hull_2d(const std::vector<Vec2>& points);

}  // namespace versor
