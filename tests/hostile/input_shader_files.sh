# Shader files given to render and check get the grader's file checks: a
# FIFO (with no writer: reading it would hang) and /dev/zero (endless) are
# refused at once, a file over 1 MiB too. render: exit 3, one line naming the
# file, no picture written; check: the scene FAILs with that line (exit 1).
. "$(dirname "$0")/lib/hostile.bash"
mkfifo "$WORK/fifo.frag"
head -c 1048577 /dev/zero | tr '\0' ' ' >"$WORK/big.frag"
scene="$SHEEN_SOURCE/scenes/tasks/00_red.json"
small=(--set image.width=16 --set image.height=16)
for frag in "$WORK/fifo.frag" /dev/zero "$WORK/big.frag"; do
  expect_exit 3 timeout 20 "$SHEEN" render "$scene" "${small[@]}" --frag "$frag" -o "$WORK/out.png"
  expect_output "^sheen: $frag: cannot read shader file: (not a regular file|1048577 bytes; the limit is 1 MiB)$"
  expect_exit 1 timeout 20 "$SHEEN" check "$scene" --vert "$frag" --out "$WORK/check"
  expect_output "^  tasks/00_red: $frag: cannot read shader file: "
done
expect_no_file "$WORK/out.png"
pass
