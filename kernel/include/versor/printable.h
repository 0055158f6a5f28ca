// The export contract: what a mesh must be before a file holds it, and the
// rounding to a file's precision that comes first (export.h applies both
// to every shape it writes; repair() promises its result passes them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <versor/budget.h>
#include <versor/mesh.h>

namespace versor {

enum class Precision { Double, Float };

// A triangle's normal as readers compute it from the corners a file stores:
// admesh (and the slicers built on it) takes (b - a) x (c - a) with the
// differences in the file's precision (float for STL) and the products in
// double, rounds the result to the file's precision and normalizes it (to
// zero when its length is under 1e-12); it then "fixes" every normal that
// differs from the stored one by 1e-3 or more in a component. The error of
// a triangle (a, b, c), in that order, is the largest difference between
// that normal and the true unit normal of the stored corners (in long
// double); 1 when either vanishes. Caps (a corner near the opposite edge,
// a few units in the last place off) have large errors from every corner,
// needles from their tip; anything else is close to 1e-7. The corners must
// already be rounded.
double normal_error(Vec3 a, Vec3 b, Vec3 c, Precision precision);

// The contract asks ten times more than admesh does.
inline constexpr double kNormalTolerance = 1e-4;

// The triangles whose normal_error is kNormalTolerance or more.
struct IllDefinedNormals {
  std::vector<std::uint32_t> triangles;  // in order
  double worst = 0;                      // the largest error found
  Vec3 sample{};                         // the centroid of the first
};
IllDefinedNormals ill_defined_normals(const Mesh& m, Precision precision);

// Throws Error(Geometry) saying what failed and where, unless the mesh, with
// its coordinates rounded to `precision`, is closed, 2-manifold and
// consistently oriented, has positive volume, no triangle without a
// well-defined normal (ill_defined_normals; this includes zero-area
// triangles), no two vertices that rounding merges, and no self-intersections.
void check_printable(const Mesh& m, Precision precision);
// The same for round_for_export's result, without testing again for what its
// repair found absent. The budget is checked in the test for crossings.
void check_printable(const Mesh& m, Precision precision, const struct RoundingRepair& repair,
                     const Budget& budget = {});

// What round_for_export changed.
struct RoundingRepair {
  std::size_t welded = 0;   // vertices merged into another
  std::size_t dropped = 0;  // triangles removed (collapsed, a coincident opposite pair, a needle)
  std::size_t cleaned = 0;  // rounds of needle and cap removal (for flat or crossing triangles)
  std::size_t thin_pieces = 0;  // triangles of pieces too thin to bound a volume (in dropped too)
  std::size_t seams = 0;        // triangles of seams rounding welded shut (in dropped too)
  std::size_t turned = 0;       // triangles listed from another corner, for a good normal
  // The mesh returned was found a closed 2-manifold free of flat, ill-defined
  // and crossing triangles as it is (so check_printable need not look for
  // them again).
  bool clean = false;
};

// The mesh as a file of `precision` will hold it: coordinates rounded,
// vertices that land on one point welded, and the triangles that collapse
// (a repeated corner) or become coincident opposite pairs removed — the edge
// collapses rounding already made, finished topologically — and pieces that
// bound no more volume than a skin 32 units in the last place of the largest
// coordinate thick over their area are dropped (what rounding leaves of a
// solid thinner than the grid; an empty result is "nothing to write"), and
// so are seams rounding welded shut: where edges are shared wrongly (by four
// triangles), a part joined to the rest only across such edges that is
// closed by itself and as thin bounds nothing (two sheets of one face).
// Then,
// only if a triangle is left without a well-defined normal
// (ill_defined_normals) or the surface crosses itself: a needle is listed
// from a corner that gives it a good normal, and the ill-defined triangles
// left (caps), or for crossings any needle or cap, smaller than 32 units in
// the last place, are removed (edges collapsed onto an endpoint or flipped;
// no point is made or moved).
// The result still goes through check_printable, which reports what this
// cannot fix. The budget is checked between the steps, in the test for
// crossings and before every collapse or flip.
Mesh round_for_export(const Mesh& m, Precision precision, RoundingRepair* report = nullptr,
                      const Budget& budget = {});

// check_manifold of the mesh as a file in double holds it (two_manifold()
// says whether it is one): vertices at one point welded, the triangles that
// collapse, coincident opposite pairs, pieces too thin to bound a volume and
// seams welded shut removed (round_for_export's first steps). Two solids
// that touch at a corner are pinched whether the corner is one vertex or two
// at one point (is_manifold() in Lua; export refuses the same meshes).
ManifoldReport check_manifold_as_written(const Mesh& m);

}  // namespace versor
