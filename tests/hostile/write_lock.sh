# Two gradings into one --out: the second is refused at once (exit 7, one
# line naming the folder) and writes nothing; once the first is done, it runs.
# First this shell holds the lock (flock(1)), then a real grading does.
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

# A real grading holds the lock to its end: this one blocks writing --json
# into a FIFO nobody reads yet, and a second grading meanwhile is refused.
first=
trap '[ -z "$first" ] || kill "$first" 2>/dev/null || true' EXIT
mkfifo "$WORK/result.fifo"
"$SHEEN" grade "$WORK/empty" --out "$WORK/out" --json "$WORK/result.fifo" >"$WORK/first.out" 2>&1 &
first=$!
for i in $(seq 100); do [ "$(cat "$WORK/out/.sheen-lock")" = "$first" ] && break; sleep 0.05; done
[ "$(cat "$WORK/out/.sheen-lock")" = "$first" ] || fail "the first grading did not take the lock"
expect_exit 7 "$SHEEN" grade "$WORK/empty" --out "$WORK/out"
expect_output "^sheen: $WORK/out: another sheen grade \(pid $first\) is writing here"
timeout 10 cat "$WORK/result.fifo" >"$WORK/result.json" || fail "the first grading wrote no --json"
got=0
wait "$first" || got=$?
first=
[ "$got" -eq 1 ] || fail "the first grading: exit $got, want 1: $(tail -3 "$WORK/first.out")"
grep -q '"submission": "empty"' "$WORK/result.json" || fail "the FIFO's reader got no result"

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
