# Where no data folder is found, a command that needs one exits 3 with one line
# naming what was looked at; commands that need none still work; SHEEN_DATA_DIR
# overrides the lookup (and a wrong one is refused, not passed over); a scene
# outside the scenes root is a usage error (exit 2) before anything renders.
. "$(dirname "$0")/lib/hostile.bash"
mkdir -p "$WORK/lone" && cp "$SHEEN" "$WORK/lone/sheen"  # the binary alone: no marker, no share/
lone="$WORK/lone/sheen"
cd "$SHEEN_SOURCE"  # the old bug: relative scene paths from the source tree
expect_exit 3 "$lone" check scenes/tasks/00_red.json --out "$WORK/check"
expect_output "no sheen data folder .*SHEEN_DATA_DIR"
[ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
expect_no_file "$WORK/check"
expect_exit 3 "$lone" render scenes/tasks/00_red.json -o "$WORK/a.png"
expect_output "no sheen data folder"
expect_exit 3 "$lone" grade "$SHEEN_SOURCE/glsl" --out "$WORK/grade"
expect_output "no sheen data folder"
expect_exit 0 "$lone" --version
expect_exit 0 "$lone" render scenes/tasks/00_red.json --glsl glsl --renderer cpu --set image.width=16 --set image.height=12 -o "$WORK/a.png"
expect_file "$WORK/a.png"
SHEEN_DATA_DIR="$SHEEN_SOURCE" expect_exit 0 "$lone" check scenes/tasks/00_red.json --out "$WORK/check"
SHEEN_DATA_DIR="$WORK/nowhere" expect_exit 3 "$SHEEN" check scenes/tasks/00_red.json --out "$WORK/check2"
expect_output "SHEEN_DATA_DIR=$WORK/nowhere: not a sheen data folder"
cp scenes/tasks/00_red.json "$WORK/outside.json"
expect_exit 2 "$SHEEN" check "$WORK/outside.json" --out "$WORK/check3"
expect_output "outside.json: not under the scenes root"
expect_no_file "$WORK/check3"
pass
