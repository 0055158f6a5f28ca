// The plane-based boolean engine (docs/engine.md): snap the operands to one
// grid, find the faces that meet, split each such face by the planes of the
// faces that meet it (a conforming convex subdivision per face), give every
// cell the winding numbers of all operands just in front of it (one exact
// ray cast per face, then across the cells' edges), keep the cells where the
// expression changes, and join what is kept into one closed surface.
#include <versor/budget.h>
#include <versor/error.h>
#include <versor/parallel.h>
#include <versor/timings.h>
#include <versor/vec.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>

#include "csg/flat_map.h"
#include "csg/plane_bvh.h"
#include "csg/plane_mesh.h"
#include "csg/small_vec.h"

namespace versor::plane {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

thread_local Stats stats;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// A sum of doubles as a double-double (hi + lo): so near exact that a term
// added and later taken out again leaves the sum as it would be without it,
// to far below a double's last place.
struct Sum2 {
  double hi = 0, lo = 0;
  void add(double x) {
    const double s = hi + x, b = s - hi, e = (hi - (s - b)) + (x - b);
    const double l = lo + e, h = s + l;
    lo = l - (h - s);
    hi = h;
  }
  double value() const { return hi + lo; }
};

// ---- the grid ---------------------------------------------------------------

// The largest power of two dividing x (x finite, nonzero).
double pow2_dividing(double x) {
  int e = 0;
  const double m = std::frexp(std::fabs(x), &e);  // |x| = m 2^e, 0.5 <= m < 1
  const auto mantissa = static_cast<std::uint64_t>(std::ldexp(m, 53));
  return std::ldexp(1.0, e - 53 + std::countr_zero(mantissa));
}

// The grid of one evaluation: fine enough that snapping moves a point by
// less than 2^-30 of the model's largest extent, as coarse as the inputs
// allow exactly (a model in whole millimetres snaps to itself), and never
// coarser than an earlier result's grid, so that result is used exactly.
Grid choose_grid(const std::vector<Operand>& ops, const std::vector<Mesh>& converted) {
  Box world;
  double h_exact = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const Operand& op = ops[i];
    const Mesh* mesh = op.mesh ? op.mesh : op.other ? &converted[i] : nullptr;
    if (mesh) {
      for (const Vec3& v : mesh->vertices) {
        world.add(v);
        for (int k = 0; k < 3; ++k)
          if (v[k] != 0) h_exact = std::min(h_exact, pow2_dividing(v[k]));
      }
    } else if (op.solid && !op.solid->empty()) {
      world.add(op.solid->box);
      h_exact = std::min(h_exact, op.solid->grid.h);
    }
  }
  Grid g;
  if (world.empty) return g;
  Vec3 c;
  double e = 0;
  for (int k = 0; k < 3; ++k) {
    c[k] = world.min[k] / 2 + world.max[k] / 2;
    e = std::max({e, world.max[k] - c[k], c[k] - world.min[k]});
  }
  e = e * (1 + 1e-9) + std::numeric_limits<double>::denorm_min();
  // |x - origin| <= e + 2^(B-3) h must stay below 2^B - 2 grid units.
  const double room =
      static_cast<double>((std::int64_t{1} << kBits) - (std::int64_t{1} << (kBits - 3)) - 8);
  double h = std::exp2(std::ceil(std::log2(e / room)));
  while (e > room * h) h *= 2;
  if (h_exact >= h && std::isfinite(h_exact)) h = h_exact;
  g.h = h;
  const double unit = h * static_cast<double>(std::int64_t{1} << (kBits - 2));
  for (int k = 0; k < 3; ++k) g.origin[k] = std::nearbyint(c[k] / unit) * unit;
  // The grid of the largest earlier result, when it has this one's step and
  // the whole model fits it: its points are then kept as they are instead of
  // being met again on a grid moved by a step of the chain (a chain's bounds
  // wander as each cut sticks out a little differently). (Not a coarser one:
  // inputs on this grid would no longer be exact.)
  const PlaneMesh* big = nullptr;
  for (const Operand& op : ops)
    if (op.solid && !op.solid->empty() && (!big || op.solid->faces() > big->faces()))
      big = op.solid;
  if (big && big->grid.h == g.h) {
    bool fits = true;
    for (int k = 0; k < 3 && fits; ++k) {
      const double reach = std::max(std::fabs(world.max[k] - big->grid.origin[k]),
                                    std::fabs(world.min[k] - big->grid.origin[k]));
      fits = reach * (1 + 1e-9) <= room * big->grid.h;
    }
    if (fits) return big->grid;
  }
  return g;
}

// ---- the scene: every operand's faces on the grid ---------------------------

struct GridHash {
  std::size_t operator()(const Grid3& g) const {
    std::uint64_t h = static_cast<std::uint64_t>(g[0]) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(g[1]) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= (static_cast<std::uint64_t>(g[2]) + 0x85EBCA6Bu) ^ (h << 7);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// A conservative box (grid units) of points.
double margin_for(const Box3& b) {
  double m = 0;
  for (int k = 0; k < 3; ++k) m = std::max({m, std::fabs(b.lo[k]), std::fabs(b.hi[k])});
  return 1e-6 + 1e-12 * m;
}

struct Scene {
  Grid grid;
  std::vector<Point> points;
  // Where the coordinates of `points` are: pools that came with them (an
  // earlier result's) and the scene's own, for the points it made.
  PointPools pools;
  std::shared_ptr<PointPool> own = std::make_shared<PointPool>();
  std::vector<Plane> planes;
  // Faces (CSR): operand, supporting plane, corners [begin, begin + count).
  std::vector<std::uint32_t> op, support, begin{0};
  std::vector<std::uint32_t> corner;  // point per slot
  std::vector<std::uint32_t> edge;    // plane per slot: the edge from this corner to the next
  std::vector<std::uint32_t> across;  // per slot: the slot running the same edge back, or kNone
  std::vector<Box3> box;
  // Each slot's face, when an earlier result brought it (see the windings).
  std::vector<std::uint32_t> slot_face;
  std::vector<std::uint32_t> op_begin{0};  // faces of operand k: [op_begin[k], op_begin[k + 1])
  std::vector<Box3> op_box;
  // The planes snapped so far (add_planar), to give a face the plane an
  // earlier one already has when the two are the same plane as far as their
  // doubles can tell (see snapped_plane).
  struct Snapped {
    double u[3];  // unit normal
    double dist;  // u · x on the plane (grid units)
    double tol_u, tol_d;
    Plane plane;
  };
  std::vector<Snapped> snapped;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> snapped_cells;

  std::uint32_t faces() const { return static_cast<std::uint32_t>(op.size()); }
  std::uint32_t count(std::uint32_t f) const { return begin[f + 1] - begin[f]; }
  // Empty again, keeping the arrays' memory.
  void clear() {
    grid = {};
    points.clear();
    pools.clear();
    own = std::make_shared<PointPool>();  // (the last result may hold the old one)
    planes.clear();
    op.clear();
    support.clear();
    begin.assign(1, 0);
    corner.clear();
    edge.clear();
    across.clear();
    box.clear();
    slot_face.clear();
    op_begin.assign(1, 0);
    op_box.clear();
    snapped.clear();
    snapped_cells.clear();
  }
  const Point& at(std::uint32_t f, std::uint32_t k) const { return points[corner[begin[f] + k]]; }
  const Plane& plane_of(std::uint32_t f, std::uint32_t k) const {
    return planes[edge[begin[f] + k]];
  }

  std::uint32_t add_plane(const Plane& p) {
    planes.push_back(p);
    return static_cast<std::uint32_t>(planes.size() - 1);
  }
  void end_face() {
    begin.push_back(static_cast<std::uint32_t>(corner.size()));
    const std::uint32_t f = faces() - 1;
    Box3 b = Box3::around(&points[corner[begin[f]]].ax);
    for (std::uint32_t s = begin[f] + 1; s < begin[f + 1]; ++s) b.add(&points[corner[s]].ax);
    box.push_back(b.grown(margin_for(b)));
  }
  // Links each slot to the one running its edge the other way, when the
  // edge has exactly those two (a non-manifold or open edge links nothing).
  // (By a hash of directed edges: sorting them was 2% of a sphere grid.)
  void link(std::uint32_t first_face) {
    const std::uint32_t from = begin[first_face];
    const auto slots = static_cast<std::uint32_t>(corner.size()) - from;
    constexpr std::uint32_t kTwice = kNone - 1;  // a directed edge run twice
    FlatMap directed(slots);
    auto next_corner = [&](std::uint32_t f, std::uint32_t k) {
      return corner[begin[f] + (k + 1) % count(f)];
    };
    auto key = [](std::uint32_t u, std::uint32_t v) {
      return static_cast<std::uint64_t>(u) << 32 | v;
    };
    for (std::uint32_t f = first_face; f < faces(); ++f) {
      for (std::uint32_t k = 0; k < count(f); ++k) {
        const std::uint32_t s = begin[f] + k;
        bool fresh = false;
        std::uint32_t& at = directed.get(key(corner[s], next_corner(f, k)), s, fresh);
        if (!fresh) at = kTwice;
      }
    }
    across.resize(corner.size(), kNone);
    for (std::uint32_t f = first_face; f < faces(); ++f) {
      for (std::uint32_t k = 0; k < count(f); ++k) {
        const std::uint32_t s = begin[f] + k, u = corner[s], v = next_corner(f, k);
        if (u == v || *directed.find(key(u, v)) == kTwice) continue;
        const std::uint32_t* back = directed.find(key(v, u));
        if (back && *back != kTwice) across[s] = *back;
      }
    }
  }
};

// Whether every vertex of m is a grid point (snapping moves nothing).
bool on_grid(const Grid& g, const Mesh& m) {
  for (const Vec3& v : m.vertices) {
    for (int k = 0; k < 3; ++k) {
      const double t = (v[k] - g.origin[k]) / g.h;
      if (t != std::nearbyint(t)) return false;
    }
  }
  return true;
}

// The grid coordinates of m's vertices (snapped), and each vertex's scene
// point: vertices that snap to one grid point share it. The points are
// numbered from the scene's end; `fresh` receives the new ones in order.
void snap_vertices(const Scene& sc, const Mesh& m, std::vector<Grid3>& coords,
                   std::vector<std::uint32_t>& vmap, std::vector<Grid3>& fresh) {
  const Grid& g = sc.grid;
  std::unordered_map<Grid3, std::uint32_t, GridHash> index;
  vmap.resize(m.vertices.size());
  coords.resize(m.vertices.size());
  const auto base = static_cast<std::uint32_t>(sc.points.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    Grid3 c;
    for (int k = 0; k < 3; ++k) {
      const double t = (m.vertices[i][k] - g.origin[k]) / g.h;
      if (!(std::fabs(t) <= static_cast<double>(kLimit)))
        throw Unsupported("a vertex lies outside the grid");
      c[k] = std::llround(t);
    }
    coords[i] = c;
    const auto [it, added] = index.try_emplace(c, base + static_cast<std::uint32_t>(fresh.size()));
    if (added) fresh.push_back(c);
    vmap[i] = it->second;
  }
}

void add_mesh(Scene& sc, const Mesh& m) {
  std::vector<std::uint32_t> vmap;
  std::vector<Grid3> coords, fresh;
  snap_vertices(sc, m, coords, vmap, fresh);
  for (const Grid3& c : fresh) sc.points.push_back(Point::on_grid(c));
  const std::uint32_t first = sc.faces();
  for (const Triangle& t : m.triangles) {
    const std::uint32_t a = vmap[t[0]], b = vmap[t[1]], c = vmap[t[2]];
    const Grid3 &ga = coords[t[0]], &gb = coords[t[1]], &gc = coords[t[2]];
    const Plane s = a == b || b == c || a == c ? Plane() : plane_through(ga, gb, gc);
    if (s.degenerate()) {
      // No area on the grid. Where the triangle had some, the grid is too
      // coarse for this model's detail (a feature under 2^-31 of its
      // extent): snapping would fold the operand, and the other engine,
      // which does not snap, takes the model.
      const Vec3 &p = m.vertices[t[0]], &q = m.vertices[t[1]], &r = m.vertices[t[2]];
      if (norm(cross(q - p, r - p)) > 0)
        throw Unsupported("a triangle near " + to_string(p) +
                          " is smaller than the grid this model's extent allows (2^-31 of it)");
      continue;  // no area to begin with: no face
    }
    sc.op.push_back(static_cast<std::uint32_t>(sc.op_begin.size() - 1));
    sc.support.push_back(sc.add_plane(s));
    sc.corner.insert(sc.corner.end(), {a, b, c});
    sc.edge.insert(sc.edge.end(), 3, kNone);  // (below)
    sc.end_face();
  }
  sc.link(first);
  // Each edge lies on the plane of the triangle across it, oriented so that
  // this triangle is in front: the flipped copy of that plane where the
  // solid is convex there, the plane itself where it is not. Only where the
  // two lie in one plane (or the edge has no partner) is a plane made for
  // the edge (through it, upright on the coordinate plane of the triangle's
  // largest normal component). A sphere's triangles had four planes each,
  // now two: a sixth of a sphere grid's peak was planes.
  std::vector<std::uint32_t> flipped(sc.faces() - first, kNone);
  const std::uint32_t slot0 = sc.begin[first];  // (every face here has three slots)
  auto grid_at = [&](std::uint32_t f, std::uint32_t k) {
    const Point& p = sc.at(f, k % 3);
    return Grid3{p.g(0), p.g(1), p.g(2)};
  };
  for (std::uint32_t f = first; f < sc.faces(); ++f) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t s = sc.begin[f] + k, t = sc.across[s];
      const Grid3 opposite = grid_at(f, k + 2);
      if (t != kNone) {
        const std::uint32_t g = first + (t - slot0) / 3;
        const Plane& q = sc.planes[sc.support[g]];
        const i128 at = static_cast<i128>(q.n[0]) * opposite[0] +
                        static_cast<i128>(q.n[1]) * opposite[1] +
                        static_cast<i128>(q.n[2]) * opposite[2] + static_cast<i128>(q.d);
        if (at > 0) {
          sc.edge[s] = sc.support[g];
          continue;
        }
        if (at < 0) {
          std::uint32_t& back = flipped[g - first];
          if (back == kNone) back = sc.add_plane(sc.planes[sc.support[g]].flipped());
          sc.edge[s] = back;
          continue;
        }
      }
      const int axis = sc.planes[sc.support[f]].dominant_axis();
      sc.edge[s] = sc.add_plane(edge_plane(grid_at(f, k), grid_at(f, k + 1), axis, opposite));
    }
  }
}

// A mesh placed along the axes, with its faces as convex planar polygons
// (a box's quads, a cylinder's caps and sides): its corners snap as
// add_mesh's do, and each polygon is one face, where its triangles were
// two faces or thirty. A plate's holes had their side quads as triangle
// pairs, each pair cutting the plate's top by one plane twice and leaving
// a corner in the middle of the hole's edge for the output to mend (6,400
// T-junctions). False, with nothing added, when a polygon does not stay
// strictly convex and planar on the grid (corners that snap together, a
// detail finer than the grid): then its triangles are added instead.
bool add_grid_faces(Scene& sc, const Mesh& m, const PlanarFaces& faces) {
  std::vector<std::uint32_t> vmap;
  std::vector<Grid3> coords, fresh;
  snap_vertices(sc, m, coords, vmap, fresh);
  std::vector<Plane> support(faces.size());
  std::vector<Plane> edges;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::vector<std::uint32_t>& fc = faces[f];
    const std::size_t n = fc.size();
    if (n < 3) return false;
    for (const std::uint32_t v : fc)
      if (v >= m.vertices.size()) return false;
    auto at = [&](std::size_t k) -> const Grid3& { return coords[fc[k % n]]; };
    const Plane s = plane_through(at(0), at(1), at(2));
    if (s.degenerate()) return false;
    const int axis = s.dominant_axis(), u = (axis + 1) % 3, v = (axis + 2) % 3;
    const std::int64_t flip = s.n[axis] > 0 ? 1 : -1;
    // Strictly convex in the projection along the axis (seen from the
    // plane's front): every turn strictly left, and the edges' directions
    // go round once (one step from the lower half of directions to the
    // upper). Then no two corners are one point and none is in line with
    // its neighbours.
    struct Dir {
      std::int64_t x, y;
    };
    auto dir = [&](std::size_t k) {
      return Dir{at(k + 1)[u] - at(k)[u], (at(k + 1)[v] - at(k)[v]) * flip};
    };
    auto upper = [](const Dir& d) { return d.y > 0 || (d.y == 0 && d.x > 0); };
    int wraps = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Dir a = dir(k), b = dir(k + 1);
      if (static_cast<i128>(a.x) * b.y - static_cast<i128>(a.y) * b.x <= 0) return false;
      wraps += !upper(a) && upper(b);
      const Grid3& c = at(k);  // on the plane (exact: below 2^96)
      if (static_cast<i128>(s.n[0]) * c[0] + static_cast<i128>(s.n[1]) * c[1] +
              static_cast<i128>(s.n[2]) * c[2] + s.d !=
          0)
        return false;
    }
    if (wraps != 1) return false;
    for (std::size_t k = 0; k < n; ++k)
      edges.push_back(edge_plane(at(k), at(k + 1), axis, at(k + 2)));
    support[f] = s;
  }
  for (const Grid3& c : fresh) sc.points.push_back(Point::on_grid(c));
  const std::uint32_t first = sc.faces();
  std::size_t slot = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    sc.op.push_back(static_cast<std::uint32_t>(sc.op_begin.size() - 1));
    sc.support.push_back(sc.add_plane(support[f]));
    for (const std::uint32_t v : faces[f]) {
      sc.corner.push_back(vmap[v]);
      sc.edge.push_back(sc.add_plane(edges[slot++]));
    }
    sc.end_face();
  }
  sc.link(first);
  return true;
}

// Whether the face across slot s lies in the same plane (the slot is an
// edge inside a flat patch, as the diagonal of a square cut in two, and no
// boundary of the surface).
bool flat_edge(const Scene& sc, std::uint32_t s) {
  const std::uint32_t t = sc.across[s];
  if (t == kNone) return false;
  const std::uint32_t f = static_cast<std::uint32_t>(
      std::upper_bound(sc.begin.begin(), sc.begin.end(), s) - sc.begin.begin() - 1);
  const std::uint32_t g = static_cast<std::uint32_t>(
      std::upper_bound(sc.begin.begin(), sc.begin.end(), t) - sc.begin.begin() - 1);
  for (std::uint32_t k = 0; k < sc.count(g); ++k)
    if (side(sc.at(g, k), sc.planes[sc.support[f]]) != 0) return false;
  return true;
}

// A placed mesh whose faces are convex planar polygons, three at each
// corner: each face's plane is snapped instead of its corners (its normal
// rounded at 2^-61, its offset to 2^-20 of a grid unit, far finer than the
// grid), and each corner is where its three planes meet, so every face stays
// planar and keeps its neighbours' edges. False, with nothing added, when a
// corner does not join three faces or the snapped faces would not be convex.
// Snapping planes one face at a time, two faces on one plane (the sides of
// two stacked cylinders of one radius, turned alike) would get planes that
// differ in the last bits of their doubles, and the result would keep a
// sliver between them 1e-9 thick: a thin tube where the user sees a cut. So a
// face whose plane is the same as an earlier face's as far as the doubles can
// tell (normals and offsets apart by less than the error the rounding of its
// corners allows) takes that face's plane. A turn the doubles can see (a cube
// turned by 1e-9 degrees: 1.7e-11 against an error of 1e-14) stays a turn.
constexpr double kSnapCellU = 0x1p-28, kSnapCellD = 1.0;  // hash cells (above any tolerance)
constexpr double kMaxTolU = 1e-10, kMaxTolD = 1e-2;

std::uint64_t snapped_key(const std::int64_t c[4]) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int k = 0; k < 4; ++k) h = (h ^ static_cast<std::uint64_t>(c[k])) * 0xc2b2ae3d27d4eb4full;
  return h;
}

// The plane of face f (normal n by Newell, centroid c, in grid units) as one
// snapped before, or none; then `fresh` is set when the face is large enough
// to be told apart, for remember_plane once its own plane is made.
std::optional<Plane> snapped_plane(const Scene& sc, const Mesh& m,
                                   const std::vector<std::uint32_t>& f,
                                   const std::vector<std::array<double, 3>>& p, const double n[3],
                                   const double c[3], std::optional<Scene::Snapped>& fresh) {
  fresh.reset();
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  Scene::Snapped q;
  for (int k = 0; k < 3; ++k) q.u[k] = n[k] / len;
  q.dist = q.u[0] * c[0] + q.u[1] * c[1] + q.u[2] * c[2];
  // The corners' error (grid units): their world doubles' rounding, and the
  // transform's, a few units in the last place of the largest.
  double reach = 0, size = 0;
  for (const std::uint32_t v : f) {
    for (int k = 0; k < 3; ++k) {
      reach = std::max(reach, std::fabs(m.vertices[v][k]) / sc.grid.h);
      reach = std::max(reach, std::fabs(p[v][k]));
      size = std::max(size, std::fabs(p[v][k] - c[k]));
    }
  }
  const double err = 16 * 0x1p-52 * reach;
  if (!(size > 0)) return std::nullopt;
  q.tol_u = 4 * err / size;
  q.tol_d = 4 * err + 2 * q.tol_u * reach;
  if (!(q.tol_u <= kMaxTolU && q.tol_d <= kMaxTolD)) return std::nullopt;  // too small to tell
  std::optional<Plane> found;
  for (int flip = 0; flip < 2 && !found; ++flip) {
    const double sgn = flip ? -1 : 1;
    const double x[4] = {sgn * q.u[0], sgn * q.u[1], sgn * q.u[2], sgn * q.dist};
    const double cell[4] = {kSnapCellU, kSnapCellU, kSnapCellU, kSnapCellD};
    const double tol[4] = {q.tol_u, q.tol_u, q.tol_u, q.tol_d};
    std::int64_t lo[4], hi[4];
    for (int k = 0; k < 4; ++k) {
      lo[k] = static_cast<std::int64_t>(std::floor((x[k] - tol[k]) / cell[k]));
      hi[k] = static_cast<std::int64_t>(std::floor((x[k] + tol[k]) / cell[k]));
    }
    std::int64_t at[4];
    for (at[0] = lo[0]; at[0] <= hi[0] && !found; ++at[0])
      for (at[1] = lo[1]; at[1] <= hi[1] && !found; ++at[1])
        for (at[2] = lo[2]; at[2] <= hi[2] && !found; ++at[2])
          for (at[3] = lo[3]; at[3] <= hi[3] && !found; ++at[3]) {
            const auto it = sc.snapped_cells.find(snapped_key(at));
            if (it == sc.snapped_cells.end()) continue;
            for (const std::uint32_t i : it->second) {
              const Scene::Snapped& e = sc.snapped[i];
              const double tu = std::max(q.tol_u, e.tol_u), td = std::max(q.tol_d, e.tol_d);
              if (std::fabs(e.u[0] - x[0]) <= tu && std::fabs(e.u[1] - x[1]) <= tu &&
                  std::fabs(e.u[2] - x[2]) <= tu && std::fabs(e.dist - x[3]) <= td) {
                found = flip ? e.plane.flipped() : e.plane;
                break;
              }
            }
          }
  }
  if (!found) fresh = q;
  return found;
}

void remember_plane(Scene& sc, Scene::Snapped q, const Plane& made) {
  q.plane = made;
  const std::int64_t at[4] = {static_cast<std::int64_t>(std::floor(q.u[0] / kSnapCellU)),
                              static_cast<std::int64_t>(std::floor(q.u[1] / kSnapCellU)),
                              static_cast<std::int64_t>(std::floor(q.u[2] / kSnapCellU)),
                              static_cast<std::int64_t>(std::floor(q.dist / kSnapCellD))};
  sc.snapped_cells[snapped_key(at)].push_back(static_cast<std::uint32_t>(sc.snapped.size()));
  sc.snapped.push_back(q);
}

bool add_planar(Scene& sc, const Mesh& m, const PlanarFaces& faces) {
  const Grid& g = sc.grid;
  std::vector<std::array<double, 3>> p(m.vertices.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) p[i][k] = (m.vertices[i][k] - g.origin[k]) / g.h;
  // Planes.
  std::vector<Plane> pl;
  pl.reserve(faces.size());
  for (const auto& f : faces) {
    if (f.size() < 3) return false;
    double n[3] = {0, 0, 0}, c[3] = {0, 0, 0};
    for (std::size_t i = 0; i < f.size(); ++i) {  // Newell's normal
      const auto &a = p[f[i]], &b = p[f[(i + 1) % f.size()]];
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
      for (int k = 0; k < 3; ++k) c[k] += a[k] / static_cast<double>(f.size());
    }
    const double big = std::max({std::fabs(n[0]), std::fabs(n[1]), std::fabs(n[2])});
    if (!(big > 0) || !std::isfinite(big)) return false;
    std::optional<Scene::Snapped> fresh;
    if (const std::optional<Plane> known = snapped_plane(sc, m, f, p, n, c, fresh)) {
      pl.push_back(*known);
      continue;
    }
    std::int64_t ni[3];
    i128 sum = 0;
    for (int k = 0; k < 3; ++k) {
      ni[k] = std::llround(std::ldexp(n[k] / big, 61));
      sum += static_cast<i128>(ni[k]) * std::llround(std::ldexp(c[k], 20));
    }
    const i128 half = static_cast<i128>(1) << 19;
    const i128 d = -((sum + (sum >= 0 ? half : -half)) / (static_cast<i128>(1) << 20));
    pl.emplace_back(ni[0], ni[1], ni[2], d);
    if (fresh) remember_plane(sc, *fresh, pl.back());
  }
  // The faces at each corner, and the face across each edge.
  std::vector<std::array<std::uint32_t, 3>> at(m.vertices.size());
  std::vector<std::uint8_t> count(m.vertices.size(), 0);
  std::unordered_map<std::uint64_t, std::uint32_t> edge_face;  // directed edge -> face
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    for (std::size_t i = 0; i < faces[f].size(); ++i) {
      const std::uint32_t v = faces[f][i], w = faces[f][(i + 1) % faces[f].size()];
      if (count[v] == 3) return false;
      at[v][count[v]++] = f;
      edge_face[static_cast<std::uint64_t>(v) << 32 | w] = f;
    }
  }
  for (std::size_t v = 0; v < count.size(); ++v)
    if (count[v] != 0 && count[v] != 3) return false;
  // Corners: where their three planes meet, near where the mesh has them.
  const auto base = static_cast<std::uint32_t>(sc.points.size());
  std::vector<std::uint32_t> index(m.vertices.size(), kNone);
  std::vector<Point> corners;
  for (std::size_t v = 0; v < count.size(); ++v) {
    if (!count[v]) continue;
    const std::optional<Met> q = meet(pl[at[v][0]], pl[at[v][1]], pl[at[v][2]]);
    if (!q) return false;
    const double off =
        std::fabs(q->ax - p[v][0]) + std::fabs(q->ay - p[v][1]) + std::fabs(q->az - p[v][2]);
    if (!(off < 0.5)) return false;  // ill-conditioned: corner snapping does better
    index[v] = base + static_cast<std::uint32_t>(corners.size());
    corners.push_back(sc.own->home(*q));
  }
  auto point = [&](std::uint32_t v) -> const Point& { return corners[index[v] - base]; };
  // Each edge lies on the plane of the face across, flipped (the face is
  // behind it: the solid is convex at the edge); check every corner turns.
  std::vector<std::uint32_t> across_face;
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    const auto& fc = faces[f];
    for (std::size_t i = 0; i < fc.size(); ++i) {
      const std::uint32_t v = fc[i], w = fc[(i + 1) % fc.size()];
      const auto it = edge_face.find(static_cast<std::uint64_t>(w) << 32 | v);
      if (it == edge_face.end()) return false;
      const Plane bound = pl[it->second].flipped();
      if (side(point(fc[(i + 2) % fc.size()]), bound) <= 0) return false;
      across_face.push_back(it->second);
    }
  }
  // Add: the points, each face's plane and its flipped copy (an edge plane).
  const auto plane_base = static_cast<std::uint32_t>(sc.planes.size());
  {
    std::size_t i = 0;
    for (std::size_t v = 0; v < count.size(); ++v) {
      if (!count[v]) continue;
      corners[i++].def = {plane_base + 2 * at[v][0], plane_base + 2 * at[v][1],
                          plane_base + 2 * at[v][2]};
    }
  }
  sc.points.insert(sc.points.end(), corners.begin(), corners.end());
  for (const Plane& q : pl) {
    sc.planes.push_back(q);
    sc.planes.push_back(q.flipped());
  }
  const std::uint32_t first = sc.faces();
  std::size_t slot = 0;
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    sc.op.push_back(static_cast<std::uint32_t>(sc.op_begin.size() - 1));
    sc.support.push_back(plane_base + 2 * f);
    for (const std::uint32_t v : faces[f]) {
      sc.corner.push_back(index[v]);
      sc.edge.push_back(plane_base + 2 * across_face[slot++] + 1);
    }
    sc.end_face();
  }
  sc.link(first);
  return true;
}

// x · 2^k + s, wrapping (the true result fits; the intermediate may not).
i128 rescaled(i128 x, int k, i128 s) {
  const auto u = (static_cast<exact::u128>(x) << k) + static_cast<exact::u128>(s);
  return static_cast<i128>(u);
}

// An earlier result on this grid: the same points and planes, with
// coordinates multiplied by 2^k and shifted (exact; the bounds of
// plane_geom.h still hold, since every plane passes through the box).
// True when nothing was rescaled or shifted (the points and planes are the
// result's own, in its order).
bool add_solid(Scene& sc, const PlaneMesh& pm) {
  const int k = static_cast<int>(std::lround(std::log2(pm.grid.h / sc.grid.h)));
  std::int64_t shift[3];
  for (int i = 0; i < 3; ++i)
    shift[i] = std::llround((pm.grid.origin[i] - sc.grid.origin[i]) / sc.grid.h);
  const bool same = k == 0 && shift[0] == 0 && shift[1] == 0 && shift[2] == 0;
  const auto plane_base = static_cast<std::uint32_t>(sc.planes.size());
  const auto point_base = static_cast<std::uint32_t>(sc.points.size());
  // (The first operand takes the cached arrays themselves, not copies: a
  // chain's step copied 6.7 MB of points here, and again into its result,
  // read every face's corners for its box and converted every plane.)
  const bool first = point_base == 0 && sc.box.empty() && plane_base == 0;
  std::vector<Point> kept;
  std::vector<Box3> kept_boxes;
  const bool cached =
      same &&
      pm.cache.take(first ? sc.points : kept, sc.pools, first ? sc.box : kept_boxes,
                    first ? &sc.slot_face : nullptr, first ? &sc.planes : nullptr) &&
      (first ? sc.points : kept).size() == pm.points.size();
  if (!cached || sc.slot_face.size() != pm.corner.size()) sc.slot_face.clear();
  if (!cached || sc.planes.size() != plane_base + pm.planes.size()) sc.planes.resize(plane_base);
  for (std::size_t i = sc.planes.size() - plane_base; i < pm.planes.size(); ++i) {
    const Plane q = pm.planes[i].plane();
    if (same) {
      sc.planes.push_back(q);
      continue;
    }
    const i128 ns = static_cast<i128>(q.n[0]) * shift[0] + static_cast<i128>(q.n[1]) * shift[1] +
                    static_cast<i128>(q.n[2]) * shift[2];
    sc.planes.emplace_back(q.n[0], q.n[1], q.n[2], rescaled(q.d, k, -ns));
  }
  // Each corner where its planes (rescaled) meet; grid points rescaled.
  if (first && (!cached || sc.box.size() != pm.faces())) sc.box.clear();
  if (!cached && first) sc.points.clear();
  if (cached && !first && kept_boxes.size() == pm.faces())
    sc.box.insert(sc.box.end(), kept_boxes.begin(), kept_boxes.end());
  if (cached && !first) {
    for (const Point& p : kept) {
      sc.points.push_back(p);
      if (!p.grid) {
        for (std::uint32_t& d : sc.points.back().def) d += plane_base;
      }
    }
  }
  if (!cached)
    sc.own->reserve(static_cast<std::size_t>(std::count_if(
        pm.points.begin(), pm.points.end(), [](const Corner& c) { return !c.grid; })));
  for (std::size_t n = cached ? pm.points.size() : 0; n < pm.points.size(); ++n) {
    const Corner& c = pm.points[n];
    if (c.grid) {
      Grid3 g;
      for (int i = 0; i < 3; ++i) {
        g[i] = static_cast<std::int64_t>(rescaled(static_cast<std::int32_t>(c.at[i]), k, shift[i]));
      }
      sc.points.push_back(Point::on_grid(g));
    } else {
      const std::uint32_t a0 = plane_base + c.at[0], a1 = plane_base + c.at[1],
                          a2 = plane_base + c.at[2];
      const std::optional<Met> q = meet(sc.planes[a0], sc.planes[a1], sc.planes[a2]);
      if (!q) throw Unsupported("a corner of an earlier result has lost its planes");
      sc.points.push_back(sc.own->home(*q));
      sc.points.back().def = {a0, a1, a2};
    }
  }
  const auto slot_base = static_cast<std::uint32_t>(sc.corner.size());
  const auto op = static_cast<std::uint32_t>(sc.op_begin.size() - 1);
  sc.op.insert(sc.op.end(), pm.faces(), op);
  // (Offset copies, not push_back one by one: a chain copies its whole
  // earlier result here at every step, and the calls were 6% of it.)
  auto offset_copy = [](std::vector<std::uint32_t>& to, const std::uint32_t* from, std::size_t n,
                        std::uint32_t base) {
    const std::size_t at = to.size();
    to.resize(at + n);
    std::uint32_t* out = to.data() + at;
    for (std::size_t i = 0; i < n; ++i) out[i] = from[i] + base;
  };
  offset_copy(sc.support, pm.support.data(), pm.support.size(), plane_base);
  offset_copy(sc.begin, pm.begin.data() + 1, pm.faces(), slot_base);
  offset_copy(sc.corner, pm.corner.data(), pm.corner.size(), point_base);
  offset_copy(sc.edge, pm.edge.data(), pm.edge.size(), plane_base);
  {
    const std::size_t at = sc.across.size();
    sc.across.resize(at + pm.across.size());
    std::uint32_t* out = sc.across.data() + at;
    for (std::size_t i = 0; i < pm.across.size(); ++i)
      out[i] = pm.across[i] == kNone ? kNone : slot_base + pm.across[i];
  }
  while (sc.box.size() < sc.faces()) {
    const std::uint32_t g = static_cast<std::uint32_t>(sc.box.size());
    Box3 b = Box3::around(&sc.at(g, 0).ax);
    for (std::uint32_t j = 1; j < sc.count(g); ++j) b.add(&sc.at(g, j).ax);
    sc.box.push_back(b.grown(margin_for(b)));
  }
  return same;
}

// ---- the expression -----------------------------------------------------------

// Operands are numbered in the order their leaves are met depth first, so
// that each node's operands are one range [lo, hi).
struct Tree {
  struct Node {
    bool leaf;
    BoolOp op;
    std::uint32_t lo, hi;
    std::vector<std::uint32_t> children;
  };
  std::vector<Node> nodes;
  std::vector<std::uint32_t> order;  // operand given -> position

  struct Entry {
    std::uint32_t op;
    std::int32_t w;
  };
  using Winding = SmallVec<Entry, 3>;  // sorted by op, no zero entries

  bool inside(const Winding& w) const {
    return w.empty() ? false : eval(0, w.data(), w.data() + w.size());
  }

 private:
  // Whether points with windings [b, e) (all within node's range) are in
  // the node's solid. Every node is empty where no operand is.
  bool eval(std::uint32_t n, const Entry* b, const Entry* e) const {
    const Node& node = nodes[n];
    if (node.leaf) return b != e && b->w > 0;
    const auto& ch = node.children;
    std::size_t groups = 0;
    bool first_in = false;
    for (const Entry* p = b; p != e;) {
      // The child holding operand p->op: the last whose lo <= op.
      std::size_t lo = 0, hi = ch.size();
      while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        if (nodes[ch[mid]].lo <= p->op)
          lo = mid;
        else
          hi = mid;
      }
      const Entry* q = p;
      while (q != e && q->op < nodes[ch[lo]].hi) ++q;
      const bool in = eval(ch[lo], p, q);
      ++groups;
      switch (node.op) {
        case BoolOp::Union:
          if (in) return true;
          break;
        case BoolOp::Intersection:
          if (!in) return false;
          break;
        case BoolOp::Difference:
          if (lo == 0) {
            if (!in) return false;
            first_in = true;
          } else if (in) {
            return false;
          }
          break;
      }
      p = q;
    }
    switch (node.op) {
      case BoolOp::Union:
        return false;
      case BoolOp::Intersection:
        return groups == ch.size();
      case BoolOp::Difference:
        return first_in;
    }
    return false;
  }
};

Tree make_tree(const Expression& ex, std::size_t operands) {
  if (ex.nodes.empty()) fail(ErrorCode::InvalidArgument, "empty boolean expression");
  Tree t;
  t.nodes.resize(ex.nodes.size());
  t.order.assign(operands, kNone);
  std::uint32_t next = 0;
  // Depth first, explicitly (expressions can be deep).
  struct Todo {
    std::uint32_t node;
    bool done;
  };
  std::vector<Todo> todo{{0, false}};
  while (!todo.empty()) {
    const Todo d = todo.back();
    todo.pop_back();
    const Expression::Node& src = ex.nodes[d.node];
    Tree::Node& dst = t.nodes[d.node];
    if (src.leaf) {
      if (src.operand >= operands || t.order[src.operand] != kNone)
        fail(ErrorCode::InvalidArgument, "a boolean expression names an operand twice");
      dst = {true, BoolOp::Union, next, next + 1, {}};
      t.order[src.operand] = next++;
      continue;
    }
    if (!d.done) {
      dst = {false, src.op, next, next, src.children};
      todo.push_back({d.node, true});
      for (std::size_t i = src.children.size(); i-- > 0;) todo.push_back({src.children[i], false});
    } else {
      dst.lo = src.children.empty() ? next : t.nodes[src.children.front()].lo;
      dst.hi = next;
    }
  }
  for (std::uint32_t o : t.order)
    if (o == kNone) fail(ErrorCode::InvalidArgument, "an operand is not in the expression");
  return t;
}

// ---- candidates ---------------------------------------------------------------

struct Cand {
  std::uint32_t g;
  bool coplanar;
  bool front;  // g has a corner strictly in front of the face's plane
  bool same;   // coplanar and facing the same way
};

// The side of p relative to the scene's plane j. On a plane it was made
// from there is no test: the filter cannot tell a zero, and the exact test
// was a tenth of a plate's whole run (the corners of a hole's faces lie on
// the planes of its neighbouring faces).
int side_at(const Point& p, const Scene& sc, std::uint32_t j) {
  if (p.def[0] == j || p.def[1] == j || p.def[2] == j) return 0;
  return side(p, sc.planes[j]);
}

// How the corners of face f lie relative to a plane.
struct Sides {
  int pos = 0, neg = 0, zero = 0;
  // On one side, touching the plane at one corner at most: cannot matter.
  bool apart() const { return (pos == 0 || neg == 0) && zero <= 1 && (pos || neg); }
};
Sides sides_of(const Scene& sc, std::uint32_t f, std::uint32_t plane) {
  Sides r;
  for (std::uint32_t k = 0; k < sc.count(f); ++k) {
    const int s = side_at(sc.at(f, k), sc, plane);
    r.pos += s > 0;
    r.neg += s < 0;
    r.zero += s == 0;
  }
  return r;
}

// The interval of face f along a line direction u where f crosses plane q
// (in doubles, grid units); false when f's corners are all clearly on one
// side of q (then f does not reach it).
bool crossing_interval(const Scene& sc, std::uint32_t f, const Plane& q, const double u[3],
                       double& lo, double& hi) {
  const std::uint32_t n = sc.count(f);
  const double scale = std::fabs(q.dn(0)) + std::fabs(q.dn(1)) + std::fabs(q.dn(2));
  double dist[64];
  std::vector<double> more;
  double* dv = n <= 64 ? dist : (more.resize(n), more.data());
  // A corner whose distance is within the doubles' error of zero counts as on
  // the plane (a corner exactly on it computes as a tiny distance of either
  // sign; taken as off, the crossing there was lost and a touching pair was
  // dropped: a cone's bottom edge lying on a cylinder's side).
  bool pos = false, neg = false;
  for (std::uint32_t k = 0; k < n; ++k) {
    const Point& p = sc.at(f, k);
    const double d = (q.dn(0) * p.ax + q.dn(1) * p.ay + q.dn(2) * p.az + q.dd) / scale;
    const double tol = 1e-6 + 1e-12 * (std::fabs(p.ax) + std::fabs(p.ay) + std::fabs(p.az));
    dv[k] = std::fabs(d) <= tol ? 0 : d;
    pos |= dv[k] >= 0;
    neg |= dv[k] <= 0;
  }
  if (!pos || !neg) return false;
  lo = 1e300;
  hi = -1e300;
  for (std::uint32_t k = 0; k < n; ++k) {
    const Point &a = sc.at(f, k), &b = sc.at(f, (k + 1) % n);
    const double da = dv[k], db = dv[(k + 1) % n];
    auto take = [&](double x, double y, double z) {
      const double t = u[0] * x + u[1] * y + u[2] * z;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    };
    if (da == 0) take(a.ax, a.ay, a.az);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const double w = da / (da - db);
      take(a.ax + w * (b.ax - a.ax), a.ay + w * (b.ay - a.ay), a.az + w * (b.az - a.az));
    }
  }
  return lo <= hi;
}

// Whether faces f and g (not coplanar) can touch: the pieces of each that
// cross the other's plane overlap along the line where the planes meet.
// Decided in doubles with a margin far above their error (a pair it keeps
// by mistake costs only a wasted split, one it dropped would be wrong).
bool may_touch(const Scene& sc, std::uint32_t f, std::uint32_t g) {
  const Plane &pf = sc.planes[sc.support[f]], &pg = sc.planes[sc.support[g]];
  double u[3] = {pf.dn(1) * pg.dn(2) - pf.dn(2) * pg.dn(1),
                 pf.dn(2) * pg.dn(0) - pf.dn(0) * pg.dn(2),
                 pf.dn(0) * pg.dn(1) - pf.dn(1) * pg.dn(0)};
  const double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double nf = std::sqrt(pf.dn(0) * pf.dn(0) + pf.dn(1) * pf.dn(1) + pf.dn(2) * pf.dn(2));
  const double ng = std::sqrt(pg.dn(0) * pg.dn(0) + pg.dn(1) * pg.dn(1) + pg.dn(2) * pg.dn(2));
  // Nearly parallel planes: the line is ill-defined; keep the pair.
  if (!(len > 1e-6 * nf * ng)) return true;
  for (double& c : u) c /= len;
  double flo, fhi, glo, ghi;
  if (!crossing_interval(sc, f, pg, u, flo, fhi)) return true;  // (the exact test decides)
  if (!crossing_interval(sc, g, pf, u, glo, ghi)) return true;
  const double margin =
      1e-3 + 1e-9 * (std::fabs(flo) + std::fabs(fhi) + std::fabs(glo) + std::fabs(ghi));
  return !(fhi + margin < glo || ghi + margin < flo);
}

// Whether every point of box b is strictly on one side of plane q, in
// doubles with a bound far above their error (each product and sum adds a
// rounding of at most 2^-53 of the sum of the terms' sizes: ten of them).
// The side of q every point of box b lies on strictly (+1 or -1), or 0
// when the doubles cannot tell.
[[gnu::always_inline]] inline int box_side(const Box3& b, const Plane& q) {
  double lo = q.dd, hi = q.dd, size = std::fabs(q.dd);
  for (int k = 0; k < 3; ++k) {
    const double n = q.dn(k), x = n * b.lo[k], y = n * b.hi[k];
    lo += std::min(x, y);
    hi += std::max(x, y);
    size += std::max(std::fabs(x), std::fabs(y));
  }
  const double err = 1e-14 * size;
  return lo > err ? 1 : hi < -err ? -1 : 0;
}
bool box_apart(const Box3& b, const Plane& q) {
  return box_side(b, q) != 0;
}

// How faces f and g meet, as a candidate of each for the other (cf: g for
// f, cg: f for g); false when they cannot matter (one stays on one side of
// the other's plane, touching it at one point at most, or they do not
// overlap where their planes meet). The answer is the same both ways, so
// both are worked out at once. `touch` is set when the two may touch rather
// than cross: coplanar, or a corner of one on the other's plane (see the
// T-junctions in evaluate).
bool classify_pair(const Scene& sc, std::uint32_t f, std::uint32_t g, Cand& cf, Cand& cg,
                   bool& touch) {
  const Plane& sf = sc.planes[sc.support[f]];
  const Plane& sg = sc.planes[sc.support[g]];
  // (A face whose box lies on one side of the other's plane has all its
  // corners there: the tests below would say so from the corners, which are
  // scattered in memory. A chain's tilted cylinder has thousands of the
  // plate's faces in its box, most of them far from each of its planes.)
  if (box_apart(sc.box[f], sg) || box_apart(sc.box[g], sf)) return false;
  const Sides gs = sides_of(sc, g, sc.support[f]);
  if (gs.pos == 0 && gs.neg == 0) {
    // g lies in f's plane, so f in g's.
    const bool same = dot_sign(sf.n, sg.n) > 0;
    cf = {g, true, false, same};
    cg = {f, true, false, same};
    touch = true;
    return true;
  }
  const Sides fs = sides_of(sc, f, sc.support[g]);
  touch = touch || gs.zero > 0 || fs.zero > 0;
  if (gs.apart() || fs.apart() || !may_touch(sc, f, g)) return false;
  cf = {g, false, gs.pos > 0, false};
  cg = {f, false, fs.pos > 0, false};
  return true;
}

// Whether candidate face c.g may touch the segment a-b (in doubles with a
// margin far above their error; a touch wrongly assumed only costs a ray).
bool may_touch_edge(const Scene& sc, const Cand& c, const Point& a, const Point& b) {
  const std::uint32_t g = c.g;
  Box3 seg = Box3::around(&a.ax);
  seg.add(&b.ax);
  seg = seg.grown(margin_for(seg));
  if (!sc.box[g].overlaps(seg)) return false;
  if (c.coplanar) return true;
  const Plane& q = sc.planes[sc.support[g]];
  auto dist = [](const Plane& pl, double x, double y, double z) {
    const double sc2 = std::fabs(pl.dn(0)) + std::fabs(pl.dn(1)) + std::fabs(pl.dn(2));
    return (pl.dn(0) * x + pl.dn(1) * y + pl.dn(2) * z + pl.dd) / sc2;
  };
  const double margin = 1e-3 + 1e-9 * (std::fabs(a.ax) + std::fabs(a.ay) + std::fabs(a.az));
  const double da = dist(q, a.ax, a.ay, a.az), db = dist(q, b.ax, b.ay, b.az);
  if ((da > margin && db > margin) || (da < -margin && db < -margin)) return false;
  if (std::fabs(da - db) < margin) return true;  // along the plane: the box said near
  const double t = std::clamp(da / (da - db), 0.0, 1.0);
  const double x = a.ax + t * (b.ax - a.ax), y = a.ay + t * (b.ay - a.ay),
               z = a.az + t * (b.az - a.az);
  for (std::uint32_t k = 0; k < sc.count(g); ++k)
    if (dist(sc.plane_of(g, k), x, y, z) < -margin) return false;  // outside g
  return true;
}

// ---- one face's subdivision -------------------------------------------------------

constexpr std::uint32_t kLocal = 0x80000000u;

struct HalfEdge {
  std::uint32_t v;     // start vertex (scene point, or kLocal | local point)
  std::uint32_t next;  // in the cell's loop
  std::uint32_t twin;  // the same edge in the neighbouring cell, or kNone on the face's boundary
  std::uint32_t cell;
  std::uint32_t plane;  // 2 · plane index + flip; the cell is on its positive side
  std::uint32_t slot;   // the face's edge it lies on (boundary), or kNone
};
static_assert(sizeof(HalfEdge) == 24);

struct Cell {
  std::uint32_t edge;
  std::uint32_t leaf;   // its BSP node
  Tree::Winding front;  // windings just in front of it
  Tree::Winding cover;  // coplanar operands covering it: +1 same way, -1 opposite
  bool known = false;
  std::int8_t keep = 0;  // +1 as the face, -1 flipped, 0 not kept
};
static_assert(sizeof(Cell) == 80);  // (its box, 48 bytes more, is Sub::box)

struct BspNode {
  std::uint32_t plane;  // plane ref, inner nodes
  std::uint32_t pos = kNone, neg = kNone;
  std::uint32_t cell = kNone;  // leaves
};

struct Sub {
  std::uint32_t face = kNone;
  std::vector<Cand> cands;
  std::vector<std::uint32_t> edge_cell;  // per edge of the face: a cell along it
  std::vector<char> touched;             // per edge: another operand's face may touch it
  std::vector<Point> local;
  PointPool pool;  // the coordinates of `local`
  std::vector<HalfEdge> he;
  std::vector<Cell> cells;
  std::vector<Box3> box;  // per cell, while the face is split and classified
  std::vector<BspNode> bsp;
};

const Plane& plane_at(const Scene& sc, std::uint32_t ref) {
  return sc.planes[ref >> 1];
}
int side_ref(const Point& p, const Scene& sc, std::uint32_t ref) {
  const int s = side_at(p, sc, ref >> 1);
  return ref & 1 ? -s : s;
}
int side_ref(const Perturbed& p, const Scene& sc, std::uint32_t ref) {
  const int s = side(p, plane_at(sc, ref));
  return ref & 1 ? -s : s;
}

const Point& point_of(const Scene& sc, const Sub& sub, std::uint32_t v) {
  return v & kLocal ? sub.local[v & ~kLocal] : sc.points[v];
}

void cell_box(const Scene& sc, Sub& sub, std::uint32_t c) {
  std::uint32_t h = sub.cells[c].edge;
  Box3 b = Box3::around(&point_of(sc, sub, sub.he[h].v).ax);
  for (h = sub.he[h].next; h != sub.cells[c].edge; h = sub.he[h].next)
    b.add(&point_of(sc, sub, sub.he[h].v).ax);
  sub.box[c] = b.grown(margin_for(b));
}

void start_sub(const Scene& sc, Sub& sub) {
  const std::uint32_t f = sub.face, n = sc.count(f);
  // (Room for about one split per candidate: growing copies.)
  const std::size_t m = sub.cands.size();
  sub.he.reserve(n + 4 * m);
  sub.cells.reserve(m + 1);
  sub.box.reserve(m + 1);
  sub.bsp.reserve(2 * m + 1);
  sub.local.reserve(m);
  sub.he.resize(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    sub.he[k] = {
        sc.corner[sc.begin[f] + k], (k + 1) % n, kNone, 0, 2 * sc.edge[sc.begin[f] + k], k};
  }
  sub.cells.push_back({0, 0, {}, {}});
  sub.box.emplace_back();
  sub.bsp.push_back({});
  sub.bsp[0].cell = 0;
  cell_box(sc, sub, 0);
}

// A thread_local as a plain reference. A thread_local in this shared
// library is a call to __tls_get_addr at each use, and GCC sees through a
// reference taken once (or a parameter that is always the same one) and
// makes the calls again, in loops: split_cell made 640,000 of them on the
// plate, classify 1.1 million. An empty asm hides where the reference
// points.
template <class T>
T& opaque(T& x) {
  T* p = &x;
  asm("" : "+r"(p));
  return *p;
}

// Scratch vectors of one thread's subdivisions (kept: growing them is what
// costs).
struct Scratch {
  std::vector<std::uint32_t> loop, walk, todo;
  std::vector<int> sign, walk_sign;
  std::vector<const Point*> pts;
};

// Puts vertex w inside half-edge h (and inside its twin).
void split_edge(Sub& sub, std::uint32_t h, std::uint32_t w) {
  const auto h2 = static_cast<std::uint32_t>(sub.he.size());
  HalfEdge e = sub.he[h];
  sub.he.push_back({w, e.next, kNone, e.cell, e.plane, e.slot});
  sub.he[h].next = h2;
  if (e.twin != kNone) {
    const std::uint32_t t = e.twin;
    const auto t2 = static_cast<std::uint32_t>(sub.he.size());
    const HalfEdge te = sub.he[t];
    sub.he.push_back({w, te.next, kNone, te.cell, te.plane, te.slot});
    sub.he[t].next = t2;
    sub.he[h].twin = t2;
    sub.he[t2].twin = h;
    sub.he[h2].twin = t;
    sub.he[t].twin = h2;
  }
}

// Splits cell c by plane ref x when x crosses its inside; false when not.
// (noclone: GCC would otherwise make a copy that reads `scratch` as the
// thread_local it always is, one __tls_get_addr per use again.)
[[gnu::noclone]] bool split_cell(const Scene& sc, Sub& sub, Scratch& scratch, std::uint32_t c,
                                 std::uint32_t x) {
  const Plane& sf = sc.planes[sc.support[sub.face]];
  std::vector<std::uint32_t>& loop = scratch.loop;
  std::vector<std::uint32_t>& walk = scratch.walk;
  std::vector<int>& sign = scratch.sign;
  std::vector<int>& walk_sign = scratch.walk_sign;
  loop.clear();
  sign.clear();
  for (std::uint32_t h = sub.cells[c].edge;;) {
    loop.push_back(h);
    sign.push_back(side_ref(point_of(sc, sub, sub.he[h].v), sc, x));
    h = sub.he[h].next;
    if (h == sub.cells[c].edge) break;
  }
  const bool has_pos = std::find(sign.begin(), sign.end(), 1) != sign.end();
  const bool has_neg = std::find(sign.begin(), sign.end(), -1) != sign.end();
  if (!has_pos || !has_neg) return false;
  // New corners where x crosses an edge strictly.
  const std::size_t m = loop.size();
  walk.clear();  // half-edges in order, new ones included
  walk_sign.clear();
  for (std::size_t i = 0; i < m; ++i) {
    walk.push_back(loop[i]);
    walk_sign.push_back(sign[i]);
    const std::size_t j = (i + 1) % m;
    if (sign[i] * sign[j] >= 0) continue;
    const std::optional<Met> w = meet(sf, plane_at(sc, sub.he[loop[i]].plane), plane_at(sc, x));
    if (!w) throw Unsupported("a splitting plane meets an edge in no point");
    sub.local.push_back(sub.pool.home(*w));
    sub.local.back().def = {sc.support[sub.face], sub.he[loop[i]].plane >> 1, x >> 1};
    split_edge(sub, loop[i], kLocal | static_cast<std::uint32_t>(sub.local.size() - 1));
    walk.push_back(sub.he[loop[i]].next);  // starts at the new corner, which lies on x
    walk_sign.push_back(0);
  }
  // Exactly two corners lie on x now: a (before the positive run) and b
  // (before the negative run).
  loop.swap(walk);
  sign.swap(walk_sign);
  const std::size_t n = loop.size();
  std::size_t ia = n, ib = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (sign[i] != 0) continue;
    const int after = sign[(i + 1) % n];
    if (after > 0) ia = i;
    if (after < 0) ib = i;
  }
  if (ia == n || ib == n) throw Unsupported("a cell split found no crossing");
  const std::uint32_t ha = loop[ia], hb = loop[ib];
  const std::uint32_t into_a = loop[(ia + n - 1) % n], into_b = loop[(ib + n - 1) % n];
  const std::uint32_t a = sub.he[ha].v, b = sub.he[hb].v;
  const auto c2 = static_cast<std::uint32_t>(sub.cells.size());
  const auto e1 = static_cast<std::uint32_t>(sub.he.size()), e2 = e1 + 1;
  sub.he.push_back({b, ha, e2, c, x, kNone});
  sub.he.push_back({a, hb, e1, c2, x ^ 1u, kNone});
  sub.he[into_b].next = e1;
  sub.he[into_a].next = e2;
  sub.cells[c].edge = ha;
  sub.cells.push_back({hb, kNone, {}, {}});
  sub.box.emplace_back();
  for (std::uint32_t h = hb;;) {
    sub.he[h].cell = c2;
    h = sub.he[h].next;
    if (h == hb) break;
  }
  // The cell's BSP leaf becomes a node over the two halves.
  const std::uint32_t node = sub.cells[c].leaf;
  const auto lp = static_cast<std::uint32_t>(sub.bsp.size()), ln = lp + 1;
  sub.bsp.push_back({});
  sub.bsp.push_back({});
  sub.bsp[lp].cell = c;
  sub.bsp[ln].cell = c2;
  sub.bsp[node] = {x, lp, ln, kNone};
  sub.cells[c].leaf = lp;
  sub.cells[c2].leaf = ln;
  cell_box(sc, sub, c);
  cell_box(sc, sub, c2);
  return true;
}

// Splits every cell that `box` overlaps by plane ref x; the points `pts`
// (the splitting face's corners) prune the BSP: a subtree on the other side
// of a node's plane from all of them cannot be touched.
[[gnu::noclone]] void insert(const Scene& sc, Sub& sub, Scratch& scratch, std::uint32_t x,
                             const Box3& box, const std::vector<const Point*>& pts) {
  std::vector<std::uint32_t>& todo = scratch.todo;
  todo.assign(1, 0);
  while (!todo.empty()) {
    const std::uint32_t n = todo.back();
    todo.pop_back();
    if (sub.bsp[n].cell != kNone) {
      const std::uint32_t c = sub.bsp[n].cell;
      if (sub.box[c].overlaps(box)) split_cell(sc, sub, scratch, c, x);
      continue;
    }
    // (Most nodes of a large face's tree are planes far from the splitting
    // face: its box on one side settles it in doubles, where its corners'
    // exact sides took four tests. A plate face's insertions passed 50
    // nodes each.)
    const std::uint32_t ref = sub.bsp[n].plane;
    if (const int b = box_side(box, plane_at(sc, ref)); b != 0) {
      todo.push_back((b > 0) != ((ref & 1) != 0) ? sub.bsp[n].pos : sub.bsp[n].neg);
      continue;
    }
    bool pos = false, neg = false;
    for (const Point* p : pts) {
      const int s = side_ref(*p, sc, ref);
      pos |= s >= 0;
      neg |= s <= 0;
    }
    if (pos) todo.push_back(sub.bsp[n].pos);
    if (neg) todo.push_back(sub.bsp[n].neg);
  }
}

bool same_box(const Box3& a, const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (a.lo[k] != b.lo[k] || a.hi[k] != b.hi[k]) return false;
  return true;
}

// Whether p and q are one plane facing one way (their coefficients may
// differ by a positive factor).
bool same_plane(const Plane& p, const Plane& q) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    if (static_cast<i128>(p.n[i]) * q.n[j] != static_cast<i128>(p.n[j]) * q.n[i]) return false;
  }
  if (dot_sign(p.n, q.n) <= 0) return false;
  const int k = p.dominant_axis();  // (q.n[k] has its sign, and neither is 0)
  return exact::mul<3>(exact::Int<2>::from(p.d), exact::Int<1>(q.n[k])) ==
         exact::mul<3>(exact::Int<2>::from(q.d), exact::Int<1>(p.n[k]));
}

void subdivide(const Scene& sc, Sub& sub) {
  start_sub(sc, sub);
  // (Scratch kept per thread, found once a face: a thread_local in this
  // shared library is a call to __tls_get_addr at each use, and split_cell
  // runs for every cell a plane may cross: 1.4% of a sphere grid.)
  thread_local Scratch kept;
  Scratch& scratch = opaque(kept);
  std::vector<const Point*>& pts = scratch.pts;
  for (std::size_t i = 0; i < sub.cands.size(); ++i) {
    const Cand& c = sub.cands[i];
    const std::uint32_t g = c.g;
    if (!c.coplanar) {
      pts.clear();
      for (std::uint32_t k = 0; k < sc.count(g); ++k) pts.push_back(&sc.at(g, k));
      // The faces after it on the same plane within the same box (the two
      // triangles of a flat quad, as a cylinder's side has) split the same
      // cells: one insertion with all their corners. (A plate face's 3,220
      // candidates were 1,610 planes.)
      while (i + 1 < sub.cands.size() && !sub.cands[i + 1].coplanar &&
             same_box(sc.box[sub.cands[i + 1].g], sc.box[g]) &&
             same_plane(sc.planes[sc.support[sub.cands[i + 1].g]], sc.planes[sc.support[g]])) {
        const std::uint32_t h = sub.cands[++i].g;
        for (std::uint32_t k = 0; k < sc.count(h); ++k) pts.push_back(&sc.at(h, k));
      }
      insert(sc, sub, scratch, 2 * sc.support[g], sc.box[g], pts);
    } else {
      const std::uint32_t n = sc.count(g);
      for (std::uint32_t k = 0; k < n; ++k) {
        if (flat_edge(sc, sc.begin[g] + k)) continue;  // inside g's operand's flat patch
        const Point &p = sc.at(g, k), &q = sc.at(g, (k + 1) % n);
        Box3 b = Box3::around(&p.ax);
        b.add(&q.ax);
        b = b.grown(margin_for(b));
        pts.assign({&p, &q});
        insert(sc, sub, scratch, 2 * sc.edge[sc.begin[g] + k], b, pts);
      }
    }
  }
}

// ---- windings -------------------------------------------------------------------

void add_to(Tree::Winding& w, std::uint32_t op, std::int32_t d) {
  if (d == 0) return;
  auto it = std::lower_bound(w.begin(), w.end(), op,
                             [](const Tree::Entry& e, std::uint32_t o) { return e.op < o; });
  if (it != w.end() && it->op == op) {
    it->w += d;
    if (it->w == 0) w.erase(it);
  } else {
    w.insert(it, {op, d});
  }
}

// A scene's arrays, kept from one evaluation to the next on each thread:
// booleans in a loop (an iterated difference) would otherwise take fresh
// memory every time, and a fresh page costs a fault when first written.
// (An evaluation never starts another on its own thread.)
class SceneLease {
 public:
  SceneLease() : scene_(free_.empty() ? std::make_unique<Scene>() : take()) { scene_->clear(); }
  ~SceneLease() {
    // (Not the points' pools: the result, if any, holds those it needs.)
    scene_->pools.clear();
    scene_->own.reset();
    if (free_.size() < 2) free_.push_back(std::move(scene_));
  }
  SceneLease(const SceneLease&) = delete;
  SceneLease& operator=(const SceneLease&) = delete;
  Scene& operator*() { return *scene_; }

 private:
  static std::unique_ptr<Scene> take() {
    auto s = std::move(free_.back());
    free_.pop_back();
    return s;
  }
  static thread_local std::vector<std::unique_ptr<Scene>> free_;
  std::unique_ptr<Scene> scene_;
};
thread_local std::vector<std::unique_ptr<Scene>> SceneLease::free_;

struct Engine {
  SceneLease lease;
  Scene& sc = *lease;
  Tree tree;
  // A hierarchy of the operands' boxes; of each operand's faces that lie in
  // another operand's box (`near`, local indices into near_faces[k]); and,
  // for rays, of all of each operand's faces (local indices), made only when
  // enough rays are cast to pay for it (an earlier result cut by a small
  // shape is mostly far from it: building its whole hierarchy at every step
  // of a chain made the step's time grow with the result).
  Bvh ops_bvh;
  std::vector<Bvh> near;
  std::vector<std::vector<std::uint32_t>> near_faces;
  std::vector<Bvh> all;
  std::vector<char> has_all;  // all[k] was built
  mutable std::atomic<std::size_t> rays{0};

  // The windings at a perturbed point, by a ray along +x.
  Tree::Winding ray(const Perturbed& o) const {
    Tree::Winding w;
    const Point& v = *o.v;
    const double margin = 1e-6 + 1e-12 * (std::fabs(v.ax) + std::fabs(v.ay) + std::fabs(v.az));
    const Plane* edges[64];
    std::vector<const Plane*> many;
    auto visit = [&](std::uint32_t g) {
      const std::uint32_t n = sc.count(g);
      const Plane* const* list = edges;
      if (n <= 64) {
        for (std::uint32_t k = 0; k < n; ++k) edges[k] = &sc.plane_of(g, k);
      } else {
        many.resize(n);
        for (std::uint32_t k = 0; k < n; ++k) many[k] = &sc.plane_of(g, k);
        list = many.data();
      }
      const int c = ray_crossing(o, sc.planes[sc.support[g]], list, static_cast<int>(n));
      if (c) add_to(w, sc.op[g], c);
    };
    Box3 q;  // (as Bvh::ray_x)
    q.lo[0] = v.ax - margin;
    q.hi[0] = 1e300;
    q.lo[1] = v.ay - margin;
    q.hi[1] = v.ay + margin;
    q.lo[2] = v.az - margin;
    q.hi[2] = v.az + margin;
    ops_bvh.ray_x(v.ax, v.ay, v.az, margin, [&](std::uint32_t k) {
      if (!sc.op_box[k].overlaps(q)) return;  // (a leaf's neighbour: see Bvh::query)
      const std::uint32_t first = sc.op_begin[k];
      if (has_all[k]) {
        all[k].ray_x(v.ax, v.ay, v.az, margin, [&](std::uint32_t j) { visit(first + j); });
        return;
      }
      for (std::uint32_t g = first; g < sc.op_begin[k + 1]; ++g)
        if (sc.box[g].overlaps(q)) visit(g);
    });
    ++rays;
    return w;
  }

  // A corner of face f that is strictly convex, with its neighbours.
  Perturbed corner_point(std::uint32_t f) const {
    const std::uint32_t n = sc.count(f);
    const Plane& s = sc.planes[sc.support[f]];
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t prev = (k + n - 1) % n, next = (k + 1) % n;
      if (side(sc.at(f, next), sc.plane_of(f, prev)) > 0)
        return {&sc.at(f, k), &sc.at(f, next), &sc.at(f, prev), {s.n[0], s.n[1], s.n[2]}};
    }
    throw Unsupported("a face has no convex corner");
  }
};

// The BSP leaf holding a perturbed point.
std::uint32_t locate(const Scene& sc, const Sub& sub, const Perturbed& p) {
  std::uint32_t n = 0;
  while (sub.bsp[n].cell == kNone) {
    const int s = side_ref(p, sc, sub.bsp[n].plane);
    if (s == 0) throw Unsupported("a perturbed point lies on a splitting plane");
    n = s > 0 ? sub.bsp[n].pos : sub.bsp[n].neg;
  }
  return sub.bsp[n].cell;
}

// Winding change from cell P to the cell Q across half-edge h of P: a path
// just in front of the face, crossing the edge at a generic point p (just
// after its start), crosses every face of another operand that holds p and
// reaches in front of this face, once. (Where an operand's flat side is cut
// into several triangles the edge may run through two of them; p lies in
// one.)
// A face's candidates by their boxes, when it has many: the top of a plate
// with 100 holes meets thousands of the holes' faces, and each edge of its
// thousands of cells looked at every one of them (a fifth of the plate's
// time). Below kIndexed a plain scan is cheaper than the hierarchy.
constexpr std::size_t kIndexed = 24;
struct CandIndex {
  bool use = false;
  Bvh crossing, coplanar;  // of the crossing (front) and the coplanar candidates
  std::vector<std::uint32_t> crossing_at, coplanar_at;  // their indices in sub.cands
  void build(const Scene& sc, const Sub& sub) {
    use = sub.cands.size() >= kIndexed;
    if (!use) return;
    crossing_at.clear();
    coplanar_at.clear();
    std::vector<Box3> cb, pb;
    for (std::uint32_t i = 0; i < sub.cands.size(); ++i) {
      const Cand& c = sub.cands[i];
      if (c.coplanar) {
        coplanar_at.push_back(i);
        pb.push_back(sc.box[c.g]);
      } else if (c.front) {
        crossing_at.push_back(i);
        cb.push_back(sc.box[c.g]);
      }
    }
    crossing.build(cb);
    coplanar.build(pb);
  }
  // Calls f(cand) for the crossing (coplanar) candidates whose boxes may
  // overlap q: all of them without the index (f checks the box itself).
  template <class F>
  void each(const Sub& sub, bool coplanar_ones, const Box3& q, F&& f) const {
    if (!use) {
      for (const Cand& c : sub.cands)
        if (coplanar_ones ? c.coplanar : !c.coplanar && c.front) f(c);
      return;
    }
    const auto& at = coplanar_ones ? coplanar_at : crossing_at;
    (coplanar_ones ? coplanar : crossing).query(q, [&](std::uint32_t i) { f(sub.cands[at[i]]); });
  }
};

void edge_delta(const Engine& en, const Sub& sub, const CandIndex& index, std::uint32_t h,
                Tree::Winding& w) {
  const Scene& sc = en.sc;
  const HalfEdge& e = sub.he[h];
  const Point& a = point_of(sc, sub, e.v);
  const Point& b = point_of(sc, sub, sub.he[e.next].v);
  Box3 eb = Box3::around(&a.ax);
  eb.add(&b.ax);
  const std::uint32_t q = e.twin;
  index.each(sub, false, eb, [&](const Cand& c) {
    const std::uint32_t g = c.g;
    if (!sc.box[g].overlaps(eb)) return;
    const std::uint32_t sg = sc.support[g];
    if ((e.plane >> 1) != sg && (side_at(a, sc, sg) != 0 || side_at(b, sc, sg) != 0)) return;
    bool inside = true;
    for (std::uint32_t k = 0; k < sc.count(g) && inside; ++k) {
      const std::uint32_t l = sc.edge[sc.begin[g] + k];
      const int sa = side_at(a, sc, l);
      inside = sa > 0 || (sa == 0 && side_at(b, sc, l) >= 0);
    }
    if (!inside) return;
    // Which side of g the cell across lies on.
    int s = 0;
    for (std::uint32_t t = sub.he[q].next; t != q && s == 0; t = sub.he[t].next)
      s = side_at(point_of(sc, sub, sub.he[t].v), sc, sg);
    if (s == 0) throw Unsupported("a cell lies in a crossing plane");
    add_to(w, sc.op[g], -s);
  });
}

// A point inside a cell: one of its convex corners, moved along its edges.
Perturbed cell_point(const Scene& sc, const Sub& sub, const Cell& cell, const Plane& support) {
  std::uint32_t prev = cell.edge;
  while (sub.he[prev].next != cell.edge) prev = sub.he[prev].next;
  for (std::uint32_t h = cell.edge;;) {
    const std::uint32_t next = sub.he[h].next;
    const Point& b = point_of(sc, sub, sub.he[next].v);
    if (side_ref(b, sc, sub.he[prev].plane) > 0)
      return {&point_of(sc, sub, sub.he[h].v),
              &b,
              &point_of(sc, sub, sub.he[prev].v),
              {support.n[0], support.n[1], support.n[2]}};
    prev = h;
    h = next;
    if (h == cell.edge) break;
  }
  throw Unsupported("a cell has no convex corner");
}

// Windings of each cell relative to the face's first cell (whose are
// taken as none), across the cells' edges; the face's own windings are
// added later, once known (so faces can be done apart).
void classify(const Engine& en, Sub& sub) {
  const Scene& sc = en.sc;
  const std::uint32_t f = sub.face;
  sub.cells[0].known = true;
  thread_local CandIndex index_kept;
  thread_local std::vector<std::uint32_t> todo_kept;
  CandIndex& index = opaque(index_kept);
  std::vector<std::uint32_t>& todo = opaque(todo_kept);
  index.build(sc, sub);
  todo.assign(1, 0);
  while (!todo.empty()) {
    const std::uint32_t c = todo.back();
    todo.pop_back();
    for (std::uint32_t h = sub.cells[c].edge;;) {
      const std::uint32_t t = sub.he[h].twin;
      if (t != kNone) {
        Cell& q = sub.cells[sub.he[t].cell];
        if (!q.known) {
          q.front = sub.cells[c].front;
          edge_delta(en, sub, index, h, q.front);
          q.known = true;
          todo.push_back(sub.he[t].cell);
        }
      }
      h = sub.he[h].next;
      if (h == sub.cells[c].edge) break;
    }
  }
  // The cell at each of the face's edges, and whether another operand's face
  // may touch that edge (then its windings need not continue across it).
  const std::uint32_t n = sc.count(f);
  sub.edge_cell.assign(n, kNone);
  for (const HalfEdge& e : sub.he)
    if (e.twin == kNone && e.slot != kNone && sub.edge_cell[e.slot] == kNone)
      sub.edge_cell[e.slot] = e.cell;
  sub.touched.assign(n, 0);
  for (std::uint32_t k = 0; k < n; ++k) {
    const Point &a = sc.at(f, k), &b = sc.at(f, (k + 1) % n);
    for (const Cand& c : sub.cands)
      if (!sub.touched[k] && may_touch_edge(sc, c, a, b)) sub.touched[k] = 1;
  }
  // Coplanar covers: an operand's flat patch covers a cell when a point
  // inside the cell (perturbed from a convex corner) lies in one of the
  // patch's faces (the cell crosses no boundary of the patch).
  const Plane& sf = sc.planes[sc.support[f]];
  for (std::size_t ci = 0; ci < sub.cells.size(); ++ci) {
    Cell& cell = sub.cells[ci];
    const Box3& box = sub.box[ci];
    std::optional<Perturbed> inner;
    index.each(sub, true, box, [&](const Cand& c) {
      if (!sc.box[c.g].overlaps(box)) return;
      if (std::any_of(cell.cover.begin(), cell.cover.end(),
                      [&](const Tree::Entry& e) { return e.op == sc.op[c.g]; }))
        return;
      if (!inner) inner = cell_point(sc, sub, cell, sf);
      bool inside = true;
      for (std::uint32_t k = 0; k < sc.count(c.g) && inside; ++k)
        inside = side(*inner, sc.plane_of(c.g, k)) > 0;
      if (inside) add_to(cell.cover, sc.op[c.g], c.same ? 1 : -1);
    });
  }
}

// Whether a piece of operand `op` with these windings in front (and these
// coplanar covers) bounds the result, and which way: +1 as its face, -1
// flipped, 0 not at all. Of coincident pieces only the first operand's is
// kept.
std::int8_t decide(const Tree& tree, std::uint32_t op, const Tree::Winding& front,
                   const Tree::Winding& cover) {
  for (const Tree::Entry& c : cover)
    if (c.op < op) return 0;
  Tree::Winding back = front;
  add_to(back, op, 1);
  for (const Tree::Entry& c : cover) add_to(back, c.op, c.w);
  const bool in_front = tree.inside(front), in_back = tree.inside(back);
  if (in_front == in_back) return 0;
  return in_back ? 1 : -1;
}

// ---- output ----------------------------------------------------------------------------

// A kept polygon: corners (global point refs) and the plane ref of each edge.
struct Poly {
  std::uint32_t support;  // plane ref
  SmallVec<std::uint32_t, 6> v, plane;
  SmallVec<std::uint32_t, 6> slot;  // each edge's scene slot (a whole face's), or kNone
  SmallVec<char, 8> seam;           // each edge: on the seam (matched by its points)
  std::uint32_t face = kNone;       // a whole face: the scene face
  bool split = false;               // cut from a face that meets other operands
};

// The same polygon seen from the other side.
void flip(Poly& p) {
  const std::size_t n = p.v.size();
  std::reverse(p.v.begin(), p.v.end());
  // Edge i now runs v[i] -> v[i+1]: the plane of the old edge v[i+1] -> v[i].
  std::reverse(p.plane.begin(), p.plane.end());
  std::rotate(p.plane.begin(), p.plane.begin() + 1, p.plane.end());
  if (p.slot.size() == n) {
    std::reverse(p.slot.begin(), p.slot.end());
    std::rotate(p.slot.begin(), p.slot.begin() + 1, p.slot.end());
  }
  if (p.seam.size() == n) {
    std::reverse(p.seam.begin(), p.seam.end());
    std::rotate(p.seam.begin(), p.seam.begin() + 1, p.seam.end());
  }
  p.support ^= 1u;
}

// Joins the kept cells of one face into convex polygons (greedily, across
// whole shared chains of edges), drops corners where the boundary runs
// straight on, and appends them with point refs offset by `base` for the
// face's own points.
void emit_cells(const Scene& sc, Sub& sub, std::uint32_t base, std::vector<Poly>& out) {
  const std::uint32_t sup = sc.support[sub.face];
  auto global = [&](std::uint32_t v) { return v & kLocal ? base + (v & ~kLocal) : v; };
  const std::size_t cells = sub.cells.size();
  std::vector<std::uint32_t> owner(cells);
  std::iota(owner.begin(), owner.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (owner[x] != x) x = owner[x] = owner[owner[x]];
    return x;
  };
  auto end_of = [&](std::uint32_t h) { return sub.he[sub.he[h].next].v; };
  auto prev_of = [&](std::uint32_t h) {
    std::uint32_t p = h;
    while (sub.he[p].next != h) p = sub.he[p].next;
    return p;
  };
  // Half-edges inside a merged polygon are dead. (A flag here, not in
  // HalfEdge: every face's half-edges are held at once while faces are
  // split, and a flag padded each by 4 bytes.)
  std::vector<char> alive(sub.he.size(), 1);
  // The loop head of each merged polygon (by root cell).
  std::vector<std::uint32_t> head(cells);
  for (std::size_t c = 0; c < cells; ++c) head[c] = sub.cells[c].edge;
  for (std::size_t c = 0; c < cells; ++c) {
    if (!sub.cells[c].keep) continue;
    bool merged = true;
    while (merged) {
      merged = false;
      const std::uint32_t root = find(static_cast<std::uint32_t>(c));
      std::uint32_t h = head[root];
      do {
        const std::uint32_t t = sub.he[h].twin;
        if (t != kNone && alive[t]) {
          const std::uint32_t other = find(sub.he[t].cell);
          if (other != root && sub.cells[other].keep == sub.cells[root].keep) {
            // The whole chain shared with `other`, from h backwards and forwards.
            std::uint32_t first = h, last = h;
            for (std::uint32_t p = prev_of(first);
                 sub.he[p].twin != kNone && find(sub.he[sub.he[p].twin].cell) == other && p != last;
                 p = prev_of(first))
              first = p;
            for (std::uint32_t nx = sub.he[last].next;
                 sub.he[nx].twin != kNone && find(sub.he[sub.he[nx].twin].cell) == other &&
                 nx != first;
                 nx = sub.he[last].next)
              last = nx;
            const std::uint32_t t_first = sub.he[first].twin, t_last = sub.he[last].twin;
            const std::uint32_t pa = prev_of(first), na = sub.he[last].next;
            const std::uint32_t pb = prev_of(t_last), nb = sub.he[t_first].next;
            const bool convex_s =
                side_ref(point_of(sc, sub, end_of(nb)), sc, sub.he[pa].plane) >= 0;
            const bool convex_e =
                side_ref(point_of(sc, sub, end_of(na)), sc, sub.he[pb].plane) >= 0;
            if (convex_s && convex_e) {
              for (std::uint32_t x = first;; x = sub.he[x].next) {
                alive[x] = 0;
                alive[sub.he[x].twin] = 0;
                if (x == last) break;
              }
              sub.he[pa].next = nb;
              sub.he[pb].next = na;
              owner[other] = root;
              head[root] = pa;
              merged = true;
              break;
            }
          }
        }
        h = sub.he[h].next;
      } while (h != head[root]);
    }
  }
  // The merged polygon across half-edge h, if a kept one.
  auto across = [&](std::uint32_t h) {
    const std::uint32_t t = sub.he[h].twin;
    if (t == kNone || !alive[t]) return kNone;
    const std::uint32_t c = find(sub.he[t].cell);
    return sub.cells[c].keep ? c : kNone;
  };
  // Whether the corner between half-edges `into` and `from` (running straight
  // on) is a corner of a kept polygon across them: one is there, and it does
  // not run straight on as well (its two half-edges there are these twins).
  auto corner_across = [&](std::uint32_t into, std::uint32_t from) {
    const std::uint32_t a = across(into), b = across(from);
    if (a == kNone && b == kNone) return false;
    return a != b || sub.he[sub.he[from].twin].next != sub.he[into].twin;
  };
  std::vector<char> turn, keep;  // per corner of a polygon's loop
  std::vector<char> turns;       // per corner of the polygon
  for (std::size_t c = 0; c < cells; ++c) {
    if (!sub.cells[c].keep || find(static_cast<std::uint32_t>(c)) != c) continue;
    // Corners, without the ones where the boundary runs straight on.
    std::vector<std::uint32_t> loop;
    for (std::uint32_t h = head[c];;) {
      loop.push_back(h);
      h = sub.he[h].next;
      if (h == head[c]) break;
    }
    Poly p;
    p.support = 2 * sup;
    p.split = true;
    const std::size_t n = loop.size();
    // Where the boundary runs straight on, the corner is dropped, unless a
    // polygon of this face across either edge has its corner there (it
    // turns, or ends the run it shares): then both keep it, and no
    // T-junction is left between two polygons of one face (a plate's top had
    // 20,000 of them to find). Such a corner's edge keeps the plane of the
    // edge it is on, and the polygon starts where it turns, as when the
    // T-junction was filled after.
    turn.resize(n);
    keep.resize(n);
    std::size_t first = n;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t into = loop[(i + n - 1) % n];
      const Point& next = point_of(sc, sub, end_of(loop[i]));
      turn[i] = side_ref(next, sc, sub.he[into].plane) != 0;
      keep[i] = turn[i] || corner_across(into, loop[i]);
      if (turn[i] && first == n) first = i;
    }
    std::uint32_t along = kNone;  // the plane of the edge from the last turn
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (first == n ? k : first + k) % n;
      if (!keep[i]) continue;
      if (turn[i] || along == kNone) along = sub.he[loop[i]].plane;
      p.v.push_back(global(sub.he[loop[i]].v));
      p.plane.push_back(along);
      turns.push_back(turn[i]);
    }
    // Each kept corner's edge runs to the next kept corner on its plane.
    p.slot.assign(p.v.size(), kNone);
    p.seam.assign(p.v.size(), 1);
    if (sub.cells[c].keep < 0) {
      flip(p);
      // (Starting where it turns again.)
      std::reverse(turns.begin(), turns.end());
      const auto j = std::find(turns.begin(), turns.end(), 1) - turns.begin();
      if (j > 0 && j < static_cast<std::ptrdiff_t>(turns.size())) {
        std::rotate(p.v.begin(), p.v.begin() + j, p.v.end());
        std::rotate(p.plane.begin(), p.plane.begin() + j, p.plane.end());
      }
    }
    turns.clear();
    out.push_back(std::move(p));
  }
}

}  // namespace

const Stats& last_stats() {
  return stats;
}

// Specks: parts of a result that lie within a grid step of one plane,
// beside a part that does not. Snapping leaves them where the inputs meet in
// a way the grid cannot hold exactly: a cone's ring lying along a turned
// prism's edges is a hair outside it, and the difference keeps a needle
// 1e-14 wide along the ring, as a part of its own, which CGAL, given the
// same doubles, does not. Nothing that thin can be told from snapping, and
// no float file could hold it (2^-36 of the seam's largest grid coordinate). A result that is all
// specks (a cube turned by 1e-9 degrees minus itself: wedges) is left as it is, for the export to
// judge. Only parts made of seam faces (the first `seam` faces of out) can be specks: a part with a
// face of an operand left whole is taken as solid (so the cost follows the seam, not the result: a
// chain's later steps).
bool drop_specks(PlaneMesh& out, const std::vector<Point>& made, std::uint32_t seam) {
  const auto faces = static_cast<std::uint32_t>(out.faces());
  if (seam == 0 || faces < 2) return false;
  const std::uint32_t seam_slots = out.begin[seam];
  std::vector<std::uint32_t> slot_face(seam_slots), part(seam);
  for (std::uint32_t f = 0; f < seam; ++f)
    for (std::uint32_t s = out.begin[f]; s < out.begin[f + 1]; ++s) slot_face[s] = f;
  std::iota(part.begin(), part.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (part[x] != x) x = part[x] = part[part[x]];
    return x;
  };
  std::vector<char> thin(seam, 1);
  std::vector<std::uint32_t> whole;  // seam faces next to a face off the seam
  for (std::uint32_t s = 0; s < seam_slots; ++s) {
    const std::uint32_t t = out.across[s];
    if (t == kNone) continue;
    if (t >= seam_slots)
      whole.push_back(slot_face[s]);
    else
      part[find(slot_face[s])] = find(slot_face[t]);
  }
  for (const std::uint32_t f : whole) thin[find(f)] = 0;
  // Thin: every corner within a grid step, and 2^-36 of the seam's largest grid coordinate,
  // of the plane of the part's first face (in doubles: their error is far
  // below it). (A grid step alone is not enough: an integer model may be on
  // a grid of step 1, with no snapping at all.)
  double extent = 0;
  for (std::uint32_t s = 0; s < seam_slots; ++s) {
    const Point& q = made[out.corner[s]];
    extent = std::max({extent, std::fabs(q.ax), std::fabs(q.ay), std::fabs(q.az)});
  }
  const double reach = std::min(1.0, extent * 0x1p-36);
  std::vector<std::uint32_t> first(seam, kNone);
  for (std::uint32_t f = 0; f < seam; ++f) {
    const std::uint32_t r = find(f);
    if (first[r] == kNone) first[r] = f;
    if (!thin[r]) continue;
    const Plane p = out.planes[out.support[first[r]]].plane();
    const double len = std::sqrt(p.dn(0) * p.dn(0) + p.dn(1) * p.dn(1) + p.dn(2) * p.dn(2));
    for (std::uint32_t s = out.begin[f]; s < out.begin[f + 1] && thin[r]; ++s) {
      const Point& q = made[out.corner[s]];
      const double d = p.dn(0) * q.ax + p.dn(1) * q.ay + p.dn(2) * q.az + p.dd;
      thin[r] = std::fabs(d) <= reach * len;
    }
  }
  bool solid = faces > seam, speck = false;
  for (std::uint32_t f = 0; f < seam; ++f) {
    if (find(f) != f) continue;
    (thin[f] ? speck : solid) = true;
  }
  if (!solid || !speck) return false;
  // Keep the rest, renumbering faces and slots.
  std::vector<std::uint32_t> new_slot(out.corner.size(), kNone);
  PlaneMesh kept;
  kept.begin.assign(1, 0);
  for (std::uint32_t f = 0; f < faces; ++f) {
    if (f < seam && thin[find(f)]) continue;
    kept.support.push_back(out.support[f]);
    for (std::uint32_t s = out.begin[f]; s < out.begin[f + 1]; ++s) {
      new_slot[s] = static_cast<std::uint32_t>(kept.corner.size());
      kept.corner.push_back(out.corner[s]);
      kept.edge.push_back(out.edge[s]);
    }
    kept.begin.push_back(static_cast<std::uint32_t>(kept.corner.size()));
  }
  kept.across.assign(kept.corner.size(), kNone);
  for (std::uint32_t s = 0; s < out.corner.size(); ++s)
    if (new_slot[s] != kNone) kept.across[new_slot[s]] = new_slot[out.across[s]];
  out.support = std::move(kept.support);
  out.begin = std::move(kept.begin);
  out.corner = std::move(kept.corner);
  out.edge = std::move(kept.edge);
  out.across = std::move(kept.across);
  return true;
}

// Drops the points no face uses (`used`) and the planes nothing refers to,
// renumbering the rest, when they are more than a quarter of all: a result
// that keeps an earlier one's points and planes (a chain's step) leaves the
// ones it cut away; each compaction costs what renumbering at every step
// did. Returns how many points and planes no face uses now.
// `doubles`, if not empty, are m's planes with their doubles, renumbered alike.
std::pair<std::size_t, std::size_t> compact(PlaneMesh& m, std::vector<Point>& made,
                                            PointPools& pools, const std::vector<char>& used,
                                            std::vector<Plane>& doubles) {
  std::vector<char> plane_used(m.planes.size(), 0);
  for (const std::uint32_t p : m.support) plane_used[p] = 1;
  for (const std::uint32_t p : m.edge) plane_used[p] = 1;
  std::size_t points = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (!used[v]) continue;
    ++points;
    if (!m.points[v].grid)
      for (const std::uint32_t p : m.points[v].at) plane_used[p] = 1;
  }
  const auto planes = static_cast<std::size_t>(std::count(plane_used.begin(), plane_used.end(), 1));
  if (4 * (m.points.size() - points) <= m.points.size() &&
      4 * (m.planes.size() - planes) <= m.planes.size())
    return {m.points.size() - points, m.planes.size() - planes};
  std::vector<std::uint32_t> new_plane(m.planes.size(), kNone), new_point(m.points.size(), kNone);
  std::uint32_t n = 0;
  for (std::size_t p = 0; p < m.planes.size(); ++p) {
    if (!plane_used[p]) continue;
    m.planes[n] = m.planes[p];
    if (!doubles.empty()) doubles[n] = doubles[p];
    new_plane[p] = n++;
  }
  m.planes.resize(n);
  if (!doubles.empty()) doubles.resize(n);
  n = 0;
  // The points' coordinates stay in the pools they are in until those hold
  // as many again of points dropped since: then they move to one pool.
  // (Moved at every compaction, they were all copied beside themselves.)
  std::size_t live = 0, held = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) live += used[v] && !made[v].grid;
  for (const auto& p : pools) held += p->size();
  std::shared_ptr<PointPool> pool;
  if (held > 2 * live + 4096) {
    pool = std::make_shared<PointPool>();
    pool->reserve(live);
  }
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (!used[v]) continue;
    Corner c = m.points[v];
    if (!c.grid)
      for (std::uint32_t& p : c.at) p = new_plane[p];
    m.points[n] = c;
    made[n] = pool ? pool->home(made[v]) : made[v];
    if (!c.grid) made[n].def = c.at;
    new_point[v] = n++;
  }
  m.points.resize(n);
  made.resize(n);
  if (pool) pools.assign(1, pool);
  for (std::uint32_t& p : m.support) p = new_plane[p];
  for (std::uint32_t& p : m.edge) p = new_plane[p];
  for (std::uint32_t& v : m.corner) v = new_point[v];
  return {0, 0};
}

std::shared_ptr<const PlaneMesh> evaluate(const std::vector<Operand>& operands,
                                          const Expression& expression, const Budget& budget) {
  const StageTimer timer(Stage::Boolean);
  stats = {};
  auto t0 = Clock::now();
  Engine en;
  en.tree = make_tree(expression, operands.size());
  Scene& sc = en.sc;
  // Solids of the other engine enter by their (exactly rounded) meshes.
  std::vector<Mesh> converted(operands.size());
  for (std::size_t i = 0; i < operands.size(); ++i)
    if (operands[i].other) converted[i] = operands[i].other->to_mesh();
  sc.grid = choose_grid(operands, converted);
  // Scene operands in expression order.
  std::vector<std::uint32_t> by_position(operands.size());
  for (std::uint32_t i = 0; i < operands.size(); ++i) by_position[en.tree.order[i]] = i;
  std::size_t all_points = 0, all_faces = 0, all_planes = 0;  // (all operands')
  {
    // One allocation for each of the scene's arrays (growing them copies).
    std::size_t slots = 0, planes = 0;
    for (std::size_t i = 0; i < operands.size(); ++i) {
      const Operand& op = operands[i];
      const Mesh* m = op.mesh ? op.mesh : op.other ? &converted[i] : nullptr;
      if (m) {
        all_points += m->vertices.size();
        all_faces += m->triangles.size();
        slots += 3 * m->triangles.size();
        planes += 4 * m->triangles.size();
      } else if (op.solid) {
        all_points += op.solid->points.size();
        all_faces += op.solid->faces();
        slots += op.solid->corner.size();
        planes += op.solid->planes.size();
      }
    }
    // (With room to grow: the next evaluation is often a little larger.)
    auto room = [](auto& v, std::size_t n) {
      if (v.capacity() < n) v.reserve(n + n / 2);
    };
    // (An earlier result first brings its points and boxes in arrays of
    // its own: room is made for the others' once it is in, below.)
    const bool arrays_come = !operands.empty() && operands[by_position[0]].solid;
    if (!arrays_come) room(sc.points, all_points);
    if (!arrays_come) room(sc.planes, planes);
    all_planes = planes;
    room(sc.op, all_faces);
    room(sc.support, all_faces);
    room(sc.begin, all_faces + 1);
    if (!arrays_come) room(sc.box, all_faces);
    room(sc.corner, slots);
    room(sc.edge, slots);
    room(sc.across, slots);
  }
  std::vector<Mesh> resnapped(operands.size());
  const auto ops = static_cast<std::uint32_t>(operands.size());
  // Scene operand 0 when it is an earlier result on this grid: its points
  // and planes are scene points and planes [0, n) in its order, and keep
  // their indices in the result (see the output).
  const PlaneMesh* kept_solid = nullptr;
  for (const std::uint32_t i : by_position) {
    budget.check();  // (a model of many operands spends seconds here)
    const Operand& op = operands[i];
    if (op.mesh && op.faces && !op.grid_corners && !on_grid(sc.grid, *op.mesh) &&
        add_planar(sc, *op.mesh, *op.faces)) {
      // (on the grid already, its corners snap exactly and cost less)
    } else if (op.mesh && op.faces && op.grid_corners && add_grid_faces(sc, *op.mesh, *op.faces)) {
    } else if (op.mesh || op.other) {
      add_mesh(sc, op.mesh ? *op.mesh : converted[i]);
    } else if (op.solid && op.solid->grid.h < sc.grid.h) {
      // A result on a finer grid than this model allows: rounded to it.
      resnapped[i] = to_mesh(*op.solid);
      add_mesh(sc, resnapped[i]);
    } else if (op.solid) {
      if (add_solid(sc, *op.solid) && sc.op_begin.size() == 1) kept_solid = op.solid;
    }
    // (A first operand's cached points, boxes and planes come with their own
    // arrays: room for the others', and an eighth to grow: a chain's next
    // step is a little larger, and each step had copied them to arrays just
    // large enough.)
    if (sc.op_begin.size() == 1) {
      if (sc.points.capacity() < all_points) sc.points.reserve(all_points + all_points / 8);
      if (sc.box.capacity() < all_faces) sc.box.reserve(all_faces + all_faces / 8);
      if (sc.planes.capacity() < all_planes) sc.planes.reserve(all_planes + all_planes / 8);
    }
    sc.op_begin.push_back(sc.faces());  // scene operand k is expression position k
  }
  const std::uint32_t faces = sc.faces();
  stats.faces = faces;
  stats.snap_ms = ms_since(t0);
  std::size_t serial = 0;  // steps of the serial loops below, for the budget's checks
  budget.check();

  // Candidates: pairs of faces of different operands whose boxes overlap.
  // Only faces inside another operand's box take part (after an earlier
  // result is cut by one small shape, most of its faces are far from it).
  t0 = Clock::now();
  sc.op_box.assign(ops, Box3{});
  for (std::uint32_t k = 0; k < ops; ++k) {
    // (A kept solid's comes with it: it may be larger than its faces' now,
    // which only lets more faces take part. A chain's step went over all
    // 20,000 boxes here.)
    if (k == 0 && kept_solid && kept_solid->faces_box_known && sc.op_begin[1] > 0) {
      sc.op_box[0] = kept_solid->faces_box;
      continue;
    }
    bool first = true;
    for (std::uint32_t f = sc.op_begin[k]; f < sc.op_begin[k + 1]; ++f) {
      if (first)
        sc.op_box[k] = sc.box[f];
      else
        sc.op_box[k].add(sc.box[f]);
      first = false;
    }
  }
  en.ops_bvh.build(sc.op_box);
  // The faces inside another operand's box: only they can meet a face of
  // another operand (whose box lies in its operand's). (The hierarchy also
  // reports the other operands of a leaf: their boxes are tested here. A
  // boolean of two is one leaf, and every face of a chain's step was near.)
  std::vector<char> active(faces, 0);
  parallel_for((faces + 1023) / 1024,
               [&](std::size_t chunk) {
                 const auto lo = static_cast<std::uint32_t>(chunk * 1024);
                 const std::uint32_t hi = std::min(faces, lo + 1024);
                 for (std::uint32_t f = lo; f < hi; ++f) {
                   const std::uint32_t own = sc.op[f];
                   // (A few operands' boxes tested directly: the hierarchy
                   // of a chain's two was half of this loop.)
                   if (ops <= 8) {
                     for (std::uint32_t k = 0; k < ops && !active[f]; ++k)
                       active[f] = k != own && sc.op_box[k].overlaps(sc.box[f]);
                     continue;
                   }
                   en.ops_bvh.query(sc.box[f], [&](std::uint32_t k) {
                     active[f] |= k != own && sc.op_box[k].overlaps(sc.box[f]);
                   });
                 }
               },
               budget);
  // (Faces outside every other operand's box are `far`: see the windings.)
  const std::vector<char> inbox = active;
  en.near.resize(ops);
  en.near_faces.resize(ops);
  // An operand's box can hold far more of another's faces than its surface
  // comes near (a long tilted cylinder across a plate): an operand with many
  // active faces keeps only those whose boxes meet an active face of another
  // (whose hierarchy is built first) and reach its plane (as classify_pair
  // asks: a tilted cylinder's sides have boxes nearly as large as its own).
  std::vector<std::uint32_t> order(ops);
  std::iota(order.begin(), order.end(), 0u);
  std::vector<std::size_t> count(ops, 0);
  for (std::uint32_t f = 0; f < faces; ++f) count[sc.op[f]] += active[f] != 0;
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return count[a] < count[b]; });
  std::vector<char> built(ops, 0);
  for (const std::uint32_t k : order) {
    const bool refine = count[k] >= 256 && count[k] >= 4 * count[order.front()];
    if (refine) {
      const std::uint32_t lo = sc.op_begin[k], n = sc.op_begin[k + 1] - lo;
      parallel_for((n + 1023) / 1024,
                   [&](std::size_t chunk) {
                     const std::uint32_t a = lo + static_cast<std::uint32_t>(chunk * 1024);
                     const std::uint32_t b = std::min(lo + n, a + 1024);
                     for (std::uint32_t f = a; f < b; ++f) {
                       if (!active[f]) continue;
                       bool near = false;
                       for (std::uint32_t j = 0; j < ops && !near; ++j) {
                         if (j == k || !built[j] || !sc.op_box[j].overlaps(sc.box[f])) continue;
                         en.near[j].query(sc.box[f], [&](std::uint32_t at) {
                           const std::uint32_t g = en.near_faces[j][at];
                           near = near || (sc.box[g].overlaps(sc.box[f]) &&
                                           !box_apart(sc.box[f], sc.planes[sc.support[g]]));
                         });
                       }
                       // (against operands not built yet, the box test stands)
                       for (std::uint32_t j = 0; j < ops && !near; ++j)
                         near = j != k && !built[j] && sc.op_box[j].overlaps(sc.box[f]);
                       if (!near) active[f] = 0;
                     }
                   },
                   budget);
    }
    std::vector<Box3> boxes;
    for (std::uint32_t f = sc.op_begin[k]; f < sc.op_begin[k + 1]; ++f) {
      if (!active[f]) continue;
      en.near_faces[k].push_back(f);
      boxes.push_back(sc.box[f]);
    }
    en.near[k].build(boxes);
    built[k] = 1;
  }
  std::vector<std::uint32_t> near_list;  // every active face, in operand order
  for (std::uint32_t k = 0; k < ops; ++k)
    near_list.insert(near_list.end(), en.near_faces[k].begin(), en.near_faces[k].end());
  // Each such face against the faces of the other operands whose boxes it
  // overlaps and whose planes it reaches. Each pair of faces is found once,
  // from the operand with fewer active faces (a chain's cylinder, not the
  // plate), where the hierarchy of the other's is pruned by the face's plane,
  // and classified both ways (the two faces' lists are merged after).
  std::vector<std::uint32_t> near_at(ops + 1, 0);  // operand k's faces in near_list
  for (std::uint32_t k = 0; k < ops; ++k)
    near_at[k + 1] = near_at[k] + static_cast<std::uint32_t>(en.near_faces[k].size());
  auto asks = [&](std::uint32_t a, std::uint32_t b) {  // whether a's faces look for b's
    const std::size_t na = en.near_faces[a].size(), nb = en.near_faces[b].size();
    return na < nb || (na == nb && a < b);
  };
  std::vector<std::vector<Cand>> cands(near_list.size());
  const std::size_t chunks = (near_list.size() + 255) / 256;
  // The pairs found for faces of the other operand: (its near_list index, cand).
  std::vector<std::vector<std::pair<std::uint32_t, Cand>>> mirrored(chunks);
  // Whether any two faces may touch rather than cross (per chunk).
  std::vector<char> touching(chunks, 0);
  parallel_for(
      chunks,
      [&](std::size_t chunk) {
        const std::size_t lo = chunk * 256, hi = std::min(near_list.size(), lo + 256);
        bool touch = false;
        for (std::size_t i = lo; i < hi; ++i) {
          const std::uint32_t f = near_list[i], own = sc.op[f];
          const Plane& pf = sc.planes[sc.support[f]];
          en.ops_bvh.query(sc.box[f], [&](std::uint32_t k) {
            if (k == own || !asks(own, k) || !sc.op_box[k].overlaps(sc.box[f])) return;
            en.near[k].query(
                sc.box[f], [&](const Box3& b) { return !box_apart(b, pf); },
                [&](std::uint32_t j) {
                  const std::uint32_t g = en.near_faces[k][j];
                  if (!sc.box[g].overlaps(sc.box[f])) return;
                  Cand cf{}, cg{};
                  if (!classify_pair(sc, f, g, cf, cg, touch)) return;
                  cands[i].push_back(cf);
                  mirrored[chunk].emplace_back(near_at[k] + j, cg);
                });
          });
        }
        touching[chunk] = touch;
      },
      budget);
  for (const auto& list : mirrored)
    for (const auto& [i, c] : list) cands[i].push_back(c);
  decltype(mirrored)().swap(mirrored);  // (held to the end, it was 5 MB of the spheres' peak)
  parallel_for(
      chunks,
      [&](std::size_t chunk) {
        const std::size_t lo = chunk * 256, hi = std::min(near_list.size(), lo + 256);
        for (std::size_t i = lo; i < hi; ++i)
          std::sort(cands[i].begin(), cands[i].end(),
                    [](const Cand& x, const Cand& y) { return x.g < y.g; });
      },
      budget);
  const bool crossings_only = std::find(touching.begin(), touching.end(), 1) == touching.end();
  std::vector<std::uint32_t> split_faces;
  std::vector<std::uint32_t> cand_of;  // split_faces[i]'s index in cands
  for (std::size_t i = 0; i < near_list.size(); ++i) {
    if (cands[i].empty()) continue;
    split_faces.push_back(near_list[i]);
    cand_of.push_back(static_cast<std::uint32_t>(i));
    stats.candidate_pairs += cands[i].size();
  }
  stats.split_faces = split_faces.size();
  stats.candidates_ms = ms_since(t0);
  budget.check();

  // Split and classify the faces that meet others.
  t0 = Clock::now();
  std::vector<Sub> subs(split_faces.size());
  std::vector<std::uint32_t> sub_of(faces, kNone);
  for (std::size_t i = 0; i < split_faces.size(); ++i) {
    subs[i].face = split_faces[i];
    subs[i].cands = std::move(cands[cand_of[i]]);
    sub_of[split_faces[i]] = static_cast<std::uint32_t>(i);
  }
  decltype(cands)().swap(cands);
  parallel_for(
      subs.size(),
      [&](std::size_t i) {
        subdivide(sc, subs[i]);
        classify(en, subs[i]);
        // (Their arrays grew by doubling: the room left over was a third
        // of a large boolean's peak. The cells' boxes are done with.)
        std::vector<Box3>().swap(subs[i].box);
        subs[i].he.shrink_to_fit();
        subs[i].cells.shrink_to_fit();
        subs[i].bsp.shrink_to_fit();
        subs[i].local.shrink_to_fit();
        subs[i].pool.shrink(subs[i].local);
      },
      budget);
  for (const Sub& s : subs) stats.cells += s.cells.size();
  stats.split_ms = ms_since(t0);
  budget.check();

  // Each face's windings (of its first cell, when split): across an edge
  // that no other operand's face touches they continue from the face
  // across, so one ray serves each connected group of faces. In front of a
  // far face (outside every other operand's box) every winding is 0: its
  // own operand's, as in front of any face of a valid solid, and the
  // others', being away from them. Far faces need no ray and join no group
  // (a step of a chain cuts a large result in a few places: most of its
  // faces are far); a group with a far face across one of its untouched
  // edges takes its windings from there.
  t0 = Clock::now();
  // (A kept solid's slots come with their faces: a chain's step spent
  // 0.2 ms here.)
  std::vector<std::uint32_t> slot_face = std::move(sc.slot_face);
  const std::uint32_t known_faces =
      kept_solid && !slot_face.empty() && slot_face.size() == sc.begin[sc.op_begin[1]]
          ? sc.op_begin[1]
          : 0;
  slot_face.resize(sc.corner.size());
  for (std::uint32_t f = known_faces; f < faces; ++f)
    for (std::uint32_t s = sc.begin[f]; s < sc.begin[f + 1]; ++s) slot_face[s] = f;
  std::vector<Tree::Winding> face_w(faces);
  std::vector<char> based(faces, 0);
  std::vector<std::uint32_t> near_all;  // the faces that are not far
  for (std::uint32_t f = 0; f < faces; ++f)
    if (inbox[f]) near_all.push_back(f);
  auto untouched = [&](std::uint32_t f, std::uint32_t k) {
    return sub_of[f] == kNone || !subs[sub_of[f]].touched[k];
  };
  // The windings along edge k of face f, relative to the face's own.
  auto along = [&](std::uint32_t f, std::uint32_t k) -> const Tree::Winding* {
    if (sub_of[f] == kNone) return nullptr;
    const Sub& sub = subs[sub_of[f]];
    return &sub.cells[sub.edge_cell[k]].front;
  };
  auto plus = [](Tree::Winding w, const Tree::Winding* d, int sign) {
    if (d)
      for (const Tree::Entry& e : *d) add_to(w, e.op, sign * e.w);
    return w;
  };
  // The groups (faces joined across untouched edges), each walked once
  // from its first face with windings relative to that face's; then one
  // known winding a group (a far face beside it, or a ray) sets them all.
  // (A walk, not a union-find: finding roots was 6% of a chain.)
  struct Group {
    std::uint32_t root;
    std::uint32_t begin, end;                    // its faces: walked[begin, end)
    std::uint32_t beside = kNone, beside_k = 0;  // a face with a far face across edge beside_k
  };
  std::vector<Group> groups;
  std::vector<std::uint32_t> walked;  // faces, group by group
  std::vector<std::uint32_t> queue;
  for (const std::uint32_t f : near_all) {
    if (based[f]) continue;
    Group gr{f, static_cast<std::uint32_t>(walked.size()), 0};
    based[f] = 1;  // (face_w[f] is none: the group's windings are relative to f's)
    walked.push_back(f);
    queue.assign(1, f);
    while (!queue.empty()) {
      const std::uint32_t h = queue.back();
      queue.pop_back();
      if ((++serial & 0xffff) == 0) budget.check();  // (serial: seconds on a million faces)
      for (std::uint32_t k = 0; k < sc.count(h); ++k) {
        const std::uint32_t t = sc.across[sc.begin[h] + k];
        if (t == kNone || !untouched(h, k)) continue;
        const std::uint32_t g = slot_face[t], kg = t - sc.begin[g];
        if (!inbox[g]) {
          if (gr.beside == kNone) gr.beside = h, gr.beside_k = k;
          continue;
        }
        if (based[g] || !untouched(g, kg)) continue;
        face_w[g] = plus(plus(face_w[h], along(h, k), 1), along(g, kg), -1);
        based[g] = 1;
        walked.push_back(g);
        queue.push_back(g);
      }
    }
    gr.end = static_cast<std::uint32_t>(walked.size());
    groups.push_back(gr);
  }
  // What to add to a group's relative windings: from the far face beside
  // it, from a group beside it (below), or from a ray.
  std::vector<Tree::Winding> offset(groups.size());
  std::vector<char> known(groups.size(), 0);
  std::vector<std::uint32_t> spreading;  // groups whose offsets are known, to spread
  for (std::uint32_t i = 0; i < groups.size(); ++i) {
    const Group& gr = groups[i];
    if (gr.beside == kNone) continue;
    // In front of the far face: none; so, in front of the face beside it,
    // as the walk goes across.
    const Tree::Winding far = plus({}, along(gr.beside, gr.beside_k), -1);
    offset[i] = plus(far, &face_w[gr.beside], -1);
    known[i] = 1;
    spreading.push_back(i);
  }
  // Where faces only cross (crossings_only), windings continue across a
  // touched edge too, just after its first corner a: no other face passes
  // through a or along the edge, and the faces crossing it do so further
  // on. There, in front of face f's cell on its edge's first piece and in
  // front of the face across's cell on its edge's last piece (which ends
  // at a), the windings are the same. So a group beside one whose offset is
  // known across such an edge needs no ray: one ray (or far face) serves
  // all the groups of an operand's connected surface (a sphere grid cast
  // 1,856 rays, one for each piece of each sphere between the curves where
  // it meets the others; now one for each sphere). An edge between two
  // groups is touched on one side at least, so it is an edge of a split
  // face: the links are found from those alone (a chain's step has two
  // groups of 20,000 faces, and walking them again cost more than its two
  // rays).
  struct Link {
    std::uint32_t f, k, g, kg;  // face f's edge k starts where face g's edge kg ends
  };
  std::vector<Link> links;
  std::vector<std::uint32_t> link_begin, link_at;                   // per group: its links (CSR)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> link_group;  // each link's two groups
  if (crossings_only && !groups.empty()) {
    std::vector<std::uint32_t> group_of(faces, kNone);
    for (std::uint32_t i = 0; i < groups.size(); ++i)
      for (std::uint32_t j = groups[i].begin; j < groups[i].end; ++j) group_of[walked[j]] = i;
    for (const Sub& sub : subs) {
      const std::uint32_t f = sub.face;
      if (group_of[f] == kNone) continue;
      for (std::uint32_t k = 0; k < sc.count(f); ++k) {
        const std::uint32_t t = sc.across[sc.begin[f] + k];
        if (t == kNone) continue;
        const std::uint32_t g = slot_face[t];
        if (group_of[g] == kNone || group_of[g] == group_of[f]) continue;
        links.push_back({f, k, g, t - sc.begin[g]});
      }
    }
    link_begin.assign(groups.size() + 1, 0);
    for (const Link& l : links) {
      ++link_begin[group_of[l.f] + 1];
      ++link_begin[group_of[l.g] + 1];
    }
    for (std::size_t i = 0; i < groups.size(); ++i) link_begin[i + 1] += link_begin[i];
    link_at.resize(2 * links.size());
    std::vector<std::uint32_t> fill(link_begin.begin(), link_begin.end() - 1);
    for (std::uint32_t i = 0; i < links.size(); ++i) {
      link_at[fill[group_of[links[i].f]]++] = i;
      link_at[fill[group_of[links[i].g]]++] = i;
    }
    link_group.resize(links.size());
    for (std::uint32_t i = 0; i < links.size(); ++i)
      link_group[i] = {group_of[links[i].f], group_of[links[i].g]};
  }
  // The relative windings in front of face f's cell along its edge k just
  // after its first corner (first: true) or just before its end (false);
  // none when f is not split. False when no such cell is found.
  auto at_corner = [&](std::uint32_t f, std::uint32_t k, bool first,
                       const Tree::Winding*& w) -> bool {
    w = nullptr;
    if (sub_of[f] == kNone) return true;
    const Sub& sub = subs[sub_of[f]];
    if (first) {
      w = &sub.cells[sub.he[k].cell].front;  // (half-edge k keeps its first corner)
      return true;
    }
    const std::uint32_t end = sc.corner[sc.begin[f] + (k + 1) % sc.count(f)];
    for (const HalfEdge& e : sub.he) {
      if (e.slot == k && sub.he[e.next].v == end) {
        w = &sub.cells[e.cell].front;
        return true;
      }
    }
    return false;
  };
  // Spreads offsets from the groups in `todo` to the groups linked to them
  // that `seen` does not have yet (with `mark`, marks them only).
  auto spread = [&](std::vector<std::uint32_t>& todo, std::vector<char>& seen, bool mark) {
    while (!todo.empty()) {
      const std::uint32_t i = todo.back();
      todo.pop_back();
      for (std::uint32_t a = link_begin[i]; a < link_begin[i + 1]; ++a) {
        const Link& l = links[link_at[a]];
        const auto [gf, gg] = link_group[link_at[a]];
        const std::uint32_t to = gf == i ? gg : gf;
        if (seen[to]) continue;
        // (A link whose cells are not found relates nothing, in both modes:
        // a group marked as reached must be reached when spreading.)
        const Tree::Winding *wf = nullptr, *wg = nullptr;
        if (!at_corner(l.f, l.k, true, wf) || !at_corner(l.g, l.kg, false, wg)) continue;
        if (!mark) {
          // offset[gf] + face_w[f] + wf = offset[gg] + face_w[g] + wg
          if (to == gg) {
            const Tree::Winding w = plus(plus(offset[gf], &face_w[l.f], 1), wf, 1);
            offset[gg] = plus(plus(w, &face_w[l.g], -1), wg, -1);
          } else {
            const Tree::Winding w = plus(plus(offset[gg], &face_w[l.g], 1), wg, 1);
            offset[gf] = plus(plus(w, &face_w[l.f], -1), wf, -1);
          }
        }
        seen[to] = 1;
        todo.push_back(to);
      }
    }
  };
  std::vector<std::uint32_t> rayed;  // groups given a ray
  if (!links.empty()) {
    spread(spreading, known, false);
    // One ray for each connected set of groups left.
    std::vector<char> marked = known;
    for (std::uint32_t i = 0; i < groups.size(); ++i) {
      if (marked[i]) continue;
      rayed.push_back(i);
      marked[i] = 1;
      spreading.assign(1, i);
      spread(spreading, marked, true);
    }
  } else {
    for (std::uint32_t i = 0; i < groups.size(); ++i)
      if (!known[i]) rayed.push_back(i);
  }
  // A ray tests every face of an operand without a hierarchy; building one
  // costs some tens of such tests a face: worth it for more rays than that.
  en.all.resize(ops);
  en.has_all.assign(ops, 0);
  if (rayed.size() > 32) {
    parallel_for(
        ops,
        [&](std::size_t k) {
          en.all[k].build(std::vector<Box3>(sc.box.begin() + sc.op_begin[k],
                                            sc.box.begin() + sc.op_begin[k + 1]));
          en.has_all[k] = 1;
        },
        budget);
  }
  parallel_for(
      rayed.size(),
      [&](std::size_t i) {
        const std::uint32_t root = groups[rayed[i]].root;  // (its relative windings are none)
        const Perturbed seed = en.corner_point(root);
        const Tree::Winding w = en.ray(seed);
        if (sub_of[root] == kNone) {
          offset[rayed[i]] = w;
        } else {
          const Sub& sub = subs[sub_of[root]];
          offset[rayed[i]] = plus(w, &sub.cells[locate(sc, sub, seed)].front, -1);
        }
      },
      budget);
  if (!links.empty()) {
    for (const std::uint32_t i : rayed) known[i] = 1;
    spreading = rayed;
    spread(spreading, known, false);
  }
  for (std::uint32_t i = 0; i < groups.size(); ++i) {
    if (offset[i].empty()) continue;
    for (std::uint32_t j = groups[i].begin; j < groups[i].end; ++j)
      face_w[walked[j]] = plus(face_w[walked[j]], &offset[i], 1);
  }
  parallel_for(
      subs.size(),
      [&](std::size_t i) {
        Sub& sub = subs[i];
        for (Cell& c : sub.cells) {
          c.front = plus(c.front, &face_w[sub.face], 1);
          c.keep = decide(en.tree, sc.op[sub.face], c.front, c.cover);
        }
      },
      budget);
  stats.rays = en.rays;
  stats.classify_ms = ms_since(t0);
  // (The hierarchies of faces are done with; the output's arrays grow.)
  decltype(en.near)().swap(en.near);
  decltype(en.all)().swap(en.all);
  decltype(en.near_faces)().swap(en.near_faces);
  budget.check();

  // Output: the pieces of split faces, and the untouched faces kept whole
  // (as they are or flipped). Untouched faces that meet only untouched
  // faces kept the same way are copied with their edges' links; the seam
  // (pieces, and whole faces next to pieces or to faces not kept alike) is
  // welded, has its T-junctions filled and is checked edge by edge.
  t0 = Clock::now();
  std::vector<std::uint32_t> base(subs.size());
  std::uint32_t total = static_cast<std::uint32_t>(sc.points.size());
  for (std::size_t i = 0; i < subs.size(); ++i) {
    base[i] = total;
    total += static_cast<std::uint32_t>(subs[i].local.size());
  }
  const std::uint32_t scene_points = static_cast<std::uint32_t>(sc.points.size());
  std::vector<const Point*> local_at(total - scene_points);
  for (std::size_t i = 0; i < subs.size(); ++i)
    for (std::size_t k = 0; k < subs[i].local.size(); ++k)
      local_at[base[i] - scene_points + k] = &subs[i].local[k];
  auto point = [&](std::uint32_t g) -> const Point& {
    return g < scene_points ? sc.points[g] : *local_at[g - scene_points];
  };
  std::vector<std::int8_t> far_kept(ops);  // a far face of each operand
  for (std::uint32_t k = 0; k < ops; ++k) far_kept[k] = decide(en.tree, k, {}, {});
  // Untouched faces: +1 as it is, -1 flipped. (The kept solid's far faces
  // filled in one go: most of a chain's step.)
  const std::uint32_t kept_faces = kept_solid ? sc.op_begin[1] : 0;
  std::vector<std::int8_t> kept(faces, 0);
  if (kept_faces > 0) std::fill_n(kept.begin(), kept_faces, far_kept[0]);
  for (std::uint32_t f = kept_faces; f < faces; ++f) kept[f] = far_kept[sc.op[f]];
  for (const std::uint32_t f : near_all)
    kept[f] = sub_of[f] != kNone ? 0 : decide(en.tree, sc.op[f], face_w[f], {});
  // An untouched face is on the seam when some edge's face across is not an
  // untouched face kept the same way.
  auto seam_slot = [&](std::uint32_t f, std::uint32_t s) {
    const std::uint32_t t = sc.across[s];
    if (t == kNone) return true;
    const std::uint32_t g = slot_face[t];
    return sub_of[g] != kNone || kept[g] != kept[f];
  };
  std::vector<std::vector<Poly>> pieces(subs.size());
  // (The split faces' arrays stay to the end: freed here, as the output's
  // arrays grow, they lowered its peak but took 5 to 16 ms of a sphere
  // grid's output, 55,000 frees, most of memory the other thread had
  // allocated.)
  parallel_for(
      subs.size(), [&](std::size_t i) { emit_cells(sc, subs[i], base[i], pieces[i]); }, budget);
  std::vector<Poly> polys;
  // Untouched faces off the seam, in order, as runs: a run of the kept
  // solid's faces as they are (most of a chain's step, placed and copied in
  // blocks), or one face.
  struct Run {
    std::uint32_t f0, f1;  // scene faces [f0, f1)
    bool as_was;
  };
  std::vector<Run> interior;
  std::uint32_t interior_faces = 0;
  auto add_interior = [&](std::uint32_t f0, std::uint32_t f1) {
    const bool as_was = f0 < kept_faces && kept[f0] > 0;
    interior_faces += f1 - f0;
    if (as_was && !interior.empty() && interior.back().as_was && interior.back().f1 == f0)
      interior.back().f1 = f1;
    else
      interior.push_back({f0, f1, as_was});
  };
  // A far face of the kept solid (whose edges are all linked) is off the
  // seam unless a face across is not far: those are marked from the near
  // side (a chain's step checked all 80,000 edges of the plate).
  std::vector<char> beside_near(kept_faces, 0);
  std::vector<std::uint32_t> beside_list;  // (the faces it marks)
  for (const std::uint32_t f : near_all) {
    for (std::uint32_t s = sc.begin[f]; s < sc.begin[f + 1]; ++s) {
      if (sc.across[s] == kNone) continue;
      const std::uint32_t g = slot_face[sc.across[s]];
      if (g < kept_faces && !beside_near[g]) {
        beside_near[g] = 1;
        beside_list.push_back(g);
      }
    }
  }
  auto visit = [&](std::uint32_t f) {
    if (sub_of[f] != kNone) {
      for (Poly& p : pieces[sub_of[f]]) polys.push_back(std::move(p));
      std::vector<Poly>().swap(pieces[sub_of[f]]);  // (all of them twice was a peak)
      return;
    }
    if (!kept[f]) return;
    if (f < kept_faces && !inbox[f] && !beside_near[f]) {
      add_interior(f, f + 1);
      return;
    }
    bool on_seam = false;
    for (std::uint32_t s = sc.begin[f]; s < sc.begin[f + 1] && !on_seam; ++s)
      on_seam = seam_slot(f, s);
    if (!on_seam) {
      add_interior(f, f + 1);
      return;
    }
    Poly p;
    p.support = 2 * sc.support[f];
    p.face = f;
    for (std::uint32_t s = sc.begin[f]; s < sc.begin[f + 1]; ++s) {
      p.v.push_back(sc.corner[s]);
      p.plane.push_back(2 * sc.edge[s]);
      p.slot.push_back(s);
      p.seam.push_back(seam_slot(f, s));
    }
    if (kept[f] < 0) flip(p);
    polys.push_back(std::move(p));
  };
  if (kept_faces > 0 && far_kept[0] > 0) {
    // The kept solid's far faces not beside a near one are off the seam as
    // they are: only the others are visited, in order.
    std::sort(beside_list.begin(), beside_list.end());
    std::vector<std::uint32_t> special;
    std::merge(near_all.begin(), std::lower_bound(near_all.begin(), near_all.end(), kept_faces),
               beside_list.begin(), beside_list.end(), std::back_inserter(special));
    special.erase(std::unique(special.begin(), special.end()), special.end());
    std::uint32_t from = 0;
    for (const std::uint32_t f : special) {
      if (from < f) add_interior(from, f);
      visit(f);
      from = f + 1;
    }
    if (from < kept_faces) add_interior(from, kept_faces);
    for (std::uint32_t f = kept_faces; f < faces; ++f) visit(f);
  } else {
    for (std::uint32_t f = 0; f < faces; ++f) {
      if ((f & 0xffff) == 0) budget.check();  // (serial: seconds on a million faces)
      visit(f);
    }
  }

  // Weld equal points (exactly), by a hash of their approximations, on the
  // seam. With a kept solid (scene operand 0, an earlier result on this
  // grid), its points keep their indices: welded id v is its point v, and
  // the result's points start as a copy of its points (those no face uses
  // any more stay, unused, until they are many: see `compact`). A chain's
  // step renumbered all 32,000 points and 17,700 planes of the plate
  // instead.
  const std::uint32_t kept_points =
      kept_solid ? static_cast<std::uint32_t>(kept_solid->points.size()) : 0;
  std::vector<std::uint32_t> weld(total, kNone);
  std::vector<std::uint32_t> rep(kept_points);  // welded id -> global ref
  std::iota(rep.begin(), rep.end(), 0u);
  {
    std::size_t corners = 0;
    for (const Poly& p : polys) corners += p.v.size();
    // Cells of 1/1024 grid units: a point's approximation is far closer than
    // 1e-3 units to the point, so equal points hash into the same cell or
    // into neighbours within that distance.
    const double q = 1.0 / 1024, slack = 1e-3;
    FlatMap cells(corners);
    std::vector<std::uint32_t> chain(kept_points, kNone);  // welded id -> the next in its cell
    auto cell_key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
      const std::uint64_t k = static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ULL ^
                              static_cast<std::uint64_t>(y) * 0xc2b2ae3d27d4eb4fULL ^
                              static_cast<std::uint64_t>(z) * 0x165667b19e3779f9ULL;
      return k == FlatMap::kEmpty ? k - 1 : k;  // (cells that share a key only share a list)
    };
    auto hashed = [&](std::uint32_t v) {
      if (weld[v] != kNone) return weld[v];
      const Point& pt = point(v);
      const double c[3] = {pt.ax / q, pt.ay / q, pt.az / q};
      std::int64_t lo[3], hi[3];
      for (int k = 0; k < 3; ++k) {
        lo[k] = static_cast<std::int64_t>(std::floor(c[k] - slack));
        hi[k] = static_cast<std::int64_t>(std::floor(c[k] + slack));
      }
      std::uint32_t found = kNone;
      for (std::int64_t x = lo[0]; x <= hi[0] && found == kNone; ++x)
        for (std::int64_t y = lo[1]; y <= hi[1] && found == kNone; ++y)
          for (std::int64_t z = lo[2]; z <= hi[2] && found == kNone; ++z) {
            const std::uint32_t* head = cells.find(cell_key(x, y, z));
            for (std::uint32_t id = head ? *head : kNone; id != kNone; id = chain[id]) {
              if (same_point(point(rep[id]), pt)) {
                found = id;
                break;
              }
            }
          }
      if (found == kNone) {
        if (v < kept_points) {
          found = v;  // (the kept solid's points are all different)
        } else {
          found = static_cast<std::uint32_t>(rep.size());
          rep.push_back(v);
          chain.push_back(kNone);
        }
        bool fresh = false;
        std::uint32_t& head = cells.get(cell_key(static_cast<std::int64_t>(std::floor(c[0])),
                                                 static_cast<std::int64_t>(std::floor(c[1])),
                                                 static_cast<std::int64_t>(std::floor(c[2]))),
                                        found, fresh);
        chain[found] = fresh ? kNone : head;
        head = found;
      }
      return weld[v] = found;
    };
    // (The kept solid's points first: a point made where faces meet that is
    // one of them takes its index.)
    for (Poly& p : polys)
      for (std::uint32_t& v : p.v)
        if (v < kept_points) v = hashed(v);
    for (std::uint32_t v = 0; v < kept_points; ++v)
      if (weld[v] == kNone) weld[v] = v;
    for (Poly& p : polys)
      for (std::uint32_t& v : p.v)
        if (v >= kept_points) v = hashed(v);
    // Off the seam, each point is its operand's own (operands' points meet
    // only where their faces do, which is on the seam).
    for (const Run& r : interior) {
      if (r.f0 < kept_faces) continue;
      for (std::uint32_t s = sc.begin[r.f0]; s < sc.begin[r.f1]; ++s) {
        const std::uint32_t v = sc.corner[s];
        if (weld[v] != kNone) continue;
        weld[v] = static_cast<std::uint32_t>(rep.size());
        rep.push_back(v);
      }
    }
  }

  auto edge_key = [](std::uint32_t a, std::uint32_t b) {
    return static_cast<std::uint64_t>(a) << 32 | b;
  };
  // T-junctions: a corner of one polygon inside a seam edge of another.
  {
    std::size_t seam_edges = 0;
    for (const Poly& p : polys)
      for (const char e : p.seam) seam_edges += e != 0;
    FlatMap directed(seam_edges);
    for (const Poly& p : polys) {
      for (std::uint32_t i = 0; i < p.v.size(); ++i) {
        bool fresh = false;
        if (p.seam[i]) directed.get(edge_key(p.v[i], p.v[(i + 1) % p.v.size()]), 1, fresh);
      }
    }
    auto matched = [&](std::uint32_t a, std::uint32_t b) {
      return directed.find(edge_key(b, a)) != nullptr;
    };
    // Candidates: every corner of a polygon cut from a split face (where
    // operands touch, two sheets may meet along an edge whose vertices only
    // one of them has), and both ends of every unmatched seam edge. Where
    // faces only cross (no two coplanar, no corner of one on the plane of a
    // face it meets), a third sheet never meets an edge run both ways: each
    // corner inside an edge splits the faces on both sides of it, and a
    // T-junction leaves the edge unmatched (a whole face beside a split one,
    // or a corner dropped where a merged polygon runs straight on). Then
    // only unmatched edges are searched (a sphere grid's seam had 150,000
    // matched edges to look along, a third of its output stage).
    const bool every_edge = !crossings_only;
    auto searched = [&](const Poly& p, std::uint32_t i) {
      return p.seam[i] && ((p.split && every_edge) || !matched(p.v[i], p.v[(i + 1) % p.v.size()]));
    };
    std::vector<char> candidate(rep.size(), 0);
    for (const Poly& p : polys) {
      for (std::uint32_t i = 0; i < p.v.size(); ++i)
        if (searched(p, i)) candidate[p.v[i]] = candidate[p.v[(i + 1) % p.v.size()]] = 1;
    }
    std::vector<std::uint32_t> loose;
    std::vector<Box3> loose_box;
    for (std::uint32_t v = 0; v < rep.size(); ++v) {
      if (!candidate[v]) continue;
      loose.push_back(v);
      loose_box.push_back(Box3::around(&point(rep[v]).ax));
    }
    Bvh index;
    index.build(loose_box);
    // The corners strictly inside edge i of p, in order along it (appended to `on`).
    auto inside_edge = [&](const Poly& p, std::uint32_t i, std::vector<std::uint32_t>& on) {
      const std::size_t first = on.size();
      const std::uint32_t a = p.v[i], b = p.v[(i + 1) % p.v.size()];
      const Point &pa = point(rep[a]), &pb = point(rep[b]);
      int axis = 0;
      double best = -1;
      for (int k = 0; k < 3; ++k) {
        const double d = std::fabs(pa.approx(k) - pb.approx(k));
        if (d > best) best = d, axis = k;
      }
      Box3 eb = Box3::around(&pa.ax);
      eb.add(&pb.ax);
      eb = eb.grown(margin_for(eb));
      const double ab[3] = {pb.ax - pa.ax, pb.ay - pa.ay, pb.az - pa.az};
      const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
      const double margin = 1e-3 + 1e-9 * (std::fabs(pa.ax) + std::fabs(pa.ay) + std::fabs(pa.az) +
                                           std::fabs(pb.ax) + std::fabs(pb.ay) + std::fabs(pb.az));
      index.query(eb, [&](std::uint32_t j) {
        const std::uint32_t c = loose[j];
        if (c == a || c == b) return;
        const Point& pc = point(rep[c]);
        // Clearly off the segment's line (in doubles, with a margin far above
        // their error): no exact test needed.
        const double ac[3] = {pc.ax - pa.ax, pc.ay - pa.ay, pc.az - pa.az};
        const double cx = ac[1] * ab[2] - ac[2] * ab[1], cy = ac[2] * ab[0] - ac[0] * ab[2],
                     cz = ac[0] * ab[1] - ac[1] * ab[0];
        if (cx * cx + cy * cy + cz * cz > margin * margin * len2) return;
        if (side_ref(pc, sc, p.support) != 0 || side_ref(pc, sc, p.plane[i]) != 0) return;
        const int sa = compare_coord(pc, pa, axis), sb = compare_coord(pc, pb, axis);
        if (sa == 0 || sb == 0 || sa == sb) return;
        on.push_back(c);
      });
      if (on.size() > first + 1) {
        const int dir = compare_coord(pb, pa, axis);
        std::sort(on.begin() + static_cast<std::ptrdiff_t>(first), on.end(),
                  [&](std::uint32_t x, std::uint32_t y) {
                    return compare_coord(point(rep[x]), point(rep[y]), axis) * dir < 0;
                  });
      }
    };
    std::atomic<std::size_t> junctions{0};
    parallel_for(
        (polys.size() + 63) / 64,
        [&](std::size_t chunk) {
          thread_local std::vector<std::uint32_t> on, at;  // corners found, and their edges
          for (std::size_t k = chunk * 64; k < std::min(polys.size(), chunk * 64 + 64); ++k) {
            Poly& p = polys[k];
            on.clear();
            at.clear();
            for (std::uint32_t i = 0; i < p.v.size(); ++i) {
              if (!searched(p, i)) continue;
              inside_edge(p, i, on);
              at.resize(on.size(), i);
            }
            if (on.empty()) continue;
            Poly q;
            q.support = p.support;
            q.face = p.face;
            q.split = p.split;
            std::size_t j = 0;
            for (std::uint32_t i = 0; i < p.v.size(); ++i) {
              q.v.push_back(p.v[i]);
              q.plane.push_back(p.plane[i]);
              q.slot.push_back(p.slot[i]);
              q.seam.push_back(p.seam[i]);
              for (; j < on.size() && at[j] == i; ++j) {
                q.v.push_back(on[j]);
                q.plane.push_back(p.plane[i]);
                q.slot.push_back(kNone);  // a new edge: no slot of its face
                q.seam.push_back(1);
              }
            }
            junctions += on.size();
            p = std::move(q);
          }
        },
        budget);
    stats.t_junctions += junctions;
  }

  // Assemble: seam polygons, then the faces off the seam, as they are.
  auto out = std::make_shared<PlaneMesh>();
  out->grid = sc.grid;
  std::vector<Point> made;  // the result's points with their coordinates (for boxes)
  if (!kept_solid) made.reserve(rep.size());
  out->points.reserve(rep.size());
  // (A kept solid's planes keep their indices too, as they are; flipped,
  // they are new planes.)
  const auto kept_planes = static_cast<std::uint32_t>(kept_solid ? kept_solid->planes.size() : 0);
  if (kept_solid) {
    out->planes.reserve(kept_planes + 2 * (sc.planes.size() - kept_planes));
    out->planes = kept_solid->planes;
    out->points = kept_solid->points;
  }
  std::vector<std::uint32_t> plane_index(2 * sc.planes.size(), kNone);
  auto plane_id = [&](std::uint32_t ref) {
    if (ref < 2 * kept_planes && !(ref & 1)) return ref >> 1;
    std::uint32_t& id = plane_index[ref];
    if (id == kNone) {
      id = static_cast<std::uint32_t>(out->planes.size());
      const Plane& p = sc.planes[ref >> 1];
      out->planes.push_back(PlaneCoefs::of(ref & 1 ? p.flipped() : p));
    }
    return id;
  };
  std::vector<Point> appended;  // (with a kept solid, its points are moved in after)
  std::vector<Point>& add = kept_solid ? appended : made;
  // The new points' coordinates (copied from the split faces' pools and the
  // scene's) go to a pool of the result's; with a kept solid, its points
  // draw on the pools they came with (a chain's result on one a step, until
  // `compact` moves them to one).
  auto pool = std::make_shared<PointPool>();
  PointPools pools;
  if (kept_solid) {
    pools = sc.pools;
    if (sc.own->size() != 0) pools.push_back(sc.own);
  }
  pools.push_back(pool);
  {
    std::size_t made_here = 0;
    for (std::size_t id = kept_points; id < rep.size(); ++id) made_here += !point(rep[id]).grid;
    pool->reserve(made_here);
  }
  for (std::size_t id = kept_points; id < rep.size(); ++id) {
    if ((++serial & 0xffff) == 0) budget.check();
    const Point& p = point(rep[id]);
    add.push_back(pool->home(p));
    if (p.grid) {
      // (A grid point made where planes of this scene met names them in its
      // def; the next evaluation numbers its planes anew, and side_at would
      // take a stale name for "on it".)
      add.back().def = {kNone, kNone, kNone};
      out->points.push_back({{static_cast<std::uint32_t>(static_cast<std::int32_t>(p.g(0))),
                              static_cast<std::uint32_t>(static_cast<std::int32_t>(p.g(1))),
                              static_cast<std::uint32_t>(static_cast<std::int32_t>(p.g(2)))},
                             true});
    } else {
      out->points.push_back(
          {{plane_id(2 * p.def[0]), plane_id(2 * p.def[1]), plane_id(2 * p.def[2])}, false});
      add.back().def = out->points.back().at;
    }
  }
  if (kept_solid) {
    // The scene's points start with the kept solid's (which are no longer
    // needed in the scene): the result's, with room for the next step's
    // operands (growing would copy them all).
    made = std::move(sc.points);
    made.resize(kept_points);
    const std::size_t want = rep.size() + rep.size() / 32 + 1024;
    if (made.capacity() < rep.size()) made.reserve(want);
    made.insert(made.end(), appended.begin(), appended.end());
  }
  // Scene slot -> output slot; a slot of a polygon on the seam is marked
  // (its face is not off the seam, and its links are made below).
  constexpr std::uint32_t kSeamSlot = 1u << 31;
  std::vector<std::uint32_t> out_slot(sc.corner.size(), kNone);
  auto slot_out = [&](std::uint32_t s) {
    const std::uint32_t o = out_slot[s];
    return o == kNone ? kNone : o & ~kSeamSlot;
  };
  std::vector<std::uint32_t> seam_slots;  // output slots of seam edges
  std::vector<std::uint32_t> pending;     // scene slots to link through the scene's links (below)
  {
    std::size_t corners = 0;
    for (const Poly& p : polys) corners += p.v.size();
    for (const Run& r : interior) corners += sc.begin[r.f1] - sc.begin[r.f0];
    if (corners >= kSeamSlot) throw Unsupported("the result has too many corners");
    const std::size_t n = polys.size() + interior_faces;
    out->support.reserve(n);
    out->begin.reserve(n + 1);
    out->corner.reserve(corners);
    out->edge.reserve(corners);
    out->across.assign(corners, kNone);
  }
  for (const Poly& p : polys) {
    out->support.push_back(plane_id(p.support));
    for (std::uint32_t i = 0; i < p.v.size(); ++i) {
      const auto o = static_cast<std::uint32_t>(out->corner.size());
      if (p.slot[i] != kNone) {
        out_slot[p.slot[i]] = o | kSeamSlot;
        pending.push_back(p.slot[i]);
      }
      if (p.seam[i]) seam_slots.push_back(o);
      out->corner.push_back(p.v[i]);
      out->edge.push_back(plane_id(p.plane[i]));
    }
    out->begin.push_back(static_cast<std::uint32_t>(out->corner.size()));
  }
  // Faces off the seam, linked where the face across is off the seam too;
  // an edge to a face on the seam is left to the loop below. (That loop
  // went over every slot of the scene: a chain's step spent a sixth of its
  // output there.)
  std::vector<char> off_seam(faces, 0);
  for (const Run& r : interior) std::fill(off_seam.begin() + r.f0, off_seam.begin() + r.f1, 1);
  // Runs of the kept solid's faces as they were (most of a chain's step) are
  // only placed here, in blocks, and copied after on both cores: their
  // corners and planes keep their indices, and their slots' links are set
  // once every face has its output slots. The others, whose planes and
  // corners get new indices in the order they come, are copied here.
  struct Placed {
    std::uint32_t f0, f1;      // scene faces [f0, f1)
    std::uint32_t face, slot;  // the first's output face and slot
    bool as_was;
  };
  constexpr std::uint32_t kRun = 2048;  // faces a block
  std::vector<Placed> placed;
  for (const Run& r : interior) {
    if ((++serial & 0xfff) == 0) budget.check();
    if (r.as_was) {
      for (std::uint32_t f0 = r.f0; f0 < r.f1; f0 += kRun) {
        const std::uint32_t f1 = std::min(r.f1, f0 + kRun);
        const auto o = static_cast<std::uint32_t>(out->begin.back());
        placed.push_back({f0, f1, static_cast<std::uint32_t>(out->support.size()), o, true});
        out->support.insert(out->support.end(), sc.support.begin() + f0, sc.support.begin() + f1);
        const std::uint32_t b = sc.begin[f0];
        for (std::uint32_t f = f0 + 1; f <= f1; ++f) out->begin.push_back(sc.begin[f] - b + o);
      }
      continue;
    }
    const std::uint32_t f = r.f0, b = sc.begin[f], n = sc.count(f);
    const bool flipped = kept[f] < 0;
    // (Output slots are placed in order; the blocks before this face are
    // filled in below.)
    out->corner.resize(out->begin.back());
    out->edge.resize(out->begin.back());
    placed.push_back({f, f + 1, static_cast<std::uint32_t>(out->support.size()),
                      static_cast<std::uint32_t>(out->corner.size()), false});
    out->support.push_back(plane_id(2 * sc.support[f] + flipped));
    for (std::uint32_t i = 0; i < n; ++i) {
      // Flipped: corners in reverse, edge i running the old edge n - 2 - i.
      const std::uint32_t c = flipped ? n - 1 - i : i;
      const std::uint32_t e = flipped ? (2 * n - 2 - i) % n : i;
      const auto o = static_cast<std::uint32_t>(out->corner.size());
      out->corner.push_back(weld[sc.corner[b + c]]);
      out->edge.push_back(plane_id(2 * sc.edge[b + e]));
      out_slot[b + e] = o;
    }
    out->begin.push_back(static_cast<std::uint32_t>(out->corner.size()));
  }
  out->corner.resize(out->begin.back());
  out->edge.resize(out->begin.back());
  // (With room for the next step of a chain, which takes it with its slots.)
  std::vector<std::uint32_t> out_face;
  out_face.reserve(out->corner.size() + (kept_solid ? out->corner.size() / 8 : 0));
  out_face.resize(out->corner.size());
  const auto seam_faces = static_cast<std::uint32_t>(polys.size());
  for (std::uint32_t f = 0; f < seam_faces; ++f)
    for (std::uint32_t s = out->begin[f]; s < out->begin[f + 1]; ++s) out_face[s] = f;
  // Tasks of about kRun faces each: [task_at[i], task_at[i + 1]) of `placed`.
  std::vector<std::size_t> task_at{0};
  for (std::size_t i = 0, n = 0; i < placed.size(); ++i) {
    n += placed[i].f1 - placed[i].f0;
    if (n >= kRun || i + 1 == placed.size()) {
      task_at.push_back(i + 1);
      n = 0;
    }
  }
  const std::size_t tasks = task_at.size() - 1;
  // The blocks copied, with their slots and faces.
  parallel_for(
      tasks,
      [&](std::size_t t) {
        for (std::size_t i = task_at[t]; i < task_at[t + 1]; ++i) {
          const Placed& p = placed[i];
          const std::uint32_t b = sc.begin[p.f0], n = sc.begin[p.f1] - b;
          if (!p.as_was) {
            for (std::uint32_t o = p.slot; o < p.slot + n; ++o) out_face[o] = p.face;
            continue;
          }
          std::copy_n(sc.corner.begin() + b, n, out->corner.begin() + p.slot);
          std::copy_n(sc.edge.begin() + b, n, out->edge.begin() + p.slot);
          for (std::uint32_t k = 0; k < n; ++k) {
            out_slot[b + k] = p.slot + k;
            out_face[p.slot + k] = slot_face[b + k] - p.f0 + p.face;
          }
        }
      },
      budget);
  // Each copied slot linked to the slot across when that face is off the
  // seam too (the same scene edge, run both ways, with the same welded
  // corners), else left for the loop below.
  std::vector<std::vector<std::uint32_t>> run_pending(tasks);
  parallel_for(
      tasks,
      [&](std::size_t t) {
        for (std::size_t i = task_at[t]; i < task_at[t + 1]; ++i) {
          const Placed& p = placed[i];
          for (std::uint32_t s = sc.begin[p.f0]; s < sc.begin[p.f1]; ++s) {
            const std::uint32_t u = sc.across[s];
            if (u == kNone) continue;
            const std::uint32_t o = out_slot[u];
            if (o == kNone || (o & kSeamSlot))
              run_pending[t].push_back(s);
            else
              out->across[out_slot[s]] = o;
          }
        }
      },
      budget);
  for (const auto& p : run_pending) pending.insert(pending.end(), p.begin(), p.end());
  // Links: across unchanged edges through the scene's links; across the seam
  // by matching, where every edge must be run exactly once each way.
  auto out_next = [&](std::uint32_t s) {
    const std::uint32_t f = out_face[s];
    return s + 1 == out->begin[f + 1] ? out->begin[f] : s + 1;
  };
  for (const std::uint32_t s : pending) {
    if ((++serial & 0xffff) == 0) budget.check();
    if (out_slot[s] == kNone || sc.across[s] == kNone) continue;
    const std::uint32_t t = slot_out(sc.across[s]);
    if (t != kNone && out->across[slot_out(s)] == kNone) {
      // Only edges that are not on the seam are linked this way.
      const std::uint32_t o = slot_out(s);
      if (out->corner[o] == out->corner[out_next(t)] &&
          out->corner[out_next(o)] == out->corner[t]) {
        out->across[o] = t;
        out->across[t] = o;
      }
    }
  }
  {
    FlatMap by_edge(seam_slots.size());
    for (const std::uint32_t o : seam_slots) {
      if (out->across[o] != kNone) continue;
      const std::uint64_t k = edge_key(out->corner[o], out->corner[out_next(o)]);
      bool fresh = false;
      by_edge.get(k, o, fresh);
      if (!fresh) {
        const Expression::Node& root = expression.nodes.front();
        fail(ErrorCode::Geometry,
             std::string("the ") + (root.leaf ? "boolean" : name_of(root.op)) +
                 " has no valid result: it would not be a closed 2-manifold (operands that touch "
                 "only along an edge or at a point, near " +
                 to_string(out->world(made[out->corner[o]])) + ")");
      }
    }
    for (const std::uint32_t o : seam_slots) {
      if (out->across[o] != kNone) continue;  // linked through the scene, or below
      const std::uint32_t a = out->corner[o], b = out->corner[out_next(o)];
      const std::uint32_t* back = by_edge.find(edge_key(b, a));
      if (!back)
        throw Unsupported("an edge of the result has no partner (near " +
                          to_string(out->world(made[a])) + ")");
      out->across[o] = *back;
      out->across[*back] = o;
    }
  }
  // A point of the seam with more than one fan of faces around it pinches
  // the result. Operands touching at a point are let be, as CGAL does (a
  // point contact, which the export's check judges); but where pinched
  // points follow one another along an edge the result touches itself along
  // a curve that lies inside a face (a cone's ring on a cylinder's side, the
  // side kept whole above and below it): every edge is linked, yet there is
  // no valid solid, so it gets the same error as operands touching along an
  // edge.
  {
    std::vector<char> on_seam(rep.size(), 0);
    for (const Poly& p : polys)
      for (const std::uint32_t v : p.v) on_seam[v] = 1;
    auto prev = [&](std::uint32_t s) {
      const std::uint32_t f = out_face[s];
      return s == out->begin[f] ? out->begin[f + 1] - 1 : s - 1;
    };
    std::vector<char> seen(out->corner.size(), 0), fans(rep.size(), 0);
    bool pinched = false;
    // (Fans are counted from the seam's polygons, the first faces: a fan of
    // faces all off the seam around a point of the seam is one where the
    // operands only touch at that point, which is let be anyway. A chain's
    // step went over all 80,000 corners here.)
    for (std::uint32_t s = 0; s < out->begin[polys.size()]; ++s) {
      const std::uint32_t v = out->corner[s];
      if (!on_seam[v] || seen[s]) continue;
      pinched |= fans[v] != 0;
      fans[v] = static_cast<char>(std::min(fans[v] + 1, 2));
      // Around v: from the corner at v of one face to the corner at v of the
      // face across the edge coming into it.
      for (std::uint32_t t = s; !seen[t]; t = out->across[prev(t)]) {
        seen[t] = 1;
        if (out->across[prev(t)] == kNone) throw Unsupported("an edge of the result is unlinked");
      }
    }
    // (Two pinched points at the ends of one edge may be two point contacts:
    // a box touching two others at the ends of one of its edges. Along a
    // line of contact the edge runs, from its end, into the inside of a face
    // of the other sheet: a cylinder's side, uncut where a cone's ring lies
    // on it.)
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> slots_at;
    for (std::uint32_t s = 0; pinched && s < out->corner.size(); ++s)
      if (fans[out->corner[s]] == 2) slots_at[out->corner[s]].push_back(s);
    auto into_a_face = [&](std::uint32_t v, std::uint32_t w) {
      const Point& pw = made[w];
      for (const std::uint32_t s : slots_at[v]) {
        const std::uint32_t f = out_face[s];
        if (side(pw, out->planes[out->support[f]].plane()) != 0) continue;
        if (side(pw, out->planes[out->edge[s]].plane()) > 0 &&
            side(pw, out->planes[out->edge[prev(s)]].plane()) > 0)
          return true;
      }
      return false;
    };
    for (std::uint32_t s = 0; pinched && s < out->corner.size(); ++s) {
      const std::uint32_t v = out->corner[s], w = out->corner[out_next(s)];
      if (fans[v] == 2 && fans[w] == 2 && (into_a_face(v, w) || into_a_face(w, v))) {
        const Expression::Node& root = expression.nodes.front();
        fail(ErrorCode::Geometry,
             std::string("the ") + (root.leaf ? "boolean" : name_of(root.op)) +
                 " has no valid result: it would not be a closed 2-manifold (it would touch "
                 "itself along a line, near " +
                 to_string(out->world(made[v])) + ")");
      }
    }
  }
  const bool dropped = drop_specks(*out, made, static_cast<std::uint32_t>(polys.size()));
  // Six times the volume of face f's fan from its first corner, about the
  // grid's origin (grid units; scaled exactly after), given its slots' points.
  auto fan_volume = [](std::uint32_t b, std::uint32_t e, auto&& at) {
    const Point& a = at(b);
    double v = 0;
    for (std::uint32_t s = b + 1; s + 1 < e; ++s) {
      const Point &p = at(s), &q = at(s + 1);
      v += a.ax * (p.ay * q.az - p.az * q.ay) + a.ay * (p.az * q.ax - p.ax * q.az) +
           a.az * (p.ax * q.ay - p.ay * q.ax);
    }
    return v;
  };
  auto out_point = [&](std::uint32_t s) -> const Point& { return made[out->corner[s]]; };
  // (A face of the kept solid: its points are the result's first, moved
  // there from the scene.)
  auto kept_point = [&](std::uint32_t s) -> const Point& { return made[sc.corner[s]]; };
  // A chain's step (a kept solid, whose faces far from the cut are kept as
  // they are) changes its volume and box by the faces it cuts and makes
  // only: the volume by their terms, the box by their points. The faces of
  // the kept solid not in the result as they were (near the other operands,
  // or beside such a face), and the result's faces not in the kept solid.
  const bool stepped = kept_solid && kept_solid->volume6_known && !dropped && far_kept[0] > 0;
  std::vector<std::uint32_t> cut, fresh;
  if (stepped) {
    auto as_was_face = [&](std::uint32_t f) { return off_seam[f] && kept[f] > 0; };
    for (const std::uint32_t f : near_all) {
      if (f >= kept_faces) break;  // (in order)
      if (!as_was_face(f)) cut.push_back(f);
    }
    for (const std::uint32_t f : beside_list)
      if (!inbox[f] && !as_was_face(f)) cut.push_back(f);
    for (std::uint32_t f = 0; f < seam_faces; ++f) fresh.push_back(f);
    for (const Placed& p : placed)
      if (!p.as_was) fresh.push_back(p.face);
  }
  // The box and the volume: of the faces changed on a step, else of all
  // (the box of the points used, the volume fanned from each face's first
  // corner, side by side on the two cores; a chain's late step spent 0.26 ms
  // on them). The sum is a double-double of the faces' terms, so that a step
  // can take a term out again.
  Sum2 vol;
  bool whole = !stepped;
  if (stepped) {
    vol = {kept_solid->volume6[0], kept_solid->volume6[1]};
    for (const std::uint32_t f : cut)
      vol.add(-fan_volume(sc.begin[f], sc.begin[f + 1], kept_point));
    Box made_box;
    for (const std::uint32_t f : fresh) {
      vol.add(fan_volume(out->begin[f], out->begin[f + 1], out_point));
      for (std::uint32_t s = out->begin[f]; s < out->begin[f + 1]; ++s)
        made_box.add(out->world(out_point(s)));
    }
    // Each side of the kept solid's box stays where a point on it is left
    // (one on no cut face is on a face kept as it was); where the cut faces
    // had one, it stays if a new point reaches it, else it is found again.
    const Box& was = kept_solid->box;
    bool min_cut[3] = {false, false, false}, max_cut[3] = {false, false, false};
    for (const std::uint32_t f : cut) {
      for (std::uint32_t s = sc.begin[f]; s < sc.begin[f + 1]; ++s) {
        const Vec3 w = out->world(kept_point(s));
        for (int i = 0; i < 3; ++i) {
          min_cut[i] |= w[i] == was.min[i];
          max_cut[i] |= w[i] == was.max[i];
        }
      }
    }
    out->box = was;
    out->box.add(made_box);
    for (int i = 0; i < 3; ++i) {
      if (min_cut[i] && (made_box.empty || made_box.min[i] > was.min[i])) whole = true;
      if (max_cut[i] && (made_box.empty || made_box.max[i] < was.max[i])) whole = true;
    }
    if (whole) out->box = {};
  }
  // Some points may no longer be used (and, with a kept solid, planes): the
  // box is of those used; when unused ones are many, they go (after). On a
  // step the points and planes of the cut faces bound them, and they are
  // counted only when the bound is large (a quarter of the points, all of
  // the planes: a plane is on many faces and points).
  std::size_t loose_points = 0, loose_planes = 0;
  if (stepped) {
    loose_points = kept_solid->loose_points;
    loose_planes = kept_solid->loose_planes;
    for (const std::uint32_t f : cut) {
      loose_points += sc.count(f);
      loose_planes += 1 + 4 * sc.count(f);  // (support, edges, the corners' planes)
    }
  }
  const bool count_loose = kept_solid && (!stepped || 4 * loose_points > made.size() ||
                                          loose_planes > out->planes.size());
  std::vector<char> used;
  if (count_loose || (whole && (dropped || kept_solid))) {
    used.assign(made.size(), 0);
    for (const std::uint32_t v : out->corner) used[v] = 1;
  }
  parallel_for(
      whole ? 2 : 0,
      [&](std::size_t task) {
        if (task == 0) {
          for (std::size_t v = 0; v < made.size(); ++v)
            if (used.empty() || used[v]) out->box.add(out->world(made[v]));
          return;
        }
        if (stepped) return;
        for (std::uint32_t f = 0; f < out->faces(); ++f)
          vol.add(fan_volume(out->begin[f], out->begin[f + 1], out_point));
      },
      budget);
  out->volume6[0] = vol.hi;
  out->volume6[1] = vol.lo;
  out->volume6_known = true;
  out->volume = vol.value() / 6 * sc.grid.h * sc.grid.h * sc.grid.h;
  // With a kept solid, the result's planes with their doubles, for the next
  // step: the scene's (the kept solid's first, in its order) and the new ones.
  std::vector<Plane> planes_made;
  if (kept_solid) {
    planes_made = std::move(sc.planes);
    planes_made.resize(kept_planes);
    planes_made.reserve(out->planes.size() + out->planes.size() / 8);
    for (std::size_t p = kept_planes; p < out->planes.size(); ++p)
      planes_made.push_back(out->planes[p].plane());
  }
  if (count_loose) {
    const auto [points, planes] = compact(*out, made, pools, used, planes_made);
    loose_points = points;
    loose_planes = planes;
  } else if (dropped) {
    // (Not counted: as many as there are, for the next step to count.)
    loose_points = made.size();
    loose_planes = out->planes.size();
  }
  out->loose_points = loose_points;
  out->loose_planes = loose_planes;
  // With a kept solid (a chain, likely to go on), each face's box and each
  // slot's face too, for the next step: a face off the seam has its scene box.
  std::vector<Box3> boxes;
  if (kept_solid && !dropped) {
    boxes.reserve(out->faces() + out->faces() / 8);  // (room for the next step's operands)
    for (std::uint32_t f = 0; f < seam_faces; ++f) {
      Box3 b = Box3::around(&made[out->corner[out->begin[f]]].ax);
      for (std::uint32_t s = out->begin[f] + 1; s < out->begin[f + 1]; ++s)
        b.add(&made[out->corner[s]].ax);
      boxes.push_back(b.grown(margin_for(b)));
    }
    for (const Placed& p : placed)
      boxes.insert(boxes.end(), sc.box.begin() + p.f0, sc.box.begin() + p.f1);
    // The kept solid's box holds the faces kept as they were; the new ones
    // are added.
    out->faces_box = sc.op_box[0];
    for (std::uint32_t f = 0; f < seam_faces; ++f) out->faces_box.add(boxes[f]);
    for (const Placed& p : placed)
      if (!p.as_was) out->faces_box.add(sc.box[p.f0]);
    out->faces_box_known = true;
  } else {
    out_face.clear();
  }
  out->cache.keep(std::move(made), std::move(pools), std::move(boxes), std::move(out_face),
                  std::move(planes_made));
  stats.output_faces = out->faces();
  stats.output_ms = ms_since(t0);
  // One line of figures per evaluation, for bench/ (VERSOR_ENGINE_STATS=1).
  if (std::getenv("VERSOR_ENGINE_STATS")) {
    std::fprintf(
        stderr,
        "engine: %zu faces %zu pairs %zu split %zu cells %zu rays -> %zu faces | snap %.2f "
        "cand %.2f split %.2f classify %.2f output %.2f ms\n",
        stats.faces, stats.candidate_pairs, stats.split_faces, stats.cells, stats.rays,
        stats.output_faces, stats.snap_ms, stats.candidates_ms, stats.split_ms, stats.classify_ms,
        stats.output_ms);
  }
  return out;
}

}  // namespace versor::plane
