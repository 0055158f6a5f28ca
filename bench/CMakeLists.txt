# Google Benchmark programs. Not part of the test suite: timings are measured
# here and never asserted in tests. Run: build/bin/versor_bench
add_executable(versor_bench kernel_bench.cpp meshops_bench.cpp render_bench.cpp)
target_link_libraries(versor_bench PRIVATE versor_kernel versor_warnings benchmark::benchmark)

# The engine soak: random boolean cases against CGAL (bench/engine_soak.cpp).
add_executable(versor_engine_soak engine_soak.cpp)
target_link_libraries(versor_engine_soak PRIVATE versor_kernel versor_warnings CGAL::CGAL gmpxx gmp)
target_include_directories(versor_engine_soak PRIVATE ${PROJECT_SOURCE_DIR}/tests
                                                      ${PROJECT_SOURCE_DIR}/kernel)
