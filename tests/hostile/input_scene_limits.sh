# Scenes beyond util/input_limits.h: a 16384 x 16384 image (it used to die
# with std::bad_alloc, exit 70) is refused when the scene is read, under a
# 1 GiB address-space limit; a 2 MB scene file and a 900 KB `name` are
# refused with a short line, however much the file holds; a FIFO as the scene
# is refused at once. Exit 3 each, nothing written.
. "$(dirname "$0")/lib/hostile.bash"
limited() { (ulimit -v 1048576 && exec timeout 20 "$@"); }
short_line() {
  [ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "not one line"
  [ "$(wc -c <"$WORK/last.out")" -lt 300 ] || fail "$(wc -c <"$WORK/last.out") bytes of message"
}
long_text() { head -c "$1" /dev/zero | tr '\0' n; }

expect_exit 3 limited "$SHEEN" render --set image.width=16384 --set image.height=16384 -o "$WORK/out"
expect_output "^sheen: \(default scene\): image.width: 16384 is outside 1..8192$"
echo '{"image": {"width": 8192, "height": 8192}}' >"$WORK/square.json"
expect_exit 3 limited "$SHEEN" render "$WORK/square.json" --renderer cpu -o "$WORK/out"
expect_output "square.json: image: 8192 x 8192 pixels: more than the limit of 33554432 pixels"

{ printf '{"name": "'; long_text 2000000; printf '"}'; } >"$WORK/big.json"
expect_exit 3 "$SHEEN" render "$WORK/big.json" -o "$WORK/out"
expect_output "big.json: cannot read the scene: 2000012 bytes; the limit is 1 MiB"
short_line
{ printf '{"name": "'; long_text 900000; printf '"}'; } >"$WORK/name.json"
expect_exit 3 "$SHEEN" render "$WORK/name.json" -o "$WORK/out"
expect_output "name.json: name: 900000 bytes; the limit is 200$"
short_line
{ printf '{"'; long_text 900000; printf '": 1}'; } >"$WORK/key.json"
expect_exit 3 "$SHEEN" render "$WORK/key.json" -o "$WORK/out"
expect_output "key.json: nnnnnnnnn+\.\.\.: unknown key"
short_line

mkfifo "$WORK/fifo.json"
expect_exit 3 timeout 20 "$SHEEN" render "$WORK/fifo.json" -o "$WORK/out"
expect_output "fifo.json: cannot read the scene: not a regular file"
expect_no_file "$WORK/out"
pass
