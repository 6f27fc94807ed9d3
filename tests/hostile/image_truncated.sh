# A truncated PNG given to `sheen diff`: exit 4 (file error), one line naming
# the file, nothing written.
. "$(dirname "$0")/lib/hostile.bash"
"$SHEEN" render "$SHEEN_SOURCE/scenes/tasks/00_red.json" --renderer cpu --set image.width=32 --set image.height=24 -o "$WORK/a.png" >/dev/null
head -c 100 "$WORK/a.png" >"$WORK/truncated.png"
expect_exit 4 "$SHEEN" diff "$WORK/a.png" "$WORK/truncated.png"
expect_output "truncated.png"
[ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
pass
