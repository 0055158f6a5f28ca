#include <versor/error.h>
#include <versor/mesh.h>

#include <algorithm>
#include <numeric>

namespace versor {
namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

}  // namespace

double volume(const Mesh& m) {
  double v = 0;
  for (const Triangle& t : m.triangles) {
    v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
  }
  return v / 6;
}

double area(const Mesh& m) {
  double a = 0;
  for (const Triangle& t : m.triangles) {
    const Vec3 p = m.vertices[t[0]];
    a += norm(cross(m.vertices[t[1]] - p, m.vertices[t[2]] - p));
  }
  return a / 2;
}

void validate_solid(const Mesh& m, const std::string& what) {
  validate_solid(m, what, check_manifold(m));
}

void validate_solid(const Mesh& m, const std::string& what, const ManifoldReport& r) {
  if (!r.ok()) fail(ErrorCode::Geometry, what + " is not a closed solid: " + r.describe());
  const double v = volume(m);
  if (v < 0) fail(ErrorCode::Geometry, what + " is inside out (its faces wind inward)");
  if (!(v > 0)) fail(ErrorCode::Geometry, what + " is flat (zero volume)");
}

std::vector<std::uint32_t> drop_unused_vertices(Mesh& m) {
  std::vector<std::uint32_t> index(m.vertices.size(), kDropped);
  for (const Triangle& t : m.triangles)
    for (const std::uint32_t v : t) index[v] = 0;
  std::uint32_t next = 0;
  for (std::uint32_t v = 0; v < index.size(); ++v) {
    if (index[v] == kDropped) continue;
    index[v] = next;
    m.vertices[next++] = m.vertices[v];
  }
  m.vertices.resize(next);
  for (Triangle& t : m.triangles)
    for (std::uint32_t& v : t) v = index[v];
  return index;
}

std::vector<std::uint32_t> face_components(
    const std::vector<Triangle>& triangles,
    const std::function<bool(std::size_t seed, std::size_t f, std::size_t g)>& join) {
  // The triangles on each undirected edge, sorted by edge.
  std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::size_t>> sides;
  sides.reserve(3 * triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = triangles[f][k], b = triangles[f][(k + 1) % 3];
      sides.push_back({{std::min(a, b), std::max(a, b)}, f});
    }
  }
  std::sort(sides.begin(), sides.end());
  auto across = [&](std::uint32_t a, std::uint32_t b) {
    const std::pair key{std::min(a, b), std::max(a, b)};
    const auto lo = std::lower_bound(sides.begin(), sides.end(), std::pair{key, std::size_t{0}});
    auto hi = lo;
    while (hi != sides.end() && hi->first == key) ++hi;
    return std::pair{lo, hi};
  };
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> set(triangles.size(), kNone);
  std::vector<std::size_t> stack;
  std::uint32_t sets = 0;
  for (std::size_t seed = 0; seed < triangles.size(); ++seed) {
    if (set[seed] != kNone) continue;
    set[seed] = sets;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const auto [lo, hi] = across(triangles[f][k], triangles[f][(k + 1) % 3]);
        for (auto it = lo; it != hi; ++it) {
          const std::size_t g = it->second;
          if (set[g] != kNone || !join(seed, f, g)) continue;
          set[g] = sets;
          stack.push_back(g);
        }
      }
    }
    ++sets;
  }
  return set;
}

std::string summary(const Mesh& m) {
  const Box b = bounds(m);
  return std::to_string(m.triangles.size()) + " triangles, volume " + format_number(volume(m)) +
         ", bounds " + to_string(b.min) + " to " + to_string(b.max);
}

Box bounds(const Mesh& m) {
  Box b;
  for (const Vec3& v : m.vertices) b.add(v);
  return b;
}

ManifoldReport check_manifold(const Mesh& m) {
  ManifoldReport r;
  bool sampled = false;
  auto note = [&](Vec3 where) {
    if (!sampled) r.sample = where;
    sampled = true;
  };
  const std::size_t n = m.vertices.size();
  auto valid = [n](const Triangle& t) {
    return t[0] < n && t[1] < n && t[2] < n && t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
  };
  // Outgoing directed edges per vertex (compressed rows, sorted), so each
  // lookup scans a vertex's few neighbours instead of hashing 3·F keys.
  std::vector<std::uint32_t> start(n + 1, 0);
  for (const Triangle& t : m.triangles) {
    if (!valid(t)) continue;
    for (int i = 0; i < 3; ++i) ++start[t[i] + 1];
  }
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> to(start[n]);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const Triangle& t : m.triangles) {
    if (!valid(t)) continue;
    for (int i = 0; i < 3; ++i) to[fill[t[i]]++] = t[(i + 1) % 3];
  }
  for (std::size_t v = 0; v < n; ++v) std::sort(to.begin() + start[v], to.begin() + start[v + 1]);
  auto uses = [&](std::uint32_t a, std::uint32_t b) {
    const auto first = to.begin() + start[a], last = to.begin() + start[a + 1];
    const auto range = std::equal_range(first, last, b);
    return static_cast<std::size_t>(range.second - range.first);
  };
  // Walk the triangles in order so the sample is deterministic.
  for (const Triangle& t : m.triangles) {
    if (!valid(t)) {
      ++r.bad_indices;
      if (t[0] < n) note(m.vertices[t[0]]);
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      if (uses(a, b) > 1) {
        ++r.overused_edges;
        note(0.5 * (m.vertices[a] + m.vertices[b]));
      } else if (uses(b, a) == 0) {
        ++r.boundary_edges;
        note(0.5 * (m.vertices[a] + m.vertices[b]));
      }
    }
  }
  if (!r.ok()) return r;
  // Every edge is right, so around each vertex v the triangles (v, b, c)
  // map b to c one to one: a single cycle (one fan) unless v is pinched.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> wedge(start[n]);
  std::copy(start.begin(), start.end() - 1, fill.begin());
  for (const Triangle& t : m.triangles)
    for (int i = 0; i < 3; ++i) wedge[fill[t[i]]++] = {t[(i + 1) % 3], t[(i + 2) % 3]};
  std::vector<char> seen(start[n], 0);
  for (std::size_t v = 0; v < n; ++v) {
    const auto first = wedge.begin() + start[v], last = wedge.begin() + start[v + 1];
    std::sort(first, last);
    int fans = 0;
    for (auto w = first; w != last; ++w) {
      if (seen[w - wedge.begin()]) continue;
      ++fans;
      for (auto at = w; !seen[at - wedge.begin()];) {
        seen[at - wedge.begin()] = 1;
        const std::uint32_t c = at->second;
        at = std::lower_bound(first, last, std::pair{c, std::uint32_t{0}});
        if (at == last || at->first != c) break;  // cannot happen: the edge v -> c exists
      }
    }
    if (fans > 1) {
      ++r.pinched_vertices;
      note(m.vertices[v]);
    }
  }
  return r;
}

std::string ManifoldReport::describe() const {
  if (two_manifold()) return "";
  std::string s;
  auto add = [&](std::size_t count, const char* what) {
    if (count == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(count) + " " + what;
  };
  add(boundary_edges, "boundary edges (the mesh is open)");
  add(overused_edges, "edges shared wrongly (flipped or non-manifold)");
  add(bad_indices, "triangles with bad vertex indices");
  add(pinched_vertices, "vertices where the surface touches itself at a point only");
  return s + "; first near " + to_string(sample);
}

std::size_t components(const Mesh& m) {
  UnionFind uf(m.vertices.size());
  std::vector<bool> used(m.vertices.size(), false);
  for (const Triangle& t : m.triangles) {
    uf.unite(t[0], t[1]);
    uf.unite(t[1], t[2]);
    used[t[0]] = used[t[1]] = used[t[2]] = true;
  }
  std::size_t c = 0;
  for (std::uint32_t v = 0; v < m.vertices.size(); ++v)
    if (used[v] && uf.find(v) == v) ++c;
  return c;
}

int genus(const Mesh& m) {
  const ManifoldReport r = check_manifold(m);
  if (!r.ok()) fail(ErrorCode::Geometry, "genus needs a closed 2-manifold: " + r.describe());
  std::vector<bool> used(m.vertices.size(), false);
  for (const Triangle& t : m.triangles) used[t[0]] = used[t[1]] = used[t[2]] = true;
  const long v = std::count(used.begin(), used.end(), true);
  const long f = static_cast<long>(m.triangles.size());
  const long e = 3 * f / 2;  // closed 2-manifold: each edge has two halves
  const long chi = v - e + f;
  const long c = static_cast<long>(components(m));
  return static_cast<int>((2 * c - chi) / 2);
}

Mesh transformed(const Mesh& m, const Mat4& map) {
  Mesh r;
  r.vertices.reserve(m.vertices.size());
  for (const Vec3& v : m.vertices) r.vertices.push_back(map.apply_point(v));
  r.triangles = m.triangles;
  if (map.determinant3() < 0) {
    for (Triangle& t : r.triangles) std::swap(t[1], t[2]);
  }
  return r;
}

void append(Mesh& to, const Mesh& from) {
  const auto base = static_cast<std::uint32_t>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  to.triangles.reserve(to.triangles.size() + from.triangles.size());
  for (Triangle t : from.triangles) {
    for (auto& i : t) i += base;
    to.triangles.push_back(t);
  }
}

}  // namespace versor
