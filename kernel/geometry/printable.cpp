// The export contract (versor/printable.h): rounding to a file's precision,
// and the check a mesh must pass before any file holds it.
#include <versor/error.h>
#include <versor/printable.h>
#include <versor/timings.h>

#include <algorithm>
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

bool flat(const Mesh& m, const Triangle& t) {
  const Vec3 a = m.vertices[t[0]];
  return cross(m.vertices[t[1]] - a, m.vertices[t[2]] - a) == Vec3{};
}

// Rounding can leave triangles flat with three distinct corners (one put on
// the opposite edge) and fold features smaller than the grid — slivers a few
// units in the last place wide, where exact faces meet at tiny angles — into
// the rest of the surface. While either is there (a few rounds at most),
// needles and caps under 32 units in the last place of the largest
// coordinate are removed; that only collapses edges onto an endpoint and
// flips edges, so every point stays a rounded input point.
void clean_rounding_damage(Mesh& m, Precision precision, RoundingRepair& repair) {
  double magnitude = 1;
  for (const Vec3& v : m.vertices)
    magnitude = std::max({magnitude, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  const double tolerance = 32 * magnitude * (precision == Precision::Float ? 0x1p-23 : 0x1p-52);
  for (int round = 0; round < 8; ++round) {
    // find_self_intersections needs a 2-manifold; check_printable reports one that is not.
    if (!check_manifold(m).ok()) return;
    const bool damaged = std::any_of(m.triangles.begin(), m.triangles.end(),
                                     [&](const Triangle& t) { return flat(m, t); }) ||
                         find_self_intersections(m).pairs > 0;
    if (!damaged) {
      repair.clean = true;
      return;
    }
    const Mesh before = m;
    remove_almost_degenerate_faces(m, tolerance);
    drop_unused_vertices(m);
    if (m.triangles == before.triangles && m.vertices == before.vertices) return;
    ++repair.cleaned;
    repair.dropped += before.triangles.size() - m.triangles.size();
  }
}

}  // namespace

void check_printable(const Mesh& input, Precision precision) {
  check_printable(input, precision, RoundingRepair{});
}

void check_printable(const Mesh& input, Precision precision, const RoundingRepair& repair) {
  const StageTimer timer(Stage::Check);
  if (input.triangles.empty())
    fail(ErrorCode::Geometry, "nothing to write: the mesh has no triangles");
  Mesh m = input;
  for (Vec3& v : m.vertices) v = rounded(v, precision);

  validate_solid(m, "mesh");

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

  if (repair.clean) return;  // round_for_export found no crossing in this very mesh
  const SelfIntersections si = find_self_intersections(m);
  if (si.pairs > 0) {
    fail(ErrorCode::Geometry, "mesh intersects itself after rounding to " +
                                  precision_name(precision) + ": " + std::to_string(si.pairs) +
                                  " pairs of triangles cross, first near " + to_string(si.sample));
  }
}

Mesh round_for_export(const Mesh& input, Precision precision, RoundingRepair* report) {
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
  RoundingRepair repair;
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
  clean_rounding_damage(m, precision, repair);
  if (report) *report = repair;
  return m;
}

}  // namespace versor
