// The plane engine's output as triangles (csg/plane_mesh.h): the polygons
// of each plane joined into regions, corners where a region's boundary runs
// straight on left out where every region agrees, and each region cut into
// triangles (convex ones by an exact fan, others by CGAL's constrained
// triangulation, through polygon.h), so the mesh has about as few triangles
// as the solid's faces need.
#include <versor/error.h>
#include <versor/parallel.h>
#include <versor/polygon.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <optional>
#include <span>
#include <unordered_map>

#include "csg/plane_mesh.h"

namespace versor::plane {

namespace {}  // namespace

Vec3 PlaneMesh::world(const Point& p) const {
  return {grid.origin.x + grid.h * p.ax, grid.origin.y + grid.h * p.ay,
          grid.origin.z + grid.h * p.az};
}

namespace {

// Triangles of a convex polygon whose corners may include points where the
// boundary runs straight on (corners of neighbouring polygons). Every
// triangle has an edge on the boundary and its third corner strictly off
// that edge's line, so none is flat: a fan from a strict corner c over the
// edges not on c's two runs, and each of those runs fanned instead from the
// corner just beyond its far end (which no line of the run passes through).
void triangulate_convex(const std::vector<Point>& points, const std::vector<Plane>& planes,
                        const std::uint32_t* v, const std::uint32_t* e, std::size_t n,
                        std::vector<Triangle>& out) {
  // strict[i]: the boundary turns at corner i (the next corner is off the
  // line of the edge coming in).
  std::vector<char> strict(n);
  std::size_t first = n;
  for (std::size_t i = 0; i < n; ++i) {
    strict[i] = side(points[v[(i + 1) % n]], planes[e[(i + n - 1) % n]]) != 0;
    if (strict[i] && first == n) first = i;
  }
  if (first == n) throw Error(ErrorCode::Geometry, "a face of a boolean result is flat");
  auto V = [&](std::size_t j) { return v[(first + j) % n]; };
  auto turns = [&](std::size_t j) { return strict[(first + j) % n] != 0; };
  std::size_t ia = 1;  // the next strict corner after V(0)
  while (!turns(ia)) ++ia;
  std::size_t ib = n - 1;  // the strict corner before V(0), going back
  while (!turns(ib)) --ib;
  if (ia >= ib) throw Error(ErrorCode::Geometry, "a face of a boolean result is flat");
  // The fan's triangles j = ia .. ib - 1; the first and the last may be
  // replaced by the fans of V(0)'s runs.
  const bool run_a = ia > 1, run_b = ib < n - 1;
  const bool single = ia + 1 == ib;
  for (std::size_t j = ia; j < ib; ++j) {
    if ((j == ia && run_a) || (j == ib - 1 && run_b && !(single && run_a))) continue;
    out.push_back({V(0), V(j), V(j + 1)});
  }
  if (run_a) {
    // V(0) .. V(ia) lie on one line: fan them from V(ia + 1).
    const std::uint32_t x = V(ia + 1);
    // With a single fan triangle and a run at both ends, the first of these,
    // V(0) V(1) x, has the other run as an edge: left to that run's fan.
    for (std::size_t j = (single && run_b) ? 1 : 0; j < ia; ++j) out.push_back({V(j), V(j + 1), x});
  }
  if (run_b) {
    // V(ib) .. V(n) = V(0) lie on one line: fan them from V(ib - 1), or
    // from V(1) when that triangle went to the other run.
    const std::uint32_t y = (single && run_a) ? V(1) : V(ib - 1);
    for (std::size_t j = ib; j < n; ++j) out.push_back({V(j), V(j + 1), y});
  }
}

// Whether a, b, c (approximations of exact points, each coordinate within a
// few units in the last place) surely turn counter-clockwise.
bool surely_ccw(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
  const double det = ux * vy - uy * vx;
  const double big = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y),
                               std::fabs(c.x), std::fabs(c.y)});
  // A coordinate is double(X) / double(W), each within 2^-52 of its value
  // (exact_int.h), so within 2.5 * 2^-52 of the largest; a difference of two
  // within twice that (its own rounding is in the last term of the bound).
  const double e = 5 * big * 0x1p-52;
  const double bound = e * (std::fabs(ux) + std::fabs(uy) + std::fabs(vx) + std::fabs(vy)) +
                       2 * e * e + 0x1p-50 * (std::fabs(ux * vy) + std::fabs(uy * vx));
  return det > bound;
}

// A plane's coefficients in lowest terms (its orientation kept): equal for
// every description of one oriented plane.
struct PlaneKey {
  std::int64_t n[3];
  i128 d;
  friend bool operator==(const PlaneKey&, const PlaneKey&) = default;
};
struct PlaneKeyHash {
  std::size_t operator()(const PlaneKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
    for (std::int64_t c : k.n) mix(static_cast<std::uint64_t>(c));
    mix(static_cast<std::uint64_t>(k.d));
    mix(static_cast<std::uint64_t>(k.d >> 64));
    return static_cast<std::size_t>(h);
  }
};

// Stein's binary gcd (no 128-bit division, which is a slow library call).
exact::u128 gcd128(exact::u128 a, exact::u128 b) {
  if (a == 0) return b;
  if (b == 0) return a;
  auto ctz = [](exact::u128 x) {
    const auto lo = static_cast<std::uint64_t>(x);
    return lo ? std::countr_zero(lo) : 64 + std::countr_zero(static_cast<std::uint64_t>(x >> 64));
  };
  const int shift = std::min(ctz(a), ctz(b));
  a >>= ctz(a);
  while (b) {
    b >>= ctz(b);
    if (a > b) std::swap(a, b);
    b -= a;
  }
  return a << shift;
}

// Stein's gcd on 64 bits (most planes' normals are coprime: then d is not
// looked at, and no 128-bit gcd is needed).
std::uint64_t gcd64(std::uint64_t a, std::uint64_t b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = std::countr_zero(a | b);
  a >>= std::countr_zero(a);
  while (b) {
    b >>= std::countr_zero(b);
    if (a > b) std::swap(a, b);
    b -= a;
  }
  return a << shift;
}

PlaneKey canonical(const Plane& p) {
  auto mag = [](i128 v) { return static_cast<exact::u128>(v < 0 ? -v : v); };
  auto mag64 = [](std::int64_t v) {
    return v < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  };
  const std::uint64_t gn = gcd64(gcd64(mag64(p.n[0]), mag64(p.n[1])), mag64(p.n[2]));
  if (gn == 1) return {{p.n[0], p.n[1], p.n[2]}, p.d};
  exact::u128 g = gcd128(gn, mag(p.d));
  if (g == 0) g = 1;
  const auto gi = static_cast<i128>(g);
  return {{static_cast<std::int64_t>(p.n[0] / gi), static_cast<std::int64_t>(p.n[1] / gi),
           static_cast<std::int64_t>(p.n[2] / gi)},
          p.d / gi};
}

// The faces of each region, in face order (one array: most regions have a
// single face).
struct Groups {
  std::vector<std::uint32_t> begin, items;
  std::size_t size() const { return begin.size() - 1; }
  std::span<const std::uint32_t> operator[](std::size_t g) const {
    return {items.data() + begin[g], items.data() + begin[g + 1]};
  }
};

}  // namespace

std::vector<Plane> PlaneMesh::made_planes() const {
  std::vector<Plane> out;
  out.reserve(planes.size());
  for (const PlaneCoefs& c : planes) out.push_back(c.plane());
  return out;
}

std::shared_ptr<const std::vector<Point>> PlaneMesh::made_points(
    const std::vector<Plane>& made) const {
  if (auto kept = cache.peek())
    return kept;  // (a copy of 200 bytes a point cost more than to_mesh)
  struct Held {
    std::vector<Point> points;
    PointPool pool;
  };
  auto held = std::make_shared<Held>();
  std::vector<Point>& out = held->points;
  out.reserve(points.size());
  held->pool.reserve(static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), [](const Corner& c) { return !c.grid; })));
  for (const Corner& c : points) {
    if (c.grid) {
      out.push_back(
          Point::on_grid({static_cast<std::int32_t>(c.at[0]), static_cast<std::int32_t>(c.at[1]),
                          static_cast<std::int32_t>(c.at[2])}));
    } else {
      const std::optional<Met> p = meet(made[c.at[0]], made[c.at[1]], made[c.at[2]]);
      if (!p) throw Error(ErrorCode::Geometry, "a corner of a boolean result has lost its planes");
      out.push_back(held->pool.home(*p));
      out.back().def = c.at;
    }
  }
  return {held, &held->points};
}

std::size_t triangle_count(const PlaneMesh& m) {
  return m.corner.size() - 2 * m.faces();
}

Mesh to_mesh(const PlaneMesh& m, std::vector<std::uint32_t>* points, const Budget* budget) {
  const std::size_t faces = m.faces();
  const std::vector<Plane> planes = m.made_planes();
  const std::shared_ptr<const std::vector<Point>> held = m.made_points(planes);
  const std::vector<Point>& pts = *held;
  // Regions: faces on one oriented plane (their support planes in lowest
  // terms, worked out once a plane).
  std::vector<std::uint32_t> group(faces);
  Groups members;
  {
    std::vector<std::uint32_t> of_plane(planes.size(), UINT32_MAX);
    std::unordered_map<PlaneKey, std::uint32_t, PlaneKeyHash> ids;
    ids.reserve(planes.size());
    std::uint32_t groups = 0;
    for (std::size_t f = 0; f < faces; ++f) {
      std::uint32_t& g = of_plane[m.support[f]];
      if (g == UINT32_MAX)
        g = ids.try_emplace(canonical(planes[m.support[f]]), groups).first->second;
      if (g == groups) ++groups;
      group[f] = g;
    }
    members.begin.assign(groups + 1, 0);
    for (std::size_t f = 0; f < faces; ++f) ++members.begin[group[f] + 1];
    for (std::uint32_t g = 0; g < groups; ++g) members.begin[g + 1] += members.begin[g];
    members.items.resize(faces);
    std::vector<std::uint32_t> fill(members.begin.begin(), members.begin.end() - 1);
    for (std::size_t f = 0; f < faces; ++f)
      members.items[fill[group[f]]++] = static_cast<std::uint32_t>(f);
  }
  std::vector<std::uint32_t> slot_face(m.corner.size());
  for (std::size_t f = 0; f < faces; ++f)
    for (std::uint32_t s = m.begin[f]; s < m.begin[f + 1]; ++s)
      slot_face[s] = static_cast<std::uint32_t>(f);
  auto next_slot = [&](std::uint32_t s) {
    const std::uint32_t f = slot_face[s];
    return s + 1 == m.begin[f + 1] ? m.begin[f] : s + 1;
  };
  // A slot is on its region's boundary when the face across is in another region.
  auto on_boundary = [&](std::uint32_t s) {
    const std::uint32_t t = m.across[s];
    return t == UINT32_MAX || group[slot_face[t]] != group[slot_face[s]];
  };
  auto end_of = [&](std::uint32_t s) { return m.corner[next_slot(s)]; };
  // The region's boundary edge after boundary slot s: turning about its end
  // through the region's faces until the boundary (where the region meets
  // itself at a corner, this keeps the region on the same side).
  auto next_boundary = [&](std::uint32_t s) {
    std::uint32_t t = next_slot(s);
    for (std::size_t guard = 0; !on_boundary(t); ++guard) {
      t = next_slot(m.across[t]);
      if (guard > m.corner.size())
        throw Error(ErrorCode::Geometry, "a region's boundary does not close");
    }
    return t;
  };

  // Corners kept: those where some region's boundary turns or meets itself,
  // and every corner of a region triangulated face by face; a corner every
  // region's boundary passes straight through is left out of all of them.
  std::vector<char> keep(pts.size(), 0);
  std::vector<char> whole(members.size(), 0);  // triangulated face by face
  auto mark_whole = [&](std::size_t g) {
    for (const std::uint32_t f : members[g])
      for (std::uint32_t s = m.begin[f]; s < m.begin[f + 1]; ++s) keep[m.corner[s]] = 1;
  };
  {
    // How many of a region's boundary edges leave each corner (stamped by region).
    std::vector<std::uint32_t> stamp(pts.size(), UINT32_MAX), leaving(pts.size(), 0);
    for (std::uint32_t g = 0; g < members.size(); ++g) {
      for (const std::uint32_t f : members[g]) {
        for (std::uint32_t s = m.begin[f]; s < m.begin[f + 1]; ++s) {
          if (!on_boundary(s)) continue;
          const std::uint32_t v = m.corner[s];
          if (stamp[v] != g) stamp[v] = g, leaving[v] = 0;
          ++leaving[v];
        }
      }
      for (const std::uint32_t f : members[g]) {
        for (std::uint32_t s = m.begin[f]; s < m.begin[f + 1]; ++s) {
          if (!on_boundary(s)) continue;
          const std::uint32_t w = end_of(s);
          if (leaving[w] != 1) {
            keep[w] = 1;  // the region meets itself here
            continue;
          }
          if (side(pts[end_of(next_boundary(s))], planes[m.edge[s]]) != 0) keep[w] = 1;
        }
      }
    }
  }

  Mesh mesh;
  std::vector<Triangle>& tris = mesh.triangles;
  // The boundary between kept corners: (from, to, plane of the edge).
  struct Chain {
    std::uint32_t from, to, plane;
  };
  // A task's reusable arrays (most regions are one triangle, and allocating
  // these for each was a third of the time).
  struct Scratch {
    std::vector<Chain> chains;
    std::vector<std::uint32_t> starts, rv, re;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> from;  // (corner, chain) sorted
  };
  // Region g's triangles, appended to `out`; false when it must go face by
  // face (marked whole) instead.
  auto region = [&](std::size_t g, std::vector<Triangle>& out, Scratch& sc) {
    if (whole[g]) {
      for (const std::uint32_t f : members[g]) {
        const std::uint32_t b = m.begin[f];
        triangulate_convex(pts, planes, &m.corner[b], &m.edge[b], m.begin[f + 1] - b, out);
      }
      return true;
    }
    std::vector<Chain>& chains = sc.chains;
    chains.clear();
    sc.starts.clear();
    for (const std::uint32_t f : members[g])
      for (std::uint32_t s = m.begin[f]; s < m.begin[f + 1]; ++s)
        if (on_boundary(s) && keep[m.corner[s]]) sc.starts.push_back(s);
    for (const std::uint32_t s : sc.starts) {
      std::uint32_t t = s;
      while (!keep[end_of(t)]) t = next_boundary(t);
      chains.push_back({m.corner[s], end_of(t), m.edge[s]});
    }
    // One convex loop: an exact fan. (The chain leaving each corner: one,
    // or the region's boundary is not one loop.)
    auto& from = sc.from;
    from.clear();
    for (std::uint32_t i = 0; i < chains.size(); ++i) from.emplace_back(chains[i].from, i);
    std::sort(from.begin(), from.end());
    bool simple = true;
    for (std::size_t i = 1; i < from.size() && simple; ++i)
      simple = from[i].first != from[i - 1].first;
    auto chain_from = [&](std::uint32_t corner) {
      const auto it = std::lower_bound(from.begin(), from.end(),
                                       std::pair<std::uint32_t, std::uint32_t>{corner, 0});
      return it != from.end() && it->first == corner ? it->second : UINT32_MAX;
    };
    std::vector<std::uint32_t>&rv = sc.rv, &re = sc.re;
    rv.clear();
    re.clear();
    if (simple && !chains.empty()) {
      for (std::uint32_t i = 0;;) {
        rv.push_back(chains[i].from);
        re.push_back(chains[i].plane);
        i = chain_from(chains[i].to);
        if (i == UINT32_MAX) {
          simple = false;
          break;
        }
        if (i == 0 || rv.size() > chains.size()) break;
      }
      simple = simple && rv.size() == chains.size();
    }
    bool convex = simple;
    for (std::size_t i = 0; convex && i < rv.size(); ++i) {
      const std::size_t n = rv.size();
      convex = side(pts[rv[(i + 1) % n]], planes[re[(i + n - 1) % n]]) >= 0;
    }
    if (convex) {
      const std::size_t before = out.size();
      try {
        triangulate_convex(pts, planes, rv.data(), re.data(), rv.size(), out);
        return true;
      } catch (const Error&) {
        out.resize(before);  // a flat region: no better than the faces
      }
    } else {
      // Projected along the plane's largest normal component (keeping the
      // turning sense when that component is positive).
      const Plane& pl = planes[m.support[members[g].front()]];
      const int k = pl.dominant_axis(), u = (k + 1) % 3, w = (k + 2) % 3;
      std::unordered_map<std::uint32_t, std::uint32_t> local;
      std::vector<Vec2> flat;
      std::vector<std::uint32_t> index;
      auto at = [&](std::uint32_t p) {
        const auto [it, fresh] = local.try_emplace(p, static_cast<std::uint32_t>(flat.size()));
        if (fresh) {
          flat.push_back({pts[p].approx(u), pts[p].approx(w)});
          index.push_back(p);
        }
        return it->second;
      };
      std::vector<std::array<std::uint32_t, 2>> edges;
      for (const Chain& c : chains) edges.push_back({at(c.from), at(c.to)});
      // (The triangulation sees the points rounded: a triangle whose turn
      // the doubles cannot vouch for, among points a hair apart, may be
      // flipped; then the region goes face by face, exactly.)
      const auto t = triangulate_edges(flat, edges);
      if (t && std::all_of(t->begin(), t->end(), [&](const Triangle& x) {
            return surely_ccw(flat[x[0]], flat[x[1]], flat[x[2]]);
          })) {
        const bool flip = pl.n[k] < 0;
        for (const Triangle& x : *t)
          out.push_back(flip ? Triangle{index[x[0]], index[x[2]], index[x[1]]}
                             : Triangle{index[x[0]], index[x[1]], index[x[2]]});
        return true;
      }
    }
    return false;
  };
  // The regions in runs of about equal work (their corners) for both
  // cores; a run stops at its first region that must go face by face. That
  // region (the first of all such) is marked, with every corner kept
  // everywhere it is used, and all runs again: as one pass in order would.
  std::vector<std::size_t> run_begin{0};
  {
    const std::size_t total = m.corner.size(), want = total / 64 + 1;
    std::size_t work = 0;
    for (std::size_t g = 0; g < members.size(); ++g) {
      for (const std::uint32_t f : members[g]) work += m.begin[f + 1] - m.begin[f];
      if (work >= want) {
        run_begin.push_back(g + 1);
        work = 0;
      }
    }
    if (run_begin.back() != members.size()) run_begin.push_back(members.size());
  }
  const std::size_t runs = run_begin.size() - 1;
  std::vector<std::vector<Triangle>> run_tris(runs);
  std::vector<std::size_t> run_failed(runs);
  for (bool again = true; again;) {
    parallel_for(
        runs,
        [&](std::size_t r) {
          Scratch sc;
          run_tris[r].clear();
          run_failed[r] = SIZE_MAX;
          for (std::size_t g = run_begin[r]; g < run_begin[r + 1]; ++g)
            if (!region(g, run_tris[r], sc)) {
              run_failed[r] = g;
              return;
            }
        },
        budget ? *budget : Budget{});
    again = false;
    for (std::size_t r = 0; r < runs && !again; ++r) {
      if (run_failed[r] == SIZE_MAX) continue;
      whole[run_failed[r]] = 1;
      mark_whole(run_failed[r]);
      again = true;
    }
  }
  std::size_t count = 0;
  for (const auto& t : run_tris) count += t.size();
  tris.reserve(count);
  for (const auto& t : run_tris) tris.insert(tris.end(), t.begin(), t.end());
  // Only the points the triangles use, in their order.
  std::vector<std::uint32_t> index(pts.size(), UINT32_MAX);
  for (Triangle& t : tris) {
    for (std::uint32_t& v : t) {
      if (index[v] == UINT32_MAX) {
        index[v] = static_cast<std::uint32_t>(mesh.vertices.size());
        mesh.vertices.push_back(m.world(pts[v]));
        if (points) points->push_back(v);
      }
      v = index[v];
    }
  }
  return mesh;
}

}  // namespace versor::plane
