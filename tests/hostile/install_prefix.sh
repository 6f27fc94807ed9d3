# An installed sheen finds its data in its own prefix, even moved elsewhere:
# `cmake --install` into a temporary prefix, the prefix moved, then `sheen
# check` (scene paths relative to the data folder, and absolute ones in it)
# and `sheen grade` of the reference submission run from an unrelated working
# directory pass; the binary holds no path of the build machine's tree.
. "$(dirname "$0")/lib/hostile.bash"
build=$(dirname "$SHEEN")
cmake --install "$build" --prefix "$WORK/staged" >/dev/null
mv "$WORK/staged" "$WORK/prefix"  # the build tree's marker is of no help now
sheen="$WORK/prefix/bin/sheen"
expect_file "$WORK/prefix/share/sheen/golden/tasks/00_red.png"
expect_file "$WORK/prefix/share/sheen/rubric/cs354.json"
expect_file "$WORK/prefix/share/sheen/cmake/sheenConfig.cmake"
! strings "$sheen" | grep -F -- "$SHEEN_SOURCE" >&2 || fail "the binary names the source tree $SHEEN_SOURCE"
! strings "$sheen" | grep -F -- "$(cd "$build" && pwd)" >&2 || fail "the binary names the build tree"
mkdir -p "$WORK/elsewhere" && cd "$WORK/elsewhere"
expect_exit 0 "$sheen" check scenes/tasks/00_red.json "$WORK/prefix/share/sheen/scenes/suite/02_diffuse_grazing_jade.json" --out check
expect_output "2 scenes: 2 PASS"
reference_submission "$WORK/elsewhere/student"
expect_exit 0 "$sheen" grade student --out grade --jobs 2
expect_output "score 100.0 / 100"
python3 - "$WORK/elsewhere/grade/grade.json" <<'PY' || fail "grade.json: not a full score"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["score"] == 100.0, d["score"]
assert [t["status"] for t in d["tasks"]] == ["pass"] * 10, [t["status"] for t in d["tasks"]]
PY
pass
