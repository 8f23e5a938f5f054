#!/usr/bin/env bash
# expect_error.sh REGEX -- COMMAND...
# Runs COMMAND (which writes to $OUT if it writes at all) in a fresh temporary
# directory and checks: a non-zero exit, exactly one "error:" line on stderr
# matching REGEX (extended grep), and no file at $OUT or beside it.
set -u
regex=$1; shift
[ "$1" = "--" ] && shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OUT="$work/out.csv"
args=()
for a in "$@"; do args+=("${a//@OUT@/$OUT}"); done
( cd "$work" && "${args[@]}" ) >"$work/stdout" 2>"$work/stderr" </dev/null
rc=$?
status=0
if [ "$rc" -eq 0 ]; then echo "FAIL: exit code 0, expected non-zero"; status=1; fi
nerr=$(grep -c 'error:' "$work/stderr")
if [ "$nerr" -ne 1 ]; then echo "FAIL: $nerr 'error:' lines on stderr, expected 1"; status=1; fi
if ! grep -Eq -- "$regex" "$work/stderr"; then echo "FAIL: stderr does not match /$regex/"; status=1; fi
if [ -e "$OUT" ]; then echo "FAIL: $OUT was written"; status=1; fi
left=$(ls -A "$work" | grep -v -x -e stdout -e stderr)
if [ -n "$left" ]; then echo "FAIL: files left behind: $left"; status=1; fi
echo "--- exit $rc, stderr:"; cat "$work/stderr"
exit $status
