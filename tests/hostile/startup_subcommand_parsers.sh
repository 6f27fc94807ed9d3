# main.cpp builds only the parser the command line uses: every subcommand
# must still be found by name, --help must still list all of them, and
# --version, a misspelt subcommand and a missing one must answer as before.
. "$(dirname "$0")/lib/hostile.bash"
subcommands=(render assets diff golden check grade autograder bench stress mutate)
expect_exit 0 "$SHEEN" --version
expect_output "^sheen [0-9]+\.[0-9]+\.[0-9]+$"
expect_exit 0 "$SHEEN" --help
for sub in "${subcommands[@]}"; do expect_output "^  $sub( |$)"; done
for sub in "${subcommands[@]}"; do
  expect_exit 0 "$SHEEN" "$sub" --help
  expect_output "^Usage: .*sheen $sub "
done
expect_exit 2 "$SHEEN" dif a.png b.png
expect_output "subcommand is required"
expect_exit 2 "$SHEEN"
expect_output "subcommand is required"
expect_exit 2 "$SHEEN" diff --no-such-option a.png b.png
expect_output "no-such-option"
pass
