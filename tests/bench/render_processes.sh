#!/usr/bin/env bash
# Issue 2's measurement: wall time to render the ten task scenes at 640 x 480
# in ONE process (context, programs and textures reused) against ONE PROCESS
# PER SCENE, interleaved, median of N runs. Also prints the first-frame split
# (context, compile, upload, draw, readback) from the JSON sidecars.
# Usage: tests/bench/render_processes.sh [path/to/sheen] [runs=5]
set -euo pipefail
cd "$(dirname "$0")/../.."
sheen=${1:-build/sheen}
runs=${2:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
size=(--set image.width=640 --set image.height=480)
scenes=(scenes/tasks/*.json)

source tests/bench/bench_lib.sh

one=() per=()
for ((i = 0; i < runs; i++)); do
  t0=$(now)
  "$sheen" render "${scenes[@]}" "${size[@]}" -o "$out/one" >/dev/null
  t1=$(now)
  for s in "${scenes[@]}"; do "$sheen" render "$s" "${size[@]}" -o "$out/per" >/dev/null; done
  t2=$(now)
  one+=("$(echo "$t1 - $t0" | bc -l)")
  per+=("$(echo "$t2 - $t1" | bc -l)")
done
m_one=$(printf '%s\n' "${one[@]}" | median)
m_per=$(printf '%s\n' "${per[@]}" | median)
printf 'one process:       median %.3f s  (runs: %s)\n' "$m_one" "${one[*]}"
printf 'process per scene: median %.3f s  (runs: %s)\n' "$m_per" "${per[*]}"
printf 'ratio per-scene / one-process: %.2f\n' "$(echo "$m_per / $m_one" | bc -l)"

# First frame of a fresh process, and the same scene drawn again warm (a
# copy of the scene under another name: program and textures cached, JIT done).
sed "s/\"name\": \"06_bump_lit\"/\"name\": \"06_again\"/" scenes/tasks/06_bump_lit.json >"$out/06_again.json"
"$sheen" render scenes/tasks/06_bump_lit.json "$out/06_again.json" "${size[@]}" -o "$out/first" >/dev/null
python3 - "$out/first/06_bump_lit.png.json" "$out/first/06_again.png.json" <<'PY'
import json, sys
first = json.load(open(sys.argv[1]))["timings_ms"]
warm = json.load(open(sys.argv[2]))["timings_ms"]
print("first frame (06_bump_lit, fresh process): context %.1f ms, compile+link %.1f ms, building textures %.1f ms, "
      "upload %.1f ms, draw %.1f ms (includes llvmpipe's JIT of the shaders), readback %.1f ms" %
      (first["context"], first["compile"], first["build_textures"], first["upload"], first["draw"], first["readback"]))
print("same scene again, warm: compile %.1f ms, building textures %.1f ms, upload %.1f ms, draw %.1f ms, readback %.1f ms" %
      (warm["compile"], warm["build_textures"], warm["upload"], warm["draw"], warm["readback"]))
PY
