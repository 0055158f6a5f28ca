# Google Benchmark programs. Not part of the test suite: timings are measured
# here and never asserted in tests. Run: build/bin/versor_bench
add_executable(versor_bench kernel_bench.cpp meshops_bench.cpp render_bench.cpp)
target_link_libraries(versor_bench PRIVATE versor_kernel versor_warnings benchmark::benchmark)
