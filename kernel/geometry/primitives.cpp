#include <versor/error.h>
#include <versor/geometry.h>

#include <cmath>
#include <numbers>

namespace versor {

int circle_segments(double r, const Resolution& res) {
  if (!std::isfinite(r) || !std::isfinite(res.fn) || !std::isfinite(res.fa) ||
      !std::isfinite(res.fs)) {
    fail(ErrorCode::InvalidArgument, "circle resolution values must be finite");
  }
  if (res.fn > 0) {
    if (res.fn < 3)
      fail(ErrorCode::InvalidArgument, "fn must be at least 3, got " + format_number(res.fn));
    if (res.fn > 1e6)
      fail(ErrorCode::InvalidArgument,
           "fn is too large (at most 1000000): " + format_number(res.fn));
    return static_cast<int>(res.fn);
  }
  if (!(res.fa > 0))
    fail(ErrorCode::InvalidArgument, "fa must be positive, got " + format_number(res.fa));
  if (!(res.fs > 0))
    fail(ErrorCode::InvalidArgument, "fs must be positive, got " + format_number(res.fs));
  const double n =
      std::ceil(std::max(std::min(360.0 / res.fa, 2 * std::numbers::pi * r / res.fs), 5.0));
  return static_cast<int>(std::min(n, 1e6));
}

Mesh cube_mesh(Vec3 size, bool center) {
  if (!is_finite(size) || !(size.x > 0 && size.y > 0 && size.z > 0)) {
    fail(ErrorCode::InvalidArgument, "cube size must be positive, got " + to_string(size));
  }
  const Vec3 o = center ? -0.5 * size : Vec3{};
  Mesh m;
  for (int i = 0; i < 8; ++i) {  // corner i has x = bit 0, y = bit 1, z = bit 2
    m.vertices.push_back(o +
                         Vec3{(i & 1) ? size.x : 0, (i & 2) ? size.y : 0, (i & 4) ? size.z : 0});
  }
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

Polygon2 circle_polygon(double r, int segments) {
  if (!std::isfinite(r) || !(r > 0))
    fail(ErrorCode::InvalidArgument, "circle radius must be positive, got " + format_number(r));
  if (segments < 3) fail(ErrorCode::InvalidArgument, "a circle needs at least 3 segments");
  std::vector<Vec2> ring;
  ring.reserve(static_cast<std::size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * std::numbers::pi * i / segments;
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return {{std::move(ring)}};
}

}  // namespace versor
