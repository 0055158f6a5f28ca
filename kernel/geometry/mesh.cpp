#include <versor/mesh.h>

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace versor {
namespace {

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t{a} << 32) | b;
}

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

Box bounds(const Mesh& m) {
  Box b;
  for (const Vec3& v : m.vertices) {
    if (b.empty) {
      b = {v, v, false};
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      b.min[i] = std::min(b.min[i], v[i]);
      b.max[i] = std::max(b.max[i], v[i]);
    }
  }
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
  std::unordered_map<std::uint64_t, std::uint32_t> uses;
  uses.reserve(m.triangles.size() * 3);
  for (const Triangle& t : m.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++r.bad_indices;
      if (t[0] < n) note(m.vertices[t[0]]);
      continue;
    }
    for (int i = 0; i < 3; ++i) ++uses[edge_key(t[i], t[(i + 1) % 3])];
  }
  // Walk the triangles (not the hash map) so the sample is deterministic.
  for (const Triangle& t : m.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      if (a == b) continue;
      const auto fwd = uses.find(edge_key(a, b));
      const auto rev = uses.find(edge_key(b, a));
      if (fwd->second > 1) {
        ++r.overused_edges;
        note(0.5 * (m.vertices[a] + m.vertices[b]));
      } else if (rev == uses.end()) {
        ++r.boundary_edges;
        note(0.5 * (m.vertices[a] + m.vertices[b]));
      }
    }
  }
  return r;
}

std::string ManifoldReport::describe() const {
  if (ok()) return "";
  std::string s;
  auto add = [&](std::size_t count, const char* what) {
    if (count == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(count) + " " + what;
  };
  add(boundary_edges, "boundary edges (the mesh is open)");
  add(overused_edges, "edges shared wrongly (flipped or non-manifold)");
  add(bad_indices, "triangles with bad vertex indices");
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

}  // namespace versor
