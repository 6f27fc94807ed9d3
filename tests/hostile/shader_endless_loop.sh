# A fragment shader whose loop never ends: llvmpipe stops it after 65 535
# iterations, the loop counter tells, and the task is a timeout with the
# loop named, long before --timeout; no process is left.
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade_task.bash"
sub="$SHEEN_SOURCE/tests/submissions/infinite_loop"
grade_one_task 4 "$sub/torus.vert" "$sub/04_specular.frag" 04_specular_blue_custom
expect_json '"status":"timeout"'
expect_json '"reason":"loop does not end (reached 65535 iterations)"'
expect_no_process "grade-task --task 4 --vert $sub"
pass
