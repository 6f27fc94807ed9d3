# A written varying followed by 30 000 spaces, and a 900 KB comment, in a
# fragment shader that needs the varying copy: the leniency rewrite (once a
# std::regex that overflowed the stack) copes, and the task passes.
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade_task.bash"
frag="$WORK/02_diffuse.frag"
{
  printf '/*'; head -c 900000 /dev/zero | tr '\0' 'x'; printf '*/\n'
  sed "s/^  lightDirection = /  lightDirection$(printf '%30000s' '')= /" "$SHEEN_SOURCE/tests/submissions/varying_write/02_diffuse.frag"
} >"$frag"
[ "$(wc -c <"$frag")" -gt 930000 ] || fail "the shader was not built"
grade_one_task 2 "$SHEEN_SOURCE/glsl/torus.vert" "$frag" 02_diffuse_light_behind
expect_json '"status":"pass"'
expect_json '"leniency":"varying copy"'
pass
