#!/usr/bin/env bash
# Grades a folder of submissions (one folder per student, each holding the
# glsl/ files) as a Slurm job array, then merges the shards in a job that
# starts once every array task succeeded (--dependency=afterok).
# docs/deploy.md, "Slurm".
#
#   examples/slurm/grade-course.sbatch SUBMISSIONS OUT [TASKS]
#
# run on a login node: writes OUT/submissions.txt (the list, in one order for
# every task), submits TASKS array tasks (default 8) of this script and the
# merge job, and prints the two job ids. The merged CSV and JSON land in
# OUT/merged/ (grades.csv, grades.json); the per-submission results in
# OUT/shards/I/NAME/. The sheen binary: $SHEEN (default: sheen on PATH).
# Extra sbatch options (partition, time, account): $SHEEN_SBATCH_OPTIONS.
#SBATCH --job-name=sheen-grade
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
set -euo pipefail

grade_shard() {  # in an array task: this task's shard of the list
  local out=$1 list=()
  mapfile -t list <"$out/submissions.txt"
  "$SHEEN" grade "${list[@]}" --shard auto --jobs "${SLURM_CPUS_PER_TASK:-1}" \
    --out "$out/shards/$SLURM_ARRAY_TASK_ID" --junit "$out/shards/$SLURM_ARRAY_TASK_ID/junit.xml"
}

merge_shards() {  # in the dependent job
  local out=$1
  "$SHEEN" grade --merge "$out"/shards/* --out "$out/merged"
}

submit() {  # on the login node
  local submissions=$1 out=$2 tasks=${3:-8}
  [ -d "$submissions" ] || { echo "grade-course: $submissions: not a folder" >&2; exit 3; }
  mkdir -p "$out/shards" "$out/logs"
  out=$(cd "$out" && pwd)
  # One list for every task (LC_ALL=C: the same order whatever a node's locale).
  find "$(cd "$submissions" && pwd)" -mindepth 1 -maxdepth 1 -type d | LC_ALL=C sort >"$out/submissions.txt"
  [ -s "$out/submissions.txt" ] || { echo "grade-course: $submissions: no submission folders" >&2; exit 3; }
  local sheen
  sheen=$(command -v "$SHEEN") || { echo "grade-course: $SHEEN: not found (set SHEEN)" >&2; exit 3; }
  local common=(--parsable --chdir="$out" --export="ALL,SHEEN=$sheen,SHEEN_OUT=$out")
  local array merge
  # shellcheck disable=SC2086  # the extra options are words on purpose
  array=$(sbatch "${common[@]}" ${SHEEN_SBATCH_OPTIONS:-} --array="1-$tasks" \
    --output="$out/logs/grade-%a.out" "$0")
  # shellcheck disable=SC2086
  merge=$(sbatch "${common[@]}" ${SHEEN_SBATCH_OPTIONS:-} --dependency="afterok:${array%%;*}" --kill-on-invalid-dep=yes \
    --cpus-per-task=1 --job-name=sheen-merge --output="$out/logs/merge.out" --export="ALL,SHEEN=$sheen,SHEEN_OUT=$out,SHEEN_MERGE=1" "$0")
  echo "array job ${array%%;*} ($tasks tasks), merge job ${merge%%;*}: results in $out/merged/grades.csv"
}

SHEEN=${SHEEN:-sheen}
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  grade_shard "$SHEEN_OUT"
elif [ -n "${SHEEN_MERGE:-}" ]; then
  merge_shards "$SHEEN_OUT"
else
  [ $# -ge 2 ] || { echo "usage: $0 SUBMISSIONS OUT [TASKS]" >&2; exit 2; }
  submit "$@"
fi
