#include <versor/polygon.h>

#include <algorithm>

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
