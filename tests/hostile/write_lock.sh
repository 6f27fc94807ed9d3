# Two gradings into one --out: the second is refused at once (exit 7, one
# line naming the folder) and writes nothing; once the first is done, it runs.
# The first is this shell holding the lock, as a running grade does.
. "$(dirname "$0")/lib/hostile.bash"
mkdir -p "$WORK/empty" "$WORK/other" "$WORK/out" "$WORK/root"
echo "not a shader" >"$WORK/empty/README"
echo "not a shader" >"$WORK/other/README"
exec 9>>"$WORK/out/.sheen-lock"
flock -n 9 || fail "cannot take the lock for the test"
expect_exit 7 "$SHEEN" grade "$WORK/empty" --out "$WORK/out"
expect_output "^sheen: $WORK/out: another sheen grade .*is writing here"
[ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
expect_no_file "$WORK/out/grade.json"
exec 9>&-
expect_exit 1 "$SHEEN" grade "$WORK/empty" --out "$WORK/out"
expect_file "$WORK/out/grade.json"

# Many submissions and --merge lock their ROOT.
expect_exit 0 "$SHEEN" grade "$WORK/empty" "$WORK/other" --out "$WORK/shard"
exec 9>>"$WORK/root/.sheen-lock"
flock -n 9 || fail "cannot take the lock for the test"
expect_exit 7 "$SHEEN" grade "$WORK/empty" "$WORK/other" --out "$WORK/root"
expect_output "^sheen: $WORK/root: another sheen grade"
expect_no_file "$WORK/root/grades.csv"
expect_exit 7 "$SHEEN" grade --merge "$WORK/shard" --out "$WORK/root"
expect_no_file "$WORK/root/grades.csv"
exec 9>&-
pass
