# `sheen grade --prepare` into one variant cache from two processes at once,
# then again: both runs succeed and leave every entry whole (the second pass
# renders nothing); a damaged cached image is rendered again, and only it; a
# damaged cached built-in cube map is made again.
. "$(dirname "$0")/lib/hostile.bash"
mkdir -p scenes/grading
cp "$SHEEN_SOURCE/scenes/grading/04_specular_gold_rotated.json" scenes/grading/
prepare() { "$SHEEN" grade --prepare --scenes-root "$WORK/scenes" --variant-cache "$WORK/cache"; }
prepare >a.out 2>&1 & a=$!
prepare >b.out 2>&1 & b=$!
wait $a || fail "first concurrent --prepare failed: $(tail -1 a.out)"
wait $b || fail "second concurrent --prepare failed: $(tail -1 b.out)"
grep -q '^3 variant goldens in' a.out || fail "a.out: $(tail -1 a.out)"
expect_exit 0 prepare
expect_output '^3 variant goldens in .*\(0 rendered now\)'
[ -z "$(find cache -name '*.tmp*')" ] || fail "temporary files left: $(find cache -name '*.tmp*')"
victim=$(find cache -name '*.png' ! -name '*.envelope.png' ! -path '*/builtin-assets/*' | head -1)
head -c 100 "$victim" >"$victim.cut" && mv "$victim.cut" "$victim"
expect_exit 0 prepare
expect_output '\(1 rendered now\)'
cube=$(find cache/builtin-assets -name 'cloudy_hills-*.png')
[ -n "$cube" ] || fail "no cached cube map in cache/builtin-assets"
size=$(stat -c %s "$cube")
head -c 100 "$cube" >"$cube.cut" && mv "$cube.cut" "$cube"
expect_exit 0 prepare
[ "$(stat -c %s "$cube")" -eq "$size" ] || fail "the damaged cube map was not made again"
pass
