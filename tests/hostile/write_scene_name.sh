# Scene names that would write outside `render -o DIR` (a path, an absolute
# path, "." or "..", empty, a control character, a long name; also by --set):
# exit 3, one line naming the scene file, nothing written anywhere.
. "$(dirname "$0")/lib/hostile.bash"
scene="$SHEEN_SOURCE/scenes/tasks/00_red.json"
mkdir -p "$WORK/deep/er/out"
long=$(printf 'n%.0s' $(seq 201))
names=('../../../x' "$WORK/abs" 'a/b' '.' '..' '' $'a\nb' $'\e[2J' "$long")
for i in "${!names[@]}"; do jq -n --arg name "${names[$i]}" '{name: $name}' >"$WORK/hostile$i.json"; done
touch "$WORK/.start"  # the scene files above are not outputs
for i in "${!names[@]}"; do
  expect_exit 3 "$SHEEN" render "$WORK/hostile$i.json" --renderer cpu -o "$WORK/deep/er/out"
  expect_output "^sheen: $WORK/hostile$i.json: name[ :]"
  [ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line for name '${names[$i]}': $(cat "$WORK/last.out")"
done
expect_exit 3 "$SHEEN" render "$scene" --renderer cpu --set name=../../x -o "$WORK/deep/er/out"
expect_output "00_red.json: name \"../../x\": contains '/'"
[ -z "$(files_outside "$WORK/none")" ] || fail "written: $(files_outside "$WORK/none")"
# A safe name is rendered, inside the folder.
expect_exit 0 "$SHEEN" render "$scene" --renderer cpu --set 'name=red (copy)' --set image.width=32 \
  --set image.height=24 -o "$WORK/deep/er/out"
expect_file "$WORK/deep/er/out/red (copy).png"
[ -z "$(files_outside "$WORK/deep/er/out")" ] || fail "written outside: $(files_outside "$WORK/deep/er/out")"
pass
