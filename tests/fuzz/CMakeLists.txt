# The fuzzers (docs/reliability.md, "How each promise is tested"): the main
# build configures and builds tests/fuzz/clang/ with clang and the sanitizers
# in build/fuzz (an ExternalProject, rebuilt with the main build so that the
# fuzzers always test the current sources), and registers one ctest test per
# fuzzer, label fuzz: a bounded run over the committed seed corpus
# (run_fuzzer.sh). Without clang or libFuzzer the tests are registered anyway
# and fail, saying what is missing: never a silent skip.
set(SHEEN_FUZZ_TARGETS scene_file image leniency diff_command)
set(SHEEN_FUZZ_SECONDS 15 CACHE STRING "Length of each ctest fuzz run, seconds")
option(SHEEN_FUZZ "Build the libFuzzer harnesses with clang (ctest's fuzz tests fail without them)" ON)
set(SHEEN_FUZZ_BINARY_DIR ${PROJECT_BINARY_DIR}/fuzz)

# clang with libFuzzer's runtime (Debian: clang, libclang-rt-14-dev).
find_program(SHEEN_FUZZ_CXX NAMES clang++-14 clang++)
set(SHEEN_FUZZ_MISSING "")
if(NOT SHEEN_FUZZ)
  set(SHEEN_FUZZ_MISSING "configured with -DSHEEN_FUZZ=OFF")
elseif(NOT SHEEN_FUZZ_CXX)
  set(SHEEN_FUZZ_MISSING "no clang++ (scripts/setup installs clang and libclang-rt-14-dev)")
else()
  execute_process(COMMAND ${SHEEN_FUZZ_CXX} --print-runtime-dir OUTPUT_VARIABLE runtime_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT EXISTS "${runtime_dir}/libclang_rt.fuzzer-${CMAKE_SYSTEM_PROCESSOR}.a")
    set(SHEEN_FUZZ_MISSING "no libFuzzer for ${SHEEN_FUZZ_CXX} (scripts/setup installs libclang-rt-14-dev)")
  endif()
endif()

if(SHEEN_FUZZ_MISSING)
  message(WARNING "fuzzers not built: ${SHEEN_FUZZ_MISSING}; ctest's fuzz tests will fail")
else()
  include(ExternalProject)
  set(fuzz_binaries "")
  foreach(target IN LISTS SHEEN_FUZZ_TARGETS)
    list(APPEND fuzz_binaries ${SHEEN_FUZZ_BINARY_DIR}/fuzz_${target})
  endforeach()
  ExternalProject_Add(sheen_fuzzers
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/clang
    BINARY_DIR ${SHEEN_FUZZ_BINARY_DIR}
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${SHEEN_FUZZ_CXX} -DSHEEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
               -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON  # its own build decides what is out of date
    BUILD_BYPRODUCTS ${fuzz_binaries})
endif()

foreach(target IN LISTS SHEEN_FUZZ_TARGETS)
  add_test(NAME fuzz/${target}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${SHEEN_FUZZ_BINARY_DIR}/fuzz_${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${CMAKE_CURRENT_BINARY_DIR}/${target}
                   ${SHEEN_FUZZ_SECONDS} "${SHEEN_FUZZ_MISSING}")
  set_tests_properties(fuzz/${target} PROPERTIES LABELS fuzz)
endforeach()
