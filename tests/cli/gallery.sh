#!/usr/bin/env bash
# gallery.sh WMR_SIM DATA_DIR TEST_DATA_DIR: every gallery robot (data/robots)
# and the xacro-shaped test URDF track line, circle and figure8 with the
# defaults (--fit-robot auto, the motors from the URDF's <limit>, the torque
# limit from the robot), with every controller: ok (settled below the ok
# threshold: issue 22's goal), the torque within the motor's stall torque and
# the wheel speed within its no-load speed (2% margin: a wheel can be pushed a
# little past it by the slip and the other wheel, docs/MODEL.md "Actuators").
# The skid-steer robots (Husky, Jackal) run as their equivalent differential drive here (the paper's plant).
# And the TurtleBot3-sized robot with --motor-stall-torque 1.5
# --motor-no-load-speed 6.4 tracks the circle with a steady error under 5 cm.
set -eu
sim=$1 data=$2 tdata=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
num() { sed -n "s/.*$1 \([0-9.e+-]*\).*/\1/p" "$2"; }

# robot file | stall torque (N m) | no-load speed (rad/s), as their <limit> say
while IFS='|' read -r urdf stall speed; do
  for traj in line circle figure8; do
    for ctrl in asmc fl fl-i backstepping smc pure-pursuit; do
      "$sim" --robot "$urdf" --traj "$traj" --controller "$ctrl" -o run.csv 2> out.txt ||
        fail "$(basename "$urdf") $traj $ctrl: exit $?: $(cat out.txt)"
      grep -q ": ok (settled at" out.txt || fail "$(basename "$urdf") $traj $ctrl not ok: $(cat out.txt)"
      tau=$(num 'max |tau|' out.txt)
      wheel=$(num 'max wheel speed' out.txt)
      awk -v t="$tau" -v s="$stall" -v w="$wheel" -v n="$speed" 'BEGIN {exit !(t <= s * (1 + 1e-9) && w <= 1.02 * n)}' ||
        fail "$(basename "$urdf") $traj $ctrl: |tau| $tau (stall $stall), wheel $wheel rad/s (no-load $speed)"
      echo "$(basename "$urdf") $traj $ctrl: $(sed -n 's/.*\(steady error [^ ]* m\).*/\1/p' out.txt), |tau| $tau, wheel $wheel"
    done
  done
done <<EOF2
$data/robots/turtlebot3_burger.urdf|1.5|6.3879
$data/robots/turtlebot3_waffle.urdf|3.0|8.0634
$data/robots/turtlebot3_waffle_pi.urdf|3.0|8.0634
$data/robots/kobuki.urdf|1.28|20
$data/robots/pioneer3dx.urdf|12.4|12.31
$data/robots/mir100.urdf|50.7|24
$data/robots/husky.urdf|101.2|6.057
$data/robots/jackal.urdf|17.78|20.41
$tdata/urdf/xacro_shaped/diff_drive.urdf|1.5|6.5
EOF2

"$sim" --robot "$data/robots/turtlebot3_burger.urdf" --traj circle --motor-stall-torque 1.5 --motor-no-load-speed 6.4 \
  -o tb3.csv 2> tb3.txt || fail "TurtleBot3 circle: $(cat tb3.txt)"
e=$(num 'steady error' tb3.txt)
awk -v e="$e" 'BEGIN {exit !(e < 0.05)}' || fail "TurtleBot3 circle steady error $e m (goal < 0.05 m)"
echo "TurtleBot3, 1.5 N m / 6.4 rad/s, circle: steady error $e m"
echo "gallery checks passed"
