// Minkowski sums of solids (csg/minkowski.h): hulls of vertex sums for
// convex operands, exact unions of hulls for one non-convex operand.
#include "csg/minkowski.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <versor/csg.h>
#include <versor/error.h>

namespace versor {
namespace {

// The sums of every point of `a` with every point of `b`.
std::vector<Vec3> pairwise_sums(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::vector<Vec3> out;
  out.reserve(a.size() * b.size());
  for (const Vec3& p : a)
    for (const Vec3& q : b) out.push_back(p + q);
  return out;
}

// Convex exactly when the hull adds no volume (to 1e-9 relative).
bool is_convex(const Mesh& m, const Mesh& hull) {
  const double v = volume(m), hv = volume(hull);
  return std::fabs(hv - v) <= 1e-9 * std::max(1.0, std::fabs(hv));
}

std::vector<Vec3> corners_of(const Mesh& m, const Triangle& t) {
  return {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
}

// A ⊕ C for a closed A and a convex C is (A + c) ∪ ⋃ hull(f ⊕ C) over the
// triangles f of A, for any point c of C: a point a + b of the sum either
// lies in A + c, or the segment from a + b - c to a crosses the boundary of
// A in some face f at a', and a + b = a' + (a point of the segment from c
// to b, which is in C). The union is exact (unite_all).
Mesh sum_with_convex(const Mesh& a, const std::vector<Vec3>& convex, const Budget& budget) {
  const Vec3 c = convex.front();
  std::vector<Solid> pieces;
  pieces.reserve(a.triangles.size() + 1);
  pieces.push_back(Solid::from_mesh(transformed(a, Mat4::translation(c))));
  for (const Triangle& t : a.triangles) {
    budget.check();
    pieces.push_back(Solid::from_mesh(convex_hull(pairwise_sums(corners_of(a, t), convex))));
  }
  return unite_all(std::move(pieces), budget).to_mesh();
}

}  // namespace

Mesh minkowski(const std::vector<Mesh>& operands, const std::vector<std::string>& names,
               const Budget& budget) {
  // Convex operands sum to one convex set (the hull of the vertex sums); at
  // most one operand may be non-convex.
  std::vector<Vec3> convex{{0, 0, 0}};
  std::optional<std::size_t> other;
  for (std::size_t k = 0; k < operands.size(); ++k) {
    const Mesh h = convex_hull(operands[k].vertices);
    if (is_convex(operands[k], h)) {
      convex = convex_hull(pairwise_sums(convex, h.vertices)).vertices;
    } else if (!other) {
      other = k;
    } else {
      // Summing two non-convex solids means uniting thousands of pieces that
      // touch each other along edges and at points, where CGAL's
      // corefinement can loop forever (seen in append_patches_to_triangle_
      // mesh): refused until the sum avoids such contacts.
      fail(ErrorCode::Geometry, "minkowski: operands " + names[*other] + " and " + names[k] +
                                    " (operand " + std::to_string(k + 1) +
                                    ") are both non-convex; at most one operand may be");
    }
  }
  if (!other) return convex_hull(convex);
  if (convex.size() == 1) return operands[*other];  // A ⊕ {0}
  return sum_with_convex(operands[*other], convex, budget);
}

}  // namespace versor
