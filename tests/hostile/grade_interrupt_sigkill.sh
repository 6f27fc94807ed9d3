# `kill -9` of `sheen grade --jobs 2` while two task children run: the
# children die with it (PR_SET_PDEATHSIG), nothing claiming a score is left.
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade.bash"
endless_submission slow1
endless_submission slow2
interrupt_when_running KILL 137 "$WORK/slow1 $WORK/slow2" \
  "$SHEEN" grade slow1 slow2 --jobs 2 --timeout 60 --out "$WORK/out"
expect_no_process "grade-task.*$WORK"
expect_no_file out/grades.json
expect_no_file out/grades.csv
expect_no_file out/slow1/grade.json
pass
