# The library: every module but the command line. One concept per file; the
# folders are the modules (image, scene, mesh, assets, gl, cpu, compare, ...).
file(GLOB_RECURSE SHEEN_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SHEEN_LIB_SOURCES EXCLUDE REGEX ".*/cli/.*")

add_library(sheen_core STATIC ${SHEEN_LIB_SOURCES})
target_include_directories(sheen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sheen_core PUBLIC
  SHEEN_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_CTOR_INIT)
target_link_libraries(sheen_core PUBLIC
  PkgConfig::EPOXY PkgConfig::STB PkgConfig::DEFLATE
  OpenEXR::OpenEXR fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)


file(GLOB SHEEN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sheen ${SHEEN_CLI_SOURCES})
target_link_libraries(sheen PRIVATE sheen_core)
set_target_properties(sheen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# How sheen (and sheen_bench, in the same folder) finds the data in the build tree.
sheen_write_data_marker(${PROJECT_BINARY_DIR})
