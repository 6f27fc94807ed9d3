# `grade --out` at a folder already in use: a new grading removes only the
# pictures sheen names (SCENE.render.png, SCENE.mask.png and their temporary
# files) from OUT/images; files sheen did not write survive.
. "$(dirname "$0")/lib/hostile.bash"
mkdir -p "$WORK/empty" && echo "not a shader" >"$WORK/empty/README"
mkdir -p "$WORK/out/images/sub"
for f in images/notes.txt images/photo.png images/sub/00_red_edge_on.render.png other.txt; do
  echo foreign >"$WORK/out/$f"
done
for f in 00_red_edge_on.render.png 00_red_edge_on.mask.png .00_red_edge_on.mask.png.tmp-99-0; do
  echo stale >"$WORK/out/images/$f"
done
expect_exit 1 "$SHEEN" grade "$WORK/empty" --out "$WORK/out"
expect_file "$WORK/out/grade.json"
for f in images/notes.txt images/photo.png images/sub/00_red_edge_on.render.png other.txt; do
  [ "$(cat "$WORK/out/$f")" = foreign ] || fail "foreign file $f was not kept"
done
for f in 00_red_edge_on.render.png 00_red_edge_on.mask.png .00_red_edge_on.mask.png.tmp-99-0; do
  expect_no_file "$WORK/out/images/$f"
done
pass
