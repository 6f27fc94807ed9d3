# Benchmarks (Google Benchmark): never part of ctest; run by hand or by
# `sheen bench` (docs/benchmarks.md). Speed targets live here, not in tests.
find_package(benchmark REQUIRED)
add_executable(sheen_bench bench_render.cpp)
target_link_libraries(sheen_bench PRIVATE sheen_core benchmark::benchmark)
set_target_properties(sheen_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
