#!/bin/bash
# Start-up and `sheen diff` against idiff, whole processes, medians of RUNS
# runs each, all commands interleaved (a, b, c, a, b, c, ...) by spawn_timer
# so that each sees the same machine load. Figures in docs/benchmarks.md.
#   usage: tests/bench/startup_and_diff.sh BUILD_DIR [RUNS=21]
# BUILD_DIR holds sheen, spawn_timer, bench_empty and bench_empty_linked
# (tests/bench/CMakeLists.txt). Start-up: `sheen --version`, the empty
# program, the empty program linked with sheen's libraries. diff: a 640x480
# RGB pair of smooth gradients with independent noise (+-3 8-bit steps) and
# a disc of radius 100 shifted by 2 pixels, `sheen diff a.png b.png` (default
# threads) and with --threads 1, against `idiff a.png b.png`.
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [RUNS]}
runs=${2:-21}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A plain-text PPM from awk (Park-Miller LCG: exact in awk's doubles, the same
# in every awk), converted to PNG by oiiotool.
make_image() {  # seed disc_x output.png
  awk -v seed="$1" -v cx="$2" 'BEGIN {
    w = 640; h = 480; s = seed; print "P3"; print w, h; print 255
    for (y = 0; y < h; y++) for (x = 0; x < w; x++) {
      inside = (x - cx) ^ 2 + (y - 240) ^ 2 <= 100 ^ 2
      r = inside ? 230 : 40 + 180 * x / w; g = inside ? 128 : 60 + 120 * y / h; b = inside ? 50 : 160
      line = ""
      for (c = 0; c < 3; c++) {
        s = (s * 16807) % 2147483647
        v = (c == 0 ? r : c == 1 ? g : b) + int(s % 7) - 3
        line = line (c ? " " : "") int(v)
      }
      print line
    }
  }' >"$work/tmp.ppm"
  oiiotool "$work/tmp.ppm" -o "$3"
}
make_image 1 320 "$work/a.png"
make_image 2 322 "$work/b.png"

echo "$(nproc) CPUs ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')), load average $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/sheen" diff "$work/a.png" "$work/b.png" || true  # the verdict, once
echo "wall median ms, wall min ms, CPU median ms, command ($runs runs each, interleaved):"
"$build/spawn_timer" "$runs" \
  "$build/bench_empty" --- "$build/bench_empty_linked" --- "$build/sheen" --version --- \
  "$build/sheen" diff "$work/a.png" "$work/b.png" --- \
  "$build/sheen" diff --threads 1 "$work/a.png" "$work/b.png" --- \
  idiff "$work/a.png" "$work/b.png" | tee "$work/medians"
awk '/ diff [^-]/ && !/threads/ { s = $1; sc = $3 } /idiff/ { i = $1; ic = $3 }
     END { printf "idiff / sheen diff: %.1fx wall, %.1fx CPU (medians)\n", i / s, ic / sc }' "$work/medians"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
