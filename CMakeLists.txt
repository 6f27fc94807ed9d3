cmake_minimum_required(VERSION 3.25)
project(sheen VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
# GL and EGL through libepoxy, which loads libEGL and the GL library at the
# first call (harness/gl/egl_context.cpp): commands that draw nothing start
# without them (docs/benchmarks.md, "Start-up").
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(OpenEXR REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# -Wno-restrict, -Wno-stringop-overflow: GCC 12's false positives on "literal" +
# std::string (GCC bug 105329; the second shows with link-time optimisation).
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict
                    -Wno-stringop-overflow)

# The CPU reference computes each quad's four fragments in vector lanes
# (harness/cpu/lanes.h). Its pixels must not depend on the instruction set:
# nothing may be fused into FMAs, so the lanes round each operation as the
# scalar code does. AVX2 where the build machine has it (docs/reference.md,
# "Performance"); otherwise the baseline SSE2 computes the same bits.
add_compile_options(-ffp-contract=off)
option(SHEEN_AVX2 "Build with -mavx2 if the build machine supports it" ON)
if(SHEEN_AVX2)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -mavx2)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" SHEEN_HOST_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  if(SHEEN_HOST_HAS_AVX2)
    add_compile_options(-mavx2)
  endif()
endif()
# AVX-512 (F, VL, DQ, BW) where the build machine has it: two quads per lane
# vector (harness/cpu/lanes.h); the same bits as AVX2 or SSE2.
option(SHEEN_AVX512 "Build with AVX-512 if the build machine supports it" ON)
if(SHEEN_AVX2 AND SHEEN_HOST_HAS_AVX2 AND SHEEN_AVX512)
  set(CMAKE_REQUIRED_FLAGS "-mavx512f -mavx512vl -mavx512dq -mavx512bw")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512vl\") && __builtin_cpu_supports(\"avx512dq\") && __builtin_cpu_supports(\"avx512bw\") ? 0 : 1; }" SHEEN_HOST_HAS_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
  if(SHEEN_HOST_HAS_AVX512)
    add_compile_options(-mavx512f -mavx512vl -mavx512dq -mavx512bw)
  endif()
endif()
if(NOT SHEEN_HOST_HAS_AVX2)
  add_compile_options(-Wno-psabi)  # 32-byte lane vectors passed without AVX: an ABI note, not a problem
  add_link_options(-Wno-psabi)     # (and in the link-time optimisation's compile)
endif()

# Link-time optimisation in Release builds: the quad walk, the quad shading
# and the texture lookups sit in files of their own (one concept per file);
# inlining across them measured 4 to 6% shorter frames (docs/benchmarks.md).
option(SHEEN_LTO "Link-time optimisation in Release builds" ON)
if(SHEEN_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT SHEEN_IPO_SUPPORTED LANGUAGES CXX)
  if(SHEEN_IPO_SUPPORTED)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
    add_link_options(-Wno-stringop-overflow)  # the link compiles: the same false positive (above)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(SheenDataMarker)
add_subdirectory(harness)
include(SheenInstall)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(SHEEN_BENCHMARKS "Build the Google Benchmark binary sheen_bench" ON)
if(SHEEN_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
