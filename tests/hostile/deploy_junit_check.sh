# sheen check --junit: one testcase per scene, valid under the JUnit schema
# Jenkins and GitLab read (tests/report/junit.xsd, xmllint), counts that add
# up, a FAIL with its metrics and its mask and diff images as attachments.
. "$(dirname "$0")/lib/hostile.bash"
command -v xmllint >/dev/null || fail "xmllint missing (scripts/setup installs libxml2-utils)"
schema="$SHEEN_SOURCE/tests/report/junit.xsd"
mkdir -p golden/tasks
cp "$SHEEN_SOURCE"/golden/tasks/00_red.* golden/tasks/
cp "$SHEEN_SOURCE"/golden/tasks/02_diffuse.json golden/tasks/
cp "$SHEEN_SOURCE"/golden/tasks/01_decal.png golden/tasks/02_diffuse.png  # the wrong picture: a FAIL
expect_exit 1 "$SHEEN" check "$SHEEN_SOURCE"/scenes/tasks/00_red.json "$SHEEN_SOURCE"/scenes/tasks/02_diffuse.json \
  --golden golden --out out --junit check.xml
xmllint --noout --schema "$schema" check.xml 2>xmllint.out || fail "schema: $(cat xmllint.out)"
python3 "$SHEEN_SOURCE/tests/report/check_junit.py" check.xml --cases 2 --failing 1
grep -q 'classname="check.tasks" name="02_diffuse"' check.xml || fail "no testcase for tasks/02_diffuse"
grep -Eq '<failure type="FAIL" message="FAIL max [0-9.]+ [^"]*failing [0-9]+' check.xml || fail "the failure does not give the metrics"
grep -q '\[\[ATTACHMENT|out/tasks/02_diffuse/mask.png\]\]' check.xml || fail "no mask attachment"
grep -q '\[\[ATTACHMENT|out/tasks/02_diffuse/diff.png\]\]' check.xml || fail "no diff attachment"
grep -q '<testcase classname="check.tasks" name="00_red" time="[0-9.]*"/>' check.xml || fail "00_red is not a plain pass"
# Written through write_file_atomic: no temporary file is left beside it.
[ -z "$(find . -maxdepth 1 -name '.check.xml.tmp-*')" ] || fail "temporary file left"
pass
