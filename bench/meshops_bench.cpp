// Costs of the mesh operations on large meshes: one Loop step on a
// 100,000-triangle mesh, and decimating a 1,000,000-triangle sphere to
// 10,000 faces (issue 7). Inputs are built once, outside the timed loop.
#include <benchmark/benchmark.h>

#include <versor/geometry.h>
#include <versor/meshops.h>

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

void BM_LoopOnce100k(benchmark::State& state) {
  const Mesh& m = sphere_100k();
  for (auto _ : state) {
    Mesh s = subdivide(m, {.method = Subdivision::Loop, .iterations = 1});
    benchmark::DoNotOptimize(s.triangles.data());
  }
  state.counters["input_triangles"] = static_cast<double>(m.triangles.size());
}
BENCHMARK(BM_LoopOnce100k)->Unit(benchmark::kMillisecond);

void BM_Decimate1MTo10k(benchmark::State& state) {
  const Mesh& m = sphere_1m();
  for (auto _ : state) {
    Mesh d = decimate(m, {.faces = 10'000});
    benchmark::DoNotOptimize(d.triangles.data());
  }
  state.counters["input_triangles"] = static_cast<double>(m.triangles.size());
}
BENCHMARK(BM_Decimate1MTo10k)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
