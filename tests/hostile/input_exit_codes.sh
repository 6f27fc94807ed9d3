# Known causes get their documented codes (README, "Exit codes"), never 70:
# a scene path that is not UTF-8 renders (exit 0) with its PNG and sidecar
# both written, the sidecar valid JSON; `diff --json` with such a path prints
# valid JSON; an output name too long to create is exit 7 and an input name
# too long to open exit 3 (diff: 4), one line each; out of memory under
# `ulimit -v` is exit 8 with one line, and neither image nor sidecar written.
. "$(dirname "$0")/lib/hostile.bash"
small=(--renderer cpu --set image.width=16 --set image.height=16)
valid_json() { python3 -c 'import json, sys; json.load(open(sys.argv[1], "rb"))' "$1" || fail "not JSON: $1"; }
one_line() { [ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "not one line: $(head -c 300 "$WORK/last.out")"; }

bad_scene="$WORK/$(printf 'r\xfe').json"
cp "$SHEEN_SOURCE/scenes/tasks/00_red.json" "$bad_scene"
expect_exit 0 "$SHEEN" render "$bad_scene" "${small[@]}" -o "$WORK/out"
expect_file "$WORK/out/00_red.png"
expect_file "$WORK/out/00_red.png.json"
valid_json "$WORK/out/00_red.png.json"

bad_png="$WORK/$(printf 's\xff').png"
cp "$WORK/out/00_red.png" "$bad_png"
expect_exit 0 "$SHEEN" diff --json "$WORK/out/00_red.png" "$bad_png"
one_line
valid_json "$WORK/last.out"

long=$(head -c 300 /dev/zero | tr '\0' n)
expect_exit 7 "$SHEEN" render "${small[@]}" -o "$WORK/$long.png"
expect_output "cannot write: the file name is 304 bytes; the limit is 225"
one_line
expect_exit 7 "$SHEEN" render "${small[@]}" -o "$WORK/$long"
expect_output "cannot create directory: File name too long"
expect_exit 3 "$SHEEN" render "$WORK/$long.json" "${small[@]}" -o "$WORK/out2"
expect_output "cannot read the scene: File name too long"
expect_exit 4 "$SHEEN" diff "$WORK/out/00_red.png" "$WORK/$long.png"
expect_output "cannot read image: File name too long"
one_line
expect_exit 4 "$SHEEN" diff "$WORK/out/00_red.png" "$WORK/out/00_red.png" --mask "$WORK/$long/mask.png"
expect_output "File name too long"
one_line
# A folder given as input whose name is too long to look up: exit 3, not 70;
# and an output folder of such a name for check: exit 7 (after its driver line).
expect_exit 3 "$SHEEN" golden "$SHEEN_SOURCE/scenes/tasks/00_red.json" --golden "$WORK/$long"
expect_output "File name too long"
one_line
expect_exit 7 "$SHEEN" check "$SHEEN_SOURCE/scenes/tasks/00_red.json" --out "$WORK/$long"
expect_output "^sheen: .*File name too long"

# 8192 x 4096 on the CPU needs about 1.2 GB; 400 MB is enough to start.
expect_exit 8 bash -c 'ulimit -v 409600 && exec "$@"' - "$SHEEN" render --renderer cpu \
  --set image.width=8192 --set image.height=4096 -o "$WORK/oom/big.png"
expect_output "^sheen: out of memory"
one_line
expect_no_file "$WORK/oom/big.png"
expect_no_file "$WORK/oom/big.png.json"
pass
