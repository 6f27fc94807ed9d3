# tests/deploy/: the integrations of docs/deploy.md run the way their systems
# run them (a private Slurm cluster, Gradescope's /autograder layout, the
# GitHub workflow's steps). One ctest test per script, deploy/<name>; a
# script exits 77 (SKIP) only where the system cannot be had here, and says why.
file(GLOB SHEEN_DEPLOY_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sh)
list(SORT SHEEN_DEPLOY_CASES)
foreach(case IN LISTS SHEEN_DEPLOY_CASES)
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME deploy/${name} COMMAND bash ${case})
  set_tests_properties(deploy/${name} PROPERTIES LABELS deploy SKIP_RETURN_CODE 77 TIMEOUT 120 ENVIRONMENT
    "SHEEN=$<TARGET_FILE:sheen>;SHEEN_SOURCE=${PROJECT_SOURCE_DIR};WORK=${CMAKE_CURRENT_BINARY_DIR}/${name};LIBGL_ALWAYS_SOFTWARE=1")
endforeach()
