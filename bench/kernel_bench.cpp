// Costs of the foundation: merging a rotation into a record (the origin
// paper's operation) against the 4×4 product it replaces, and turning a
// script-sized shape into a mesh and an STL.
#include <benchmark/benchmark.h>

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
  const Shape s = Shape::circle(10, {static_cast<double>(state.range(0)), 12, 2})
                      .linear_extrude({2, false})
                      .rotated(Quat::from_axis_angle({1, 0, 0}, 30));
  for (auto _ : state) benchmark::DoNotOptimize(to_mesh(s));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ExtrudedCircleToMesh)->Arg(64)->Arg(256)->Arg(4096);

void BM_CheckAndWriteStl(benchmark::State& state) {
  const Mesh m = to_mesh(
      Shape::circle(10, {static_cast<double>(state.range(0)), 12, 2}).linear_extrude({2, false}));
  for (auto _ : state) {
    check_printable(m, Precision::Float);
    std::ostringstream out;
    write_stl_binary(out, m);
    benchmark::DoNotOptimize(out.str().size());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.triangles.size()));
}
BENCHMARK(BM_CheckAndWriteStl)->Arg(256)->Arg(4096);

}  // namespace

BENCHMARK_MAIN();
