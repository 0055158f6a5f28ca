// The export contract: what a mesh must be before a file holds it, and the
// rounding to a file's precision that comes first (export.h applies both
// to every shape it writes; repair() promises its result passes them).
#pragma once

#include <cstddef>

#include <versor/budget.h>
#include <versor/mesh.h>

namespace versor {

enum class Precision { Double, Float };

// Throws Error(Geometry) saying what failed and where, unless the mesh, with
// its coordinates rounded to `precision`, is closed, 2-manifold and
// consistently oriented, has positive volume, no zero-area triangles, no two
// vertices that rounding merges, and no self-intersections.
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
  // The mesh returned was found free of flat and crossing triangles as it
  // is (so check_printable need not look for crossings again).
  bool clean = false;
};

// The mesh as a file of `precision` will hold it: coordinates rounded,
// vertices that land on one point welded, and the triangles that collapse
// (a repeated corner) or become coincident opposite pairs removed — the edge
// collapses rounding already made, finished topologically. Then, only if a
// triangle is left flat with three distinct corners or the surface crosses
// itself, needles and caps smaller than 32 units in the last place of the
// largest coordinate are removed (edges collapsed onto an endpoint or
// flipped; no point is made or moved). The result still goes through
// check_printable, which reports what this cannot fix.
Mesh round_for_export(const Mesh& m, Precision precision, RoundingRepair* report = nullptr,
                      const Budget& budget = {});

}  // namespace versor
