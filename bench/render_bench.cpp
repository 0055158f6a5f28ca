// The pictures issue's figure: a 1,000,000-triangle sphere (fn = 1000 gives
// 999,996 triangles) drawn at 800x600 and encoded as PNG, as -o model.png
// does after evaluation. Run: build/bin/versor_bench --benchmark_filter=Render
#include <benchmark/benchmark.h>

#include <versor/eval.h>
#include <versor/render.h>
#include <versor/shape.h>

namespace {

using namespace versor;

void BM_Render1MTriangles(benchmark::State& state) {
  const Mesh m = to_mesh(Shape::sphere(10, {.fn = 1000}));
  RenderOptions o;
  o.ortho = state.range(0) != 0;
  for (auto _ : state) {
    const Image im = render({RenderItem{&m}}, o);
    benchmark::DoNotOptimize(im.rgba.data());
  }
  state.counters["triangles"] = static_cast<double>(m.triangles.size());
}
BENCHMARK(BM_Render1MTriangles)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Render1MTrianglesAndPng(benchmark::State& state) {
  const Mesh m = to_mesh(Shape::sphere(10, {.fn = 1000}));
  for (auto _ : state) {
    const Image im = render({RenderItem{&m}}, RenderOptions{});
    benchmark::DoNotOptimize(encode_png(im).data());
  }
}
BENCHMARK(BM_Render1MTrianglesAndPng)->Unit(benchmark::kMillisecond);

}  // namespace
