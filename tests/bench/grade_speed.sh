#!/usr/bin/env bash
# Issue 13's grading-speed measurement: wall time of `sheen grade` on some
# test submissions with two binaries (a baseline and this build), runs
# interleaved, median of N, with a warm variant cache (one grading of the
# same submission before, same binary) and with an empty one.
# Usage: tests/bench/grade_speed.sh BASELINE_SHEEN [NEW_SHEEN=build/sheen] [runs=3] [submissions...]
# (default submissions: reference swapped_radii inward_normals)
set -euo pipefail
cd "$(dirname "$0")/../.."
old=$1
new=${2:-build/sheen}
runs=${3:-3}
shift $(($# < 3 ? $# : 3))
subs=("$@")
[ ${#subs[@]} -gt 0 ] || subs=(reference swapped_radii inward_normals)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export LIBGL_ALWAYS_SOFTWARE=1

source tests/bench/bench_lib.sh

# seconds SHEEN SUBMISSION CACHE: one grading's wall time.
seconds() {
  local t0 t1
  t0=$(now)
  "$1" grade "tests/submissions/$2" --out "$out/run" --variant-cache "$3" >/dev/null || true
  t1=$(now)
  echo "$t1 - $t0" | bc -l
}

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-28s %-6s %10s %10s\n' submission cache baseline new
for s in "${subs[@]}"; do
  for which in old new; do seconds "${!which}" "$s" "$out/warm-$which" >/dev/null; done  # warms each cache
  declare -A t=()
  for ((i = 0; i < runs; i++)); do
    for which in old new; do
      t[$which-warm]+="$(seconds "${!which}" "$s" "$out/warm-$which") "
      rm -rf "$out/cold"
      t[$which-cold]+="$(seconds "${!which}" "$s" "$out/cold") "
    done
  done
  for cache in warm cold; do
    m_old=$(printf '%s\n' ${t[old-$cache]} | median)
    m_new=$(printf '%s\n' ${t[new-$cache]} | median)
    printf '%-28s %-6s %9.2fs %9.2fs\n' "$s" "$cache" "$m_old" "$m_new"
  done
  unset t
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
