# Helpers for tests/hostile/*.sh (sourced). Environment from CMake: SHEEN (the
# binary), SHEEN_SOURCE (the source tree), WORK (this case's scratch folder,
# emptied here). Every helper fails the case with one line naming what broke.
set -euo pipefail
: "${SHEEN:?}" "${SHEEN_SOURCE:?}" "${WORK:?}"
rm -rf "$WORK" && mkdir -p "$WORK"
cd "$WORK"

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_exit CODE CMD...: runs CMD (stdout and stderr to $WORK/last.out) and
# requires exit status CODE.
expect_exit() {
  local want=$1; shift
  local got=0
  "$@" >"$WORK/last.out" 2>&1 || got=$?
  [ "$got" -eq "$want" ] || { tail -5 "$WORK/last.out" >&2; fail "exit $got, want $want: $*"; }
}

# expect_output REGEX: the last expect_exit's output matches REGEX (grep -E).
expect_output() {
  grep -Eq -- "$1" "$WORK/last.out" || { tail -5 "$WORK/last.out" >&2; fail "output lacks /$1/"; }
}

expect_file() { [ -e "$1" ] || fail "missing $1"; }
expect_no_file() { [ ! -e "$1" ] || fail "must not exist: $1"; }

# expect_no_process PATTERN: no process whose command line matches PATTERN
# (pgrep -f) is left; waits up to 5 s for ones being killed to go.
expect_no_process() {
  local i
  for i in $(seq 50); do
    pgrep -f -- "$1" >/dev/null || return 0
    sleep 0.1
  done
  pgrep -af -- "$1" >&2 || true
  fail "processes left matching /$1/"
}

# files_outside DIR: every file created under $WORK outside DIR (none allowed).
files_outside() {
  find "$WORK" -newer "$WORK/.start" -type f ! -path "$1/*" ! -path "$WORK/last.out" ! -path "$WORK/.start"
}
touch "$WORK/.start"

# A copy of the reference solutions, as a student's submission folder.
reference_submission() {
  mkdir -p "$1" && cp "$SHEEN_SOURCE"/glsl/*.vert "$SHEEN_SOURCE"/glsl/*.frag "$1"/
}

pass() { echo "PASS: ${0##*/}"; }
