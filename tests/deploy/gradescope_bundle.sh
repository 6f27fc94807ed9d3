# sheen autograder's bundle, run the way Gradescope runs it: the bundle's
# contents in ROOT/source (as Gradescope unpacks the zip into
# /autograder/source), the student's upload in ROOT/submission, results in
# ROOT/results (run_autograder with AUTOGRADER_ROOT=ROOT). Three uploads: the
# reference in a zip's extra folder with a name in the wrong case, a broken
# one (files at top level, task 2 without ambient, task 3 does not compile), an empty one. Each
# results.json must keep Gradescope's documented schema
# (gradescope_results.py). setup.sh is checked by shellcheck and a dry run
# for Ubuntu 22.04 and Debian 12 (no Ubuntu root can be made here).
set -euo pipefail
: "${SHEEN:?}" "${SHEEN_SOURCE:?}" "${WORK:?}"
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
check_results() { python3 "$SHEEN_SOURCE/tests/deploy/gradescope_results.py" "$@" || fail "results: $1"; }

"$SHEEN" autograder --out bundle >autograder.out || fail "sheen autograder: $(cat autograder.out)"
for f in setup.sh run_autograder; do [ -x "bundle/$f" ] || fail "bundle/$f missing or not executable"; done
for f in CMakeLists.txt harness glsl/torus.vert golden scenes/grading rubric/cs354.json; do
  [ -e "bundle/sheen/$f" ] || fail "bundle/sheen/$f missing"
done
"$SHEEN" autograder --out bundle >again.out 2>&1 && fail "a second bundle over a full folder was written"
grep -q "exists and is not an empty folder" again.out || fail "no clear error: $(cat again.out)"
if command -v shellcheck >/dev/null; then
  shellcheck bundle/setup.sh bundle/run_autograder || fail "shellcheck"
fi
SHEEN_SETUP_DRY_RUN=1 SHEEN_SETUP_OS=ubuntu:22.04 bash bundle/setup.sh >dry-ubuntu.out || fail "dry run (Ubuntu 22.04)"
grep -q "^+ .*apt-get install .*g++-12" dry-ubuntu.out || fail "Ubuntu 22.04: no g++-12"
grep -q "^+ python3 -m pip install --quiet cmake>=3.25" dry-ubuntu.out || fail "Ubuntu 22.04: no CMake from PyPI"
grep -q "^+ cmake --install /tmp/sheen-deps/OpenEXR/build" dry-ubuntu.out || fail "Ubuntu 22.04: no OpenEXR 3"
SHEEN_SETUP_DRY_RUN=1 SHEEN_SETUP_OS=debian:12 bash bundle/setup.sh >dry-debian.out || fail "dry run (Debian 12)"
grep -q "^+ .*apt-get install .*libopenexr-dev" dry-debian.out || fail "Debian 12: no libopenexr-dev"
grep -q "^+ cmake --build $WORK/bundle/sheen/build --target sheen" dry-debian.out || fail "no build of sheen"

# ROOT as /autograder: source (the unpacked bundle), submission, results.
autograder() {  # NAME: runs the bundle's run_autograder on root-NAME
  AUTOGRADER_ROOT="$WORK/root-$1" SHEEN="$SHEEN" bash "$WORK/root-$1/source/run_autograder" \
    >"$1.out" 2>&1 || fail "run_autograder ($1): $(tail -3 "$1.out")"
}
new_root() {
  mkdir -p "root-$1/submission" "root-$1/results"
  cp -r bundle "root-$1/source"
}

new_root reference
mkdir -p root-reference/submission/hw3-shaders/glsl
cp "$SHEEN_SOURCE"/glsl/* root-reference/submission/hw3-shaders/glsl/
mv root-reference/submission/hw3-shaders/glsl/torus.vert root-reference/submission/hw3-shaders/glsl/Torus.VERT
mkdir -p root-reference/submission/__MACOSX && echo junk >root-reference/submission/__MACOSX/torus.vert
autograder reference
grep -q "using hw3-shaders/glsl/Torus.VERT as torus.vert" reference.out || fail "the wrong-case file was not used"
check_results root-reference/results/results.json --score 100 --tests 10

new_root broken  # files at top level; task 2 without ambient (pictures), task 3 does not compile
cp "$SHEEN_SOURCE"/glsl/* root-broken/submission/
cp "$SHEEN_SOURCE"/tests/submissions/no_ambient/02_diffuse.frag root-broken/submission/
echo 'this is not GLSL' >>root-broken/submission/03_bump_diffuse.frag
autograder broken
check_results root-broken/results/results.json --score 84 --tests 10 --pictures
python3 - root-broken/results/results.json <<'PY' || fail "tasks 2 and 3 of the broken upload"
import json, sys
doc = json.load(open(sys.argv[1]))
t2, t3 = doc["tests"][2], doc["tests"][3]
assert t2["score"] == 4 and "deduction 6 (major)" in t2["output"], t2
assert t3["score"] == 0 and "compile-error" in t3["output"] and t3["visibility"] == "visible", t3
assert "<h3>Task 2: " in doc["output"], "no pictures of task 2"
PY

new_root empty
echo "I could not get it to work" >root-empty/submission/README.txt
autograder empty
check_results root-empty/results/results.json --score 0 --tests 0
grep -q "No shader files found" root-empty/results/results.json || fail "the empty upload is not explained"
echo "PASS: gradescope_bundle"
