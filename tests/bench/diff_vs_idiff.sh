#!/bin/bash
# Wall time of `sheen diff a.png b.png` vs `idiff a.png b.png` on a 640x480
# pair of realistic different images: smooth gradients with independent noise
# (+-3 8-bit steps) and a disc of radius 100 shifted by 2 pixels. Median of
# RUNS runs each, interleaved. Results go in docs/benchmarks.md.
#   usage: tests/bench/diff_vs_idiff.sh SHEEN_BINARY [RUNS=11]
set -euo pipefail
sheen=${1:?usage: $0 SHEEN_BINARY [RUNS]}
runs=${2:-11}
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

now_ns() { date +%s%N; }
time_one() {  # prints elapsed milliseconds of "$@" (exit status ignored)
  local t0 t1
  t0=$(now_ns)
  "$@" >/dev/null 2>&1 || true
  t1=$(now_ns)
  awk -v d=$((t1 - t0)) 'BEGIN { printf "%.2f\n", d / 1e6 }'
}
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

"$sheen" diff "$work/a.png" "$work/b.png" || true  # show the verdict once, warm the caches
idiff "$work/a.png" "$work/b.png" >/dev/null 2>&1 || true
: >"$work/sheen.ms"
: >"$work/idiff.ms"
for _ in $(seq "$runs"); do
  time_one "$sheen" diff "$work/a.png" "$work/b.png" >>"$work/sheen.ms"
  time_one idiff "$work/a.png" "$work/b.png" >>"$work/idiff.ms"
done
s=$(median <"$work/sheen.ms")
i=$(median <"$work/idiff.ms")
echo "sheen diff median ${s} ms, idiff median ${i} ms (${runs} runs each, interleaved)"
awk -v s="$s" -v i="$i" 'BEGIN { printf "ratio idiff/sheen = %.1fx\n", i / s }'
