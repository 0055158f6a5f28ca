// Costs of the foundation: merging a rotation into a record (the origin
// paper's operation) against the 4×4 product it replaces, and turning a
// script-sized shape into a mesh and an STL.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <sstream>

#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>
#include <versor/shape.h>

namespace {

using namespace versor;

void BM_RecordRotate(benchmark::State& state) {
  Transform r;
  const Quat q = Quat::from_axis_angle({1, 2, 3}, 0.7);
  for (auto _ : state) {
    r = r.rotated(q);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_RecordRotate);

void BM_MatrixProduct(benchmark::State& state) {
  Mat4 m;
  const Mat4 step = Mat4::rotation(Quat::from_axis_angle({1, 2, 3}, 0.7));
  for (auto _ : state) {
    m = step * m;
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_MatrixProduct);

void BM_ExtrudedCircleToMesh(benchmark::State& state) {
  const Shape s = Shape::circle(10, {.fn = static_cast<double>(state.range(0))})
                      .linear_extrude({.height = 2})
                      .rotated(Quat::from_axis_angle({1, 0, 0}, 30));
  for (auto _ : state) benchmark::DoNotOptimize(to_mesh(s));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ExtrudedCircleToMesh)->Arg(64)->Arg(256)->Arg(4096);

void BM_CheckAndWriteStl(benchmark::State& state) {
  const Mesh m = to_mesh(
      Shape::circle(10, {.fn = static_cast<double>(state.range(0))}).linear_extrude({.height = 2}));
  for (auto _ : state) {
    check_printable(m, Precision::Float);
    std::ostringstream out;
    write_stl_binary(out, m);
    benchmark::DoNotOptimize(out.str().size());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.triangles.size()));
}
BENCHMARK(BM_CheckAndWriteStl)->Arg(256)->Arg(4096);

// The shapes issue's figure: a 1,000,000-triangle sphere (fn = 1000 gives
// 999,996) generated and written as binary STL, without and with the export
// contract's checks.
void BM_Sphere1MGenerateAndWrite(benchmark::State& state) {
  for (auto _ : state) {
    const Mesh m = to_mesh(Shape::sphere(10, {.fn = 1000}));
    write_file_atomically("versor_bench_sphere.stl",
                          [&](std::ostream& out) { write_stl_binary(out, m); });
  }
  std::remove("versor_bench_sphere.stl");
}
BENCHMARK(BM_Sphere1MGenerateAndWrite)->Unit(benchmark::kMillisecond);

void BM_Sphere1MExportContract(benchmark::State& state) {
  const Mesh m = to_mesh(Shape::sphere(10, {.fn = 1000}));
  for (auto _ : state) check_printable(m, Precision::Float);
}
BENCHMARK(BM_Sphere1MExportContract)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
