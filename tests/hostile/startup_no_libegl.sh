# GL is loaded only by the commands that draw (gl/egl_context.cpp): with a
# libEGL.so.1 that cannot be loaded first on the library path, commands
# that need no GL still work, and a GPU render fails with exit 4 (no
# context) and one line naming the library, instead of the loader refusing
# to start sheen at all.
. "$(dirname "$0")/lib/hostile.bash"
mkdir -p "$WORK/lib" && : >"$WORK/lib/libEGL.so.1"  # not an ELF file: dlopen fails on it
export LD_LIBRARY_PATH="$WORK/lib"
expect_exit 0 "$SHEEN" --version
expect_exit 0 "$SHEEN" render "$SHEEN_SOURCE/scenes/tasks/00_red.json" --renderer cpu --set image.width=32 \
  --set image.height=24 -o "$WORK/a.png"
expect_exit 0 "$SHEEN" diff "$WORK/a.png" "$WORK/a.png"
expect_output "^PASS "
expect_exit 4 "$SHEEN" render "$SHEEN_SOURCE/scenes/tasks/00_red.json" --set image.width=32 \
  --set image.height=24 -o "$WORK/gpu.png"
expect_output "cannot load libEGL.so.1"
[ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
expect_no_file "$WORK/gpu.png"
pass
