// Costs of the mesh operations on large meshes: one Loop step on a
// 100,000-triangle mesh, and decimating a 1,000,000-triangle sphere to
// 10,000 faces (issue 7). Inputs are built once, outside the timed loop.
#include <benchmark/benchmark.h>

#include <versor/geometry.h>
#include <versor/meshops.h>

#include <cstdint>
#include <vector>

namespace {

using namespace versor;

// OpenSCAD-style spheres of n segments have 2n((n+1)/2 - 1) + 2(n - 2)
// triangles (bands plus the two polygon caps); the counters report them.
const Mesh& sphere_100k() {  // 100,802 triangles
  static const Mesh m = sphere_mesh(10, 317);
  return m;
}
const Mesh& sphere_1m() {  // 1,002,998 triangles
  static const Mesh m = sphere_mesh(10, 1001);
  return m;
}

// A sphere without high-valence vertices: the surface of a cube of n×n
// quads a face (each split in two, counter-clockwise from outside),
// projected onto the sphere: 12·n² triangles, every vertex of valence 3 to 6.
Mesh cube_sphere(double r, int n) {
  Mesh m;
  const int side = n + 1;
  std::vector<std::uint32_t> index(static_cast<std::size_t>(side) * side * side, ~0u);
  auto vertex = [&](int i, int j, int k) {
    std::uint32_t& slot = index[(static_cast<std::size_t>(i) * side + j) * side + k];
    if (slot == ~0u) {
      const Vec3 p{2.0 * i / n - 1, 2.0 * j / n - 1, 2.0 * k / n - 1};
      slot = static_cast<std::uint32_t>(m.vertices.size());
      m.vertices.push_back(r * (p / norm(p)));
    }
    return slot;
  };
  // Each face: the fixed axis, its value (0 or n), and two axes (u, v) with
  // u × v pointing outward.
  struct Face {
    int axis, value, u, v;
  };
  const Face faces[] = {{0, n, 1, 2}, {0, 0, 2, 1}, {1, n, 2, 0},
                        {1, 0, 0, 2}, {2, n, 0, 1}, {2, 0, 1, 0}};
  for (const Face& f : faces) {
    auto at = [&](int a, int b) {
      int c[3];
      c[f.axis] = f.value;
      c[f.u] = a;
      c[f.v] = b;
      return vertex(c[0], c[1], c[2]);
    };
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const std::uint32_t p = at(a, b), q = at(a + 1, b), s = at(a + 1, b + 1), t = at(a, b + 1);
        m.triangles.push_back({p, q, s});
        m.triangles.push_back({p, s, t});
      }
    }
  }
  return m;
}

const Mesh& cube_sphere_1m() {  // 12 · 289² = 1,002,252 triangles
  static const Mesh m = cube_sphere(10, 289);
  return m;
}

void BM_LoopOnce100k(benchmark::State& state) {
  const Mesh& m = sphere_100k();
  for (auto _ : state) {
    Mesh s = subdivide(m, {.method = Subdivision::Loop, .iterations = 1});
    benchmark::DoNotOptimize(s.triangles.data());
  }
  state.counters["input_triangles"] = static_cast<double>(m.triangles.size());
}
BENCHMARK(BM_LoopOnce100k)->Unit(benchmark::kMillisecond);

// Decimation of `m` to 10,000 faces, the mesh built before the timing.
void decimate_to_10k(benchmark::State& state, const Mesh& (*input)()) {
  const Mesh& m = input();
  for (auto _ : state) {
    Mesh d = decimate(m, {.faces = 10'000});
    benchmark::DoNotOptimize(d.triangles.data());
  }
  state.counters["input_triangles"] = static_cast<double>(m.triangles.size());
}

// The primitive sphere (what sphere{} gives), and a sphere whose vertices
// all have valence 3 to 6: OpenMesh re-evaluates every outgoing edge of
// each vertex next to a collapse (and ModNormalFlipping every face around
// it), so the primitive's two pole fans (valence ~1000) weigh on it.
BENCHMARK_CAPTURE(decimate_to_10k, sphere_1M, sphere_1m)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(decimate_to_10k, cube_sphere_1M, cube_sphere_1m)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
