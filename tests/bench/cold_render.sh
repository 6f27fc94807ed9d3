#!/usr/bin/env bash
# One scene from scratch, as a user runs it: `sheen render SCENE` (llvmpipe: EGL context,
# compile, JIT, textures, draw) against `sheen render SCENE --renderer cpu` (textures,
# render), whole process wall time at 640 x 480, interleaved, median of N, per task.
# Usage: tests/bench/cold_render.sh [path/to/sheen] [runs=5]
set -euo pipefail
cd "$(dirname "$0")/../.."
sheen=${1:-build/sheen}
runs=${2:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
size=(--set image.width=640 --set image.height=480)
source tests/bench/bench_lib.sh
echo "| task | gpu (llvmpipe) median s | cpu reference median s | cpu / gpu |"
echo "|---|---|---|---|"
for scene in scenes/tasks/*.json; do
  gpu=() cpu=()
  for ((i = 0; i < runs; i++)); do
    t0=$(now); "$sheen" render "$scene" "${size[@]}" -o "$out/g.png" >/dev/null
    t1=$(now); "$sheen" render "$scene" "${size[@]}" -o "$out/c.png" --renderer cpu >/dev/null
    t2=$(now)
    gpu+=("$(echo "$t1 - $t0" | bc -l)"); cpu+=("$(echo "$t2 - $t1" | bc -l)")
  done
  g=$(printf '%s\n' "${gpu[@]}" | median); c=$(printf '%s\n' "${cpu[@]}" | median)
  printf '| %s | %.3f | %.3f | %.2f |\n' "$(basename "$scene" .json)" "$g" "$c" "$(echo "$c / $g" | bc -l)"
done
