# SIGINT to `sheen grade --jobs 2` while two task children run: both are
# killed, the finished submission's results are written, grades.json says
# the run was interrupted and which positions were not graded, the CSV has
# only the finished row, one line on stderr, exit 130. Then SIGTERM to one
# submission: exit 143, nothing claiming a score written.
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade.bash"
mkdir -p done && echo "no shaders here" >done/README  # every task missing-file: graded at once
endless_submission slow1
endless_submission slow2
interrupt_when_running INT 130 "$WORK/slow1 $WORK/slow2" \
  "$SHEEN" grade done slow1 slow2 --jobs 2 --timeout 60 --out "$WORK/out"
expect_no_process "grade-task.*$WORK"
[ "$(wc -l <stderr.txt)" -eq 1 ] || fail "stderr not one line: $(cat stderr.txt)"
grep -q "interrupted by SIGINT: 1 of 3 submissions graded, 2 not" stderr.txt || fail "stderr: $(cat stderr.txt)"
jq -e '.interrupted == true and .signal == "SIGINT" and .not_graded == [2, 3] and
       ([.submissions[].position] == [1]) and .total == 3' out/grades.json >/dev/null ||
  fail "grades.json: $(cat out/grades.json)"
[ "$(wc -l <out/grades.csv)" -eq 2 ] || fail "CSV: $(cat out/grades.csv)"
grep -q "^done,0.00," out/grades.csv || fail "CSV row: $(cat out/grades.csv)"
expect_file out/done/grade.json
expect_no_file out/slow1/grade.json
expect_no_file out/slow2/report.html
# A merge refuses the interrupted shard.
expect_exit 3 "$SHEEN" grade --merge out --out merged
expect_output "interrupted"
expect_no_file merged/grades.csv

interrupt_when_running TERM 143 "$WORK/slow1" \
  "$SHEEN" grade slow1 --timeout 60 --out "$WORK/single" --gradescope "$WORK/results.json"
expect_no_process "grade-task.*$WORK"
grep -q "interrupted by SIGTERM" stderr.txt || fail "stderr: $(cat stderr.txt)"
expect_no_file single/grade.json
expect_no_file single/report.html
expect_no_file results.json
pass
