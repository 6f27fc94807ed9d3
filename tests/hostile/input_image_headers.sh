# Images whose headers claim more pixels than util/input_limits.h allows: a
# decodable 16384 x 16384 PNG (261 KB) and a 10 KB EXR header claiming
# 20000 x 20000. Each is refused from its header under a 1 GiB address-space
# limit (decoding them takes 1.3 GB and 4.8 GB): `diff` exit 4 (idiff's file
# error), `render` with the PNG as a texture exit 3, one line naming the file
# and the limit.
. "$(dirname "$0")/lib/hostile.bash"
make_image() { python3 "$SHEEN_SOURCE/tests/hostile/lib/hostile_images.py" "$@" || fail "cannot make $*"; }
make_image png 16384 16384 "$WORK/huge.png"
make_image exr 20000 20000 "$WORK/huge.exr"
"$SHEEN" render --renderer cpu --set image.width=16 --set image.height=16 -o "$WORK/small.png" >/dev/null
limited() { (ulimit -v 1048576 && exec timeout 20 "$@"); }
one_line() { [ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "not one line: $(head -c 500 "$WORK/last.out")"; }

expect_exit 4 limited "$SHEEN" diff "$WORK/small.png" "$WORK/huge.png"
expect_output "huge.png: cannot read image: 16384 x 16384 pixels: wider than the limit of 8192"
one_line
expect_exit 4 limited "$SHEEN" diff "$WORK/huge.exr" "$WORK/small.png"
expect_output "huge.exr: cannot read image: .*8192"
one_line
expect_exit 3 limited "$SHEEN" render "$SHEEN_SOURCE/scenes/tasks/01_decal.json" --renderer cpu \
  --set image.width=16 --set image.height=16 \
  --set "textures.decal=$WORK/huge.png" -o "$WORK/out.png"
expect_output "huge.png: cannot read image: .*limit of 8192"
one_line
expect_no_file "$WORK/out.png"
pass
