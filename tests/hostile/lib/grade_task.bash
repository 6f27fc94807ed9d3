# Helpers for the shader_* cases (sourced after hostile.bash): one task of
# `sheen grade` in its child, `sheen grade-task`, on one grading scene; its
# JSON line in $WORK/task.json.

# grade_one_task TASK VERT FRAG SCENE_NAME: exit 0 and one JSON result.
grade_one_task() {
  expect_exit 0 "$SHEEN" grade-task --task "$1" --vert "$2" --frag "$3" --golden "$SHEEN_SOURCE/golden" \
    --scenes-root "$SHEEN_SOURCE/scenes" "$SHEEN_SOURCE/scenes/grading/$4.json"
  grep '^{' "$WORK/last.out" >"$WORK/task.json" || fail "no JSON result: $(tail -1 "$WORK/last.out")"
}

# expect_json TEXT: the result holds TEXT exactly (a "key":value pair).
expect_json() {
  grep -qF -- "$1" "$WORK/task.json" || { head -c 600 "$WORK/task.json" >&2; fail "result lacks $1"; }
}
