# The libFuzzer harnesses (tests/fuzz/*.cpp), built with clang, AddressSanitizer
# and UndefinedBehaviorSanitizer in a build tree of their own (build/fuzz),
# because the main build uses g++ and no sanitizer. The main build configures
# and builds this project (tests/fuzz/CMakeLists.txt, docs/reliability.md).
# Each harness compiles only the library sources it exercises.
cmake_minimum_required(VERSION 3.25)
project(sheen_fuzzers LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT SHEEN_SOURCE_DIR)
  message(FATAL_ERROR "SHEEN_SOURCE_DIR: the sheen checkout (set by tests/fuzz/CMakeLists.txt)")
endif()
set(harness ${SHEEN_SOURCE_DIR}/harness)
set(fuzz ${SHEEN_SOURCE_DIR}/tests/fuzz)

find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(OpenEXR REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# -O1 and frame pointers: readable sanitizer stacks at a fuzzing speed.
# -fno-sanitize-recover: every undefined behaviour ends the run as a finding.
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_compile_options(-O1 -g -fno-omit-frame-pointer ${sanitizers}
                    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
add_link_options(${sanitizers})
add_compile_definitions(SHEEN_VERSION="fuzz" GLM_FORCE_CTOR_INIT)
include_directories(${harness} ${fuzz})

# stb_image compiled here from Debian's header (the code of libstb.so), so the
# decoders are instrumented: coverage guides the fuzzer inside them and ASan
# sees their reads. OpenEXR stays the system library: ASan still checks every
# allocation it makes (malloc_limit_mb), but coverage stops at its boundary;
# so does libdeflate's (image/png_decode.cpp's own code is instrumented).
add_library(sheen_stb STATIC ${fuzz}/stb_implementation.cpp)
target_include_directories(sheen_stb PUBLIC ${STB_INCLUDE_DIRS})  # not libstb.so
# Third-party code: no warnings; and stb's PNG reader copies a zero-length IDAT
# chunk from its not-yet-allocated buffer (memcpy(NULL + 0, src, 0), stb_image.h
# stbi__parse_png_file): undefined by the letter of C, harmless on every libc,
# and not sheen's to fix. Every other check stays on, in stb too.
set_source_files_properties(${fuzz}/stb_implementation.cpp PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=nonnull-attribute")

add_library(sheen_fuzz_common STATIC ${fuzz}/scratch_dir.cpp ${fuzz}/split_input.cpp
                                     ${fuzz}/finding.cpp)

# The library's modules a fuzzer needs, each a static library of the module's
# sources (globbed, so that a file added to a module is compiled here too); the
# linker takes from them only the objects a fuzzer calls into.
function(add_module name)
  file(GLOB sources CONFIGURE_DEPENDS ${ARGN})
  add_library(sheen_${name} STATIC ${sources})
endfunction()
add_module(util ${harness}/util/*.cpp)
add_module(image ${harness}/image/*.cpp)
add_module(scene ${harness}/scene/*.cpp)
add_module(compare ${harness}/compare/*.cpp)
add_module(grade ${harness}/grade/*.cpp)
target_link_libraries(sheen_util PUBLIC fmt::fmt Threads::Threads)
target_link_libraries(sheen_image PUBLIC sheen_util sheen_stb PkgConfig::DEFLATE OpenEXR::OpenEXR)
target_link_libraries(sheen_scene PUBLIC sheen_util nlohmann_json::nlohmann_json)
target_link_libraries(sheen_compare PUBLIC sheen_util nlohmann_json::nlohmann_json)
target_link_libraries(sheen_grade PUBLIC sheen_util)
add_library(sheen_diff STATIC ${harness}/cli/cmd_diff.cpp)

# fuzz_NAME from tests/fuzz/fuzz_NAME.cpp, linked with what it exercises.
function(add_fuzzer name)
  add_executable(fuzz_${name} ${fuzz}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE sheen_fuzz_common ${ARGN})
endfunction()

add_fuzzer(scene_file sheen_scene)
add_fuzzer(image sheen_image)
add_fuzzer(leniency sheen_grade)
add_fuzzer(diff_command sheen_diff sheen_compare sheen_image sheen_scene)
