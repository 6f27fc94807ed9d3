cmake_minimum_required(VERSION 3.25)
project(sheen VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
pkg_check_modules(GLEW REQUIRED IMPORTED_TARGET glew)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(OpenEXR REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# -Wno-restrict: GCC 12's false positive on "literal" + std::string (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict)

add_subdirectory(harness)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(SHEEN_BENCHMARKS "Build the Google Benchmark binary sheen_bench" ON)
if(SHEEN_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
