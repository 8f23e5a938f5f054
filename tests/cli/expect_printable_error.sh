#!/usr/bin/env bash
# expect_printable_error.sh REGEX -- COMMAND...
# expect_error.sh (beside this script) and, in addition, the error message
# must be printable: no control bytes (ESC, NUL, ...) copied from the input
# onto the user's terminal.
set -u
here=$(cd "$(dirname "$0")" && pwd)
out=$("$here/expect_error.sh" "$@" 2>&1)
rc=$?
printf '%s\n' "$out"
# expect_error.sh prints the command's stderr after the "--- exit" line.
if printf '%s\n' "$out" | sed -n '/^--- exit/,$p' | LC_ALL=C grep -q '[[:cntrl:]]'; then
  # [[:cntrl:]] does not match the newline that ends each line.
  echo "FAIL: the error message contains control characters"
  exit 1
fi
exit $rc
