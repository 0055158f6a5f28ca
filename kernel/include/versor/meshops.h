// Mesh operations: subdivision, decimation, smoothing and repair.
//
// Every operation takes a mesh and returns a new one; the input is never
// changed. Subdivision, decimation and smoothing need a closed, consistently
// oriented 2-manifold (check_manifold().ok()) and keep it one: they throw
// Error(Geometry) naming the problem otherwise. repair() is the way from a
// broken imported mesh to one they accept.
//
// Hazards: decimation and smoothing move vertices, so a thin part can come
// out self-intersecting (the export contract, check_printable, catches it);
// subdivision and smoothing shrink convex regions (Loop, √3 and Catmull–Clark
// approximate; they do not interpolate).
#pragma once

#include <cstddef>
#include <limits>
#include <string>

#include <versor/budget.h>
#include <versor/mesh.h>

namespace versor {

// @name Subdivision
enum class Subdivision {
  Loop,          // triangles: each splits into 4, vertices smoothed (Loop 1987)
  Sqrt3,         // triangles: each gets a centre vertex and edges flip (Kobbelt 2000): ×3
  CatmullClark,  // quads: on the polygon form (coplanar neighbouring triangles
                 // merged into one face), each n-gon into n quads, each quad
                 // then split along its shorter diagonal
};
// "Loop", "√3", "Catmull–Clark" (for descriptions and messages).
const char* name_of(Subdivision method);
struct Subdivide {
  Subdivision method = Subdivision::Loop;
  int iterations = 1;  // 0..8; each Loop step ×4 triangles, √3 ×3
};
// The budget is checked between steps (one step of a large mesh is one call).
Mesh subdivide(const Mesh& m, const Subdivide& options, const Budget& budget = {});

// @name Decimation
// Edge collapses in the order of least quadric error (Garland–Heckbert),
// refusing any collapse that would flip a face normal by more than
// max_normal_deviation degrees or break the 2-manifold (OpenMesh checks the
// link condition), so a closed manifold stays closed and manifold.
struct Decimate {
  std::size_t faces = 0;  // target triangle count; 0: use ratio
  double ratio = 0;       // target as a fraction of the input's triangles, in (0, 1]
  // Collapses whose quadric error (the root of the summed squared distances
  // to the planes of the original faces around the new vertex, in model
  // units) would pass this are refused: decimation stops early instead.
  double max_error = std::numeric_limits<double>::infinity();
  double max_normal_deviation = 60;  // degrees
};
// Exactly one of faces and ratio must be given. The result may keep more
// triangles than asked when max_error or the manifold rules stop it.
// The budget is checked every thousand collapses.
Mesh decimate(const Mesh& m, const Decimate& options, const Budget& budget = {});

// @name Smoothing
// Taubin's λ|μ smoothing with the uniform Laplacian: each iteration a
// shrinking step λ then an inflating step μ, so the mesh is smoothed without
// the shrinking of plain Laplacian smoothing. With keep_volume the result is
// then scaled about its centroid back to the input's volume.
struct Smooth {
  int iterations = 1;  // 0..1000
  double lambda = 0.5;
  double mu = -0.53;  // |mu| slightly above lambda (Taubin 1995)
  bool keep_volume = true;
};
// The budget is checked every iteration.
Mesh smooth(const Mesh& m, const Smooth& options, const Budget& budget = {});

// @name Repair
struct Repair {
  // Vertices closer than this fraction of the bounding-box diagonal are
  // welded into one (0: only bit-identical positions).
  double weld_tolerance = 1e-6;
  // Boundary loops with at most this many edges (at least 3) are filled;
  // larger holes make the mesh beyond repair.
  std::size_t max_hole_edges = 64;
};

// What repair() changed; all zero when the input was already fine.
struct RepairReport {
  std::size_t welded_vertices = 0;   // vertices merged into another
  std::size_t degenerate_faces = 0;  // triangles removed: repeated corner or zero area
  std::size_t duplicate_faces = 0;   // triangles removed: the same corners as another
  std::size_t flipped_faces = 0;     // triangles turned to agree with their neighbours/outward
  std::size_t holes_filled = 0;      // boundary loops closed
  std::size_t fill_triangles = 0;    // triangles added to close them
  std::size_t removed_vertices = 0;  // vertices no triangle used any more
  bool changed() const;
  std::string describe() const;  // "welded 12 vertices, filled 1 hole (3 triangles)"; "no changes"
};

struct Repaired {
  Mesh mesh;
  RepairReport report;
};

// Welds vertices, drops degenerate and duplicate triangles (a coincident
// pair of opposite orientation bounds nothing and both go), orients every
// connected part consistently and outward (a part nested inside another as
// a cavity inward), and fills boundary loops of up to max_hole_edges edges.
// The result passes check_printable(Precision::Double); when it cannot be
// made to, Error(Geometry) says why (an edge shared by more than two faces,
// a non-orientable surface, a hole too large, self-intersections...).
Repaired repair(const Mesh& m, const Repair& options = {});

}  // namespace versor
