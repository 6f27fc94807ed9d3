# examples/github-classroom/: the workflow's structure (tests/deploy/github_workflow.py:
# GitHub's syntax rules and the reporter's conventions; actionlint when it is
# installed), then its run: steps run here in order, as the runner runs them
# (bash -eo pipefail, GITHUB_STEP_SUMMARY and GITHUB_OUTPUT files), on a
# student repository whose glsl/ passes task 0 only: the summary must hold
# the table, the reporter's input must add up to sheen's score, the
# artifact's files must exist.
set -euo pipefail
: "${SHEEN:?}" "${SHEEN_SOURCE:?}" "${WORK:?}"
rm -rf "$WORK" && mkdir -p "$WORK/repo/glsl" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
workflow="$SHEEN_SOURCE/examples/github-classroom/.github/workflows/classroom.yml"
python3 "$SHEEN_SOURCE/tests/deploy/github_workflow.py" "$workflow" steps || fail "workflow structure"
if command -v actionlint >/dev/null; then actionlint "$workflow" || fail "actionlint"; fi

# The student's repository, and sheen where the checkout step puts it.
cp "$SHEEN_SOURCE"/glsl/torus.vert "$SHEEN_SOURCE"/glsl/00_red.frag repo/glsl/
printf '#error a | b <b>bold</b> *x*\nvoid main() { gl_FragColor = vec4(1.0); }\n' >repo/glsl/02_diffuse.frag
ln -s "$SHEEN_SOURCE" repo/sheen
export GITHUB_STEP_SUMMARY="$WORK/summary.md" GITHUB_OUTPUT="$WORK/output"
: >"$GITHUB_STEP_SUMMARY" && : >"$GITHUB_OUTPUT"
export SHEEN  # the job's env gives sheen/build/sheen; here the binary under test
ran=0
for script in steps/*.sh; do
  grep -q '^# Build sheen$' "$script" && continue  # scripts/setup: the build under test is used instead
  (cd repo && bash --noprofile --norc -eo pipefail "$WORK/$script") >"$script.out" 2>&1 ||
    fail "step $(head -1 "$script"): $(tail -3 "$script.out")"
  ran=$((ran + 1))
done
[ "$ran" -eq 2 ] || fail "ran $ran run: steps, want 2 (Grade, Score)"
grep -q '^## sheen grade: glsl: 10.0 / 100$' summary.md || fail "summary heading: $(head -1 summary.md)"
grep -Fq '#error a \| b &lt;b&gt;bold&lt;/b&gt; \*x\*' summary.md || fail "task 2's row, escaped: $(grep '^| 2 ' summary.md)"
grep -q '^| 2 | 02_diffuse.frag | compile-error | 0.0 | ' summary.md || fail "task 2's row: $(grep '^| 2 ' summary.md)"
[ "$(grep -c '^| [0-9] |' summary.md)" -eq 10 ] || fail "not 10 task rows"
for f in repo/out/grade/report.html repo/out/junit.xml; do [ -s "$f" ] || fail "artifact $f missing"; done
# As autograding-grading-reporter reads it: env SHEEN_RESULTS = the step output.
python3 - "$GITHUB_OUTPUT" repo/out/grade/grade.json <<'PY' || fail "reporter input"
import base64, json, sys
line = [l for l in open(sys.argv[1]) if l.startswith("result=")][-1]
result = json.loads(base64.b64decode(line[len("result="):]))
grade = json.load(open(sys.argv[2]))
total = sum(t["score"] for t in result["tests"])
assert result["max_score"] == 100 and len(result["tests"]) == 10, result
assert abs(total - grade["score"]) < 1e-9 and total == 10, (total, grade["score"])
assert result["status"] == "fail" and result["tests"][0]["status"] == "pass", result
PY
echo "PASS: github_classroom"
