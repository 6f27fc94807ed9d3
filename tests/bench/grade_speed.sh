#!/usr/bin/env bash
# Issue 13's grading-speed measurement: wall time and CPU time (user + system
# of the grading and all its children: less sensitive to other load) of
# `sheen grade` on some test submissions with two binaries (a baseline and
# this build), runs interleaved, median of N, with a warm variant cache (one
# grading of the same submission before, same binary) and with an empty one.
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

# seconds SHEEN SUBMISSION CACHE: one grading's "wall cpu" seconds.
seconds() {
  /usr/bin/time -f '%e %U %S' -o "$out/time" "$1" grade "tests/submissions/$2" --out "$out/run" \
    --variant-cache "$3" >/dev/null || true
  awk 'END {printf "%s %.2f\n", $1, $2 + $3}' "$out/time"  # the last line: time may note an exit status first
}

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-28s %-6s %-5s %10s %10s\n' submission cache what baseline new
for s in "${subs[@]}"; do
  for which in old new; do seconds "${!which}" "$s" "$out/warm-$which" >/dev/null; done  # warms each cache
  declare -A t=()
  for ((i = 0; i < runs; i++)); do
    for which in old new; do
      read -r w c < <(seconds "${!which}" "$s" "$out/warm-$which")
      t[$which-warm-wall]+="$w " t[$which-warm-cpu]+="$c "
      rm -rf "$out/cold"
      read -r w c < <(seconds "${!which}" "$s" "$out/cold")
      t[$which-cold-wall]+="$w " t[$which-cold-cpu]+="$c "
    done
  done
  for cache in warm cold; do
    for what in wall cpu; do
      m_old=$(printf '%s\n' ${t[old-$cache-$what]} | median)
      m_new=$(printf '%s\n' ${t[new-$cache-$what]} | median)
      printf '%-28s %-6s %-5s %9.2fs %9.2fs\n' "$s" "$cache" "$what" "$m_old" "$m_new"
    done
  done
  unset t
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
