# A project that tests scenes of its own with sheen (docs/install.md, "CMake"):
# configure it with the prefix sheen is installed in, then run ctest.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/usr/local && ctest --test-dir build
# The goldens in golden/ were made with
#   sheen golden --scenes-root scenes --golden golden
cmake_minimum_required(VERSION 3.20)
project(sheen_example LANGUAGES NONE)

find_package(sheen 0.1 REQUIRED)
enable_testing()
# The scenes use the course's shaders installed with sheen (GLSL_DIR's
# default); LIBGL_ALWAYS_SOFTWARE=1: Mesa's llvmpipe, as on a CI machine
# without a GPU.
sheen_add_scene_tests(DIR scenes GOLDEN_DIR golden LABELS example ENVIRONMENT LIBGL_ALWAYS_SOFTWARE=1)
