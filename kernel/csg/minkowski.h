// Minkowski sums of solids given as meshes (private to the kernel; 2D sums
// are clip.h's minkowski2d).
#pragma once

#include <string>
#include <vector>

#include <versor/budget.h>
#include <versor/mesh.h>

namespace versor {

// The Minkowski sum of closed, outward solids, in world coordinates.
// Convex operands sum to one convex set, the hull of their vertex sums; one
// non-convex operand A with the convex rest C gives (A + c) ∪ ⋃ hull(f ⊕ C)
// over A's triangles f, united exactly. Two non-convex operands are refused
// with Error(Geometry) naming them by `names` (one per operand, as scripts
// know them). The union runs under `budget`.
Mesh minkowski(const std::vector<Mesh>& operands, const std::vector<std::string>& names,
               const Budget& budget);

}  // namespace versor
