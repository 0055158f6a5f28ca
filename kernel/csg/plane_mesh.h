// The plane-based boolean engine's solids and its entry point (private to
// the kernel; docs/engine.md describes the method).
//
// A PlaneMesh is a closed, outward-oriented surface made of convex polygons.
// Each polygon lies on a plane of its operand's input and is bounded by
// planes of the inputs; each corner is a grid point or where three such
// planes meet (plane_geom.h). Nothing in it was ever rounded, so it can be
// an operand again, exactly, on its own grid or any finer one (a grid a
// power of two finer, with an origin on both grids).
#pragma once

#include <array>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <versor/budget.h>
#include <versor/csg.h>
#include <versor/geometry.h>
#include <versor/mesh.h>

#include "csg/plane_bvh.h"
#include "csg/plane_geom.h"

namespace versor::plane {

// World coordinates are origin + h · (grid coordinates); h is a power of two
// and each origin coordinate a multiple of 2^(B-2) h (B = kBits).
struct Grid {
  double h = 1;
  Vec3 origin{};
};

// A corner as stored: a grid point, or three planes of the mesh that meet
// there (12 bytes where the point's coordinates need 128).
struct Corner {
  std::array<std::uint32_t, 3> at;  // grid: the coordinates (as int32); else plane indices
  bool grid;
};

// The points of a PlaneMesh with their coordinates, as the evaluation that
// made the mesh had them (each point's `def` indexes the mesh's planes).
// Meeting three planes again costs as much as a small boolean: a chain of
// booleans spent a quarter of its time there. The next evaluation that takes
// the mesh as an operand takes them (once: memory stays with the newest
// result), and to_mesh reads them; without them both meet the planes again.
class PointCache {
 public:
  PointCache() = default;
  PointCache(const PointCache&) {}  // (a copy makes its own)
  PointCache& operator=(const PointCache&) { return *this; }
  // The points, and (if not empty) each face's box in grid units as the
  // evaluation had it, each slot's face and the planes with their doubles
  // (a chain's next step need not read every face's corners again, nor walk
  // every face's slots, nor convert every plane).
  void keep(std::vector<Point> points, PointPools pools, std::vector<Box3> boxes = {},
            std::vector<std::uint32_t> slot_face = {}, std::vector<Plane> planes = {}) {
    auto p = std::make_shared<Made>(Made{std::move(points), std::move(pools), std::move(boxes),
                                         std::move(slot_face), std::move(planes)});
    const std::lock_guard<std::mutex> g(m_);
    made_ = std::move(p);
  }
  // The points and boxes, taken out of the cache: the arrays themselves
  // when nothing else holds them (to_mesh may be reading the points; then
  // copies), and the pools their coordinates are in (added to `pools`).
  // False when there are none.
  bool take(std::vector<Point>& points, PointPools& pools, std::vector<Box3>& boxes,
            std::vector<std::uint32_t>* slot_face = nullptr,
            std::vector<Plane>* planes = nullptr) const {
    std::shared_ptr<Made> p;
    {
      const std::lock_guard<std::mutex> g(m_);
      p = std::move(made_);
    }
    if (!p) return false;
    pools.insert(pools.end(), p->pools.begin(), p->pools.end());
    if (p.use_count() == 1) {
      points = std::move(p->points);
      boxes = std::move(p->boxes);
      if (slot_face) *slot_face = std::move(p->slot_face);
      if (planes) *planes = std::move(p->planes);
    } else {
      points = p->points;
      boxes = p->boxes;
      if (slot_face) *slot_face = p->slot_face;
      if (planes) *planes = p->planes;
    }
    return true;
  }
  std::shared_ptr<const std::vector<Point>> peek() const {
    const std::lock_guard<std::mutex> g(m_);
    if (!made_) return nullptr;
    return {made_, &made_->points};
  }

 private:
  struct Made {
    std::vector<Point> points;
    PointPools pools;
    std::vector<Box3> boxes;
    std::vector<std::uint32_t> slot_face;
    std::vector<Plane> planes;
  };
  mutable std::mutex m_;
  mutable std::shared_ptr<Made> made_;
};

struct PlaneMesh {
  Grid grid;
  std::vector<Corner> points;
  std::vector<PlaneCoefs> planes;
  // Face f: plane `support[f]`, corners corner[begin[f] .. begin[f + 1]),
  // counter-clockwise seen from the positive side of its plane; the edge from
  // corner k to corner k + 1 lies on plane edge[k] (the polygon on its
  // positive side). Every edge is shared with exactly one other face, which
  // runs it the other way.
  std::vector<std::uint32_t> support;
  std::vector<std::uint32_t> begin{0};
  std::vector<std::uint32_t> corner;
  std::vector<std::uint32_t> edge;
  std::vector<std::uint32_t> across;  // per corner: the corner of the face running its edge back
  Box box;                            // world coordinates, of the rounded points
  double volume = 0;                  // enclosed (world units), from the rounded points
  // For the next step of a chain (an evaluation that keeps this mesh's
  // points and faces, see evaluate): six times the volume in grid units as a
  // double-double sum of each face's term (a step takes out the terms of the
  // faces it cuts and adds those of its new ones), and upper bounds on the
  // points and planes that no face uses.
  double volume6[2] = {0, 0};
  bool volume6_known = false;
  std::size_t loose_points = 0, loose_planes = 0;
  // A box (grid units) holding every face's box as the evaluation had it
  // (when known): the kept solid's box of a step, grown by its new faces'.
  Box3 faces_box{};
  bool faces_box_known = false;
  PointCache cache;  // the points with their coordinates, for a while

  std::size_t faces() const { return support.size(); }
  // The planes with their filters' doubles, and the points with their
  // coordinates (each where its planes meet).
  std::vector<Plane> made_planes() const;
  std::shared_ptr<const std::vector<Point>> made_points(const std::vector<Plane>& made) const;
  bool empty() const { return support.empty(); }
  Vec3 world(const Point& p) const;
};

// A triangle mesh in world coordinates (doubles, the nearest to the exact
// points up to a few units in the last place): each convex face cut into
// triangles at its corners, so the mesh is closed and 2-manifold wherever
// the PlaneMesh is.
// `points`, if given, receives the point of each vertex (an index into
// m.points).
Mesh to_mesh(const PlaneMesh& m, std::vector<std::uint32_t>* points = nullptr,
             const Budget* budget = nullptr);

// The number of triangles to_mesh gives.
std::size_t triangle_count(const PlaneMesh& m);

// An operand of an evaluation: a closed, outward-oriented triangle mesh in
// world coordinates (snapped to the evaluation's grid), an earlier result,
// or a solid of the other engine (used through its mesh).
struct Operand {
  const Mesh* mesh = nullptr;
  const PlaneMesh* solid = nullptr;
  const Solid* other = nullptr;
  // With a mesh: its faces as planar polygons, three at each corner
  // (geometry.h). Their planes are snapped instead of their corners, so
  // they stay planar wherever the mesh was placed.
  const PlanarFaces* faces = nullptr;
  // The mesh was placed along the axes (moved, scaled, mirrored): its
  // corners snap as a mesh's do, which keeps its faces planar, and each
  // face is one polygon instead of its triangles.
  bool grid_corners = false;
};

// A Solid holding a result, and a Solid as an operand (csg/solid_cgal.cpp,
// where Solid's forms are defined).
Solid solid_of(std::shared_ptr<const PlaneMesh> m);
Operand operand_of(const Solid& s);

// A boolean expression over operands: node 0 is the root; a leaf names an
// operand, an inner node applies op to its children (difference: the first
// minus all the others).
struct Expression {
  struct Node {
    bool leaf = true;
    std::uint32_t operand = 0;
    BoolOp op = BoolOp::Union;
    std::vector<std::uint32_t> children;
  };
  std::vector<Node> nodes;
};

// What the engine cannot do exactly; the caller falls back to the other
// engine (csg.h) and says so.
class Unsupported : public std::exception {
 public:
  explicit Unsupported(std::string why) : why_(std::move(why)) {}
  const char* what() const noexcept override { return why_.c_str(); }

 private:
  std::string why_;
};

// Per-stage figures of the last evaluation on this thread (for bench/).
struct Stats {
  std::size_t faces = 0, candidate_pairs = 0, split_faces = 0, cells = 0, rays = 0;
  std::size_t output_faces = 0, t_junctions = 0;
  double snap_ms = 0, candidates_ms = 0, split_ms = 0, classify_ms = 0, output_ms = 0;
};
const Stats& last_stats();

// The solid the expression describes, in one pass over all operands. Throws
// Error(Geometry) when the result is not a closed 2-manifold (operands that
// touch along an edge), Unsupported when the operands do not fit the grid.
std::shared_ptr<const PlaneMesh> evaluate(const std::vector<Operand>& operands,
                                          const Expression& expression, const Budget& budget = {});

}  // namespace versor::plane
