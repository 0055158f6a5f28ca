// Ring separation (csg/rings.h): where Clipper's output rings still meet,
// at a shared point or a point on another ring's edge, they are taken apart
// into rings that Polygon2 and triangulate() accept. Exact integer
// arithmetic on Clipper's grid; no Clipper call.
#include "csg/rings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>

#include <versor/clip.h>

namespace versor::clip_detail {
namespace {

namespace cl = ClipperLib;

// Exact products of coordinate differences (up to 2^54 each).
__extension__ typedef __int128 Wide;

bool less_point(const cl::IntPoint& a, const cl::IntPoint& b) {
  return a.X != b.X ? a.X < b.X : a.Y < b.Y;
}

Wide cross(cl::IntPoint o, cl::IntPoint a, cl::IntPoint b) {
  return static_cast<Wide>(a.X - o.X) * static_cast<Wide>(b.Y - o.Y) -
         static_cast<Wide>(a.Y - o.Y) * static_cast<Wide>(b.X - o.X);
}

// Does the segment a-b pass through the square of half-width r centred on v
// (closed)? Exact.
bool passes_near(cl::IntPoint a, cl::IntPoint b, cl::IntPoint v, cl::cInt r) {
  int below = 0, above = 0;
  for (const cl::IntPoint c : {cl::IntPoint(v.X - r, v.Y - r), cl::IntPoint(v.X + r, v.Y - r),
                               cl::IntPoint(v.X - r, v.Y + r), cl::IntPoint(v.X + r, v.Y + r)}) {
    const Wide side = cross(a, b, c);
    below += side < 0 ? 1 : 0;
    above += side > 0 ? 1 : 0;
  }
  return below < 4 && above < 4;
}

}  // namespace

// Puts vertices into the edges that pass them. With reach 0, the vertices
// lying exactly inside an edge, so that each place where rings meet becomes a
// repeated point. With reach r > 0, every vertex whose square of half-width r
// grid units an edge passes through (snap rounding): the edge is rerouted
// through the vertex, moving it by at most ~1.5r units. Clipper decides the
// order of edges on rounded scanline positions, so it can miss a crossing
// that lies within a unit of a vertex, and no later union finds it; the
// reroute turns such a crossing into a shared point. Returns whether any
// vertex was put in.
bool put_vertices_into_edges(std::vector<cl::Path>& rings, cl::cInt reach) {
  std::vector<cl::IntPoint> points;
  for (const auto& ring : rings) points.insert(points.end(), ring.begin(), ring.end());
  std::sort(points.begin(), points.end(), less_point);
  points.erase(std::unique(points.begin(), points.end()), points.end());

  bool changed = false;
  for (auto& ring : rings) {
    const std::size_t n = ring.size();
    // (edge index, position along the edge, point)
    std::vector<std::tuple<std::size_t, Wide, cl::IntPoint>> inserts;
    for (std::size_t i = 0; i < n; ++i) {
      const cl::IntPoint a = ring[i], b = ring[(i + 1) % n];
      const cl::cInt ylo = std::min(a.Y, b.Y) - reach, yhi = std::max(a.Y, b.Y) + reach;
      const cl::cInt xhi = std::max(a.X, b.X) + reach;
      auto it = std::lower_bound(points.begin(), points.end(),
                                 cl::IntPoint(std::min(a.X, b.X) - reach, ylo), less_point);
      for (; it != points.end() && it->X <= xhi; ++it) {
        const cl::IntPoint v = *it;
        if (v.Y < ylo || v.Y > yhi || v == a || v == b) continue;
        if (reach > 0 ? !passes_near(a, b, v, reach) : cross(a, b, v) != 0) continue;
        const Wide along = static_cast<Wide>(v.X - a.X) * static_cast<Wide>(b.X - a.X) +
                           static_cast<Wide>(v.Y - a.Y) * static_cast<Wide>(b.Y - a.Y);
        inserts.emplace_back(i, along, v);
      }
    }
    if (inserts.empty()) continue;
    changed = true;
    std::sort(inserts.begin(), inserts.end(), [](const auto& x, const auto& y) {
      if (std::get<0>(x) != std::get<0>(y)) return std::get<0>(x) < std::get<0>(y);
      if (std::get<1>(x) != std::get<1>(y)) return std::get<1>(x) < std::get<1>(y);
      return less_point(std::get<2>(x), std::get<2>(y));
    });
    cl::Path out;
    out.reserve(n + inserts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      out.push_back(ring[i]);
      for (; k < inserts.size() && std::get<0>(inserts[k]) == i; ++k) {
        out.push_back(std::get<2>(inserts[k]));
      }
    }
    ring = std::move(out);
  }
  return changed;
}

namespace {

Vec2 unscaled(cl::IntPoint p) {
  return {static_cast<double>(p.X) / kClipScale, static_cast<double>(p.Y) / kClipScale};
}

// One end of an edge at a shared point: the direction from the point along
// the edge, and whether the ring leaves the point by it (out) or arrives.
struct End {
  cl::IntPoint dir;
  std::size_t edge;
  bool out;
};

int half(cl::IntPoint d) {
  return d.Y < 0 || (d.Y == 0 && d.X < 0) ? 1 : 0;
}

// Counter-clockwise order of directions, starting at +x.
bool angle_less(const End& a, const End& b) {
  const int ha = half(a.dir), hb = half(b.dir);
  if (ha != hb) return ha < hb;
  return cross({0, 0}, a.dir, b.dir) > 0;
}

// The point at distance d (scaled units) from p towards p + dir.
Vec2 along(cl::IntPoint p, cl::IntPoint dir, double d) {
  const double dx = static_cast<double>(dir.X), dy = static_cast<double>(dir.Y);
  const double len = std::hypot(dx, dy);
  return {(static_cast<double>(p.X) + d * dx / len) / kClipScale,
          (static_cast<double>(p.Y) + d * dy / len) / kClipScale};
}

double length(cl::IntPoint d) {
  return std::hypot(static_cast<double>(d.X), static_cast<double>(d.Y));
}

struct DirectedEdge {
  cl::IntPoint from, to;
};

// Distance from p to the segment e, in grid units (rounded).
double distance_to(cl::IntPoint p, const DirectedEdge& e) {
  const double ax = static_cast<double>(e.from.X), ay = static_cast<double>(e.from.Y);
  const double dx = static_cast<double>(e.to.X) - ax, dy = static_cast<double>(e.to.Y) - ay;
  const double px = static_cast<double>(p.X) - ax, py = static_cast<double>(p.Y) - ay;
  const double t = std::clamp((px * dx + py * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - t * dx, py - t * dy);
}

// How a ring goes on after an edge: by edge `next`, either through the
// shared end point itself or, cutting the corner, through two points `a` (on
// the arriving edge) and `b` (on the leaving one).
struct Link {
  std::size_t next = 0;
  bool cut = false;
  Vec2 a{}, b{};
};

// Links the edges meeting at p (ends sorted around it), or false when they do
// not alternate between leaving and arriving (rings overlap there).
bool link_at(cl::IntPoint p, std::vector<End>& ends, std::vector<Link>& links, double clearance) {
  if (ends.size() == 2) {  // a plain vertex
    const std::size_t in = ends[0].out ? ends[1].edge : ends[0].edge;
    const std::size_t out = ends[0].out ? ends[0].edge : ends[1].edge;
    if (ends[0].out == ends[1].out) return false;
    links[in].next = out;
    return true;
  }
  std::sort(ends.begin(), ends.end(), angle_less);
  const std::size_t m = ends.size();
  for (std::size_t k = 0; k < m; ++k) {
    const End &e = ends[k], &f = ends[(k + 1) % m];
    if (e.out == f.out || (cross({0, 0}, e.dir, f.dir) == 0 && half(e.dir) == half(f.dir))) {
      return false;  // not alternating, or two ends in one direction
    }
  }
  // Filled sectors: a leaving end followed (counter-clockwise) by an arriving one.
  const std::size_t start = ends[0].out ? 0 : 1;
  std::size_t widest = start;
  double widest_angle = -1;
  for (std::size_t k = start; k < m; k += 2) {
    const End &a = ends[k], &b = ends[(k + 1) % m];
    const double c = static_cast<double>(cross({0, 0}, a.dir, b.dir));
    const double d = static_cast<double>(a.dir.X) * static_cast<double>(b.dir.X) +
                     static_cast<double>(a.dir.Y) * static_cast<double>(b.dir.Y);
    double angle = std::atan2(c, d);
    if (angle < 0) angle += 2 * std::numbers::pi;
    if (angle > widest_angle) {
      widest_angle = angle;
      widest = k;
    }
  }
  const double scale =
      std::max(std::fabs(static_cast<double>(p.X)), std::fabs(static_cast<double>(p.Y)));
  for (std::size_t k = start; k < m; k += 2) {
    const End &leave = ends[k], &arrive = ends[(k + 1) % m];
    Link& link = links[arrive.edge];
    link.next = leave.edge;
    if (k == widest) continue;
    if (cross({0, 0}, leave.dir, arrive.dir) <= 0) return false;  // only the widest may be ≥ 180°
    // A cut that float rounding (STL, 3MF) would undo welds the point back:
    // 2^-21 of its magnitude is four float units in the last place, when
    // the edges are long and no other edge is near enough to be crossed.
    const double shortest = std::min(length(leave.dir), length(arrive.dir));
    const double d = std::max(std::min(0.125, 0.25 * shortest),
                              std::min({std::ldexp(scale, -21), 0.25 * shortest, clearance / 2}));
    link.cut = true;
    link.a = along(p, arrive.dir, d);
    link.b = along(p, leave.dir, d);
  }
  return true;
}

int sign(Wide w) {
  return w > 0 ? 1 : w < 0 ? -1 : 0;
}

}  // namespace

// Rings (filled region on the left of every edge) in which no point repeats,
// or nothing when the rings overlap in a way this cannot resolve.
//
// The rings are taken apart into directed edges. Two opposite copies of an
// edge (an outer ring and a hole that Clipper left sharing a wall with empty
// space on both sides) add nothing to the winding number anywhere and are
// dropped. Around a point P where k edges arrive, the 2k edge ends alternate
// between leaving and arriving, and the filled sectors are those from a
// leaving end counter-clockwise to the next arriving end. The widest sector
// keeps P; in every other one (all narrower than 180°) the arriving edge is
// joined to the leaving edge by a chord across the sector at distance d from
// P, which removes a triangle of area below d²/2 from the region. d is four
// float units in the last place of P (2^-21 of its magnitude), so that the
// two corners stay apart when a file rounds them to float, as long as that
// is under a quarter of both edges and half the distance to the nearest
// other edge, so the triangle holds no other point or edge; never less than
// 1/8 of a grid unit (or a quarter of the edges), which holds no other grid
// point either. Rings may merge (a hole touching its outer ring opens into a
// bay) or split (a ring pinched at a point) on the way.
std::optional<std::vector<std::vector<Vec2>>> separate(const std::vector<cl::Path>& rings) {
  std::vector<DirectedEdge> all;
  for (const auto& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const cl::IntPoint a = ring[i], b = ring[(i + 1) % ring.size()];
      if (a != b) all.push_back({a, b});
    }
  }
  // Cancel opposite copies: sort by segment (forward copies first), then
  // count the copies each way.
  auto forward = [](const DirectedEdge& e) { return less_point(e.from, e.to); };
  auto segment = [&](const DirectedEdge& e) {
    return forward(e) ? std::pair(e.from, e.to) : std::pair(e.to, e.from);
  };
  auto segment_less = [&](const DirectedEdge& e, const DirectedEdge& f) {
    const auto [e0, e1] = segment(e);
    const auto [f0, f1] = segment(f);
    if (e0 != f0) return less_point(e0, f0);
    return less_point(e1, f1);
  };
  std::sort(all.begin(), all.end(), [&](const DirectedEdge& e, const DirectedEdge& f) {
    if (segment_less(e, f) || segment_less(f, e)) return segment_less(e, f);
    return forward(e) && !forward(f);
  });
  std::vector<DirectedEdge> edges;
  edges.reserve(all.size());
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && !segment_less(all[i], all[j])) ++j;
    std::size_t ahead = 0;  // all[i, i + ahead) go forward, the rest of all[i, j) back
    while (i + ahead < j && forward(all[i + ahead])) ++ahead;
    const std::size_t back = j - i - ahead;
    if (ahead > back + 1 || back > ahead + 1) return std::nullopt;  // an edge twice one way
    if (ahead > back) edges.push_back(all[i]);
    if (back > ahead) edges.push_back(all[j - 1]);
    i = j;
  }

  // Ends of edges at each point: (point, edge, leaving).
  std::vector<std::tuple<cl::IntPoint, std::size_t, bool>> at;
  at.reserve(2 * edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    at.emplace_back(edges[e].from, e, true);
    at.emplace_back(edges[e].to, e, false);
  }
  std::sort(at.begin(), at.end(), [](const auto& x, const auto& y) {
    if (std::get<0>(x) != std::get<0>(y)) return less_point(std::get<0>(x), std::get<0>(y));
    return std::get<1>(x) != std::get<1>(y) ? std::get<1>(x) < std::get<1>(y)
                                            : std::get<2>(x) < std::get<2>(y);
  });
  std::vector<Link> links(edges.size());
  std::vector<End> ends;
  for (std::size_t i = 0; i < at.size();) {
    const cl::IntPoint p = std::get<0>(at[i]);
    ends.clear();
    for (; i < at.size() && std::get<0>(at[i]) == p; ++i) {
      const std::size_t e = std::get<1>(at[i]);
      const bool out = std::get<2>(at[i]);
      const cl::IntPoint other = out ? edges[e].to : edges[e].from;
      ends.push_back({{other.X - p.X, other.Y - p.Y}, e, out});
    }
    if (ends.size() % 2 != 0) return std::nullopt;
    // How far the nearest edge not at p is, where p is shared (rare).
    double clearance = 0;
    if (ends.size() > 2) {
      clearance = std::numeric_limits<double>::infinity();
      for (const DirectedEdge& e : edges)
        if (e.from != p && e.to != p) clearance = std::min(clearance, distance_to(p, e));
    }
    if (!link_at(p, ends, links, clearance)) return std::nullopt;
  }

  std::vector<std::vector<Vec2>> out;
  std::vector<bool> done(edges.size(), false);
  for (std::size_t e0 = 0; e0 < edges.size(); ++e0) {
    if (done[e0]) continue;
    std::vector<Vec2> ring;
    std::size_t e = e0;
    do {
      done[e] = true;
      const Link& link = links[e];
      if (link.cut) {
        ring.push_back(link.a);
        ring.push_back(link.b);
      } else {
        ring.push_back(unscaled(edges[e].to));
      }
      e = link.next;
    } while (e != e0 && !done[e]);
    if (e != e0) return std::nullopt;  // cannot happen when every point is balanced
    if (ring.size() >= 3) out.push_back(std::move(ring));
  }
  return out;
}

// No two edges cross properly (meeting at a point or overlapping along a
// line is left to separate()). A sweep along x.
bool crossing_free(const std::vector<cl::Path>& rings) {
  struct Edge {
    cl::IntPoint a, b;  // a before b in (x, y) order
  };
  std::vector<Edge> edges;
  for (const auto& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      cl::IntPoint a = ring[i], b = ring[(i + 1) % ring.size()];
      if (less_point(b, a)) std::swap(a, b);
      edges.push_back({a, b});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& e, const Edge& f) { return less_point(e.a, f.a); });
  std::vector<const Edge*> active;
  for (const Edge& e : edges) {
    std::erase_if(active, [&](const Edge* f) { return f->b.X < e.a.X; });
    const cl::cInt lo = std::min(e.a.Y, e.b.Y), hi = std::max(e.a.Y, e.b.Y);
    for (const Edge* f : active) {
      if (std::max(f->a.Y, f->b.Y) < lo || std::min(f->a.Y, f->b.Y) > hi) continue;
      const int d1 = sign(cross(e.a, e.b, f->a)), d2 = sign(cross(e.a, e.b, f->b));
      const int d3 = sign(cross(f->a, f->b, e.a)), d4 = sign(cross(f->a, f->b, e.b));
      if (d1 * d2 < 0 && d3 * d4 < 0) return false;
    }
    active.push_back(&e);
  }
  return true;
}

}  // namespace versor::clip_detail
