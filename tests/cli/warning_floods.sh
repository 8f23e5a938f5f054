#!/usr/bin/env bash
# warning_floods.sh WMR_SIM WMR_BATCH ROBOT_URDF: bounded messages (issue 13 g).
#   * a URDF warning repeated per collision (1000 times) is printed once with
#     its count; 900 distinct warnings (one impossible inertia per link) are
#     cut after 10 with "and N more warnings";
#   * wmr_batch prints the robot's warnings once, not per scenario;
#   * --progress 1e-300 prints at most 4 progress lines a second;
#   * a 128 KiB argument quoted in an error gives a line of at most ~1 KB.
set -u
sim=$1 batch=$2 robot=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }

# One warning 500 times per wheel: 500 cylinder collisions not along the axle.
col=$(awk 'BEGIN { for (i = 0; i < 500; i++) printf "<collision><geometry><cylinder radius=\"0.01\" length=\"0.01\"/></geometry></collision>" }')
sed -e "s|<link name=\"right_wheel\">|&$col|" -e "s|<link name=\"left_wheel\">|&$col|" "$robot" > repeated.urdf
"$sim" --robot repeated.urdf --duration 0.01 -o out.csv 2>err.txt || fail "repeated.urdf refused: $(head -c 300 err.txt)"
n=$(grep -c 'warning:' err.txt)
echo "1000 repeated warnings -> $n warning lines"
[ "$n" -le 4 ] || fail "repeated warnings: $n lines"
grep -q "not aligned with the axle of joint 'right_wheel_joint'.*(500 times)" err.txt || fail "no count: $(cat err.txt)"

# 900 distinct warnings: links with an impossible inertia.
links=$(awk 'BEGIN { for (i = 0; i < 900; i++) printf "<link name=\"b%d\"><inertial><mass value=\"0.001\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/></inertial></link><joint name=\"bj%d\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"b%d\"/></joint>\n", i, i, i }')
printf '%s\n' "$(sed '$d' "$robot")" "$links" '</robot>' > distinct.urdf
"$sim" --robot distinct.urdf --duration 0.01 -o out.csv 2>err.txt || fail "distinct.urdf refused: $(head -c 300 err.txt)"
# The URDF's warnings: at most 10 and one "and N more" line (the front end's own
# notes, such as "motors unknown" for a robot without motor figures, are not URDF warnings).
n=$(grep 'warning:' err.txt | grep -c 'distinct.urdf')
echo "901 distinct warnings -> $n warning lines: $(grep 'more warnings' err.txt)"
[ "$n" -le 11 ] || fail "distinct warnings: $n lines"
[ "$(grep -c 'warning:' err.txt)" -le 13 ] || fail "warnings in all: $(grep -c 'warning:' err.txt) lines"
grep -q "distinct.urdf: and 891 more warnings" err.txt || fail "no 'and N more': $(tail -n 2 err.txt)"
"$batch" --robot distinct.urdf --seed 1..50 --duration 0.01 -q -o sum.csv 2>err.txt || fail "wmr_batch: $(head -c 300 err.txt)"
n=$(grep -c 'warning:' err.txt)
echo "wmr_batch, 50 scenarios of that robot -> $n warning lines"
[ "$n" -le 11 ] || fail "wmr_batch warnings: $n lines"

# Progress: at most 4 lines a second however small --progress is.
t0=$(date +%s.%N)
"$batch" --seed 1..8 --duration 600 --jobs 2 --progress 1e-300 -o sum.csv 2>err.txt || fail "progress run"
secs=$(echo "$(date +%s.%N) - $t0" | bc)
n=$(grep -c 'scenarios (' err.txt)
echo "--progress 1e-300 over $secs s -> $n progress lines"
[ "$(echo "$n <= 4 * $secs + 2" | bc)" -eq 1 ] || fail "$n progress lines in $secs s"

# A huge argument quoted in an error: one line of bounded length.
big=$(head -c 131072 /dev/zero | tr '\0' a)
"$sim" --traj "$big" -o out.csv 2>err.txt
len=$(wc -c < err.txt)
echo "128 KiB --traj value -> error of $len bytes"
[ "$len" -le 2100 ] || fail "error of $len bytes"
[ "$(wc -l < err.txt)" -eq 1 ] || fail "error of $(wc -l < err.txt) lines"
"$batch" --gain-k "$big" -o out.csv 2>err.txt
len=$(wc -c < err.txt)
echo "128 KiB --gain-k list -> error of $len bytes"
[ "$len" -le 2100 ] || fail "wmr_batch error of $len bytes"
[ $status -eq 0 ] && echo "messages stay bounded"
exit $status
