# Bytes the course's compiler took: a UTF-8 byte order mark (stripped: the
# task passes), a NUL in a comment (comment text: passes), a NUL in code
# (compile-error naming file, line and "NUL byte"); and a fragment shader
# that never writes gl_FragColor (fail, saying so, not "NaN output").
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade_task.bash"
vert="$SHEEN_SOURCE/glsl/torus.vert"
red="$SHEEN_SOURCE/glsl/00_red.frag"
{ printf '\357\273\277'; cat "$red"; } >"$WORK/bom.frag"
grade_one_task 0 "$vert" "$WORK/bom.frag" 00_red_edge_on
expect_json '"status":"pass"'
{ printf '// a \000 in a comment\n'; cat "$red"; } >"$WORK/nul_comment.frag"
grade_one_task 0 "$vert" "$WORK/nul_comment.frag" 00_red_edge_on
expect_json '"status":"pass"'
{ cat "$red"; printf 'float x\000;\n'; } >"$WORK/nul_code.frag"
line=$(( $(wc -l <"$red") + 1 ))
grade_one_task 0 "$vert" "$WORK/nul_code.frag" 00_red_edge_on
expect_json '"status":"compile-error"'
expect_json "\"reason\":\"nul_code.frag:$line: NUL byte outside a comment\""
printf 'uniform vec4 LMa;\nvoid main() { vec4 c = LMa; }\n' >"$WORK/silent.frag"
grade_one_task 0 "$vert" "$WORK/silent.frag" 00_red_edge_on
expect_json '"status":"fail"'
expect_json '"reason":"silent.frag never writes gl_FragColor (nor gl_FragData)"'
pass
