#!/usr/bin/env bash
# output_paths.sh WMR_SIM WMR_BATCH ROBOT_URDF: where the output goes (README,
# "Output files"), issue 13:
#   * -o /dev/null and -o /dev/stdout (a pipe, a regular file) are written
#     directly or through to the link's target; /dev/stdout stays a link;
#   * an output through a symbolic link writes the file it names (the link
#     stays a link, the temporary is made beside the target and not left);
#     a link to nothing is refused;
#   * an output that is an input (--robot, --traj file:PATH, --config, also
#     through a link) is refused and the input is unchanged;
#   * a write-protected file is refused, replaced with --force;
#   * wmr_batch: a summary path that is one of the batch's traces is refused.
set -u
sim=$1 batch=$2 robot=$3
work=$(mktemp -d)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
cd "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
rows() { [ "$(wc -l < "$1")" -eq "$2" ] || fail "$1: $(wc -l < "$1") lines, expected $2"; }
refused() {  # refused REGEX CMD...: exit 2, one error line matching REGEX
  local regex=$1; shift
  "$@" >stdout 2>stderr </dev/null
  local rc=$?
  echo "refused? exit $rc: $(head -c 300 stderr)"
  [ "$rc" -eq 2 ] || fail "$*: exit $rc, expected 2"
  [ "$(grep -c 'error:' stderr)" -eq 1 ] || fail "$*: not one error line"
  grep -Eq -- "$regex" stderr || fail "$*: stderr does not match /$regex/"
}
no_temps() { local t; t=$(ls -A "$@" | grep '\.tmp\.' || true); [ -z "$t" ] || fail "temporary left: $t"; }
run=(--duration 0.01)

# /dev/null: accepted (a character device, written directly, never replaced).
"$sim" "${run[@]}" -o /dev/null 2>err.txt || fail "-o /dev/null: $(cat err.txt)"
[ -c /dev/null ] || fail "/dev/null is no longer a character device"
"$batch" --seed 1..2 --duration 0.01 -q -o /dev/null || fail "wmr_batch -o /dev/null"

# /dev/stdout: a pipe (written directly) and a regular file (through the link to it).
n=$("$sim" "${run[@]}" -o /dev/stdout 2>/dev/null | wc -l)
[ "$n" -eq 11 ] || fail "-o /dev/stdout into a pipe: $n lines"
"$sim" "${run[@]}" -o /dev/stdout >stdout_file.csv 2>err.txt || fail "-o /dev/stdout > file: $(cat err.txt)"
rows stdout_file.csv 11
[ -L /dev/stdout ] || fail "/dev/stdout is no longer a symbolic link"
no_temps . /dev
"$batch" --seed 1..2 --duration 0.01 -q -o /dev/stdout >batch_stdout.csv || fail "wmr_batch -o /dev/stdout"
rows batch_stdout.csv 3

# A symbolic link to a file in another directory: written through, the link stays.
mkdir real links
echo old > real/target.csv
ln -s ../real/target.csv links/out.csv
"$sim" "${run[@]}" -o links/out.csv 2>err.txt || fail "through a link: $(cat err.txt)"
[ -L links/out.csv ] || fail "links/out.csv is no longer a link"
rows real/target.csv 11
no_temps real links
# ... to a file that does not exist yet: refused (a link to nothing).
ln -s ../real/missing.csv links/dangling.csv
refused "links/dangling.csv': it is a symbolic link to a file or directory that does not exist" "$sim" "${run[@]}" -o links/dangling.csv
[ ! -e real/missing.csv ] || fail "real/missing.csv created"

# An output that is an input: refused, the input unchanged.
cp "$robot" robot.urdf
ln -s robot.urdf robot_link.urdf
refused "cannot write 'robot.urdf': it is the --robot file" "$sim" "${run[@]}" --robot robot.urdf -o robot.urdf
refused "cannot write 'robot_link.urdf': it is the --robot file" "$sim" "${run[@]}" --robot robot.urdf -o robot_link.urdf
cmp -s "$robot" robot.urdf || fail "robot.urdf changed"
awk 'BEGIN {print "t,x,y"; for (i = 0; i <= 20; i++) printf "%d,%d,0\n", i, i}' > path.csv
cp path.csv path.orig
refused "it is the --traj file" "$sim" "${run[@]}" --traj file:path.csv -o path.csv
printf 'duration = 0.01\n' > run.toml
refused "it is the --config file" "$sim" --config run.toml -o run.toml
refused "--write-config: cannot write 'robot.urdf': it is the --robot file" "$sim" "${run[@]}" --robot robot.urdf --write-config robot.urdf -o x.csv
refused "it is the --robot file" "$batch" --seed 1..2 --duration 0.01 --robot robot.urdf -o robot.urdf
refused "it is the file of --traj file:path.csv" "$batch" --traj line,file:path.csv --duration 0.01 -o path.csv
cmp -s "$robot" robot.urdf || fail "robot.urdf changed"
cmp -s path.orig path.csv || fail "path.csv changed"

# A write-protected file: refused, replaced with --force.
echo protected > ro.csv
chmod 444 ro.csv
refused "ro.csv': the file is write-protected; give --force" "$sim" "${run[@]}" -o ro.csv
[ "$(cat ro.csv)" = protected ] || fail "ro.csv changed without --force"
"$sim" "${run[@]}" --force -o ro.csv 2>/dev/null || fail "--force did not replace ro.csv"
rows ro.csv 11
echo protected > ro2.csv
chmod 444 ro2.csv
refused "write-protected" "$batch" --seed 1..2 --duration 0.01 -o ro2.csv
"$batch" --seed 1..2 --duration 0.01 -q --force -o ro2.csv || fail "wmr_batch --force"
rows ro2.csv 3

# wmr_batch: the summary must not be one of the traces.
mkdir traces
refused "it is the trace of scenario 1 \(--trace-dir\)" "$batch" --seed 1..3 --duration 0.01 --trace-dir traces -o traces/scenario_000001.csv
refused "it is the trace of scenario 2" "$batch" --seed 1..3 --duration 0.01 --trace-dir traces -o ./traces/../traces/scenario_000002.csv
[ -z "$(ls -A traces)" ] || fail "traces written by a refused batch: $(ls traces)"
"$batch" --seed 1..3 --duration 0.01 -q --trace-dir traces -o traces/summary.csv || fail "summary beside the traces"
[ "$(ls traces | wc -l)" -eq 4 ] || fail "traces + summary: $(ls traces)"

# A FIFO: written directly when someone reads it, refused at once when nobody does.
mkfifo fifo.csv
# The test holds the FIFO open (read and write) itself, so there is a reader
# before wmr_sim opens it (no race with a background reader); the 11 rows fit
# in the pipe's buffer and are read back after the run.
exec 3<>fifo.csv
timeout 20 "$sim" "${run[@]}" -o fifo.csv 2>err.txt || fail "FIFO with a reader: $(cat err.txt)"
timeout 5 head -n 11 <&3 > from_fifo.csv
exec 3>&-
rows from_fifo.csv 11
[ -p fifo.csv ] || fail "fifo.csv is no longer a FIFO"
refused "fifo.csv': it is a FIFO \(a pipe\) that nobody reads" timeout 10 "$sim" "${run[@]}" -o fifo.csv
no_temps .
[ $status -eq 0 ] && echo "all output path checks passed"
exit $status
