# --timeout must be a finite number of CPU seconds in (0, 3600]; --memory a
# number of bytes; a budget too small for --jobs children is refused. Each is
# exit 2 with one line naming the option, before anything is graded.
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade.bash"
one_task_submission sub
for t in nan inf 1e10 -1 0 3601 abc ""; do
  expect_exit 2 "$SHEEN" grade sub --out out --timeout "$t"
  expect_one_line
  expect_output "^sheen: --timeout: '$t'"
done
for m in 0 abc 1.5G 8T; do
  expect_exit 2 "$SHEEN" grade sub --out out --memory "$m"
  expect_one_line
  expect_output "^sheen: --memory: '$m'"
done
expect_exit 2 "$SHEEN" grade sub sub --out out --memory 2G --jobs 4
expect_one_line
expect_output "^sheen: --jobs 4: .*below the [0-9]+ MiB a task needs; use --jobs [0-9]+ or fewer"
expect_no_file out
pass
