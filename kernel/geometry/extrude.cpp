#include <versor/error.h>
#include <versor/geometry.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_set>

#include "geometry/budget.h"

namespace versor {
namespace {

constexpr double kPi = std::numbers::pi;

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t{a} << 32) | b;
}

// Directed boundary edges of a triangulated region, in triangle order: an edge
// a->b of a counter-clockwise triangle whose reverse no triangle uses. The
// region lies to its left, so a wall standing on it faces right. This holds
// whatever way the caller's rings wind.
std::vector<std::array<std::uint32_t, 2>> boundary(const std::vector<Triangle>& cap) {
  std::unordered_set<std::uint64_t> edges;
  for (const Triangle& t : cap)
    for (int i = 0; i < 3; ++i) edges.insert(edge_key(t[i], t[(i + 1) % 3]));
  std::vector<std::array<std::uint32_t, 2>> out;
  for (const Triangle& t : cap) {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      if (!edges.contains(edge_key(b, a))) out.push_back({a, b});
    }
  }
  return out;
}

std::vector<Vec2> flat_points(const Polygon2& p) {
  std::vector<Vec2> pts;
  pts.reserve(point_count(p));
  for (const auto& ring : p.rings) pts.insert(pts.end(), ring.begin(), ring.end());
  return pts;
}

double max_radius(const std::vector<Vec2>& pts) {
  double r = 0;
  for (Vec2 v : pts) r = std::max(r, std::hypot(v.x, v.y));
  return r;
}

// A prism-like solid over `cap` through `layers` copies of its points, the
// first and last layers capped (unless `closed`
// joins the last layer back onto the first), walls between neighbours.
// `vertex(i, layer)` names the mesh vertex of a point in a layer (so points
// that several layers share, on a revolve's axis, are one vertex);
// triangles that collapse onto a repeated vertex are dropped.
template <class Vertex>
Mesh stack_layers(const std::vector<Triangle>& cap, std::uint32_t layers, bool closed,
                  Vertex vertex, Mesh m, const Budget& budget) {
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a != b && b != c && a != c) m.triangles.push_back({a, b, c});
  };
  if (!closed) {
    std::size_t done = 0;
    for (const Triangle& t : cap) {
      if ((++done & 65535) == 0) budget.check();
      add(vertex(t[0], 0), vertex(t[2], 0), vertex(t[1], 0));  // first layer faces back
      const std::uint32_t l = layers - 1;
      add(vertex(t[0], l), vertex(t[1], l), vertex(t[2], l));
    }
  }
  const auto walls = boundary(cap);
  const std::uint32_t steps = closed ? layers : layers - 1;
  for (std::uint32_t k = 0; k < steps; ++k) {
    budget.check();  // a layer has at most kMaxPrimitiveTriangles / 2 walls
    const std::uint32_t k1 = (k + 1) % layers;
    for (const auto& [a, b] : walls) {
      add(vertex(a, k), vertex(b, k), vertex(b, k1));
      add(vertex(a, k), vertex(b, k1), vertex(a, k1));
    }
  }
  return m;
}

// An extrusion whose last layer is scaled to 0 in x, in y or in both (as
// OpenSCAD's scale = 0 or {0, 1}): `m` holds slices + 1 layers of n points,
// and the last layer lies on a line (x = 0 or y = 0) or at one point. Its
// points are welded by position along that line; it gets no cap; and each
// wall quad reaching it is split at every welded point between its two top
// corners, so that the walls meet edge to edge along the line. The result is
// checked: an outline whose boundary crosses the line's sweep more than twice
// over (a U turned 90 degrees) would put three faces on one edge.
Mesh collapse_top(const std::vector<Triangle>& cap, std::uint32_t n, std::uint32_t slices, Mesh m,
                  Vec2 scale) {
  const std::uint32_t top = slices * n;
  // The coordinate along the line (0 for the point).
  auto along = [&](std::uint32_t i) {
    const Vec3 v = m.vertices[top + i];
    return scale.x == 0 && scale.y == 0 ? 0.0 : scale.x == 0 ? v.y : v.x;
  };
  // Positions along the line that differ by rounding only (a circle's
  // points at θ and 180° - θ) are one point: within 1e-9 of the extent.
  std::vector<double> raw;
  double extent = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    raw.push_back(along(i));
    extent = std::max(extent, std::fabs(raw.back()));
  }
  std::sort(raw.begin(), raw.end());
  raw.erase(std::unique(raw.begin(), raw.end()), raw.end());
  const double eps = 1e-9 * std::max(extent, 1e-300);
  std::vector<double> stops;                       // one value per welded point
  std::vector<std::uint32_t> cluster(raw.size());  // raw value -> its stop
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (stops.empty() || raw[k] - stops.back() > eps) stops.push_back(raw[k]);
    cluster[k] = static_cast<std::uint32_t>(stops.size() - 1);
  }
  const double z = m.vertices[top].z;
  std::vector<std::uint32_t> welded(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    welded[i] = cluster[static_cast<std::size_t>(
        std::lower_bound(raw.begin(), raw.end(), along(i)) - raw.begin())];
  }
  m.vertices.resize(top);
  for (double u : stops)
    m.vertices.push_back(scale.x == 0 && scale.y == 0 ? Vec3{0, 0, z}
                         : scale.x == 0               ? Vec3{0, u, z}
                                                      : Vec3{u, 0, z});
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a != b && b != c && a != c) m.triangles.push_back({a, b, c});
  };
  for (const Triangle& t : cap) add(t[0], t[2], t[1]);  // the first layer faces back
  const auto walls = boundary(cap);
  for (std::uint32_t k = 0; k + 1 < slices; ++k) {
    for (const auto& [a, b] : walls) {
      add(k * n + a, k * n + b, (k + 1) * n + b);
      add(k * n + a, (k + 1) * n + b, (k + 1) * n + a);
    }
  }
  const std::uint32_t k = slices - 1;
  for (const auto& [a, b] : walls) {
    const std::uint32_t ta = welded[a], tb = welded[b];
    add(k * n + a, k * n + b, top + tb);
    // From b's top corner back to a's, through every stop between them.
    const int step = ta > tb ? 1 : -1;
    for (std::uint32_t j = tb; j != ta; j = static_cast<std::uint32_t>(static_cast<int>(j) + step))
      add(k * n + a, top + j, top + static_cast<std::uint32_t>(static_cast<int>(j) + step));
  }
  const ManifoldReport r = check_manifold(m);
  if (!r.ok()) {
    fail(ErrorCode::Geometry,
         std::string("linear_extrude with scale ") +
             (scale.x == 0 && scale.y == 0 ? "0" : "to a line") +
             " of this outline does not close into a solid (the outline folds back over the "
             "line it is scaled onto); scale it to a small positive size instead");
  }
  return m;
}

}  // namespace

int extrude_slices(const Polygon2& p, const LinearExtrude& o) {
  if (o.slices) {
    if (*o.slices < 1 || *o.slices > kMaxSegments) {
      fail(ErrorCode::InvalidArgument, "slices must be a whole number from 1 to " +
                                           std::to_string(kMaxSegments) + ", got " +
                                           std::to_string(*o.slices));
    }
    return *o.slices;
  }
  if (o.twist == 0) return 1;
  const int around = circle_segments(std::max(max_radius(flat_points(p)), 1e-9), o.resolution);
  const double n = std::ceil(around * std::fabs(o.twist) / 360);
  if (n > kMaxSegments) fail(ErrorCode::InvalidArgument, "the twist needs too many slices");
  return std::max(1, static_cast<int>(n));
}

Mesh linear_extrude(const Polygon2& p, const LinearExtrude& o, const Budget& budget) {
  const double h = o.height;
  if (!std::isfinite(h) || !(h > 0)) {
    fail(ErrorCode::InvalidArgument,
         "linear_extrude height must be positive, got " + format_number(h));
  }
  if (!std::isfinite(o.twist)) fail(ErrorCode::InvalidArgument, "twist must be finite");
  if (!std::isfinite(o.scale.x) || !std::isfinite(o.scale.y) ||
      !(o.scale.x >= 0 && o.scale.y >= 0)) {
    fail(ErrorCode::InvalidArgument, "linear_extrude scale must be positive or 0, got (" +
                                         format_number(o.scale.x) + ", " +
                                         format_number(o.scale.y) + ")");
  }
  const std::vector<Triangle> cap = triangulate(p, budget);  // validates the rings
  const std::vector<Vec2> pts = flat_points(p);
  const auto n = static_cast<std::uint32_t>(pts.size());
  const auto slices = static_cast<std::uint32_t>(extrude_slices(p, o));
  check_triangle_budget(2.0 * n * slices + 2.0 * static_cast<double>(cap.size()),
                        "this linear_extrude");
  const double z0 = o.center ? -h / 2 : 0;
  Mesh m;
  m.vertices.reserve(static_cast<std::size_t>(n) * (slices + 1));
  for (std::uint32_t k = 0; k <= slices; ++k) {
    budget.check();
    // As OpenSCAD: rotate by -twist·t (clockwise seen from +z), then scale.
    const double t = static_cast<double>(k) / slices;
    const double a = -o.twist * t * kPi / 180, c = std::cos(a), s = std::sin(a);
    const double sx = 1 + (o.scale.x - 1) * t, sy = 1 + (o.scale.y - 1) * t;
    const double z = k == slices ? z0 + h : z0 + h * t;
    for (Vec2 v : pts) {
      if (o.twist == 0) {
        m.vertices.push_back({sx * v.x, sy * v.y, z});
      } else {
        m.vertices.push_back({sx * (c * v.x - s * v.y), sy * (s * v.x + c * v.y), z});
      }
    }
  }
  if (o.scale.x == 0 || o.scale.y == 0) return collapse_top(cap, n, slices, std::move(m), o.scale);
  return stack_layers(
      cap, slices + 1, false, [n](std::uint32_t i, std::uint32_t k) { return k * n + i; },
      std::move(m), budget);
}

Mesh rotate_extrude(const Polygon2& p, const RotateExtrude& o, const Budget& budget) {
  const double angle = o.angle;
  if (!std::isfinite(angle) || angle == 0 || std::fabs(angle) > 360) {
    fail(ErrorCode::InvalidArgument,
         "rotate_extrude angle must be in [-360, 0) or (0, 360], got " + format_number(angle));
  }
  const std::vector<Triangle> cap = triangulate(p, budget);
  const std::vector<Vec2> pts = flat_points(p);
  double rmax = 0;
  for (Vec2 v : pts) {
    if (v.x < 0) {
      fail(ErrorCode::Geometry,
           "rotate_extrude needs the 2D shape in x >= 0 (its distance from "
           "the axis); it reaches x = " +
               format_number(v.x));
    }
    rmax = std::max(rmax, v.x);
  }
  const bool full = std::fabs(angle) == 360;
  const int around = circle_segments(rmax, o.resolution);
  const auto steps = static_cast<std::uint32_t>(
      full ? around : std::max(1.0, std::ceil(around * std::fabs(angle) / 360)));
  const std::uint32_t layers = full ? steps : steps + 1;
  check_triangle_budget(
      2.0 * static_cast<double>(pts.size()) * steps + 2.0 * static_cast<double>(cap.size()),
      "this rotate_extrude");
  const auto n = static_cast<std::uint32_t>(pts.size());

  // Points on the axis are one vertex for every layer; the others get one per layer.
  std::vector<std::uint32_t> axis_vertex(n, 0);
  Mesh m;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (pts[i].x == 0) {
      axis_vertex[i] = static_cast<std::uint32_t>(m.vertices.size());
      m.vertices.push_back({0, 0, pts[i].y});
    }
  }
  const auto ring_base = static_cast<std::uint32_t>(m.vertices.size());
  for (std::uint32_t k = 0; k < layers; ++k) {
    const double a = angle * k / steps * kPi / 180;
    const double c = k == 0 ? 1 : std::cos(a), s = k == 0 ? 0 : std::sin(a);
    for (Vec2 v : pts) m.vertices.push_back({v.x * c, v.x * s, v.y});  // axis points: unused
  }
  auto vertex = [&](std::uint32_t i, std::uint32_t k) {
    return pts[i].x == 0 ? axis_vertex[i] : ring_base + k * n + i;
  };
  Mesh out = stack_layers(cap, layers, full, vertex, std::move(m), budget);
  // Drop the per-layer copies of axis points, which no triangle uses.
  drop_unused_vertices(out);
  // (x, y, angle) is a left-handed frame for a positive sweep: turn the
  // solid outward whichever way it came out.
  if (volume(out) < 0) {
    for (Triangle& t : out.triangles) std::swap(t[1], t[2]);
  }
  return out;
}

}  // namespace versor
