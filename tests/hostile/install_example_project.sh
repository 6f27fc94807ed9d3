# examples/cmake-project against an installed sheen: configures with
# find_package(sheen), gets one ctest test per scene from
# sheen_add_scene_tests(), and its ctest passes. Then a golden made wrong
# (another scene's picture) must make its test fail.
. "$(dirname "$0")/lib/hostile.bash"
cmake --install "$(dirname "$SHEEN")" --prefix "$WORK/prefix" >/dev/null
cp -r "$SHEEN_SOURCE/examples/cmake-project" "$WORK/project"
expect_exit 0 cmake -S "$WORK/project" -B "$WORK/project/build" -DCMAKE_PREFIX_PATH="$WORK/prefix"
expect_exit 0 ctest --test-dir "$WORK/project/build" -N
expect_output "Total Tests: 2"
expect_exit 0 ctest --test-dir "$WORK/project/build" -j2 --output-on-failure
expect_output "100% tests passed"
cp "$WORK/project/golden/red_from_above.png" "$WORK/project/golden/jade_ring.png"
expect_exit 8 ctest --test-dir "$WORK/project/build" -R jade_ring  # ctest's exit for failed tests
expect_output "sheen/jade_ring .*Failed"
pass
