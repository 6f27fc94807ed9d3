# tests/hostile/: one ctest test per script, hostile/<name> for <name>.sh
# (docs/reliability.md). Each script gets the sheen binary, the source tree and
# a fresh scratch folder of its own in the environment, and the helpers of
# lib/hostile.bash; it exits non-zero on the first broken promise.
file(GLOB SHEEN_HOSTILE_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sh)
list(SORT SHEEN_HOSTILE_CASES)
foreach(case IN LISTS SHEEN_HOSTILE_CASES)
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME hostile/${name} COMMAND bash ${case})
  set_tests_properties(hostile/${name} PROPERTIES LABELS hostile ENVIRONMENT
    "SHEEN=$<TARGET_FILE:sheen>;SHEEN_SOURCE=${PROJECT_SOURCE_DIR};WORK=${CMAKE_CURRENT_BINARY_DIR}/${name};LIBGL_ALWAYS_SOFTWARE=1")
endforeach()
