// Loop, √3 and Catmull–Clark subdivision with OpenMesh's uniform subdividers.
#include <versor/error.h>
#include <versor/geometry.h>
#include <versor/meshops.h>

// The mesh types first: OpenMesh's tools need them declared.
#include "meshops/openmesh_mesh.h"

#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3T.hh>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "geometry/budget.h"

namespace versor {
namespace {

using meshops_detail::PolyMesh;
using meshops_detail::TriMesh;

// The polygon form of a closed mesh: each connected region of coplanar
// triangles whose boundary is one simple loop becomes one polygon (its
// inner vertices dropped: they lie in the plane); other triangles stay.
std::vector<std::vector<std::uint32_t>> polygon_form(const Mesh& m) {
  const std::size_t n = m.triangles.size();
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> edge_face;
  for (std::size_t f = 0; f < n; ++f) {
    const Triangle& t = m.triangles[f];
    for (int k = 0; k < 3; ++k) edge_face[{t[k], t[(k + 1) % 3]}] = f;
  }
  std::vector<Vec3> normal(n);
  double scale = 0;
  for (const Vec3& v : m.vertices)
    scale = std::max({scale, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  for (std::size_t f = 0; f < n; ++f) {
    const Triangle& t = m.triangles[f];
    const Vec3 a = m.vertices[t[0]];
    const Vec3 c = cross(m.vertices[t[1]] - a, m.vertices[t[2]] - a);
    const double len = norm(c);
    normal[f] = len > 0 ? c / len : Vec3{};
  }
  auto coplanar = [&](std::size_t f, std::size_t g) {
    if (normal[f] == Vec3{} || dot(normal[f], normal[g]) < 1 - 1e-12) return false;
    const double d = dot(normal[f], m.vertices[m.triangles[f][0]]);
    for (std::uint32_t v : m.triangles[g]) {
      if (std::fabs(dot(normal[f], m.vertices[v]) - d) > 1e-12 * scale) return false;
    }
    return true;
  };
  // Regions grow from their first triangle while coplanar with it.
  const std::vector<std::uint32_t> region = face_components(
      m.triangles, [&](std::size_t seed, std::size_t, std::size_t g) { return coplanar(seed, g); });
  std::vector<std::vector<std::size_t>> regions;
  for (std::size_t f = 0; f < n; ++f) {
    if (region[f] >= regions.size()) regions.resize(region[f] + std::size_t{1});
    regions[region[f]].push_back(f);
  }
  std::vector<std::vector<std::uint32_t>> faces;
  for (std::uint32_t r = 0; r < regions.size(); ++r) {
    const std::vector<std::size_t>& members = regions[r];
    // The region's boundary as next-vertex links; one simple loop or none.
    std::map<std::uint32_t, std::uint32_t> next;
    bool simple = true;
    for (std::size_t f : members) {
      const Triangle& t = m.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        if (region[edge_face.at({b, a})] == r) continue;
        simple = simple && next.emplace(a, b).second;
      }
    }
    std::vector<std::uint32_t> loop;
    if (simple && members.size() > 1 && !next.empty()) {
      std::uint32_t v = next.begin()->first;
      do {
        loop.push_back(v);
        v = next.at(v);
      } while (v != loop.front() && loop.size() <= next.size());
      simple = loop.size() == next.size() && v == loop.front();
    }
    if (simple && members.size() > 1) {
      faces.push_back(std::move(loop));
    } else {
      for (std::size_t f : members) {
        const Triangle& t = m.triangles[f];
        faces.push_back({t[0], t[1], t[2]});
      }
    }
  }
  return faces;
}

// The polygon form as a PolyMesh (only the vertices it uses), or an empty
// optional-like false when OpenMesh refuses a face.
bool to_polymesh(const Mesh& m, const std::vector<std::vector<std::uint32_t>>& faces,
                 PolyMesh& out) {
  out.clear();
  std::vector<int> index(m.vertices.size(), -1);
  std::vector<PolyMesh::VertexHandle> handles;
  for (const auto& face : faces) {
    handles.clear();
    for (std::uint32_t v : face) {
      if (index[v] < 0) {
        const Vec3 p = m.vertices[v];
        index[v] = out.add_vertex({p.x, p.y, p.z}).idx();
      }
      handles.emplace_back(index[v]);
    }
    if (!out.add_face(handles).is_valid()) return false;
  }
  return true;
}

// Runs `iterations` steps of an OpenMesh subdivider on `mesh`, one at a
// time, the budget checked before each.
template <class Subdivider, class OpenMeshMesh>
void run_steps(Subdivider& subdivider, OpenMeshMesh& mesh, int iterations, const Budget& budget) {
  subdivider.attach(mesh);
  try {
    for (int i = 0; i < iterations; ++i) {
      budget.check();
      subdivider(1);
    }
  } catch (...) {
    subdivider.detach();  // (its destructor would call its pure cleanup())
    throw;
  }
  subdivider.detach();
}

Mesh catmull_clark(const Mesh& m, int iterations, const Budget& budget) {
  PolyMesh p;
  if (!to_polymesh(m, polygon_form(m), p)) {
    std::vector<std::vector<std::uint32_t>> triangles;
    for (const Triangle& t : m.triangles) triangles.push_back({t[0], t[1], t[2]});
    if (!to_polymesh(m, triangles, p)) {
      fail(ErrorCode::Geometry, "Catmull–Clark subdivision needs a 2-manifold");
    }
  }
  OpenMesh::Subdivider::Uniform::CatmullClarkT<PolyMesh, double> cc;
  run_steps(cc, p, iterations, budget);
  return meshops_detail::from_openmesh(p);
}

template <template <class, class> class Scheme>
Mesh subdivide_triangles(const Mesh& m, int iterations, const std::string& what,
                         const Budget& budget) {
  TriMesh t = meshops_detail::to_trimesh(m, what);
  Scheme<TriMesh, double> scheme;
  // OpenMesh's weight table covers valences below 50 and is read unchecked;
  // a vertex of higher valence (a sphere's pole at fn = 64) would read past
  // it. Both schemes keep the old vertices' valences and give new ones 6, so
  // a table as long as the input's highest valence serves every step.
  std::size_t highest = 0;
  for (const auto v : t.vertices()) highest = std::max(highest, std::size_t{t.valence(v)});
  scheme.init_weights(std::max<std::size_t>(50, highest + 1));
  run_steps(scheme, t, iterations, budget);
  return meshops_detail::from_openmesh(t);
}

}  // namespace

const char* name_of(Subdivision method) {
  switch (method) {
    case Subdivision::Loop:
      return "Loop";
    case Subdivision::Sqrt3:
      return "√3";
    case Subdivision::CatmullClark:
      break;
  }
  return "Catmull–Clark";
}

Mesh subdivide(const Mesh& m, const Subdivide& options, const Budget& budget) {
  if (options.iterations < 0 || options.iterations > 8) {
    fail(ErrorCode::InvalidArgument,
         "subdivide: iterations must be 0..8, got " + std::to_string(options.iterations));
  }
  meshops_detail::require_closed_manifold(m, "subdivide");
  if (options.iterations == 0) return m;
  // Loop ×4 and √3 ×3 triangles a step; Catmull–Clark at most ×6 (a
  // triangle into 3 quads) on the first step and ×4 after.
  const double n = static_cast<double>(m.triangles.size()), k = options.iterations;
  const double expected = options.method == Subdivision::Loop    ? n * std::pow(4, k)
                          : options.method == Subdivision::Sqrt3 ? n * std::pow(3, k)
                                                                 : 6 * n * std::pow(4, k - 1);
  check_triangle_budget(expected, "this subdivision");
  switch (options.method) {
    case Subdivision::Loop:
      return subdivide_triangles<OpenMesh::Subdivider::Uniform::LoopT>(m, options.iterations,
                                                                       "Loop subdivision", budget);
    case Subdivision::Sqrt3:
      return subdivide_triangles<OpenMesh::Subdivider::Uniform::Sqrt3T>(m, options.iterations,
                                                                        "√3 subdivision", budget);
    case Subdivision::CatmullClark:
      break;
  }
  return catmull_clark(m, options.iterations, budget);
}

}  // namespace versor
