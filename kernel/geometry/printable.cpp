// The export contract (versor/printable.h): rounding to a file's precision,
// and the check a mesh must pass before any file holds it.
#include <versor/error.h>
#include <versor/printable.h>
#include <versor/timings.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <vector>

#include "geometry/validate.h"

namespace versor {
namespace {

Vec3 rounded(Vec3 v, Precision p) {
  if (p == Precision::Double) return v;
  return round_to_float(v);
}

std::string precision_name(Precision p) {
  return p == Precision::Float ? "float" : "double";
}

// The unit normal of (a, b, c) as normal_error says readers compute it, in T.
template <class T>
std::array<T, 3> reader_normal(Vec3 a, Vec3 b, Vec3 c) {
  const T u[3] = {T(T(b.x) - T(a.x)), T(T(b.y) - T(a.y)), T(T(b.z) - T(a.z))};
  const T v[3] = {T(T(c.x) - T(a.x)), T(T(c.y) - T(a.y)), T(T(c.z) - T(a.z))};
  // admesh rounds the first product to T before subtracting the second.
  auto minor = [](T p1, T p2, T q1, T q2) {
    const double p = static_cast<double>(p1) * static_cast<double>(p2);
    const double q = static_cast<double>(q1) * static_cast<double>(q2);
    return T(static_cast<double>(T(p)) - q);
  };
  std::array<T, 3> n{minor(u[1], v[2], u[2], v[1]), minor(u[2], v[0], u[0], v[2]),
                     minor(u[0], v[1], u[1], v[0])};
  double length = 0;
  for (const T x : n) length += static_cast<double>(x) * static_cast<double>(x);
  length = std::sqrt(length);
  const double shortest = sizeof(T) == sizeof(float) ? 1e-12 : 0;  // admesh's cut
  if (!(length > shortest)) return {T(0), T(0), T(0)};
  const double factor = 1 / length;
  for (T& x : n) x = T(static_cast<double>(x) * factor);
  return n;
}

bool flat(const Mesh& m, const Triangle& t) {
  const Vec3 a = m.vertices[t[0]];
  return cross(m.vertices[t[1]] - a, m.vertices[t[2]] - a) == Vec3{};
}

// The largest coordinate's magnitude (at least `floor`) times 32 units in
// the last place of `precision`: what rounding can damage.
double damage_scale(const Mesh& m, Precision precision, double floor = 1) {
  double magnitude = floor;
  for (const Vec3& v : m.vertices)
    magnitude = std::max({magnitude, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  return 32 * magnitude * (precision == Precision::Float ? 0x1p-23 : 0x1p-52);
}

// The sides of the triangles sorted by edge: the key is the edge's lower
// vertex index times 2^32 plus the higher, the value the triangle times 2,
// plus 1 when the side runs from the higher to the lower.
using Sides = std::vector<std::pair<std::uint64_t, std::uint64_t>>;
Sides sorted_sides(const Mesh& m) {
  Sides sides;
  sides.reserve(3 * m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = m.triangles[f][k], b = m.triangles[f][(k + 1) % 3];
      sides.emplace_back(std::min(a, b) << 32 | std::max(a, b), 2 * f + (a > b ? 1 : 0));
    }
  }
  std::sort(sides.begin(), sides.end());
  return sides;
}

// Sets of triangles, joined one pair at a time (union-find).
class TriangleSets {
 public:
  explicit TriangleSets(std::size_t n) : parent_(n) {
    for (std::size_t f = 0; f < n; ++f) parent_[f] = static_cast<std::uint32_t>(f);
  }
  std::uint32_t root(std::uint32_t f) {
    while (parent_[f] != f) f = parent_[f] = parent_[parent_[f]];
    return f;
  }
  void join(std::uint32_t f, std::uint32_t g) { parent_[root(f)] = root(g); }

 private:
  std::vector<std::uint32_t> parent_;
};

// Keeps the triangles whose set is not `drop`ped (by root); returns how
// many went.
template <class Drop>
std::size_t keep_sets(Mesh& m, TriangleSets& sets, const Drop& drop) {
  std::vector<Triangle> kept;
  kept.reserve(m.triangles.size());
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f)
    if (!drop(sets.root(f))) kept.push_back(m.triangles[f]);
  const std::size_t dropped = m.triangles.size() - kept.size();
  if (dropped) {
    m.triangles = std::move(kept);
    drop_unused_vertices(m);
  }
  return dropped;
}

// The volume and the area of each set (by root).
void measure_sets(const Mesh& m, TriangleSets& sets, std::vector<double>& volume,
                  std::vector<double>& surface) {
  volume.assign(m.triangles.size(), 0);
  surface.assign(m.triangles.size(), 0);
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f) {
    const Vec3 a = m.vertices[m.triangles[f][0]], b = m.vertices[m.triangles[f][1]],
               c = m.vertices[m.triangles[f][2]];
    volume[sets.root(f)] += dot(a, cross(b, c)) / 6;
    surface[sets.root(f)] += norm(cross(b - a, c - a)) / 2;
  }
}

// Pieces (sets of triangles joined by edges) that bound no more volume than
// a skin `tolerance` thick over their area: what rounding leaves of a solid
// thinner than the grid (a wedge a hair wide folds flat). They are removed.
std::size_t drop_thin_pieces(Mesh& m, const Sides& sides, double tolerance) {
  if (m.triangles.empty()) return 0;
  TriangleSets pieces(m.triangles.size());
  for (std::size_t i = 1; i < sides.size(); ++i) {
    if (sides[i].first == sides[i - 1].first)
      pieces.join(static_cast<std::uint32_t>(sides[i].second / 2),
                  static_cast<std::uint32_t>(sides[i - 1].second / 2));
  }
  std::vector<double> volume, surface;
  measure_sets(m, pieces, volume, surface);
  return keep_sets(m, pieces,
                   [&](std::uint32_t r) { return std::fabs(volume[r]) <= tolerance * surface[r]; });
}

// Rounding can weld the two sheets of a seam (two almost-equal faces of the
// exact solid, a hair apart) into one: their triangles then lie on the same
// rounded points, and edges of the seam are shared by four triangles. Such
// a seam is a closed surface of its own that bounds nothing. The triangles
// are joined across the edges that are right (one triangle on each side, of
// opposite orientation); a set so joined that is closed by itself (on each
// wrong edge it has as many sides one way as the other) and bounds no more
// volume than a skin `tolerance` thick over its area is removed. Nothing is
// done when every edge is right. Returns the triangles removed.
std::size_t drop_welded_seams(Mesh& m, const Sides& sides, double tolerance) {
  TriangleSets sets(m.triangles.size());
  std::vector<std::pair<std::size_t, std::size_t>> wrong;  // runs [begin, end) of sides
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].first == sides[i].first) ++j;
    if (j - i == 2 && (sides[i].second & 1) != (sides[i + 1].second & 1)) {
      sets.join(static_cast<std::uint32_t>(sides[i].second / 2),
                static_cast<std::uint32_t>(sides[i + 1].second / 2));
    } else {
      wrong.emplace_back(i, j);
    }
    i = j;
  }
  if (wrong.empty()) return 0;
  std::vector<bool> on_seam(m.triangles.size(), false), open(m.triangles.size(), false);
  std::vector<std::pair<std::uint32_t, int>> balance;  // (set, +1 or -1) on one edge
  for (const auto& [begin, end] : wrong) {
    balance.clear();
    for (std::size_t i = begin; i < end; ++i)
      balance.emplace_back(sets.root(static_cast<std::uint32_t>(sides[i].second / 2)),
                           (sides[i].second & 1) ? -1 : 1);
    std::sort(balance.begin(), balance.end());
    for (std::size_t i = 0; i < balance.size();) {
      int sum = 0;
      std::size_t j = i;
      for (; j < balance.size() && balance[j].first == balance[i].first; ++j)
        sum += balance[j].second;
      on_seam[balance[i].first] = true;
      if (sum != 0) open[balance[i].first] = true;
      i = j;
    }
  }
  std::vector<double> volume, surface;
  measure_sets(m, sets, volume, surface);
  return keep_sets(m, sets, [&](std::uint32_t r) {
    return on_seam[r] && !open[r] && std::fabs(volume[r]) <= tolerance * surface[r];
  });
}

// Each triangle whose normal a reader computes badly from its first corner
// (a needle seen from its tip) listed from the corner that gives the best
// one: the same triangle, the same orientation. Returns how many turned.
std::size_t turn_to_best_corner(Mesh& m, Precision precision) {
  std::size_t turned = 0;
  for (Triangle& t : m.triangles) {
    const Vec3 p[3] = {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
    double best = normal_error(p[0], p[1], p[2], precision);
    if (best < kNormalTolerance) continue;
    int from = 0;
    for (int k = 1; k < 3; ++k) {
      const double e = normal_error(p[k], p[(k + 1) % 3], p[(k + 2) % 3], precision);
      if (e < best) {
        best = e;
        from = k;
      }
    }
    if (from == 0) continue;
    std::rotate(t.begin(), t.begin() + from, t.end());
    ++turned;
  }
  return turned;
}

// Rounding can leave triangles flat with three distinct corners (one put on
// the opposite edge), needles and caps whose normal a reader computes
// wrongly (ill_defined_normals), and fold features smaller than the grid —
// slivers a few units in the last place wide, where exact faces meet at
// tiny angles — into the rest of the surface. While any is there (a few
// rounds at most): a needle is listed from a corner whose normal is right;
// what is still ill-defined (caps, which have no such corner), or, for
// crossings, any needle or cap, is removed if under 32 units in the last
// place of the largest coordinate; that only collapses edges onto an
// endpoint and flips edges, so every point stays a rounded input point.
void clean_rounding_damage(Mesh& m, Precision precision, RoundingRepair& repair,
                           const Budget& budget) {
  const double tolerance = damage_scale(m, precision);
  for (int round = 0; round < 8; ++round) {
    // find_self_intersections needs a 2-manifold; check_printable reports one that is not.
    budget.check();
    if (!check_manifold(m).two_manifold()) return;
    budget.check();
    repair.turned += turn_to_best_corner(m, precision);
    const IllDefinedNormals ill = ill_defined_normals(m, precision);
    budget.check();
    const bool crossing = ill.triangles.empty() && find_self_intersections(m, budget).pairs > 0;
    if (ill.triangles.empty() && !crossing) {
      repair.clean = true;
      return;
    }
    const Mesh before = m;
    if (crossing) {
      remove_almost_degenerate_faces(m, tolerance, budget);
    } else {
      remove_almost_degenerate_faces(m, tolerance, ill.triangles, budget);
    }
    budget.check();
    drop_unused_vertices(m);
    if (m.triangles == before.triangles && m.vertices == before.vertices) return;
    ++repair.cleaned;
    repair.dropped += before.triangles.size() - m.triangles.size();
  }
}

}  // namespace

double normal_error(Vec3 a, Vec3 b, Vec3 c, Precision precision) {
  using L = long double;
  const L u[3] = {L(b.x) - L(a.x), L(b.y) - L(a.y), L(b.z) - L(a.z)};
  const L v[3] = {L(c.x) - L(a.x), L(c.y) - L(a.y), L(c.z) - L(a.z)};
  L n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const L length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > 0)) return 1;
  for (L& x : n) x /= length;
  std::array<double, 3> reader{};
  if (precision == Precision::Float) {
    const std::array<float, 3> f = reader_normal<float>(a, b, c);
    reader = {f[0], f[1], f[2]};
  } else {
    reader = reader_normal<double>(a, b, c);
  }
  if (reader == std::array<double, 3>{}) return 1;
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    worst = std::max(worst, static_cast<double>(std::fabs(L(reader[i]) - n[i])));
  return worst;
}

IllDefinedNormals ill_defined_normals(const Mesh& m, Precision precision) {
  IllDefinedNormals r;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Triangle& t = m.triangles[f];
    const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const double e = normal_error(a, b, c, precision);
    if (e < kNormalTolerance) continue;
    if (r.triangles.empty()) r.sample = (a + b + c) / 3;
    r.triangles.push_back(static_cast<std::uint32_t>(f));
    r.worst = std::max(r.worst, e);
  }
  return r;
}

void check_printable(const Mesh& input, Precision precision) {
  check_printable(input, precision, RoundingRepair{});
}

void check_printable(const Mesh& input, Precision precision, const RoundingRepair& repair,
                     const Budget& budget) {
  const StageTimer timer(Stage::Check);
  if (input.triangles.empty()) {
    if (repair.thin_pieces > 0) {
      fail(ErrorCode::Geometry, "nothing to write: rounded to " + precision_name(precision) +
                                    ", the solid is thinner than its precision and nothing of it "
                                    "is left");
    }
    fail(ErrorCode::Geometry, "nothing to write: the mesh has no triangles");
  }
  Mesh m = input;
  for (Vec3& v : m.vertices) v = rounded(v, precision);

  // round_for_export's last round found this very mesh a closed 2-manifold
  // with every normal well defined (repair.clean: the rounding above changes
  // nothing of it): those are not counted again (check_printable was 70 M
  // instructions of a sphere grid's export).
  const ManifoldReport topology = repair.clean ? ManifoldReport{} : check_manifold(m);
  if (!topology.two_manifold())
    fail(ErrorCode::Geometry, "mesh is not a closed solid: " + topology.describe());
  validate_solid(m, "mesh", topology);  // (the same report: checking twice cost 1% of an export)

  // Two vertices that rounding puts on one point are welded by any reader,
  // which changes the topology that was just checked.
  std::vector<std::uint32_t> order(m.vertices.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 p = m.vertices[a], q = m.vertices[b];
    return std::tie(p.x, p.y, p.z, a) < std::tie(q.x, q.y, q.z, b);
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (m.vertices[order[k]] == m.vertices[order[k - 1]]) {
      fail(ErrorCode::Geometry, "rounding to " + precision_name(precision) + " merges vertices " +
                                    std::to_string(order[k - 1]) + " and " +
                                    std::to_string(order[k]) + " at " +
                                    to_string(m.vertices[order[k]]));
    }
  }

  if (repair.clean) return;  // (no flat triangle, no ill-defined normal, no crossing)
  std::size_t degenerate = 0;
  Vec3 sample{};
  for (const Triangle& t : m.triangles) {
    if (flat(m, t) && degenerate++ == 0) sample = m.vertices[t[0]];
  }
  if (degenerate > 0) {
    fail(ErrorCode::Geometry, std::to_string(degenerate) +
                                  " zero-area triangles after rounding to " +
                                  precision_name(precision) + ", first near " + to_string(sample));
  }
  const IllDefinedNormals ill = ill_defined_normals(m, precision);
  if (!ill.triangles.empty()) {
    fail(ErrorCode::Geometry,
         std::to_string(ill.triangles.size()) +
             " triangles whose normal a reader cannot compute in " + precision_name(precision) +
             " (caps or needles thinner than its precision, or triangles too small; it would be " +
             format_number(ill.worst) + " off), first near " + to_string(ill.sample));
  }

  const SelfIntersections si = find_self_intersections(m, budget);
  if (si.pairs > 0) {
    fail(ErrorCode::Geometry, "mesh intersects itself after rounding to " +
                                  precision_name(precision) + ": " + std::to_string(si.pairs) +
                                  " pairs of triangles cross, first near " + to_string(si.sample));
  }
}

namespace {

// round_for_export's first steps: coordinates rounded, vertices at one point
// welded, collapsed triangles and coincident opposite pairs removed.
Mesh welded(const Mesh& input, Precision precision, RoundingRepair& repair) {
  Mesh m;
  m.vertices.reserve(input.vertices.size());
  std::vector<std::uint32_t> order(input.vertices.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<Vec3> r(input.vertices.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec3 v = input.vertices[i];
    if (!is_finite(v))
      fail(ErrorCode::Geometry, "vertex " + std::to_string(i) + " is not finite: " + to_string(v));
    if (precision == Precision::Float) {
      constexpr double kFloatMax = 3.4028234663852886e38;
      if (std::fabs(v.x) > kFloatMax || std::fabs(v.y) > kFloatMax || std::fabs(v.z) > kFloatMax) {
        fail(ErrorCode::Geometry, "vertex " + std::to_string(i) + " at " + to_string(v) +
                                      " is beyond the range of a float (STL stores floats)");
      }
    }
    r[i] = rounded(v, precision);
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::tie(r[a].x, r[a].y, r[a].z, a) < std::tie(r[b].x, r[b].y, r[b].z, b);
  });
  // Each vertex maps to the first (lowest-index) vertex at its rounded point;
  // survivors keep their relative order, so output stays deterministic.
  std::vector<std::uint32_t> rep(r.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    rep[order[k]] = (k > 0 && r[order[k]] == r[order[k - 1]]) ? rep[order[k - 1]] : order[k];
  }
  std::vector<std::uint32_t> index(r.size(), 0);
  for (std::uint32_t v = 0; v < r.size(); ++v) {
    if (rep[v] != v) {
      ++repair.welded;
      continue;
    }
    index[v] = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back(r[v]);
  }
  std::vector<Triangle> kept;
  kept.reserve(input.triangles.size());
  for (const Triangle& t : input.triangles) {
    const Triangle u{index[rep[t[0]]], index[rep[t[1]]], index[rep[t[2]]]};
    if (u[0] == u[1] || u[1] == u[2] || u[0] == u[2]) {
      ++repair.dropped;
      continue;
    }
    kept.push_back(u);
  }
  // Coincident triangles of opposite orientation (a fin left by a collapse)
  // bound nothing: remove both.
  auto canonical = [](Triangle t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  std::vector<std::pair<Triangle, std::size_t>> keyed;
  keyed.reserve(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    Triangle c = canonical(kept[i]);
    if (c[1] > c[2]) std::swap(c[1], c[2]);  // the vertex set, orientation ignored
    keyed.emplace_back(c, i);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<bool> drop(kept.size(), false);
  for (std::size_t k = 0; k + 1 < keyed.size(); ++k) {
    if (keyed[k].first != keyed[k + 1].first) continue;
    const Triangle a = canonical(kept[keyed[k].second]), b = canonical(kept[keyed[k + 1].second]);
    if (a[1] == b[2] && a[2] == b[1] && !drop[keyed[k].second]) {
      drop[keyed[k].second] = drop[keyed[k + 1].second] = true;
      repair.dropped += 2;
      ++k;
    }
  }
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (!drop[i]) m.triangles.push_back(kept[i]);
  drop_unused_vertices(m);
  return m;
}

// The wrong edges (see drop_welded_seams) shorter than `tolerance`: their
// ends merged (each vertex moved onto the lowest-numbered of those it is
// merged with), as a needle is collapsed: what rounding left of an edge a
// few units in the last place long. Returns how many vertices moved.
std::size_t merge_short_wrong_edges(Mesh& m, const Sides& sides, double tolerance) {
  std::vector<std::uint32_t> to(m.vertices.size());
  for (std::uint32_t v = 0; v < to.size(); ++v) to[v] = v;
  auto root = [&](std::uint32_t v) {
    while (to[v] != v) v = to[v] = to[to[v]];
    return v;
  };
  std::size_t merged = 0;
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].first == sides[i].first) ++j;
    const bool right = j - i == 2 && (sides[i].second & 1) != (sides[i + 1].second & 1);
    const auto a = static_cast<std::uint32_t>(sides[i].first >> 32),
               b = static_cast<std::uint32_t>(sides[i].first & 0xffffffffu);
    if (!right && norm(m.vertices[a] - m.vertices[b]) <= tolerance) {
      const std::uint32_t ra = root(a), rb = root(b);
      if (ra != rb) {
        to[std::max(ra, rb)] = std::min(ra, rb);
        ++merged;
      }
    }
    i = j;
  }
  for (std::uint32_t v = 0; v < to.size(); ++v) m.vertices[v] = m.vertices[root(v)];
  return merged;
}

// What rounding made of parts thinner than the grid, removed: pieces too
// thin to bound a volume, seams welded shut, and where edges are still
// wrong, those shorter than the grid collapsed (and the mesh welded again).
// A few rounds: one removal can free another. Nothing changes where every
// edge is right and every piece bounds a volume. The budget is checked
// between the steps.
void drop_thin_parts(Mesh& m, Precision precision, RoundingRepair& repair, const Budget& budget) {
  const double tolerance = damage_scale(m, precision, 0.0);
  for (int round = 0; round < 4; ++round) {
    budget.check();
    Sides sides = sorted_sides(m);
    budget.check();
    const std::size_t thin = drop_thin_pieces(m, sides, tolerance);
    repair.thin_pieces += thin;
    repair.dropped += thin;
    if (thin > 0) sides = sorted_sides(m);
    const std::size_t seams = drop_welded_seams(m, sides, tolerance);
    repair.seams += seams;
    repair.dropped += seams;
    if (seams > 0) continue;
    if (merge_short_wrong_edges(m, sides, tolerance) == 0) return;
    m = welded(m, precision, repair);
  }
}

}  // namespace

ManifoldReport check_manifold_as_written(const Mesh& m) {
  RoundingRepair repair;
  Mesh w = welded(m, Precision::Double, repair);
  drop_thin_parts(w, Precision::Double, repair, Budget{});
  return check_manifold(w);
}

Mesh round_for_export(const Mesh& input, Precision precision, RoundingRepair* report,
                      const Budget& budget) {
  const StageTimer timer(Stage::Check);  // (the export contract's first half)
  RoundingRepair repair;
  Mesh m = welded(input, precision, repair);
  drop_thin_parts(m, precision, repair, budget);
  clean_rounding_damage(m, precision, repair, budget);
  if (report) *report = repair;
  return m;
}

}  // namespace versor
