#include <versor/error.h>
#include <versor/polygon.h>

#include <algorithm>
#include <cmath>

namespace versor {

double signed_area(const std::vector<Vec2>& ring) {
  double a = 0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) a += cross(ring[i], ring[(i + 1) % n]);
  return a / 2;
}

double area(const Polygon2& p) {
  double a = 0;
  for (const auto& ring : p.rings) a += signed_area(ring);
  return a;
}

std::size_t point_count(const Polygon2& p) {
  std::size_t n = 0;
  for (const auto& ring : p.rings) n += ring.size();
  return n;
}

Box2 bounds(const Polygon2& p) {
  Box2 b;
  for (const auto& ring : p.rings) {
    for (Vec2 v : ring) {
      if (b.empty) {
        b = {v, v, false};
        continue;
      }
      b.min = {std::min(b.min.x, v.x), std::min(b.min.y, v.y)};
      b.max = {std::max(b.max.x, v.x), std::max(b.max.y, v.y)};
    }
  }
  return b;
}

std::vector<Triangle> triangulate_face(const std::vector<Vec3>& points,
                                       std::span<const std::uint32_t> face, const Budget& budget) {
  const std::size_t n = face.size();
  if (n < 3) fail(ErrorCode::Geometry, "a face needs at least 3 points");
  if (n == 3) return {{face[0], face[1], face[2]}};
  // Newell's normal (twice the vector area), about the first corner to keep
  // the numbers small: robust for any planar polygon, convex or not.
  const Vec3 o = points[face[0]];
  Vec3 normal{};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 a = points[face[i]] - o, b = points[face[(i + 1) % n]] - o;
    normal = normal +
             Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  const double length = norm(normal);
  if (!(length > 0) || !std::isfinite(length)) {
    fail(ErrorCode::Geometry, "the " + std::to_string(n) + "-sided face has no area");
  }
  const Vec3 w = normal / length;
  // (u, v, w) right-handed, so the face winds counter-clockwise in (u, v).
  const int axis = std::fabs(w.x) <= std::fabs(w.y) && std::fabs(w.x) <= std::fabs(w.z) ? 0
                   : std::fabs(w.y) <= std::fabs(w.z)                                   ? 1
                                                                                        : 2;
  Vec3 least{};
  least[axis] = 1;
  Vec3 u = cross(w, least);
  u = u / norm(u);
  const Vec3 v = cross(w, u);
  Polygon2 polygon;
  auto& ring = polygon.rings.emplace_back();
  ring.reserve(n);
  for (std::uint32_t i : face) {
    const Vec3 p = points[i] - o;
    ring.push_back({dot(p, u), dot(p, v)});
  }
  std::vector<Triangle> pieces;
  bool simple = true;
  try {
    pieces = triangulate(polygon, budget);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::Geometry) throw;
    simple = false;
  }
  // A simple polygon of n corners always makes n - 2 triangles; anything else
  // (touching itself, folded over in projection) is refused.
  if (!simple || pieces.size() != n - 2) {
    fail(ErrorCode::Geometry, "the " + std::to_string(n) +
                                  "-sided face is not a simple polygon in its plane (it crosses or "
                                  "touches itself, or repeats a corner)");
  }
  for (Triangle& t : pieces)
    for (auto& i : t) i = face[i];
  return pieces;
}

Polygon2 transformed(const Polygon2& p, const Mat4& map) {
  Polygon2 r = p;
  const bool flip = map.determinant3() < 0;
  for (auto& ring : r.rings) {
    for (Vec2& v : ring) {
      const Vec3 w = map.apply_point({v.x, v.y, 0});
      v = {w.x, w.y};
    }
    if (flip) std::reverse(ring.begin(), ring.end());
  }
  return r;
}

}  // namespace versor
