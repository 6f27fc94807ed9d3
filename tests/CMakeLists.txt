find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary for the unit and rendering tests; every TEST is its own
# ctest test (gtest_discover_tests), so `ctest -j2` spreads them.
file(GLOB SHEEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(sheen_tests ${SHEEN_TEST_SOURCES})
target_link_libraries(sheen_tests PRIVATE sheen_core GTest::gtest GTest::gtest_main)
# The paths on one file's compile line only (unit/test_paths.h).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/unit/test_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "SHEEN_SOURCE_TREE_PATH=\"${PROJECT_SOURCE_DIR}\";SHEEN_TEST_TMP_PATH=\"${CMAKE_CURRENT_BINARY_DIR}/tmp\";SHEEN_BINARY_PATH=\"$<TARGET_FILE:sheen>\"")
add_dependencies(sheen_tests sheen)
sheen_write_data_marker(${CMAKE_CURRENT_BINARY_DIR})  # sheen_tests finds the data as sheen does
# Gradings of committed submissions are shared between test processes
# (unit/grade_test_util.h) within one ctest run: the fixture empties them first.
add_test(NAME gradings/clear COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/tmp/gradings ${CMAKE_CURRENT_BINARY_DIR}/tmp/variant-cache)
set_tests_properties(gradings/clear PROPERTIES FIXTURES_SETUP gradings)
gtest_discover_tests(sheen_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1" FIXTURES_REQUIRED gradings)

# One `sheen check` test per scene file (docs/golden.md, "ctest"): name
# check/<path under scenes/ without .json>, label task-NN from the NN_ prefix of
# the scene's "fragment" shader (else of the scene file's name) plus `check`.
# Each test has its own --out folder, so `ctest -j2` shares no output file.
file(GLOB_RECURSE SHEEN_SCENE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
# scenes/stress/ has no goldens: `sheen stress` checks it (stress/suite below).
list(FILTER SHEEN_SCENE_FILES EXCLUDE REGEX "/scenes/stress/")
list(SORT SHEEN_SCENE_FILES)
foreach(scene_file IN LISTS SHEEN_SCENE_FILES)
  file(RELATIVE_PATH scene_rel ${PROJECT_SOURCE_DIR}/scenes ${scene_file})
  string(REGEX REPLACE "\\.json$" "" scene_rel "${scene_rel}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scene_file})
  file(READ ${scene_file} scene_text)
  get_filename_component(scene_name ${scene_file} NAME)
  set(scene_labels check)
  if(scene_text MATCHES "\"fragment\"[ \t\r\n]*:[ \t\r\n]*\"([^\"]*/)?([0-9][0-9])_")
    list(PREPEND scene_labels "task-${CMAKE_MATCH_2}")
  elseif(scene_name MATCHES "^([0-9][0-9])_")
    list(PREPEND scene_labels "task-${CMAKE_MATCH_1}")
  endif()
  add_test(NAME check/${scene_rel}
           COMMAND $<TARGET_FILE:sheen> check ${scene_file} --out ${CMAKE_CURRENT_BINARY_DIR}/check-out/${scene_rel})
  set_tests_properties(check/${scene_rel} PROPERTIES
    LABELS "${scene_labels}" ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
endforeach()

# The stored goldens are what the CPU reference renders now (writes nothing).
add_test(NAME golden/verify COMMAND $<TARGET_FILE:sheen> golden --verify)
set_tests_properties(golden/verify PROPERTIES LABELS golden ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")

# `sheen stress` over scenes/stress/ (docs/stress.md) as ONE test: one GL
# context and one asset library for all scenes, and the suite is short, so
# per-scene tests would spend more on start-up than -j2 wins back. Scenes of
# open findings (docs/stress.md, "Findings": real instabilities not fixed yet)
# are listed in SHEEN_STRESS_OPEN and left out until the fix lands.
set(SHEEN_STRESS_OPEN "")
file(GLOB SHEEN_STRESS_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/stress/*.json)
list(SORT SHEEN_STRESS_SCENES)
foreach(open_scene IN LISTS SHEEN_STRESS_OPEN)
  list(REMOVE_ITEM SHEEN_STRESS_SCENES ${PROJECT_SOURCE_DIR}/scenes/stress/${open_scene}.json)
endforeach()
add_test(NAME stress/suite
         COMMAND $<TARGET_FILE:sheen> stress ${SHEEN_STRESS_SCENES} --out ${CMAKE_CURRENT_BINARY_DIR}/stress-out)
set_tests_properties(stress/suite PROPERTIES LABELS stress ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")

# Hostile input, faults and load (docs/reliability.md).
add_subdirectory(hostile)
add_subdirectory(deploy)
# The libFuzzer harnesses, built with clang in build/fuzz (tests/fuzz/).
add_subdirectory(fuzz)
