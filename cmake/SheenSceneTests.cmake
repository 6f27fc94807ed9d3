# sheen_add_scene_tests(DIR dir [SCENES_ROOT root] [GOLDEN_DIR golden]
#                       [GLSL_DIR glsl] [OUT_DIR out] [NAME_PREFIX prefix]
#                       [LABELS label ...] [ENVIRONMENT VAR=value ...])
#
# One ctest test per scene file (*.json, recursively) under DIR: `sheen check`
# of that scene against its golden, so a project tests its own scenes and
# shaders (docs/install.md, "CMake"). The test is named PREFIX + the scene's
# path under SCENES_ROOT without ".json" (PREFIX default "sheen/"), and passes
# when the scene PASSes or WARNs (sheen check's exit 0).
#   SCENES_ROOT  the folder GOLDEN_DIR mirrors (default: DIR)
#   GOLDEN_DIR   the goldens, made with `sheen golden --scenes-root ROOT --golden DIR`
#                (default: golden/ beside the calling CMakeLists.txt)
#   GLSL_DIR     where the scenes' shader names are found (default: the
#                course's shaders installed with sheen, SHEEN_DATA_DIR/glsl)
#   OUT_DIR      sheen check's --out folders (default: sheen-check/ in the build tree)
#   LABELS       ctest labels of every test (with "sheen")
#   ENVIRONMENT  extra environment, e.g. LIBGL_ALWAYS_SOFTWARE=1 for llvmpipe
# Relative folders are taken from the calling CMakeLists.txt's folder.
function(sheen_add_scene_tests)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "DIR;SCENES_ROOT;GOLDEN_DIR;GLSL_DIR;OUT_DIR;NAME_PREFIX"
                        "LABELS;ENVIRONMENT")
  if(NOT arg_DIR)
    message(FATAL_ERROR "sheen_add_scene_tests: DIR (a folder of scene files) is required")
  endif()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "sheen_add_scene_tests: unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT TARGET sheen::sheen)
    message(FATAL_ERROR "sheen_add_scene_tests: no target sheen::sheen (call find_package(sheen) first)")
  endif()
  cmake_path(ABSOLUTE_PATH arg_DIR BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE)
  if(NOT arg_SCENES_ROOT)
    set(arg_SCENES_ROOT ${arg_DIR})
  endif()
  if(NOT arg_GOLDEN_DIR)
    set(arg_GOLDEN_DIR golden)
  endif()
  if(NOT arg_GLSL_DIR)
    set(arg_GLSL_DIR ${SHEEN_DATA_DIR}/glsl)
  endif()
  if(NOT arg_OUT_DIR)
    set(arg_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/sheen-check)
  endif()
  if(NOT DEFINED arg_NAME_PREFIX)
    set(arg_NAME_PREFIX "sheen/")
  endif()
  foreach(folder SCENES_ROOT GOLDEN_DIR GLSL_DIR)
    cmake_path(ABSOLUTE_PATH arg_${folder} BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE)
  endforeach()
  cmake_path(ABSOLUTE_PATH arg_OUT_DIR BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} NORMALIZE)
  file(GLOB_RECURSE scene_files CONFIGURE_DEPENDS ${arg_DIR}/*.json)
  if(NOT scene_files)
    message(FATAL_ERROR "sheen_add_scene_tests: no scene files (*.json) under ${arg_DIR}")
  endif()
  list(SORT scene_files)
  foreach(scene_file IN LISTS scene_files)
    file(RELATIVE_PATH rel ${arg_SCENES_ROOT} ${scene_file})
    if(rel MATCHES "^\\.\\./")
      message(FATAL_ERROR "sheen_add_scene_tests: ${scene_file} is not under SCENES_ROOT ${arg_SCENES_ROOT}")
    endif()
    string(REGEX REPLACE "\\.json$" "" rel "${rel}")
    add_test(NAME ${arg_NAME_PREFIX}${rel}
             COMMAND sheen::sheen check ${scene_file} --scenes-root ${arg_SCENES_ROOT} --golden ${arg_GOLDEN_DIR}
                     --glsl ${arg_GLSL_DIR} --out ${arg_OUT_DIR}/${rel})
    set_tests_properties(${arg_NAME_PREFIX}${rel} PROPERTIES LABELS "sheen;${arg_LABELS}")
    if(arg_ENVIRONMENT)
      set_tests_properties(${arg_NAME_PREFIX}${rel} PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
    endif()
  endforeach()
endfunction()
