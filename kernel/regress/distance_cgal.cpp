// The sampled symmetric Hausdorff distance of regress.h: exact point-triangle
// distances through a CGAL AABB tree, from deterministic sample points.
#include <versor/regress.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace versor {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

constexpr double kTargetSamples =
    20000;                     // grid points a mesh, beside vertices, midpoints, centroids
constexpr int kMaxDepth = 10;  // at most 2^10 leaves a triangle

struct Corners {
  Vec3 a, b, c;
};

// Samples of one triangle: the midpoint of each split and the centroid of
// each leaf, splitting at the longest edge until every edge is <= spacing.
void sample_triangle(Corners t, double spacing, int depth, std::vector<Vec3>& out) {
  const double ab = norm(t.b - t.a), bc = norm(t.c - t.b), ca = norm(t.a - t.c);
  const double longest = std::max({ab, bc, ca});
  if (longest <= spacing || depth == kMaxDepth) {
    out.push_back((t.a + t.b + t.c) / 3.0);
    return;
  }
  // Rotate so that a-b is the longest edge, then split it.
  if (bc == longest)
    t = {t.b, t.c, t.a};
  else if (ca == longest)
    t = {t.c, t.a, t.b};
  const Vec3 mid = (t.a + t.b) / 2.0;
  out.push_back(mid);
  sample_triangle({t.a, mid, t.c}, spacing, depth + 1, out);
  sample_triangle({mid, t.b, t.c}, spacing, depth + 1, out);
}

std::vector<Vec3> samples(const Mesh& m) {
  std::vector<Vec3> out = m.vertices;
  const double a = area(m);
  const double spacing = a > 0 ? std::sqrt(2 * a / kTargetSamples) : 0;
  for (const Triangle& t : m.triangles) {
    const Corners c{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
    out.push_back((c.a + c.b) / 2.0);
    out.push_back((c.b + c.c) / 2.0);
    out.push_back((c.c + c.a) / 2.0);
    if (spacing > 0) sample_triangle(c, spacing, 0, out);
  }
  return out;
}

// The farthest sample of `from` from the surface of `to`.
Distance one_way(const Mesh& from, const Mesh& to, const Budget& budget) {
  Triangles triangles;
  triangles.reserve(to.triangles.size());
  for (const Triangle& t : to.triangles) {
    const Vec3 p = to.vertices[t[0]], q = to.vertices[t[1]], r = to.vertices[t[2]];
    K::Triangle_3 tri(Point(p.x, p.y, p.z), Point(q.x, q.y, q.z), Point(r.x, r.y, r.z));
    // A zero-area triangle lies on its neighbours' edges: nothing is lost.
    if (!tri.is_degenerate()) triangles.push_back(tri);
  }
  Distance d;
  if (triangles.empty()) {
    d.value = from.triangles.empty() ? 0 : std::numeric_limits<double>::infinity();
    return d;
  }
  Tree tree(triangles.begin(), triangles.end());
  // No search index (CGAL would build one at the first query without a
  // hint): each query starts from the last one's answer.
  tree.do_not_accelerate_distance_queries();
  tree.build();    // (else the first query would build it)
  budget.check();  // (building the tree is one call)
  double worst = -1;
  std::size_t done = 0;
  // Samples come triangle by triangle, so the closest point of one is a
  // good first guess for the next: the search starts from it instead of
  // asking the tree's own index for a guess (1.7 s of `versor test` on
  // hinge.lua, whose script runs in 0.05 s).
  std::optional<Point> hint;
  for (const Vec3& s : samples(from)) {
    if ((++done & 4095) == 0) budget.check();
    const Point q(s.x, s.y, s.z);
    const Point closest = hint ? tree.closest_point(q, *hint) : tree.closest_point(q);
    hint = closest;
    const double squared = CGAL::squared_distance(q, closest);
    if (squared > worst) {
      worst = squared;
      d.where = s;
    }
  }
  d.value = worst > 0 ? std::sqrt(worst) : 0;
  return d;
}

}  // namespace

Distance hausdorff_distance(const Mesh& a, const Mesh& b, const Budget& budget) {
  if (a.triangles.empty() && b.triangles.empty()) return {};
  if (a.triangles.empty() || b.triangles.empty())
    return {std::numeric_limits<double>::infinity(), {}};
  const Distance ab = one_way(a, b, budget), ba = one_way(b, a, budget);
  return ab.value >= ba.value ? ab : ba;
}

}  // namespace versor
