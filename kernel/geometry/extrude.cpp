#include <versor/error.h>
#include <versor/geometry.h>

#include <cmath>
#include <unordered_set>

namespace versor {

Mesh linear_extrude(const Polygon2& p, const LinearExtrude& options) {
  const double h = options.height;
  if (!std::isfinite(h) || !(h > 0)) {
    fail(ErrorCode::InvalidArgument,
         "linear_extrude height must be positive, got " + format_number(h));
  }
  const std::vector<Triangle> cap = triangulate(p);  // validates the rings
  const double z0 = options.center ? -h / 2 : 0, z1 = z0 + h;
  const auto n = static_cast<std::uint32_t>(point_count(p));
  Mesh m;
  m.vertices.reserve(2 * n);
  for (double z : {z0, z1})
    for (const auto& ring : p.rings)
      for (Vec2 v : ring) m.vertices.push_back({v.x, v.y, z});
  for (const Triangle& t : cap) {
    m.triangles.push_back({t[0], t[2], t[1]});              // bottom faces down
    m.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});  // top faces up
  }
  // Walls stand on the cap's boundary: an edge a->b of a counter-clockwise
  // cap triangle whose reverse no cap triangle uses has the material on its
  // left, so its outward wall faces right. This holds whatever way the
  // caller's rings wind.
  std::unordered_set<std::uint64_t> cap_edges;
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  for (const Triangle& t : cap)
    for (int i = 0; i < 3; ++i) cap_edges.insert(key(t[i], t[(i + 1) % 3]));
  for (const Triangle& t : cap) {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      if (cap_edges.count(key(b, a))) continue;
      m.triangles.push_back({a, b, b + n});
      m.triangles.push_back({a, b + n, a + n});
    }
  }
  return m;
}

}  // namespace versor
