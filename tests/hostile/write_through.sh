# Outputs that are not regular files are written through as they are, never
# replaced: a symlink stays a link (its target gets the picture), a FIFO stays
# a FIFO (its reader gets the picture), --json /dev/stdout goes to stdout, and
# --gradescope /dev/full is exit 7 naming it.
. "$(dirname "$0")/lib/hostile.bash"
scene="$SHEEN_SOURCE/scenes/tasks/00_red.json"
small=(--renderer cpu --set image.width=32 --set image.height=24)
reader=
trap '[ -z "$reader" ] || kill "$reader" 2>/dev/null || true' EXIT

mkdir -p "$WORK/real"
ln -s real/target.png "$WORK/link.png"
expect_exit 0 "$SHEEN" render "$scene" "${small[@]}" -o "$WORK/link.png"
[ -L "$WORK/link.png" ] || fail "link.png was replaced: $(ls -l "$WORK/link.png")"
[ "$(head -c 4 "$WORK/real/target.png" | tail -c 3)" = PNG ] || fail "real/target.png is not a PNG"

mkfifo "$WORK/fifo.png"
timeout 10 cat "$WORK/fifo.png" >"$WORK/from_fifo.png" &
reader=$!
expect_exit 0 "$SHEEN" render "$scene" "${small[@]}" -o "$WORK/fifo.png"
wait "$reader" || fail "the FIFO's reader got nothing within 10 s"
reader=
[ -p "$WORK/fifo.png" ] || fail "fifo.png is no longer a FIFO: $(ls -l "$WORK/fifo.png")"
cmp -s "$WORK/from_fifo.png" "$WORK/real/target.png" || fail "the FIFO's reader did not get the picture"

# A submission with no shader files: every task missing-file, no child runs.
mkdir -p "$WORK/empty" && echo "not a shader" >"$WORK/empty/README"
got=0
"$SHEEN" grade "$WORK/empty" --out "$WORK/out" --json /dev/stdout | cat >"$WORK/stdout.txt" || got=$?
[ "$got" -eq 1 ] || fail "exit $got, want 1: grade --json /dev/stdout"
[ "$(head -c 7 "$WORK/stdout.txt")" = grading ] || fail "the table does not come first: $(head -3 "$WORK/stdout.txt")"
grep -q '"submission": "empty"' "$WORK/stdout.txt" || fail "--json /dev/stdout printed no result"
# Through a link first: run as root, a sheen that renames over its output
# replaces the test's link here, not the machine's /dev/full.
ln -s /dev/full "$WORK/full.json"
expect_exit 7 "$SHEEN" grade "$WORK/empty" --out "$WORK/out" --gradescope "$WORK/full.json"
[ -L "$WORK/full.json" ] || fail "full.json (a link to /dev/full) was replaced"
expect_exit 7 "$SHEEN" grade "$WORK/empty" --out "$WORK/out" --gradescope /dev/full
expect_output "^sheen: /dev/full: cannot write: No space left on device"
[ -c /dev/full ] || fail "/dev/full is no longer a device"
pass
