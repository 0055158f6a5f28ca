// The shape tree's nodes (private to the kernel). A node holds geometry in
// its own frame; the Shape holding it adds the record. Primitives,
// extrusions, hulls, 2D operations and minkowski sums are built when the
// node is made, so a bad parameter is reported by the call that made it;
// BooleanNode and MatrixNode work at evaluation (model/node.cpp).
#pragma once

#include <atomic>
#include <functional>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <versor/budget.h>
#include <versor/csg.h>
#include <versor/error.h>
#include <versor/geometry.h>
#include <versor/shape.h>

namespace versor {

// Geometry is asked for under the evaluation's budget (versor/budget.h),
// which a node hands on to everything it evaluates.
class Node {
 public:
  virtual ~Node();  // gives back what charge() counted
  virtual Dim dim() const = 0;
  virtual std::string kind() const = 0;
  virtual Mesh mesh(const Budget&) const {
    fail(ErrorCode::InvalidArgument, kind() + " is 2D; extrude it to get a solid");
  }
  virtual Polygon2 polygon(const Budget&) const {
    fail(ErrorCode::InvalidArgument, kind() + " is 3D, not 2D");
  }
  // The exact solid in the node's frame; booleans compute it, others convert mesh().
  virtual Solid solid(const Budget& budget) const { return Solid::from_mesh(mesh(budget)); }

 protected:
  // Counts `bytes` against the geometry memory installed on this thread
  // (GeometryScope, shape.h), if any; throws Error(Limit) naming `what` when
  // they would pass its limit.
  void charge(std::size_t bytes, const char* what);
  // The geometry memory charge() counted against, if any.
  GeometryMemory* account() const { return account_.get(); }

 private:
  std::shared_ptr<GeometryMemory> account_;
  std::size_t charged_ = 0;
};

// A solid: primitives, extrusions, polyhedra, imported meshes. `trusted`
// says it cannot intersect itself by construction (the primitives, hulls,
// boolean results); any other mesh is checked once before a boolean uses it.
class MeshNode final : public Node {
 public:
  MeshNode(std::string kind, Mesh mesh, bool trusted = false, PlanarFaces faces = {})
      : kind_(std::move(kind)),
        mesh_(std::make_shared<const Mesh>(std::move(mesh))),
        trusted_(trusted),
        faces_(std::move(faces)) {
    std::size_t bytes = sizeof(*this) + mesh_->vertices.capacity() * sizeof(Vec3) +
                        mesh_->triangles.capacity() * sizeof(Triangle);
    for (const auto& f : faces_) bytes += f.capacity() * sizeof(f[0]);
    charge(bytes, "this solid");
  }
  Dim dim() const override { return Dim::Three; }
  std::string kind() const override { return kind_; }
  Mesh mesh(const Budget&) const override { return *mesh_; }
  // Checked and converted once, however often it is placed; a mesh that
  // intersects itself has no inside to combine.
  Solid solid(const Budget&) const override;
  // The same check; the mesh itself (for the plane engine, which snaps it
  // where it is placed).
  const Mesh& checked_mesh(const Budget& budget) const;
  // The mesh as made, not checked (for what placing a copy of it costs).
  const Mesh& unchecked_mesh() const { return *mesh_; }
  // Its faces as planar polygons, three at each corner (geometry.h), or
  // none.
  const PlanarFaces& planar_faces() const { return faces_; }

 private:
  std::string kind_;
  std::shared_ptr<const Mesh> mesh_;
  bool trusted_;
  PlanarFaces faces_;
  mutable std::once_flag once_;
  mutable std::optional<Solid> solid_;
};

// A region of the plane: circle, square, polygon (normalized).
class PolygonNode final : public Node {
 public:
  PolygonNode(std::string kind, Polygon2 polygon)
      : kind_(std::move(kind)), polygon_(std::move(polygon)) {}
  Dim dim() const override { return Dim::Two; }
  std::string kind() const override { return kind_; }
  Polygon2 polygon(const Budget&) const override { return polygon_; }

 private:
  std::string kind_;
  Polygon2 polygon_;
};

// A 3D boolean of shapes; the exact result is computed once and kept.
class BooleanNode final : public Node {
 public:
  BooleanNode(BoolOp op, std::vector<Shape> operands);
  // Without recursion: `s = s + x` a million times is a million-deep chain.
  ~BooleanNode() override;
  Dim dim() const override { return Dim::Three; }
  std::string kind() const override;
  Mesh mesh(const Budget& budget) const override { return solid(budget).to_mesh(budget); }
  // Computed under the budget of the first evaluation that asks (a limit
  // that stops it leaves it to be computed again), by the budget's engine,
  // and kept while anyone could ask for it again.
  Solid solid(const Budget& budget) const override;
  // The result, if it is kept.
  std::optional<Solid> kept() const;
  const std::vector<Shape>& operands() const { return operands_; }

 private:
  friend class PlaneTree;
  // Lets go of the results of booleans below this one that only an
  // evaluated boolean still holds (no shape of the script, no other
  // boolean not evaluated yet): a chain `s = s - c` evaluated at each step
  // would otherwise keep every step's result (370 MB for 200 cuts of a
  // plate). Such a result is computed again if it is asked for after all.
  void let_go_below() const;
  // The operands, with unplaced, unevaluated booleans of the same kind
  // spliced in (and, for CGAL, evaluated ones pinched at a point, which it
  // cannot take as operands).
  std::vector<Shape> flattened(bool pinched_open) const;
  Solid evaluate_cgal(const Budget& budget) const;
  Solid evaluate_plane(const Budget& budget) const;

  BoolOp op_;
  std::vector<Shape> operands_;
  mutable std::mutex mutex_;  // guards result_
  mutable std::optional<Solid> result_;
  mutable std::atomic<bool> evaluated_{false};  // result_ is set
};

// A general affine map the child's record could not hold (a mirror, a
// shear). Its solid is the child's exact solid under the exact map, made
// once: a boolean below it stays exact.
class MatrixNode final : public Node {
 public:
  // The dimension is kept: asking the child each time would walk a chain of
  // matrix nodes (mirrors of mirrors) once a link.
  MatrixNode(Shape child, const Mat4& m) : child_(std::move(child)), m_(m), dim_(child_.dim()) {
    charge(sizeof(*this), "this transform");
  }
  ~MatrixNode() override;  // without recursion, as ~BooleanNode
  Dim dim() const override { return dim_; }
  // "matrix of (child)", or "matrix of (N more matrices of (child))" over a
  // chain of them.
  std::string kind() const override;
  Mesh mesh(const Budget& budget) const override;
  Polygon2 polygon(const Budget& budget) const override;
  Solid solid(const Budget& budget) const override;

 private:
  friend class PlaneTree;
  friend class BooleanNode;  // counts what its operands place
  Shape child_;
  Mat4 m_;
  Dim dim_;
  mutable std::once_flag once_;
  mutable std::optional<Solid> solid_;
};

// Identical primitives share one node: the node made on this thread for the
// same `key` (the primitive's name and the exact bits of its parameters), if
// a shape still holds it, else the one make() returns, remembered for the
// next call. A script that places a million copies of one sphere holds one
// mesh. What is remembered is forgotten when a GeometryScope begins or ends
// on the thread, so runs never share nodes (each charges its own).
std::shared_ptr<const Node> shared_primitive(
    const std::string& key, const std::function<std::shared_ptr<const Node>()>& make);

// The key of a primitive for shared_primitive: `name` and the bytes of
// `values`.
std::string primitive_key(const char* name, std::initializer_list<double> values);

}  // namespace versor
