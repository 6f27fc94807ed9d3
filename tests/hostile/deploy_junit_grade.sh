# sheen grade --junit over hostile student text: a folder name and a
# compile log (#error) full of XML markup, control characters and invalid
# UTF-8 still give JUnit XML that xmllint accepts under tests/report/junit.xsd,
# with the text escaped, the control characters gone, and a testcase per task
# and per task-scene.
. "$(dirname "$0")/lib/hostile.bash"
command -v xmllint >/dev/null || fail "xmllint missing (scripts/setup installs libxml2-utils)"
sub='a&b<"c">'
mkdir "$sub"  # cheap: task 0 renders, task 2 does not compile, the others are missing files
cp "$SHEEN_SOURCE"/glsl/torus.vert "$SHEEN_SOURCE"/glsl/00_red.frag "$sub"/
printf '#error x&y <z> "q" ]]> \033[2J \001\302\205 \377\376 end\nvoid main() { gl_FragColor = vec4(1.0); }\n' \
  >"$sub/02_diffuse.frag"
expect_exit 1 "$SHEEN" grade "$sub" --out out --junit grade.xml
xmllint --noout --schema "$SHEEN_SOURCE/tests/report/junit.xsd" grade.xml 2>xmllint.out || fail "schema: $(cat xmllint.out)"
scenes=$(ls "$SHEEN_SOURCE"/scenes/grading/*.json | wc -l)
# Every task and scene is a case; all but task 0's fail (not judged: compile-error, missing-file).
python3 "$SHEEN_SOURCE/tests/report/check_junit.py" grade.xml --cases $((10 + scenes)) --failing $((9 + scenes - 4))
grep -q '<testsuite name="a&amp;b&lt;&quot;c&quot;&gt;"' grade.xml || fail "the folder name is not escaped"
grep -q '<failure type="compile-error"' grade.xml || fail "no compile-error failure"
grep -q '<failure type="missing-file"' grade.xml || fail "no missing-file failure"
grep -q '<testcase classname="grade.a&amp;b&lt;&quot;c&quot;&gt;.task0" name="00_red_[a-z_]*" time="[0-9.]*"/>' grade.xml ||
  fail "task 0's scenes are not plain passes"
grep -q 'x&amp;y &lt;z&gt; &quot;q&quot; ]]&gt;' grade.xml || fail "the #error text is not there, escaped"
python3 - grade.xml <<'PY' || fail "control characters left"
import sys
text = open(sys.argv[1], encoding="utf-8").read()  # invalid UTF-8 would raise
bad = [c for c in text if (ord(c) < 0x20 and c not in "\t\n") or 0x7f <= ord(c) <= 0x9f]
sys.exit(1 if bad else 0)
PY
pass
