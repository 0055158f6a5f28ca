// Indexed triangle meshes and their measures.
//
// Triangles wind counter-clockwise seen from outside, so for a closed mesh
// volume() is positive. Measures work on any mesh; genus() needs a closed
// 2-manifold (check_manifold().ok()).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <versor/matrix.h>
#include <versor/vec.h>

namespace versor {

using Triangle = std::array<std::uint32_t, 3>;

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
};

// Adds `from`'s vertices and triangles to `to` (the parts share no vertex).
void append(Mesh& to, const Mesh& from);

struct Box {
  Vec3 min{}, max{};
  bool empty = true;

  // Grows the box to hold p (or another box).
  void add(Vec3 p) {
    if (empty) {
      *this = {p, p, false};
      return;
    }
    for (int i = 0; i < 3; ++i) {
      if (p[i] < min[i]) min[i] = p[i];
      if (p[i] > max[i]) max[i] = p[i];
    }
  }
  void add(const Box& b) {
    if (b.empty) return;
    add(b.min);
    add(b.max);
  }
};

double volume(const Mesh& m);  // signed: positive when outward-oriented and closed
double area(const Mesh& m);
Box bounds(const Mesh& m);
// "12 triangles, volume 1, bounds (0, 0, 0) to (1, 1, 1)", for people.
std::string summary(const Mesh& m);

// Topology by vertex index: every directed edge must occur once and its
// reverse once (closed, 2-manifold, consistently oriented).
struct ManifoldReport {
  std::size_t boundary_edges = 0;  // an edge with no opposite half
  std::size_t overused_edges = 0;  // a directed edge used twice or more (flipped or non-manifold)
  std::size_t bad_indices = 0;     // triangles with out-of-range or repeated indices
  // A vertex whose triangles make two or more fans (parts that touch at a
  // point only); looked for only when every edge is right.
  std::size_t pinched_vertices = 0;
  Vec3 sample{};  // a location of the first problem found
  // Closed and oriented by edges: what booleans take (a union may pass
  // through solids pinched at a point).
  bool ok() const { return boundary_edges == 0 && overused_edges == 0 && bad_indices == 0; }
  // ok() and no pinched vertex: what a file holds.
  bool two_manifold() const { return ok() && pinched_vertices == 0; }
  std::string describe() const;  // "" when two_manifold()
};
ManifoldReport check_manifold(const Mesh& m);

// The one check that a mesh bounds a solid: closed, 2-manifold and outward
// with a positive volume. Throws Error(Geometry) naming `what`: "<what> is
// not a closed solid: <report>", "<what> is inside out (its faces wind
// inward)" or "<what> is flat (zero volume)".
void validate_solid(const Mesh& m, const std::string& what);
// The same with m's check_manifold report, made already.
void validate_solid(const Mesh& m, const std::string& what, const ManifoldReport& report);

// @name Shared steps of mesh algorithms
// The vertex index drop_unused_vertices gives a vertex it leaves out.
inline constexpr std::uint32_t kDropped = UINT32_MAX;
// Leaves out the vertices no triangle uses, keeping the others in order;
// returns the new index of every old vertex (kDropped for one left out).
std::vector<std::uint32_t> drop_unused_vertices(Mesh& m);
// Sets of triangles flooded across shared edges (by vertex index, either
// direction; an edge of more than two triangles links them all): from the
// lowest-numbered triangle `seed` not yet in a set, a triangle g across an
// edge of a triangle f of the set joins it when join(seed, f, g) holds
// (asked for each such pair while g is in no set). Returns the set of every
// triangle, numbered 0, 1, ... in the order of their seeds.
std::vector<std::uint32_t> face_components(
    const std::vector<Triangle>& triangles,
    const std::function<bool(std::size_t seed, std::size_t f, std::size_t g)>& join);

std::size_t components(const Mesh& m);  // connected by shared vertices
// Genus of a closed 2-manifold, summed over its components: (2c - χ) / 2.
// Error(Geometry) "genus needs a closed 2-manifold: ..." for any other mesh.
int genus(const Mesh& m);

// The mesh under an affine map; triangle winding is reversed when the map
// mirrors (determinant < 0) so outward stays outward.
Mesh transformed(const Mesh& m, const Mat4& map);

}  // namespace versor
