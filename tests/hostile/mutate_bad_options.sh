# sheen mutate with a task or operator that does not exist, or an --out that
# is a file: exit 2 (usage) or 7 (output), one line naming what is wrong,
# before any rendering, and nothing written.
. "$(dirname "$0")/lib/hostile.bash"
expect_exit 2 "$SHEEN" mutate --tasks 99 --out "$WORK/out"
expect_output "^sheen: --tasks 99: no such task"
[ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
expect_exit 2 "$SHEEN" mutate --operators swap_everything --out "$WORK/out"
expect_output "^sheen: --operators swap_everything: no such operator"
[ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
expect_no_file "$WORK/out"
: >"$WORK/a_file"
expect_exit 7 "$SHEEN" mutate --tasks 00 --out "$WORK/a_file"
expect_output "a_file"
[ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
[ ! -s "$WORK/a_file" ] || fail "a_file was written"
pass
