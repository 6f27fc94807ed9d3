# The grader cannot save (docs/reliability.md, "No wrong grade"): a file-size
# limit the task child's first picture exceeds, one that only report.html
# exceeds (single and many submissions), and an --out that is a file. Each
# is exit 7 with one line, and no file claiming a score is left.
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade.bash"
one_task_submission sub
one_task_submission sub2
score_files=(out/grade.json out/report.html result.json results.json out/grades.json out/grades.csv
             out/sub/grade.json out/sub/report.html out/sub2/grade.json)
expect_no_scores() {
  local f
  for f in "${score_files[@]}"; do expect_no_file "$f"; done
}

# Only stderr is checked (stdout has the table of tasks as they finish).
# 1 KiB: the child cannot save task 0's first picture (about 3 KB).
expect_exit 7 bash -c 'ulimit -f 1; exec "$0" grade sub --out out --json result.json --gradescope results.json >/dev/null' "$SHEEN"
expect_one_line
expect_output "task 0: the grader could not save its results: .*images/.*png"
expect_no_scores

# 64 KiB: the pictures and grade.json (13 KB) fit, report.html (460 KB) does not.
expect_exit 7 bash -c 'ulimit -f 64; exec "$0" grade sub --out out --json result.json --gradescope results.json >/dev/null' "$SHEEN"
expect_one_line
expect_output "report.html"
expect_file out/images
expect_no_scores
expect_exit 7 bash -c 'ulimit -f 64; exec "$0" grade sub sub2 --jobs 2 --out out >/dev/null' "$SHEEN"
expect_one_line
expect_output "report.html"
expect_no_scores

# --out names a file: refused before anything is graded, the file untouched.
echo "precious" >file
expect_exit 7 bash -c 'exec "$0" grade sub --out file >/dev/null' "$SHEEN"
expect_one_line
expect_output "file"
[ "$(cat file)" = precious ] || fail "--out file was changed"
pass
