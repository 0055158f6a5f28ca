#include <versor/error.h>
#include <versor/geometry.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>
#include <vector>

#include "geometry/budget.h"

namespace versor {
namespace {

constexpr double kPi = std::numbers::pi;

void require_positive(double v, const char* what) {
  if (!std::isfinite(v) || !(v > 0)) {
    fail(ErrorCode::InvalidArgument,
         std::string(what) + " must be positive, got " + format_number(v));
  }
}

// A regular polygon of `n` points on radius rho at height z, first on +x.
void push_ring(std::vector<Vec3>& out, double rho, int n, double z) {
  for (int j = 0; j < n; ++j) {
    const double a = 2 * kPi * j / n;
    out.push_back({rho * std::cos(a), rho * std::sin(a), z});
  }
}

// Fan over ring [first, first + n): counter-clockwise seen from +z when up.
void push_cap(std::vector<Triangle>& out, std::uint32_t first, std::uint32_t n, bool up) {
  for (std::uint32_t j = 1; j + 1 < n; ++j) {
    if (up) {
      out.push_back({first, first + j, first + j + 1});
    } else {
      out.push_back({first, first + j + 1, first + j});
    }
  }
}

// Quads between an upper and a lower ring of n points each, facing outward.
void push_band(std::vector<Triangle>& out, std::uint32_t upper, std::uint32_t lower,
               std::uint32_t n) {
  for (std::uint32_t j = 0; j < n; ++j) {
    const std::uint32_t k = (j + 1) % n;
    out.push_back({upper + j, lower + j, lower + k});
    out.push_back({upper + j, lower + k, upper + k});
  }
}

}  // namespace

int circle_segments(double r, const Resolution& res) {
  if (!std::isfinite(r) || !std::isfinite(res.fn) || !std::isfinite(res.fa) ||
      !std::isfinite(res.fs) || !std::isfinite(res.tol)) {
    fail(ErrorCode::InvalidArgument, "circle resolution values must be finite");
  }
  auto bounded = [](double n, const char* what) {
    if (n > kMaxSegments) {
      fail(ErrorCode::InvalidArgument, std::string(what) + " asks for " + format_number(n) +
                                           " segments, more than the limit of " +
                                           std::to_string(kMaxSegments));
    }
    return static_cast<int>(n);
  };
  if (res.fn > 0) {
    if (res.fn < 3) {
      fail(ErrorCode::InvalidArgument, "fn must be at least 3, got " + format_number(res.fn));
    }
    return bounded(std::floor(res.fn), "fn");
  }
  if (res.tol < 0)
    fail(ErrorCode::InvalidArgument, "tol must be positive, got " + format_number(res.tol));
  if (res.tol > 0) {
    // The sagitta r(1 - cos(π/n)) of a chord must not exceed tol.
    if (res.tol >= r) return 5;
    return bounded(std::max(5.0, std::ceil(kPi / std::acos(1 - res.tol / r))), "tol");
  }
  if (!(res.fa > 0))
    fail(ErrorCode::InvalidArgument, "fa must be positive, got " + format_number(res.fa));
  if (!(res.fs > 0))
    fail(ErrorCode::InvalidArgument, "fs must be positive, got " + format_number(res.fs));
  return bounded(std::ceil(std::max(std::min(360.0 / res.fa, 2 * kPi * r / res.fs), 5.0)), "fa/fs");
}

Polygon2 circle_polygon(double r, int segments, Fit fit) {
  require_positive(r, "circle radius");
  if (segments < 3) fail(ErrorCode::InvalidArgument, "a circle needs at least 3 segments");
  // Circumscribed: the edges' midpoints (the apothem) lie on the circle.
  const double rho = fit == Fit::Outer ? r / std::cos(kPi / segments) : r;
  std::vector<Vec2> ring;
  ring.reserve(static_cast<std::size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * kPi * i / segments;
    ring.push_back({rho * std::cos(a), rho * std::sin(a)});
  }
  return {{std::move(ring)}};
}

Polygon2 square_polygon(Vec2 size, bool center) {
  if (!std::isfinite(size.x) || !std::isfinite(size.y) || !(size.x > 0 && size.y > 0)) {
    fail(ErrorCode::InvalidArgument, "square size must be positive, got (" + format_number(size.x) +
                                         ", " + format_number(size.y) + ")");
  }
  const Vec2 o = center ? Vec2{-size.x / 2, -size.y / 2} : Vec2{};
  return {{{o, o + Vec2{size.x, 0}, o + size, o + Vec2{0, size.y}}}};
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

PlanarFaces cube_faces() {
  // The quads of cube_mesh's triangle pairs.
  return {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
}

PlanarFaces cylinder_faces(int segments) {
  const auto n = static_cast<std::uint32_t>(segments);
  PlanarFaces f;
  f.reserve(n + 2);
  auto& bottom = f.emplace_back();  // ring 0 [0, n), seen from below
  bottom.push_back(0);
  for (std::uint32_t j = n - 1; j > 0; --j) bottom.push_back(j);
  auto& top = f.emplace_back();  // ring 1 [n, 2n)
  for (std::uint32_t j = 0; j < n; ++j) top.push_back(n + j);
  for (std::uint32_t j = 0; j < n; ++j) {  // push_band's quads
    const std::uint32_t k = (j + 1) % n;
    f.push_back({n + j, j, k, n + k});
  }
  return f;
}

Mesh sphere_mesh(double r, int segments) {
  require_positive(r, "sphere radius");
  if (segments < 3) fail(ErrorCode::InvalidArgument, "a sphere needs at least 3 segments");
  const int rings = (segments + 1) / 2;
  check_triangle_budget(2.0 * segments * rings, "this sphere");
  const auto n = static_cast<std::uint32_t>(segments);
  Mesh m;
  m.vertices.reserve(static_cast<std::size_t>(rings) * n);
  for (int i = 0; i < rings; ++i) {
    const double phi = kPi * (i + 0.5) / rings;
    push_ring(m.vertices, r * std::sin(phi), segments, r * std::cos(phi));
  }
  m.triangles.reserve(2 * static_cast<std::size_t>(rings) * n);
  push_cap(m.triangles, 0, n, true);
  for (std::uint32_t i = 0; i + 1 < static_cast<std::uint32_t>(rings); ++i) {
    push_band(m.triangles, i * n, (i + 1) * n, n);
  }
  push_cap(m.triangles, (static_cast<std::uint32_t>(rings) - 1) * n, n, false);
  return m;
}

Mesh cylinder_mesh(double h, double r1, double r2, int segments, bool center) {
  require_positive(h, "cylinder height");
  if (!std::isfinite(r1) || !std::isfinite(r2) || r1 < 0 || r2 < 0 || (r1 == 0 && r2 == 0)) {
    fail(ErrorCode::InvalidArgument, "cylinder radii must be >= 0 and not both 0, got r1 = " +
                                         format_number(r1) + ", r2 = " + format_number(r2));
  }
  if (segments < 3) fail(ErrorCode::InvalidArgument, "a cylinder needs at least 3 segments");
  if (r1 == 0) {  // apex at the bottom: the r2 = 0 cone, mirrored in z
    const Mesh up = cylinder_mesh(h, r2, 0, segments, center);
    return transformed(up, Mat4::scaling({1, 1, -1}) * Mat4::translation({0, 0, center ? 0 : -h}));
  }
  const double z0 = center ? -h / 2 : 0, z1 = z0 + h;
  const auto n = static_cast<std::uint32_t>(segments);
  Mesh m;
  push_ring(m.vertices, r1, segments, z0);
  push_cap(m.triangles, 0, n, false);
  if (r2 == 0) {
    m.vertices.push_back({0, 0, z1});
    for (std::uint32_t j = 0; j < n; ++j) m.triangles.push_back({j, (j + 1) % n, n});
  } else {
    push_ring(m.vertices, r2, segments, z1);
    push_cap(m.triangles, n, n, true);
    push_band(m.triangles, n, 0, n);
  }
  return m;
}

Mesh torus_mesh(double R, double r, int major_segments, int minor_segments) {
  require_positive(r, "torus minor radius r");
  require_positive(R, "torus major radius R");
  if (!(R > r)) {
    fail(ErrorCode::InvalidArgument, "torus needs R > r (got R = " + format_number(R) + ", r = " +
                                         format_number(r) + "): it would cross its axis");
  }
  check_triangle_budget(2.0 * major_segments * minor_segments, "this torus");
  Polygon2 profile = circle_polygon(r, minor_segments);
  for (Vec2& v : profile.rings[0]) v.x += R;
  RotateExtrude options;
  options.resolution.fn = major_segments;
  return rotate_extrude(profile, options);
}

Mesh polyhedron_mesh(const std::vector<Vec3>& points,
                     const std::vector<std::vector<std::uint32_t>>& faces, const Budget& budget) {
  if (faces.empty()) fail(ErrorCode::Geometry, "polyhedron has no faces");
  // The loops below are linear in the points and corners (a face's repeated
  // points are found by sorting): the budget is checked every 4,096 faces,
  // and a large face's triangulation checks it inside.
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!is_finite(points[i])) {
      fail(ErrorCode::Geometry,
           "polyhedron point " + std::to_string(i + 1) + " is not finite: " + to_string(points[i]));
    }
  }
  auto face_error = [](std::size_t k, const std::string& what) {
    fail(ErrorCode::Geometry, "polyhedron face " + std::to_string(k + 1) + ": " + what);
  };
  Mesh m;
  m.vertices = points;
  // Directed edge -> the face that uses it, for the first-bad-face messages.
  std::unordered_map<std::uint64_t, std::size_t> owner;
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  std::vector<std::uint32_t> sorted;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    if ((k & 4095) == 4095) budget.check();
    const auto& f = faces[k];
    if (f.size() < 3)
      face_error(k, "has " + std::to_string(f.size()) + " points, needs at least 3");
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f[i] >= points.size()) {
        face_error(k, "index " + std::to_string(f[i] + 1) + " is out of range (" +
                          std::to_string(points.size()) + " points)");
      }
    }
    // Sorted, not pairwise: a face may have hundreds of thousands of points.
    sorted.assign(f.begin(), f.end());
    std::sort(sorted.begin(), sorted.end());
    if (const auto r = std::adjacent_find(sorted.begin(), sorted.end()); r != sorted.end())
      face_error(k, "repeats point " + std::to_string(*r + 1));
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::uint32_t a = f[i], b = f[(i + 1) % f.size()];
      const auto [it, fresh] = owner.emplace(key(a, b), k);
      if (!fresh) {
        face_error(k, "edge " + std::to_string(a + 1) + "->" + std::to_string(b + 1) +
                          " runs the same way in face " + std::to_string(it->second + 1) +
                          " (faces wound inconsistently, or an edge shared by more than 2 faces)");
      }
    }
    try {
      for (const Triangle& t : triangulate_face(points, f, budget)) m.triangles.push_back(t);
    } catch (const Error& e) {
      if (e.code() == ErrorCode::Limit) throw;
      face_error(k, e.what());
    }
  }
  for (std::size_t k = 0; k < faces.size(); ++k) {
    if ((k & 4095) == 4095) budget.check();
    const auto& f = faces[k];
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::uint32_t a = f[i], b = f[(i + 1) % f.size()];
      if (!owner.contains(key(b, a))) {
        face_error(k, "edge " + std::to_string(a + 1) + "->" + std::to_string(b + 1) +
                          " has no face on its other side (the polyhedron is open)");
      }
    }
  }
  const double v = volume(m);
  if (v < 0) {
    fail(ErrorCode::Geometry,
         "polyhedron faces wind inward (clockwise seen from outside): reverse each face's points");
  }
  if (v == 0) fail(ErrorCode::Geometry, "polyhedron is flat (zero volume)");
  return m;
}

}  // namespace versor
