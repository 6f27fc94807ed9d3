# The batch CSV: a folder name that starts a formula is a quoted text cell
# ("'=..."), and a folder name that is not UTF-8 gives the same CSV and
# grades.json unsharded and merged from shards (U+FFFD in both).
. "$(dirname "$0")/lib/hostile.bash"
cd "$WORK"
formula='=HYPERLINK("http://x","y")'
latin1=$'caf\xe9'
for dir in "$formula" "$latin1"; do mkdir -p "$dir" && echo "not a shader" >"$dir/README"; done
expect_exit 0 "$SHEEN" grade "$formula" "$latin1" --out whole
expect_exit 0 "$SHEEN" grade "$formula" "$latin1" --shard 1/2 --out s1
expect_exit 0 "$SHEEN" grade "$formula" "$latin1" --shard 2/2 --out s2
expect_exit 0 "$SHEEN" grade --merge s2 s1 --out merged
cmp whole/grades.csv merged/grades.csv || fail "merged CSV differs: $(diff <(cat -v whole/grades.csv) <(cat -v merged/grades.csv))"
cmp -s whole/grades.json merged/grades.json || fail "merged grades.json differs from the unsharded one"
grep -qF "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\",0.00," whole/grades.csv || fail "formula cell not escaped: $(cat whole/grades.csv)"
grep -q "^caf"$'\xef\xbf\xbd'",0.00," whole/grades.csv || fail "non-UTF-8 name not U+FFFD: $(cat -v whole/grades.csv)"
pass
