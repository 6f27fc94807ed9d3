# The plain reference (`--renderer plain`) gives the fast path's bits on
# extreme scenes too (the eye inside the tube, a torus far from the origin, a
# horn torus, the light on the surface: cube maps and normal maps included),
# as float EXR so that every bit counts; and a fragment shader without a twin
# is exit 3 (input) with one line naming it, nothing written.
. "$(dirname "$0")/lib/hostile.bash"
for scene in eye_in_tube_07 far_origin_06 horn_07 light_on_surface_09; do
  for renderer in cpu plain; do
    "$SHEEN" render "$SHEEN_SOURCE/scenes/stress/$scene.json" --renderer $renderer --set image.width=48 \
      --set image.height=32 -o "$WORK/${scene}_$renderer.exr" >/dev/null || fail "$scene: --renderer $renderer failed"
  done
  cmp -s "$WORK/${scene}_cpu.exr" "$WORK/${scene}_plain.exr" || fail "$scene: the plain path's picture differs"
done
expect_exit 3 "$SHEEN" render "$SHEEN_SOURCE/scenes/tasks/00_red.json" --renderer plain \
  --set shaders.fragment=no_such_twin.frag -o "$WORK/none.png"
expect_output "no_such_twin.frag"
[ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
expect_no_file "$WORK/none.png"
pass
