# The run's memory is a budget shared by the children that run at once:
# --memory 2F --jobs 2 gives each task child RLIMIT_AS = F, the floor a task
# needs (512 MiB + 32 MiB per CPU). Under it the reference's tasks 8 and 9
# (cube maps, the largest) still pass, and a preprocessor bomb (2^40 tokens)
# ends its own task, never the run.
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade.bash"
cpus=$(nproc)
[ "$cpus" -gt 32 ] && cpus=32
floor_mib=$((512 + 32 * cpus))
mkdir -p heavy
cp "$SHEEN_SOURCE"/glsl/torus.vert "$SHEEN_SOURCE"/glsl/08_*.frag "$SHEEN_SOURCE"/glsl/09_*.frag heavy/
{
  echo "#define A0 1.0"
  for i in $(seq 1 40); do echo "#define A$i A$((i - 1)) + A$((i - 1))"; done
  echo "void main() { gl_FragColor = vec4(A40, 0.0, 0.0, 1.0); }"
} >bomb.frag
one_task_submission bomb bomb.frag
expect_exit 0 "$SHEEN" grade heavy bomb --jobs 2 --memory "$((2 * floor_mib))M" --out out
jq -e --argjson bytes "$((floor_mib << 20))" '[.submissions[].grade.limits.memory_bytes] == [$bytes, $bytes]' \
  out/grades.json >/dev/null || fail "limits: $(jq -c '[.submissions[].grade.limits]' out/grades.json)"
jq -e '.submissions[0].grade.tasks[8].status == "pass" and .submissions[0].grade.tasks[9].status == "pass"' \
  out/grades.json >/dev/null || fail "heavy: $(jq -c '[.submissions[0].grade.tasks[] | .status]' out/grades.json)"
jq -e '.submissions[1].grade.tasks[0].status | IN("crash", "compile-error")' out/grades.json >/dev/null ||
  fail "bomb: $(jq -c '.submissions[1].grade.tasks[0] | {status, reason}' out/grades.json)"
pass
