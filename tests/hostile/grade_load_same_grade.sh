# The score does not depend on the load: a valid task that needs about 0.75 s
# of CPU time gets the same grade alone (--jobs 1) and as one of six copies
# graded at once (--jobs 6), with --timeout 2. The limit is CPU time; on 2
# cores six copies take about 2.3 s of wall clock each, which a wall-clock
# limit of 2 s would have called a timeout.
. "$(dirname "$0")/lib/hostile.bash"
. "$(dirname "$0")/lib/grade.bash"
cat >slow.frag <<'GLSL'
// Task 0, slowly: the red torus after a loop whose sum stays below 1e9.
void main()
{
  float s = 0.0;
  for (int i = 0; i < 1200; ++i)
    s += sin(gl_FragCoord.x * 0.01 + float(i));
  gl_FragColor = vec4(s > 1.0e9 ? 0.0 : 1.0, 0.0, 0.0, 1.0);
}
GLSL
one_task_submission alone slow.frag
copies=()
for i in 1 2 3 4 5 6; do cp -r alone "copy$i" && copies+=("copy$i"); done
expect_exit 0 "$SHEEN" grade alone --jobs 1 --timeout 2 --csv alone.csv --out one
expect_exit 0 "$SHEEN" grade "${copies[@]}" --jobs 6 --timeout 2 --csv six.csv --out six
want=$(sed -n 2p alone.csv | cut -d, -f2-)
case "$want" in 10.00,10.00,0.00,*,pass,missing-file,*) ;; *) fail "alone: $want" ;; esac
[ "$(wc -l <six.csv)" -eq 7 ] || fail "six.csv: $(cat six.csv)"
sed -n '2,$p' six.csv | cut -d, -f2- | while read -r row; do
  [ "$row" = "$want" ] || fail "under --jobs 6: $row, alone: $want"
done
pass
