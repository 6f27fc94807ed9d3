# `sheen check` fails a WARN unless --allow-warn, and a uniform shift under
# the WARN threshold fails through the bias tier (docs/tolerances.md,
# docs/golden.md): the background of a golden's scene moved by 5/255.
. "$(dirname "$0")/lib/hostile.bash"
mkdir -p scenes golden
scene() {  # scene BACKGROUND_RED TOLERANCE_JSON
  cat >scenes/shift.json <<JSON
{ "name": "shift", "shaders": { "vertex": "torus.vert", "fragment": "00_red.frag" },
  "image": { "width": 64, "height": 48 }, "background": [$1, 0.2, 0.2], "tolerance": { $2 } }
JSON
}
check() { "$SHEEN" check --golden golden --scenes-root scenes --out out scenes/shift.json "$@"; }
scene 0.2 ''
"$SHEEN" golden --golden golden --scenes-root scenes scenes/shift.json >/dev/null
scene 0.22 '"bias_threshold": 1.0'  # only the WARN tier can see it
expect_exit 1 check
expect_output "shift +WARN"
grep -q '"passed": *false' out/results.json || fail "results.json: passed is not false"
expect_exit 0 check --allow-warn
grep -q '"passed": *true' out/results.json || fail "results.json: passed is not true with --allow-warn"
scene 0.22 ''  # the default bias tier
expect_exit 1 check --allow-warn
expect_output "shift +FAIL"
expect_output "12 of 12 tiles over"
scene 0.2 ''  # the golden's own scene passes every tier
expect_exit 0 check
pass
