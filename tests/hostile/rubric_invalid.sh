# A rubric that is not valid (bad JSON, a deduction outside its range, an
# unknown key, a named fault missing or out of range, a missing file) given
# to `sheen grade --rubric`: exit 3, one line naming the file and the key,
# nothing graded or written.
. "$(dirname "$0")/lib/hostile.bash"
reference_submission "$WORK/sub"
check_rubric() {  # TEXT REGEX
  printf '%s' "$1" >"$WORK/rubric.json"
  expect_exit 3 "$SHEEN" grade "$WORK/sub" --rubric "$WORK/rubric.json" --out "$WORK/out"
  expect_output "rubric.json: rubric: $2"
  [ "$(wc -l <"$WORK/last.out")" -eq 1 ] || fail "more than one line: $(cat "$WORK/last.out")"
  expect_no_file "$WORK/out"
}
good='"severity": {"minor_max_torus_error": 0.1, "wrong_min_torus_error": 0.45, "wrong_max_structure": 0.65}, "faults": {"torus.vert": {"minor": 2, "major": 5}}'
check_rubric '{"deductions": {"minor": 2, "major": 6}, ' 'invalid JSON'
check_rubric "{\"deductions\": {\"minor\": 5, \"major\": 6}, $good}" 'deductions.minor: 5 is outside 1 to 4'
check_rubric "{\"deductions\": {\"minor\": 2, \"major\": \"6\"}, $good}" 'deductions.major: not a number'
check_rubric "{\"deductions\": {\"minor\": 2, \"major\": 6, \"typo\": 1}, $good}" 'deductions.typo: unknown key'
check_rubric "{\"deductions\": {\"minor\": 2}, $good}" 'deductions.major: missing'
check_rubric '{"deductions": {"minor": 2, "major": 6}, "severity": {"minor_max_torus_error": 0.5, "wrong_min_torus_error": 0.45, "wrong_max_structure": 0.65}, "faults": {"torus.vert": {"minor": 2, "major": 5}}}' 'severity.wrong_min_torus_error: must be above'
# Named faults (docs/grading.md, "Named faults"): one missing, priced 10, one the grader does not model.
cuts='"deductions": {"minor": 2, "major": 6}, "severity": {"minor_max_torus_error": 0.1, "wrong_min_torus_error": 0.45, "wrong_max_structure": 0.65}'
named='"torus.vert": {"minor": 2, "major": 5}, "no_specular_guard": 2, "no_ambient": 6, "light_unnormalised": 6, "normal_map_not_unpacked": 6, "decal_added_unlit": 5, "reflection_mirrored": 8, "reflection_along_normal": 7'
check_rubric "{$cuts, \"faults\": {$named}}" 'faults.no_object_to_world: missing'
check_rubric "{$cuts, \"faults\": {$named, \"no_object_to_world\": 10}}" 'faults.no_object_to_world: 10 is outside 1 to 9'
check_rubric "{$cuts, \"faults\": {$named, \"no_object_to_world\": 6, \"inward_normals\": 5}}" 'faults.inward_normals: unknown key'
rm "$WORK/rubric.json"
expect_exit 3 "$SHEEN" grade "$WORK/sub" --rubric "$WORK/rubric.json" --out "$WORK/out"
expect_output "rubric.json: rubric: cannot read the file"
pass
