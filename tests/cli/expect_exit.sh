#!/usr/bin/env bash
# expect_exit.sh CODE PATTERN CMD...: runs CMD; passes when it exits with CODE and its
# output (stdout + stderr) matches the extended regex PATTERN. For a non-zero CODE, stderr
# must hold an "error" line and no sign of a crash.
want="$1"; pattern="$2"; shift 2
out="$(mktemp)"; err="$(mktemp)"
trap 'rm -f "$out" "$err"' EXIT
"$@" >"$out" 2>"$err"
got=$?
cat "$out" "$err"
fail() { echo "FAIL: $*"; exit 1; }
[ "$got" -eq "$want" ] || fail "exit $got, expected $want"
cat "$out" "$err" | grep -q -E -- "$pattern" || fail "output does not match '$pattern'"
if [ "$want" -ne 0 ]; then
  grep -q "error" "$err" || fail "no error line on stderr"
fi
if grep -q -E "terminate called|Segmentation fault|Aborted|core dumped" "$err"; then fail "crashed"; fi
echo "ok: exit $got"
