// The comparison of the plane engine with CGAL's corefinement (the oracle)
// on one case of engine_cases.h: shared by the differential test
// (engine_diff_test.cpp, a fixed set in CI) and the soak (bench/engine_soak.cpp,
// as many cases as you like). Both engines take the same double meshes; the
// plane engine snaps them to its grid, so on other than whole-number inputs
// the volumes may differ by what snapping moves (under 2^-25 of the model's
// extent per coordinate).
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <gmpxx.h>

#include <versor/csg.h>
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/io.h>
#include <versor/regress.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <string>

#include "csg/plane_mesh.h"
#include "engine_cases.h"
#include "geometry/validate.h"

// (A namespace of its own: other tests have an Outcome and a run() too.)
namespace versor::test::diff {

// The parts of m, with parts whose vertices come within eps of each other
// counted as one: two cones stacked ring to ring by a translate in doubles
// are 1e-16 apart for CGAL and one part for the plane engine, whose snapped
// planes join them (as the script means). Within the snap bound, either.
inline std::size_t parts_within(const Mesh& m, double eps) {
  std::vector<std::uint32_t> up(m.vertices.size());
  std::iota(up.begin(), up.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  };
  for (const Triangle& t : m.triangles) {
    up[find(t[1])] = find(t[0]);
    up[find(t[2])] = find(t[0]);
  }
  std::map<std::array<long long, 3>, std::vector<std::uint32_t>> cells;
  auto cell = [&](const Vec3& p) {
    return std::array<long long, 3>{std::llround(std::floor(p.x / eps)),
                                    std::llround(std::floor(p.y / eps)),
                                    std::llround(std::floor(p.z / eps))};
  };
  for (std::uint32_t v = 0; v < m.vertices.size(); ++v) cells[cell(m.vertices[v])].push_back(v);
  for (std::uint32_t v = 0; v < m.vertices.size(); ++v) {
    const std::array<long long, 3> c = cell(m.vertices[v]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (const std::uint32_t w : it->second)
            if (norm(m.vertices[w] - m.vertices[v]) <= eps) up[find(w)] = find(v);
        }
  }
  std::set<std::uint32_t> roots;
  for (const Triangle& t : m.triangles) roots.insert(find(t[0]));
  return roots.size();
}

struct Outcome {
  std::optional<Mesh> mesh;
  std::string error;
  std::optional<Solid> solid;               // the result
  const plane::PlaneMesh* exact = nullptr;  // the plane engine's own form of it
};

inline mpz_class to_mpz(const plane::Coord& v) {
  const plane::Coord m = v.negative() ? -v : v;
  mpz_class r;
  mpz_import(r.get_mpz_t(), m.limb.size(), -1, sizeof(std::uint64_t), 0, 0, m.limb.data());
  return v.negative() ? mpz_class(-r) : r;
}

// Pairs of triangles of the engine's result that cross, in exact rational
// coordinates (grid units): what the engine made, before any rounding.
inline std::size_t exact_self_intersections(const plane::PlaneMesh& pm) {
  std::vector<std::uint32_t> which;
  const Mesh triangles = plane::to_mesh(pm, &which);
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  using SM = CGAL::Surface_mesh<K::Point_3>;
  SM sm;
  std::vector<SM::Vertex_index> v;
  const auto held = pm.made_points(pm.made_planes());
  const std::vector<plane::Point>& points = *held;
  for (const std::uint32_t i : which) {
    const plane::Point& p = points[i];
    const plane::Coord w = p.weight();
    mpq_class c[3] = {{to_mpz(p.coord(0)), to_mpz(w)},
                      {to_mpz(p.coord(1)), to_mpz(w)},
                      {to_mpz(p.coord(2)), to_mpz(w)}};
    for (mpq_class& q : c) q.canonicalize();
    v.push_back(sm.add_vertex(K::Point_3(K::FT(c[0]), K::FT(c[1]), K::FT(c[2]))));
  }
  for (const Triangle& t : triangles.triangles) sm.add_face(v[t[0]], v[t[1]], v[t[2]]);
  std::vector<std::pair<SM::Face_index, SM::Face_index>> out;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(out));
  return out.size();
}

inline void write_off(const std::string& path, const Mesh& m) {
  std::ofstream f(path);
  versor::write_off(f, m);
}

// The case's shape tree, made anew (a boolean keeps the result of its first
// evaluation, so each engine gets its own nodes), as a script builds it.
inline Shape tree_of(const EngineCase& c) {
  std::vector<std::optional<Shape>> made(c.nodes.size());
  // Children before parents, explicitly.
  std::vector<std::pair<std::uint32_t, bool>> todo{{0, false}};
  while (!todo.empty()) {
    auto [n, done] = todo.back();
    todo.pop_back();
    const EngineCase::Node& node = c.nodes[n];
    if (node.leaf) {
      made[n] = c.leaves[node.operand];
      continue;
    }
    if (!done) {
      todo.push_back({n, true});
      for (std::uint32_t ch : node.children) todo.push_back({ch, false});
      continue;
    }
    std::vector<Shape> ops;
    for (std::uint32_t ch : node.children) ops.push_back(*made[ch]);
    made[n] = Shape::boolean(node.op, ops);
  }
  return *made[0];
}

inline Outcome run(const EngineCase& c, Budget::Engine engine) {
  Budget b;
  b.engine = engine;
  std::string notes;
  b.notes = [&](const std::string& line) { notes += line + "; "; };
  try {
    Outcome o;
    o.solid = to_solid(tree_of(c), b);
    o.mesh = o.solid->to_mesh();
    if (engine == Budget::Engine::Plane) {
      o.exact = plane::operand_of(*o.solid).solid;
      if (!notes.empty()) o.error = "fell back: " + notes;
    }
    return o;
  } catch (const Error& e) {
    Outcome o;
    o.error = e.what();
    return o;
  }
}

inline double extent_of(const std::vector<Mesh>& meshes) {
  Box b;
  for (const Mesh& m : meshes) b.add(bounds(m));
  double e = 0;
  for (int k = 0; k < 3; ++k) e = std::max(e, b.max[k] - b.min[k]);
  return e;
}

// "" when the plane engine's result agrees with the oracle's.
inline std::string disagreement(const EngineCase& c, bool* skipped) {
  std::vector<Mesh> meshes;
  double leaf_area = 0;
  for (const Shape& s : c.leaves) {
    meshes.push_back(to_mesh(s));
    leaf_area += area(meshes.back());
  }
  const Outcome oracle = run(c, Budget::Engine::Cgal);
  const Outcome ours = run(c, Budget::Engine::Plane);
  if (ours.mesh && !ours.error.empty()) return "the plane engine " + ours.error;
  if (const char* one = std::getenv("VERSOR_ENGINE_CASE")) {
    const std::string base = std::string("/tmp/case-") + one;
    if (ours.mesh) write_off(base + "-plane.off", *ours.mesh);
    if (oracle.mesh) write_off(base + "-cgal.off", *oracle.mesh);
    for (std::size_t k = 0; k < meshes.size(); ++k)
      write_off(base + "-in" + std::to_string(k) + ".off", meshes[k]);
  }
  *skipped = false;
  if (!ours.mesh) {
    if (!oracle.mesh) {
      *skipped = true;  // neither has a result (a non-manifold answer)
      if (std::getenv("VERSOR_ENGINE_SKIPS"))
        std::fprintf(stderr, "skip (both failed): %s | %s\n", ours.error.c_str(),
                     oracle.error.c_str());
      return "";
    }
    return "plane engine failed: " + ours.error + " (CGAL: volume " +
           format_number(volume(*oracle.mesh)) + ")";
  }
  const Mesh& m = *ours.mesh;
  const ManifoldReport topo = check_manifold(m);
  if (!topo.ok()) return "plane result is not a closed 2-manifold: " + topo.describe();
  if (!m.triangles.empty() && ours.exact) {
    const double v = volume(m);
    if (!(v > 0)) return "plane result has volume " + format_number(v);
    // Rounded to doubles a sliver may fold; only what crosses exactly counts.
    if (find_self_intersections(m).pairs > 0) {
      if (const std::size_t n = exact_self_intersections(*ours.exact))
        return "plane result intersects itself (exactly): " + std::to_string(n) + " pairs";
    }
  }
  // CGAL found no result, or one that is not valid once rounded (parts
  // touching at a point left apart): ours is a valid solid, nothing to compare.
  if (!oracle.mesh || !check_manifold(*oracle.mesh).ok() ||
      find_self_intersections(*oracle.mesh).pairs > 0) {
    if (std::getenv("VERSOR_ENGINE_SKIPS"))
      std::fprintf(stderr, "skip (oracle %s): %s\n", oracle.mesh ? "invalid" : "failed",
                   oracle.error.c_str());
    *skipped = true;
    return "";
  }
  const Mesh& r = *oracle.mesh;
  const double vo = volume(r), vp = volume(m);
  const double snap = extent_of(meshes) * 0x1p-25;
  const double tol = c.integer ? 1e-12 * std::max(1.0, std::fabs(vo))
                               : 4 * leaf_area * snap + 1e-9 * std::max(1.0, std::fabs(vo));
  std::string out;
  if (!(std::fabs(vo - vp) <= tol)) {
    out += "volume " + format_number(vp) + " vs CGAL " + format_number(vo) + " (difference " +
           format_number(vp - vo) + ", tolerance " + format_number(tol) + "); ";
  }
  if (r.triangles.empty() != m.triangles.empty()) out += "one result is empty; ";
  if (!r.triangles.empty() && !m.triangles.empty()) {
    if (genus(r) != genus(m))
      out += "genus " + std::to_string(genus(m)) + " vs CGAL " + std::to_string(genus(r)) + "; ";
    if (components(r) != components(m) && (c.integer || components(m) != parts_within(r, snap)))
      out += "components " + std::to_string(components(m)) + " vs CGAL " +
             std::to_string(components(r)) + "; ";
  }
  return out;
}

}  // namespace versor::test::diff
