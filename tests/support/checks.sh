# The tally of the end-to-end test scripts (tests/cli, tests/cluster, tests/report): source it, then
# `check "what" "command"` (or ok/bad directly), and end with the counts and `test $fail -eq 0`.
pass=0; fail=0
ok() { echo "ok: $1"; pass=$((pass+1)); }
bad() { echo "FAILED: $1"; fail=$((fail+1)); }
check() { if eval "$2"; then ok "$1"; else bad "$1"; fi; }
