// Repair of imported meshes: weld, drop degenerate and duplicate triangles,
// orient, fill small holes, then hold the result to the export contract.
#include <versor/error.h>
#include <versor/meshops.h>
#include <versor/polygon.h>
#include <versor/printable.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numbers>
#include <span>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace versor {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

Edge undirected(std::uint32_t a, std::uint32_t b) {
  return a < b ? Edge{a, b} : Edge{b, a};
}

bool has_repeated_corner(const Triangle& t) {
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}

// ---- welding --------------------------------------------------------------------

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// rep[v]: the lowest-index vertex within `tolerance` of v (v itself when
// none is), found through a grid of cells `tolerance` wide. With tolerance
// 0 only equal positions weld (-0 and +0 alike).
std::vector<std::uint32_t> weld(const std::vector<Vec3>& x, double tolerance) {
  std::vector<std::uint32_t> rep(x.size());
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::uint32_t>, CellHash> cells;
  auto key = [&](Vec3 p) {
    std::array<std::int64_t, 3> k{};
    for (int i = 0; i < 3; ++i) {
      if (tolerance > 0) {
        k[i] = static_cast<std::int64_t>(std::floor(p[i] / tolerance));
      } else {
        const double c = p[i] == 0 ? 0.0 : p[i];
        std::memcpy(&k[i], &c, sizeof c);
      }
    }
    return k;
  };
  for (std::uint32_t v = 0; v < x.size(); ++v) {
    rep[v] = v;
    const auto k = key(x[v]);
    const int reach = tolerance > 0 ? 1 : 0;
    for (int dx = -reach; dx <= reach && rep[v] == v; ++dx) {
      for (int dy = -reach; dy <= reach && rep[v] == v; ++dy) {
        for (int dz = -reach; dz <= reach && rep[v] == v; ++dz) {
          const auto it = cells.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == cells.end()) continue;
          for (std::uint32_t w : it->second) {
            if (tolerance > 0 ? norm(x[w] - x[v]) <= tolerance : x[w] == x[v]) {
              rep[v] = w;
              break;
            }
          }
        }
      }
    }
    if (rep[v] == v) cells[k].push_back(v);
  }
  return rep;
}

// ---- degenerate and duplicate triangles ----------------------------------------

// Zero-area triangles whose corners are distinct ("caps": one corner on the
// segment of the other two) are removed, and the triangle on the other side
// of that segment is split at the corner, which keeps the surface closed.
// A cap with no single neighbour there is dropped (its hole is left to the
// hole filling). Edges are looked up in a map kept up to date, so the cost
// is proportional to the caps, not to caps × triangles. Returns the number
// of caps removed; `tris` may hold removed entries marked by kRemoved.
constexpr std::uint32_t kRemoved = ~0u;

std::size_t remove_caps(std::vector<Triangle>& tris, const std::vector<Vec3>& x) {
  auto zero_area = [&](const Triangle& t) {
    return t[0] != kRemoved && cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]) == Vec3{};
  };
  std::vector<std::size_t> work;
  for (std::size_t f = 0; f < tris.size(); ++f) {
    if (zero_area(tris[f])) work.push_back(f);
  }
  if (work.empty()) return 0;
  std::map<Edge, std::vector<std::size_t>> edges;
  auto link = [&](std::size_t f, bool add) {
    const Triangle& t = tris[f];
    for (int k = 0; k < 3; ++k) {
      auto& faces = edges[undirected(t[k], t[(k + 1) % 3])];
      if (add) {
        faces.push_back(f);
      } else {
        faces.erase(std::find(faces.begin(), faces.end(), f));
      }
    }
  };
  for (std::size_t f = 0; f < tris.size(); ++f) link(f, true);
  std::size_t removed = 0;
  // Each split can make at most two new caps; the bound stops a cycle.
  for (std::size_t step = 0; !work.empty() && step < 4 * tris.size(); ++step) {
    const std::size_t cap = work.back();
    work.pop_back();
    if (!zero_area(tris[cap])) continue;
    const Triangle t = tris[cap];
    // The corner opposite the longest edge lies on it.
    int k = 0;
    double longest = -1;
    for (int i = 0; i < 3; ++i) {
      const double len = norm(x[t[(i + 2) % 3]] - x[t[(i + 1) % 3]]);
      if (len > longest) longest = len, k = i;
    }
    const std::uint32_t c = t[k], a = t[(k + 1) % 3], b = t[(k + 2) % 3];
    const auto& across = edges[undirected(a, b)];
    ++removed;
    link(cap, false);
    if (across.size() != 1) {
      tris[cap] = {kRemoved, kRemoved, kRemoved};
      continue;
    }
    const std::size_t other = across.front();
    const Triangle u = tris[other];
    int j = 0;  // u's corner that is neither a nor b
    while (u[j] == a || u[j] == b) ++j;
    const std::uint32_t d = u[j], p = u[(j + 1) % 3], q = u[(j + 2) % 3];  // d -> p -> q
    link(other, false);
    tris[other] = {d, p, c};
    tris[cap] = {d, c, q};
    link(other, true);
    link(cap, true);
    work.push_back(other);
    work.push_back(cap);
  }
  return removed;
}

struct Cleaned {
  std::vector<Triangle> triangles;
  std::size_t degenerate = 0, duplicates = 0;
};

Cleaned clean(std::vector<Triangle> tris, const std::vector<Vec3>& x) {
  Cleaned out;
  std::vector<Triangle> kept;
  for (const Triangle& t : tris) {
    if (has_repeated_corner(t)) {
      ++out.degenerate;
    } else {
      kept.push_back(t);
    }
  }
  // Duplicates: triangles on the same three vertices. Orientations cancel
  // in pairs (a coincident opposite pair bounds nothing); one triangle of
  // the majority orientation survives.
  std::map<Triangle, std::vector<std::size_t>> groups;
  for (std::size_t f = 0; f < kept.size(); ++f) {
    Triangle s = kept[f];
    std::sort(s.begin(), s.end());
    groups[s].push_back(f);
  }
  std::vector<bool> keep(kept.size(), true);
  for (const auto& group : groups) {
    // (not a structured binding: Clang 14 cannot capture one in the lambda)
    const Triangle& sorted = group.first;
    const std::vector<std::size_t>& members = group.second;
    if (members.size() == 1) continue;
    auto even = [&](std::size_t f) {  // is kept[f] an even permutation of `sorted`?
      const Triangle& t = kept[f];
      const int i = static_cast<int>(std::find(t.begin(), t.end(), sorted[0]) - t.begin());
      return t[(i + 1) % 3] == sorted[1];
    };
    std::vector<std::size_t> pos, neg;
    for (std::size_t f : members) (even(f) ? pos : neg).push_back(f);
    for (std::size_t f : members) keep[f] = false;
    if (pos.size() > neg.size()) keep[pos.front()] = true;
    if (neg.size() > pos.size()) keep[neg.front()] = true;
    out.duplicates += members.size() - (pos.size() != neg.size() ? 1 : 0);
  }
  for (std::size_t f = 0; f < kept.size(); ++f) {
    if (keep[f]) out.triangles.push_back(kept[f]);
  }
  out.degenerate += remove_caps(out.triangles, x);
  out.triangles.erase(std::remove_if(out.triangles.begin(), out.triangles.end(),
                                     [](const Triangle& t) { return t[0] == kRemoved; }),
                      out.triangles.end());
  return out;
}

// ---- orientation ------------------------------------------------------------------

// Faces on each undirected edge; throws for an edge of more than two.
std::map<Edge, std::vector<std::size_t>> edge_faces(const std::vector<Triangle>& tris,
                                                    const std::vector<Vec3>& x) {
  std::map<Edge, std::vector<std::size_t>> edges;
  for (std::size_t f = 0; f < tris.size(); ++f) {
    for (int k = 0; k < 3; ++k) edges[undirected(tris[f][k], tris[f][(k + 1) % 3])].push_back(f);
  }
  for (const auto& [e, faces] : edges) {
    if (faces.size() > 2) {
      fail(ErrorCode::Geometry, "the mesh is beyond repair: an edge at " + to_string(x[e.first]) +
                                    " - " + to_string(x[e.second]) + " is shared by " +
                                    std::to_string(faces.size()) + " triangles (not a 2-manifold)");
    }
  }
  return edges;
}

bool has_directed(const Triangle& t, std::uint32_t a, std::uint32_t b) {
  for (int k = 0; k < 3; ++k) {
    if (t[k] == a && t[(k + 1) % 3] == b) return true;
  }
  return false;
}

void flip(Triangle& t) {
  std::swap(t[1], t[2]);
}

// Makes neighbours agree across every shared edge, part by part (each part
// keeps the orientation most of its triangles had). Returns the component
// of each triangle.
std::vector<std::size_t> orient_consistently(std::vector<Triangle>& tris,
                                             const std::vector<Vec3>& x) {
  const auto edges = edge_faces(tris, x);
  // Flooding a part from its first triangle, each triangle g reached across
  // an edge a -> b of triangle f (as f now stands) is flipped when it uses
  // the edge the same way.
  std::vector<char> flipped(tris.size(), 0);
  auto oriented = [&](std::size_t f) {
    Triangle t = tris[f];
    if (flipped[f]) flip(t);
    return t;
  };
  const std::vector<std::uint32_t> part =
      face_components(tris, [&](std::size_t, std::size_t f, std::size_t g) {
        const Triangle t = oriented(f);
        for (int k = 0; k < 3; ++k) {
          if (has_directed(tris[g], t[k], t[(k + 1) % 3]) ||
              has_directed(tris[g], t[(k + 1) % 3], t[k])) {
            flipped[g] = has_directed(tris[g], t[k], t[(k + 1) % 3]) ? 1 : 0;
            break;
          }
        }
        return true;
      });
  // Across every edge the two triangles must now disagree in direction; a
  // pair that still agrees closes a loop that turns the surface over.
  for (const auto& [e, faces] : edges) {
    if (faces.size() != 2) continue;
    const Triangle t = oriented(faces[0]), u = oriented(faces[1]);
    for (int k = 0; k < 3; ++k) {
      if (has_directed(u, t[k], t[(k + 1) % 3])) {
        fail(ErrorCode::Geometry,
             "the mesh is beyond repair: it is not orientable (a Möbius-like surface) around " +
                 to_string(x[t[k]]));
      }
    }
  }
  const std::size_t parts =
      part.empty() ? 0 : *std::max_element(part.begin(), part.end()) + std::size_t{1};
  std::vector<std::size_t> members(parts, 0), turned(parts, 0);
  for (std::size_t f = 0; f < tris.size(); ++f) {
    ++members[part[f]];
    turned[part[f]] += static_cast<std::size_t>(flipped[f]);
  }
  std::vector<std::size_t> component(tris.size());
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const bool invert = 2 * turned[part[f]] > members[part[f]];
    if (flipped[f] != static_cast<char>(invert)) flip(tris[f]);
    component[f] = part[f];
  }
  return component;
}

// ---- holes --------------------------------------------------------------------------

struct Filled {
  std::size_t holes = 0, triangles = 0;
};

Filled fill_holes(std::vector<Triangle>& tris, std::vector<Vec3>& x,
                  std::vector<std::size_t>& component, std::size_t max_edges) {
  std::map<Edge, int> directed;
  for (const Triangle& t : tris) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  std::map<std::uint32_t, std::vector<std::uint32_t>> next;  // boundary edges by start
  std::map<std::uint32_t, std::size_t> part_of;
  for (std::size_t f = 0; f < tris.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tris[f][k], b = tris[f][(k + 1) % 3];
      if (!directed.count({b, a})) {
        next[a].push_back(b);
        part_of[a] = component[f];
      }
    }
  }
  Filled filled;
  while (!next.empty()) {
    // One loop, following boundary edges from the lowest vertex.
    std::vector<std::uint32_t> loop;
    std::uint32_t v = next.begin()->first;
    const std::uint32_t start = v;
    do {
      loop.push_back(v);
      auto it = next.find(v);
      if (it == next.end()) {
        fail(ErrorCode::Geometry, "the mesh is beyond repair: a boundary near " + to_string(x[v]) +
                                      " does not close into a loop");
      }
      const std::uint32_t w = it->second.back();
      it->second.pop_back();
      if (it->second.empty()) next.erase(it);
      v = w;
    } while (v != start && loop.size() <= max_edges);
    if (v != start) {
      fail(ErrorCode::Geometry, "the mesh is beyond repair: a hole near " + to_string(x[start]) +
                                    " has more than " + std::to_string(max_edges) +
                                    " edges (max_hole_edges)");
    }
    // The filling winds against the loop, so each boundary edge a -> b meets b -> a.
    std::vector<std::uint32_t> face(loop.rbegin(), loop.rend());
    const std::size_t part = part_of[start];
    std::vector<Triangle> patch;
    if (face.size() == 3) {
      patch.push_back({face[0], face[1], face[2]});
    } else {
      try {
        patch = triangulate_face(x, std::span<const std::uint32_t>(face));
      } catch (const Error& e) {
        if (e.code() != ErrorCode::Geometry) throw;
        // Not simple in any plane: a fan from the loop's centroid.
        Vec3 c{};
        for (std::uint32_t u : face) c = c + x[u];
        const auto centre = static_cast<std::uint32_t>(x.size());
        x.push_back(c / static_cast<double>(face.size()));
        patch.clear();
        for (std::size_t i = 0; i < face.size(); ++i) {
          patch.push_back({face[i], face[(i + 1) % face.size()], centre});
        }
      }
    }
    for (const Triangle& t : patch) {
      tris.push_back(t);
      component.push_back(part);
    }
    ++filled.holes;
    filled.triangles += patch.size();
  }
  return filled;
}

// ---- outward ------------------------------------------------------------------------

// The winding number of the closed surface `faces` around p (Van Oosterom
// and Strackee's solid angle of each triangle, summed, over 4π).
double winding_number(const std::vector<Triangle>& tris, std::span<const std::size_t> faces,
                      const std::vector<Vec3>& x, Vec3 p) {
  double total = 0;
  for (std::size_t f : faces) {
    const Vec3 a = x[tris[f][0]] - p, b = x[tris[f][1]] - p, c = x[tris[f][2]] - p;
    const double la = norm(a), lb = norm(b), lc = norm(c);
    const double num = dot(a, cross(b, c));
    const double den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    total += 2 * std::atan2(num, den);
  }
  return total / (4 * std::numbers::pi);
}

// Each part's triangles turned so that it bounds its solid: outward, or
// inward for a part nested inside an odd number of others (a cavity).
// Returns the number of triangles flipped.
std::size_t orient_outward(std::vector<Triangle>& tris, const std::vector<Vec3>& x,
                           const std::vector<std::size_t>& component) {
  std::size_t parts = 0;
  for (std::size_t c : component) parts = std::max(parts, c + 1);
  std::vector<std::vector<std::size_t>> members(parts);
  for (std::size_t f = 0; f < tris.size(); ++f) members[component[f]].push_back(f);
  std::vector<double> signed_volume(parts, 0);
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const Triangle& t = tris[f];
    signed_volume[component[f]] += dot(x[t[0]], cross(x[t[1]], x[t[2]])) / 6;
  }
  std::size_t flipped = 0;
  constexpr std::size_t kMaxNestingParts = 256;  // beyond this, every part outward
  for (std::size_t c = 0; c < parts; ++c) {
    if (members[c].empty()) continue;
    std::size_t depth = 0;
    if (parts <= kMaxNestingParts) {
      const Vec3 p = x[tris[members[c].front()][0]];
      for (std::size_t d = 0; d < parts; ++d) {
        if (d != c && !members[d].empty() &&
            std::fabs(winding_number(tris, members[d], x, p)) > 0.5) {
          ++depth;
        }
      }
    }
    const bool want_positive = depth % 2 == 0;
    if ((signed_volume[c] > 0) != want_positive) {
      for (std::size_t f : members[c]) flip(tris[f]);
      flipped += members[c].size();
    }
  }
  return flipped;
}

}  // namespace

bool RepairReport::changed() const {
  return welded_vertices || degenerate_faces || duplicate_faces || flipped_faces || holes_filled ||
         removed_vertices;
}

std::string RepairReport::describe() const {
  std::string s;
  auto item = [&](std::size_t n, const char* one, const char* many) {
    if (n == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(n) + " " + (n == 1 ? one : many);
  };
  item(welded_vertices, "vertex welded", "vertices welded");
  item(degenerate_faces, "degenerate triangle removed", "degenerate triangles removed");
  item(duplicate_faces, "duplicate triangle removed", "duplicate triangles removed");
  item(flipped_faces, "triangle flipped", "triangles flipped");
  if (holes_filled > 0) {
    if (!s.empty()) s += ", ";
    s += std::to_string(holes_filled) + (holes_filled == 1 ? " hole" : " holes") + " filled with " +
         std::to_string(fill_triangles) + (fill_triangles == 1 ? " triangle" : " triangles");
  }
  item(removed_vertices, "unused vertex removed", "unused vertices removed");
  return s.empty() ? "no changes" : s;
}

Repaired repair(const Mesh& input, const Repair& options) {
  if (!(options.weld_tolerance >= 0 && options.weld_tolerance < 1)) {
    fail(ErrorCode::InvalidArgument,
         "repair: weld_tolerance must be in [0, 1), got " + format_number(options.weld_tolerance));
  }
  if (options.max_hole_edges < 3) {
    fail(ErrorCode::InvalidArgument, "repair: max_hole_edges must be at least 3, got " +
                                         std::to_string(options.max_hole_edges));
  }
  if (input.triangles.empty()) fail(ErrorCode::Geometry, "repair: the mesh has no triangles");
  for (std::size_t i = 0; i < input.vertices.size(); ++i) {
    if (!is_finite(input.vertices[i])) {
      fail(ErrorCode::Geometry, "repair: vertex " + std::to_string(i) +
                                    " is not finite: " + to_string(input.vertices[i]));
    }
  }
  for (std::size_t f = 0; f < input.triangles.size(); ++f) {
    for (std::uint32_t v : input.triangles[f]) {
      if (v >= input.vertices.size()) {
        fail(ErrorCode::InvalidArgument, "repair: triangle " + std::to_string(f) + " uses vertex " +
                                             std::to_string(v) + " of " +
                                             std::to_string(input.vertices.size()));
      }
    }
  }
  Repaired out;
  RepairReport& report = out.report;
  const Box box = bounds(input);
  const double diagonal = norm(box.max - box.min);

  // Weld: every corner to its representative.
  const std::vector<std::uint32_t> rep = weld(input.vertices, options.weld_tolerance * diagonal);
  std::vector<Triangle> tris;
  tris.reserve(input.triangles.size());
  std::vector<bool> was_used(input.vertices.size(), false);
  for (const Triangle& t : input.triangles) {
    for (std::uint32_t v : t) was_used[v] = true;
    tris.push_back({rep[t[0]], rep[t[1]], rep[t[2]]});
  }
  for (std::uint32_t v = 0; v < rep.size(); ++v) {
    if (rep[v] != v && was_used[v]) ++report.welded_vertices;
  }
  std::vector<Vec3> x = input.vertices;

  Cleaned cleaned = clean(std::move(tris), x);
  report.degenerate_faces = cleaned.degenerate;
  report.duplicate_faces = cleaned.duplicates;
  tris = std::move(cleaned.triangles);
  if (tris.empty()) fail(ErrorCode::Geometry, "the mesh is beyond repair: no triangle has area");

  // Orientation, holes, outward; then count the triangles that ended up
  // turned against the input (matched by their vertex sets).
  std::vector<Triangle> before = tris;
  std::vector<std::size_t> component = orient_consistently(tris, x);
  const Filled filled = fill_holes(tris, x, component, options.max_hole_edges);
  report.holes_filled = filled.holes;
  report.fill_triangles = filled.triangles;
  orient_outward(tris, x, component);
  for (std::size_t f = 0; f < before.size(); ++f) {
    if (before[f] != tris[f] && !has_directed(tris[f], before[f][0], before[f][1])) {
      ++report.flipped_faces;
    }
  }

  // Only the vertices still used, in their order.
  out.mesh = {std::move(x), std::move(tris)};
  const std::vector<std::uint32_t> index = drop_unused_vertices(out.mesh);
  for (std::uint32_t v = 0; v < index.size() && v < input.vertices.size(); ++v)
    if (index[v] == kDropped && rep[v] == v) ++report.removed_vertices;

  try {
    check_printable(out.mesh, Precision::Double);
  } catch (const Error& e) {
    fail(ErrorCode::Geometry, std::string("the mesh is beyond repair: ") + e.what() + " (after " +
                                  report.describe() + ")");
  }
  return out;
}

}  // namespace versor
