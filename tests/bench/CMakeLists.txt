# Benchmarks (Google Benchmark): never part of ctest; run by hand or by
# `sheen bench` (docs/benchmarks.md). Speed targets live here, not in tests.
find_package(benchmark REQUIRED)
add_executable(sheen_bench bench_render.cpp)
target_link_libraries(sheen_bench PRIVATE sheen_core benchmark::benchmark)
set_target_properties(sheen_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# PNG decoders side by side (tests/bench/png_decode.cpp); only where libpng and
# libspng are installed: they are candidates measured, not dependencies.
pkg_check_modules(PNG_CANDIDATES IMPORTED_TARGET libpng spng)
if(PNG_CANDIDATES_FOUND)
  add_executable(png_decode_bench png_decode.cpp)
  target_link_libraries(png_decode_bench PRIVATE sheen_core PkgConfig::PNG_CANDIDATES)
  set_target_properties(png_decode_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# tests/bench/startup_and_diff.sh: a clock for whole processes, and the empty
# program plain and linked (--no-as-needed: kept although unused) with the
# libraries sheen links (harness/CMakeLists.txt, sheen_core).
add_executable(spawn_timer spawn_timer.cpp)
add_executable(bench_empty empty_main.cpp)
add_executable(bench_empty_linked empty_main.cpp)
target_link_libraries(bench_empty_linked PRIVATE -Wl,--no-as-needed PkgConfig::EPOXY PkgConfig::STB
                      PkgConfig::DEFLATE OpenEXR::OpenEXR fmt::fmt Threads::Threads)
set_target_properties(spawn_timer bench_empty bench_empty_linked PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
