#!/usr/bin/env bash
# readonly_dir.sh WMR_SIM: an output path in a read-only directory is refused
# with one readable message naming the directory, a non-zero exit and no file
# (not even a temporary) left in the directory; an existing file in it keeps
# its content. root ignores directory permissions, so as root the run is done
# as the unprivileged user nobody (uid/gid 65534) via setpriv or runuser; if
# neither works (or nobody cannot run WMR_SIM from where it is), the test is
# skipped with a visible message (exit 77, ctest SKIP_RETURN_CODE in
# tests/reliability.cmake); with CI=true a test that cannot run fails (exit 1).
set -u
sim=$1
work=$(mktemp -d)
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
chmod 755 "$work"
mkdir "$work/ro"
echo "previous content" > "$work/ro/keep.csv"
chmod 444 "$work/ro/keep.csv"
chmod 555 "$work/ro"

skip() {  # reason: a visible skip here, a failure in CI
  if [ "${CI:-}" = true ]; then
    echo "FAIL (CI=true, the test must run): $*"
    exit 1
  fi
  echo "SKIP: $*"
  exit 77
}

as_user=()
if [ "$(id -u)" -eq 0 ]; then
  if command -v setpriv >/dev/null && setpriv --reuid=65534 --regid=65534 --clear-groups true 2>/dev/null; then
    as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  elif command -v runuser >/dev/null && runuser -u nobody -- true 2>/dev/null; then
    as_user=(runuser -u nobody --)
  else
    skip "running as root and neither setpriv nor runuser can switch to nobody; a read-only directory cannot be tested as root"
  fi
  if ! "${as_user[@]}" test -x "$sim"; then
    skip "user nobody cannot execute $sim (a parent directory is not world-searchable); read-only directory not tested"
  fi
  if "${as_user[@]}" touch "$work/ro/probe" 2>/dev/null; then
    rm -f "$work/ro/probe"
    skip "user nobody can write to a mode-555 directory here; read-only directory not tested"
  fi
elif touch "$work/ro/probe" 2>/dev/null; then
  rm -f "$work/ro/probe"
  skip "this user can write to a mode-555 directory (capabilities?); read-only directory not tested"
fi

# The robot from a world-readable copy (the build tree may not be readable by nobody).
robot=()
shipped=$(dirname "$sim")/../share/wmr/wmr.urdf
if [ -r "$shipped" ]; then
  cp "$shipped" "$work/robot.urdf" && chmod 644 "$work/robot.urdf" && robot=(--robot "$work/robot.urdf")
fi

status=0
for target in "$work/ro/out.csv" "$work/ro/keep.csv"; do
  ( cd "$work" && "${as_user[@]}" "$sim" --duration 0.1 "${robot[@]}" -o "$target" ) >"$work/stdout" 2>"$work/stderr" </dev/null
  rc=$?
  echo "--- $target: exit $rc, stderr:"; cat "$work/stderr"
  [ "$rc" -ne 0 ] || { echo "FAIL: exit code 0 for $target"; status=1; }
  [ "$(grep -c 'error:' "$work/stderr")" -eq 1 ] || { echo "FAIL: expected exactly one 'error:' line"; status=1; }
  grep -Eq "directory '$work/ro' is not writable" "$work/stderr" || { echo "FAIL: the message does not name the read-only directory"; status=1; }
done
[ ! -e "$work/ro/out.csv" ] || { echo "FAIL: out.csv was written"; status=1; }
[ "$(cat "$work/ro/keep.csv")" = "previous content" ] || { echo "FAIL: keep.csv changed"; status=1; }
left=$(ls -A "$work/ro" | grep -v -x keep.csv)
[ -z "$left" ] || { echo "FAIL: files left in the directory: $left"; status=1; }
[ $status -eq 0 ] && echo "read-only directory refused cleanly (as ${as_user[*]:-$(id -un)})"
exit $status
