// Taubin λ|μ smoothing with the uniform Laplacian, volume kept by scaling.
#include <versor/error.h>
#include <versor/meshops.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meshops/require.h"

namespace versor {
namespace {

// Each vertex's neighbours (by edge), sorted and unique: compressed rows.
struct Neighbours {
  std::vector<std::size_t> start;
  std::vector<std::uint32_t> list;
};

Neighbours neighbours(const Mesh& m) {
  std::vector<std::vector<std::uint32_t>> rows(m.vertices.size());
  for (const Triangle& t : m.triangles) {
    for (int k = 0; k < 3; ++k) rows[t[k]].push_back(t[(k + 1) % 3]);
  }
  Neighbours n;
  n.start.reserve(rows.size() + 1);
  n.start.push_back(0);
  for (auto& row : rows) {
    // Closed manifold: each neighbour appears once as "next"; sorted for a
    // summation order independent of the triangle order.
    std::sort(row.begin(), row.end());
    n.list.insert(n.list.end(), row.begin(), row.end());
    n.start.push_back(n.list.size());
  }
  return n;
}

void laplacian_step(const Neighbours& n, double factor, std::vector<Vec3>& x,
                    std::vector<Vec3>& scratch) {
  scratch.resize(x.size());
  for (std::size_t v = 0; v < x.size(); ++v) {
    const std::size_t b = n.start[v], e = n.start[v + 1];
    if (b == e) {
      scratch[v] = x[v];
      continue;
    }
    Vec3 sum{};
    for (std::size_t i = b; i < e; ++i) sum = sum + x[n.list[i]];
    const Vec3 mean = sum / static_cast<double>(e - b);
    scratch[v] = x[v] + factor * (mean - x[v]);
  }
  x.swap(scratch);
}

Vec3 centroid(const Mesh& m) {  // of the solid, from signed tetrahedra
  Vec3 c{};
  double total = 0;
  for (const Triangle& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], d = m.vertices[t[2]];
    const double v = dot(a, cross(b, d)) / 6;
    c = c + (v / 4) * (a + b + d);
    total += v;
  }
  return total != 0 ? c / total : Vec3{};
}

}  // namespace

Mesh smooth(const Mesh& m, const Smooth& options, const Budget& budget) {
  if (options.iterations < 0 || options.iterations > 1000) {
    fail(ErrorCode::InvalidArgument,
         "smooth: iterations must be 0..1000, got " + std::to_string(options.iterations));
  }
  if (!(options.lambda > 0 && options.lambda < 1) || !(options.mu < -options.lambda) ||
      !(options.mu > -1)) {
    fail(ErrorCode::InvalidArgument,
         "smooth: need 0 < lambda < 1 and -1 < mu < -lambda, got lambda = " +
             format_number(options.lambda) + ", mu = " + format_number(options.mu));
  }
  meshops_detail::require_closed_manifold(m, "smooth");
  Mesh out = m;
  if (options.iterations == 0) return out;
  const Neighbours n = neighbours(m);
  std::vector<Vec3> scratch;
  for (int i = 0; i < options.iterations; ++i) {
    budget.check();
    laplacian_step(n, options.lambda, out.vertices, scratch);
    laplacian_step(n, options.mu, out.vertices, scratch);
  }
  if (options.keep_volume) {
    const double before = volume(m), after = volume(out);
    if (before > 0 && after > 0) {
      const double k = std::cbrt(before / after);
      const Vec3 c = centroid(out);
      for (Vec3& v : out.vertices) v = c + k * (v - c);
    }
  }
  return out;
}

}  // namespace versor
