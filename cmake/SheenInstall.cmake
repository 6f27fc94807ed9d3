# `cmake --install`, the CMake package and `cpack -G DEB` (docs/install.md).
# The layout is the one the binary looks for (harness/util/data_dir.h):
# <prefix>/bin/sheen and its data in <prefix>/share/sheen/.
include(CMakePackageConfigHelpers)

set(SHEEN_INSTALL_DATA_DIR share/sheen)
set(SHEEN_INSTALL_CMAKE_DIR share/sheen/cmake)

install(TARGETS sheen EXPORT sheenTargets RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/glsl ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/golden
                  ${PROJECT_SOURCE_DIR}/rubric
        DESTINATION ${SHEEN_INSTALL_DATA_DIR})

# find_package(sheen): sheen::sheen, SHEEN_DATA_DIR, sheen_add_scene_tests().
install(EXPORT sheenTargets NAMESPACE sheen:: DESTINATION ${SHEEN_INSTALL_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sheenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sheenConfig.cmake
  INSTALL_DESTINATION ${SHEEN_INSTALL_CMAKE_DIR}
  PATH_VARS SHEEN_INSTALL_DATA_DIR)
# 0.x: a new minor version may change the command line, so only the same
# minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sheenConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sheenConfig.cmake ${PROJECT_BINARY_DIR}/sheenConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/SheenSceneTests.cmake
        DESTINATION ${SHEEN_INSTALL_CMAKE_DIR})

# The Debian package. Its dependencies: the shared libraries sheen links,
# computed by dpkg-shlibdeps from the binary (libegl1, libopengl0, libglew2.2,
# libopenexr, libfmt, ...), plus what EGL loads at run time and no linker sees:
# Mesa's EGL vendor library and its drivers (llvmpipe).
set(CPACK_PACKAGE_NAME sheen)
set(CPACK_PACKAGE_VENDOR "The sheen project")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Headless GLSL shader regression harness and grader")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The sheen project")
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_GENERATOR DEB)
include(CPack)
