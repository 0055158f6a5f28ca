// Sweeps along paths (versor/sweep.h): frames by double reflection, the
// tube's mesh, helices.
#include <versor/error.h>
#include <versor/sweep.h>

#include <cmath>
#include <numbers>
#include <string>

#include "geometry/budget.h"
#include "geometry/validate.h"

namespace versor {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3 unit(Vec3 v) {
  return v / norm(v);
}

// v rotated by `a` radians about the unit axis k (Rodrigues).
Vec3 turned(Vec3 v, Vec3 k, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return c * v + s * cross(k, v) + ((1 - c) * dot(k, v)) * k;
}

// v with its component along the unit vector t removed, made unit; or zero.
Vec3 across(Vec3 v, Vec3 t) {
  const Vec3 w = v - dot(v, t) * t;
  const double n = norm(w);
  return n > 1e-9 ? w / n : Vec3{};
}

Quat frame_rotation(Vec3 n, Vec3 b, Vec3 t) {
  const double m[3][3] = {{n.x, b.x, t.x}, {n.y, b.y, t.y}, {n.z, b.z, t.z}};
  return Quat::from_rotation_matrix(m);
}

std::string point_name(std::size_t i) {
  return std::to_string(i + 1);
}

}  // namespace

std::vector<Transform> sweep_frames(std::vector<Vec3> path, FrameKind kind, bool closed) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!is_finite(path[i]))
      fail(ErrorCode::InvalidArgument, "sweep: path point " + point_name(i) + " is not finite");
  }
  if (closed && path.size() > 1 && path.front() == path.back()) path.pop_back();
  const std::size_t n = path.size(), least = closed ? 3 : 2;
  if (n < least) {
    fail(ErrorCode::InvalidArgument, std::string("sweep: a") + (closed ? " closed" : "") +
                                         " path needs at least " + std::to_string(least) +
                                         " points, got " + std::to_string(n));
  }
  const std::size_t segments = closed ? n : n - 1;
  std::vector<Vec3> dir(segments);
  for (std::size_t j = 0; j < segments; ++j) {
    const Vec3 d = path[(j + 1) % n] - path[j];
    if (!(norm(d) > 0)) {
      fail(ErrorCode::InvalidArgument, "sweep: path points " + point_name(j) + " and " +
                                           point_name((j + 1) % n) +
                                           " coincide (a zero-length segment)");
    }
    dir[j] = unit(d);
  }
  // Tangents: the bisector of the two segments at a point (one at an open end).
  std::vector<Vec3> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool first = i == 0 && !closed, last = i == n - 1 && !closed;
    const Vec3 sum = first  ? dir[0]
                     : last ? dir[n - 2]
                            : dir[(i + segments - 1) % segments] + dir[i];
    if (!(norm(sum) > 1e-9)) {
      fail(ErrorCode::InvalidArgument,
           "sweep: the path turns straight back on itself at point " + point_name(i));
    }
    t[i] = unit(sum);
  }
  Vec3 n0 = across({1, 0, 0}, t[0]);
  if (norm(n0) < 1e-3 || std::fabs(t[0].x) > 1 - 1e-6) n0 = across({0, 1, 0}, t[0]);
  std::vector<Vec3> r(n);
  r[0] = n0;
  if (kind == FrameKind::Rmf) {
    // Double reflection: reflect in the plane bisecting the chord, then in
    // the one taking the reflected tangent onto the next tangent.
    auto step = [&](Vec3 ri, std::size_t i, std::size_t k) {
      const Vec3 v1 = path[k] - path[i];
      const double c1 = dot(v1, v1);
      const Vec3 rl = ri - (2 / c1) * dot(v1, ri) * v1, tl = t[i] - (2 / c1) * dot(v1, t[i]) * v1;
      const Vec3 v2 = t[k] - tl;
      const double c2 = dot(v2, v2);
      const Vec3 next = c2 > 1e-300 ? rl - (2 / c2) * dot(v2, rl) * v2 : rl;
      const Vec3 clean = across(next, t[k]);  // no drift out of the normal plane
      return norm(clean) > 0 ? clean : next;
    };
    for (std::size_t i = 0; i + 1 < n; ++i) r[i + 1] = step(r[i], i, i + 1);
    if (closed) {
      // Round the loop the frame comes back turned by phi about t[0]; undo
      // it gradually, in proportion to arc length.
      const Vec3 back = step(r[n - 1], n - 1, 0);
      const double phi = std::atan2(dot(cross(r[0], back), t[0]), dot(r[0], back));
      double total = 0;
      for (std::size_t j = 0; j < segments; ++j) total += norm(path[(j + 1) % n] - path[j]);
      double s = 0;
      for (std::size_t i = 1; i < n; ++i) {
        s += norm(path[i] - path[i - 1]);
        r[i] = across(turned(r[i], t[i], -phi * s / total), t[i]);
      }
    }
  } else {
    for (std::size_t i = 1; i < n; ++i) {
      Vec3 ni{};
      if (kind == FrameKind::Frenet) {
        const std::size_t a = closed ? (i + n - 1) % n : i - 1;
        const std::size_t b = closed ? (i + 1) % n : std::min(i + 1, n - 1);
        ni = across(t[b] - t[a], t[i]);
      } else {
        ni = across(n0, t[i]);
      }
      if (!(norm(ni) > 0)) ni = across(r[i - 1], t[i]);  // straight (or along n0): carry on
      if (!(norm(ni) > 0)) ni = across(n0, t[i]);
      r[i] = ni;
    }
    if (kind == FrameKind::Frenet) {
      // The first frame follows the curvature too where there is any.
      const Vec3 k0 =
          across(t[closed ? 1 : std::min<std::size_t>(1, n - 1)] - t[closed ? n - 1 : 0], t[0]);
      if (norm(k0) > 0) r[0] = k0;
    }
  }
  std::vector<Transform> frames;
  frames.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    frames.emplace_back(path[i], Vec3{1, 1, 1}, frame_rotation(r[i], cross(t[i], r[i]), t[i]),
                        Vec3{});
  }
  return frames;
}

Mesh sweep(const Polygon2& profile, const std::vector<Vec3>& path, const Sweep& o,
           const Budget& budget) {
  if (profile.rings.empty() || !(area(profile) > 0))
    fail(ErrorCode::InvalidArgument, "sweep: the profile has no area");
  if (!std::isfinite(o.twist)) fail(ErrorCode::InvalidArgument, "sweep: twist must be finite");
  if (!std::isfinite(o.scale.x) || !std::isfinite(o.scale.y) || !(o.scale.x > 0 && o.scale.y > 0)) {
    fail(ErrorCode::InvalidArgument, "sweep: scale must be positive, got (" +
                                         format_number(o.scale.x) + ", " +
                                         format_number(o.scale.y) + ")");
  }
  if (o.closed && std::fmod(o.twist, 360) != 0) {
    fail(ErrorCode::InvalidArgument,
         "sweep: a closed path needs a twist of whole turns (360° "
         "steps), or its ends would not meet; got " +
             format_number(o.twist));
  }
  if (o.closed && (o.scale.x != 1 || o.scale.y != 1))
    fail(ErrorCode::InvalidArgument,
         "sweep: a closed path cannot scale the profile (its ends meet)");
  const std::vector<Transform> frames = sweep_frames(path, o.frames, o.closed);
  const std::size_t n = frames.size();
  std::vector<Vec2> pts;
  std::vector<std::size_t> start;
  for (const auto& ring : profile.rings) {
    start.push_back(pts.size());
    pts.insert(pts.end(), ring.begin(), ring.end());
  }
  const std::size_t per = pts.size();
  const std::vector<Triangle> cap =
      o.closed ? std::vector<Triangle>{} : triangulate(profile, budget);
  const std::size_t rows = o.closed ? n : n - 1;
  check_triangle_budget(
      2.0 * static_cast<double>(per * rows) + 2.0 * static_cast<double>(cap.size()), "this sweep");
  // Arc length fractions, for twist and scale.
  std::vector<double> s(n + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    if (i == n && !o.closed) break;
    s[i] = s[i - 1] + norm(frames[i % n].translation() - frames[i - 1].translation());
  }
  const double total = o.closed ? s[n] : s[n - 1];
  Mesh m;
  m.vertices.reserve(per * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double f = s[i] / total;
    const double a = -o.twist * f * kPi / 180, c = std::cos(a), sn = std::sin(a);
    const double sx = 1 + (o.scale.x - 1) * f, sy = 1 + (o.scale.y - 1) * f;
    const Mat4 frame = frames[i].matrix();
    for (Vec2 v : pts) {
      const Vec3 local = o.twist == 0
                             ? Vec3{sx * v.x, sy * v.y, 0}
                             : Vec3{sx * (c * v.x - sn * v.y), sy * (sn * v.x + c * v.y), 0};
      m.vertices.push_back(frame.apply_point(local));
    }
  }
  auto at = [per](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(i * per + j); };
  for (std::size_t i = 0; i < rows; ++i) {
    const std::size_t k = (i + 1) % n;
    for (std::size_t ring = 0; ring < start.size(); ++ring) {
      const std::size_t o0 = start[ring], len = profile.rings[ring].size();
      for (std::size_t j = 0; j < len; ++j) {
        const std::size_t a = o0 + j, b = o0 + (j + 1) % len;
        m.triangles.push_back({at(i, a), at(i, b), at(k, b)});
        m.triangles.push_back({at(i, a), at(k, b), at(k, a)});
      }
    }
  }
  for (const Triangle& t : cap) {
    m.triangles.push_back({at(0, t[0]), at(0, t[2]), at(0, t[1])});
    m.triangles.push_back({at(n - 1, t[0]), at(n - 1, t[1]), at(n - 1, t[2])});
  }
  validate_solid(m, "sweep");
  const SelfIntersections x = find_self_intersections(m, budget);
  if (x.pairs > 0) {
    fail(ErrorCode::Geometry, "sweep: the tube intersects itself near " + to_string(x.sample) +
                                  " (the path bends tighter than the profile is wide, or "
                                  "crosses itself)");
  }
  return m;
}

std::vector<Vec3> helix_points(const Helix& h) {
  auto positive = [](double v, const char* what) {
    if (!std::isfinite(v) || !(v > 0)) {
      fail(ErrorCode::InvalidArgument,
           std::string("helix: ") + what + " must be positive, got " + format_number(v));
    }
  };
  positive(h.r, "r");
  positive(h.pitch, "pitch");
  positive(h.turns, "turns");
  const double per_turn = circle_segments(h.r, h.resolution);
  const double count = std::ceil(per_turn * h.turns - 1e-9);
  if (count > kMaxSegments * 100.0) fail(ErrorCode::InvalidArgument, "helix: too many segments");
  const auto segments = static_cast<std::size_t>(std::max(1.0, count));
  std::vector<Vec3> p;
  p.reserve(segments + 1);
  const double sign = h.left ? -1 : 1;
  for (std::size_t k = 0; k <= segments; ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(segments);
    const double a = sign * 2 * kPi * h.turns * f;
    p.push_back({h.r * std::cos(a), h.r * std::sin(a), h.pitch * h.turns * f});
  }
  return p;
}

}  // namespace versor
