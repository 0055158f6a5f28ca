// Costs of the foundation: merging a rotation into a record (the origin
// paper's operation) against the 4×4 product it replaces, and turning a
// script-sized shape into a mesh and an STL.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <sstream>

#include <versor/csg.h>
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

// The export contract's checks (closed, 2-manifold, no crossings after
// rounding: the self-intersection test is most of it) on three bench models'
// boolean results: bench/models/plate_holes.lua (flat faces meeting at
// right angles), a 4 x 4 x 4 corner of rotated_cubes.lua (turned faces)
// and a corner of sphere_grid.lua (below).
Mesh plate_holes() {
  std::vector<Shape> parts{Shape::cube({100, 100, 5})};
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      parts.push_back(
          Shape::cylinder(20, 3, 3, {.fn = 32}).translated({10.0 * i + 5, 10.0 * j + 5, -5}));
  return to_mesh(Shape::boolean(BoolOp::Difference, parts));
}

Mesh rotated_cubes() {
  std::vector<Shape> parts;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        parts.push_back(Shape::cube({10, 10, 10}, true)
                            .rotated(Quat::from_axis_angle({1, 2, 3}, 7 * i + 3 * j + k))
                            .translated({9.0 * i, 9.0 * j, 9.0 * k}));
  return to_mesh(Shape::boolean(BoolOp::Union, parts));
}

// A 2 x 2 x 4 corner of sphere_grid.lua (smooth: most candidate pairs are
// neighbours).
Mesh sphere_grid() {
  std::vector<Shape> parts;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 4; ++k)
        parts.push_back(Shape::sphere(10, {.fn = 32}).translated({15.0 * i, 15.0 * j, 15.0 * k}));
  return to_mesh(Shape::boolean(BoolOp::Union, parts));
}

void BM_ExportChecks(benchmark::State& state, Mesh (*make)()) {
  const Mesh m = make();
  for (auto _ : state) check_printable(m, Precision::Float);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.triangles.size()));
}
BENCHMARK_CAPTURE(BM_ExportChecks, PlateHoles, plate_holes)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExportChecks, RotatedCubes, rotated_cubes)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExportChecks, SphereGrid, sphere_grid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
