#!/bin/sh
# usage: expect_error.sh REGEX COMMAND...
# Passes when COMMAND exits non-zero, prints an "ERROR:" line matching REGEX,
# and was not killed by a signal (a crash is a failure, not an error message).
regex=$1
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out" | tail -n 5
if [ "$rc" -eq 0 ]; then echo "FAIL: exit code 0"; exit 1; fi
if [ "$rc" -gt 128 ]; then echo "FAIL: killed by signal $((rc - 128))"; exit 1; fi
if ! printf '%s\n' "$out" | grep -E "ERROR( on proc [0-9]+)?: .*$regex" >/dev/null; then
  echo "FAIL: no ERROR line matching: $regex"; exit 1
fi
echo "PASS: exit $rc with the expected ERROR"
