# Helpers of the grade_* cases (sourced after lib/hostile.bash).

# one_task_submission DIR [FRAG_FILE]: torus.vert and 00_red.frag (the
# reference's, or FRAG_FILE) only; the other nine tasks are missing-file,
# graded at once without a child process.
one_task_submission() {
  mkdir -p "$1"
  cp "$SHEEN_SOURCE/glsl/torus.vert" "$1/"
  cp "${2:-$SHEEN_SOURCE/glsl/00_red.frag}" "$1/00_red.frag"
}

# endless_submission DIR: task 0's shader never ends (a child that runs until
# it is killed).
endless_submission() {
  cat >"$WORK/endless.frag" <<'GLSL'
uniform float sheenNever;
void main()
{
  float s = 0.0;
  for (float i = 0.0; i >= 0.0 || sheenNever > 2.0; i += 1.0)
    s = fract(s + i * 0.001);
  gl_FragColor = vec4(1.0, s, 0.0, 1.0);
}
GLSL
  one_task_submission "$1" "$WORK/endless.frag"
}

# The task children this case started: their command lines name $WORK.
task_children() { pgrep -f -- "grade-task.*$WORK" || true; }

# wait_for_task_child PATTERN: until a task child whose command line matches
# PATTERN runs (at most 60 s).
wait_for_task_child() {
  local i
  for i in $(seq 600); do
    pgrep -f -- "grade-task.*$1" >/dev/null && return 0
    sleep 0.1
  done
  fail "no task child matching /$1/ started"
}

# On exit: kills, by id, any task child this case left (after a failure).
kill_left_children() {
  local p
  for p in $(task_children); do kill -KILL "$p" 2>/dev/null || true; done
}
trap kill_left_children EXIT

# expect_one_line: the last expect_exit's output is exactly one line.
expect_one_line() {
  [ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "not one line: $(head -c 2000 "$WORK/last.out")"
}

# interrupt_when_running SIGNAL WANT "PATTERN..." CMD...: starts CMD in the
# background (stdout and stderr to $WORK/stdout.txt, stderr.txt), waits until
# a task child matching each pattern runs, sends SIGNAL to CMD and requires
# exit status WANT. Job control (set -m) gives CMD its own process group, so
# SIGINT is not ignored as it is for a script's background job.
interrupt_when_running() {
  local signal=$1 want=$2 patterns=$3 parent p got=0
  shift 3
  set -m
  "$@" >"$WORK/stdout.txt" 2>"$WORK/stderr.txt" &
  parent=$!
  for p in $patterns; do wait_for_task_child "$p"; done
  kill "-$signal" "$parent"
  wait "$parent" || got=$?
  [ "$got" -eq "$want" ] || fail "exit $got after SIG$signal, want $want: $(cat "$WORK/stderr.txt")"
}
