# --shard auto: exit 2 with one line naming the engines when none is set;
# under GNU parallel's variables (PARALLEL_SEQ, auto/N) and a Slurm array's
# it grades the shard they name (grades.json's "shard").
. "$(dirname "$0")/lib/hostile.bash"
for s in a b c; do mkdir "$s" && cp "$SHEEN_SOURCE/glsl/torus.vert" "$s/"; done  # no fragment shader: graded at once
unset SLURM_ARRAY_TASK_ID JOB_COMPLETION_INDEX PARALLEL_SEQ
expect_exit 2 "$SHEEN" grade a b c --shard auto --out none
expect_output "^sheen: --shard auto: no job array found: .*SLURM_ARRAY_TASK_ID.*JOB_COMPLETION_INDEX.*PARALLEL_SEQ"
[ "$(wc -l <last.out)" -eq 1 ] || fail "more than one line: $(cat last.out)"
expect_no_file none
expect_exit 2 env JOB_COMPLETION_INDEX=0 "$SHEEN" grade a b c --shard auto --out none
expect_output "auto/N"
shard_of() { python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["shard"]["index"], d["shard"]["count"], [s["position"] for s in d["submissions"]])' "$1"; }
expect_exit 0 env PARALLEL_SEQ=2 "$SHEEN" grade a b c --shard auto/2 --out p
[ "$(shard_of p/grades.json)" = "2 2 [2]" ] || fail "GNU parallel: $(shard_of p/grades.json)"
expect_exit 0 env SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=3 SLURM_ARRAY_TASK_STEP=1 \
  "$SHEEN" grade a b c --shard auto --out s
[ "$(shard_of s/grades.json)" = "3 3 [3]" ] || fail "Slurm: $(shard_of s/grades.json)"
pass
