#!/usr/bin/env bash
# One bounded libFuzzer run for ctest (tests/fuzz/CMakeLists.txt):
#   run_fuzzer.sh FUZZER SEED_CORPUS WORK SECONDS [WHY_NOT_BUILT]
# Runs FUZZER for SECONDS over SEED_CORPUS and WORK/corpus (the inputs found
# by earlier runs; the committed corpus is never written). A crash, a leak, a
# sanitizer report, an input slower than 10 s, more than 2048 MB resident or
# one allocation over 1024 MB ends the run with a non-zero status, and the
# input is kept in WORK/artifacts/. A missing fuzzer fails the test.
set -uo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4 why_not_built=${5:-}
if [ ! -x "$fuzzer" ]; then
  echo "FAIL: $fuzzer was not built${why_not_built:+: $why_not_built}" >&2
  exit 1
fi
# WORK/tmp holds the harnesses' scratch folders; a crashed run leaves its own.
rm -rf "$work/tmp"
mkdir -p "$work/corpus" "$work/artifacts" "$work/tmp"
# Absolute paths: fuzz_diff_command works in its scratch folder.
seeds=$(realpath "$seeds") work=$(realpath "$work")
TMPDIR="$work/tmp" "$fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 -malloc_limit_mb=1024 \
  -timeout=10 -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" "$seeds"
status=$?
if [ "$status" -ne 0 ]; then
  echo "FAIL: $(basename "$fuzzer") exited $status; the input: $(ls -t "$work/artifacts" | head -1 | sed "s|^|$work/artifacts/|")" >&2
  echo "reproduce: $fuzzer FILE" >&2
fi
exit "$status"
