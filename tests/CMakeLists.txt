find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary for the unit and rendering tests; every TEST is its own
# ctest test (gtest_discover_tests), so `ctest -j2` spreads them.
file(GLOB SHEEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(sheen_tests ${SHEEN_TEST_SOURCES})
target_link_libraries(sheen_tests PRIVATE sheen_core GTest::gtest GTest::gtest_main)
target_compile_definitions(sheen_tests PRIVATE
  SHEEN_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  SHEEN_BINARY="$<TARGET_FILE:sheen>")
add_dependencies(sheen_tests sheen)
gtest_discover_tests(sheen_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
