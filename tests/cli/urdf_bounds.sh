#!/usr/bin/env bash
# urdf_bounds.sh WMR_SIM ROBOT_URDF [OUT_DIR]: adversarial robot files (issue 13)
# refused by the loader's bounds and tree checks before the XML parsers can
# crash, recurse or go quadratic: each run must end within 20 s (under 1 GiB
# of address space unless sanitized) with exit 2, exactly one "error:" line
# that names the limit or the problem, and no output file. The files are
# generated from ROBOT_URDF (a valid robot): the class of each input, not one
# input, is what is checked (several sizes per limit). With OUT_DIR the
# small inputs are also copied there (to refresh tests/fuzz/regressions/urdf).
set -u
sim=$1 robot=$2 keep=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
limit_vm=yes
[ "${WMR_SANITIZED:-0}" = 1 ] && limit_vm=no

head_part() { sed -n '1,/<robot /p' "$robot"; }     # up to and including <robot ...>
body_part() { sed -n '/<robot /,/<\/robot>/p' "$robot" | sed '1d;$d'; }
valid_with() {  # valid_with TEXT: the robot with TEXT inserted before </robot>
  head_part; body_part; printf '%s\n' "$1"; echo '</robot>'
}

# expect NAME REGEX: run on NAME.urdf, check the refusal
expect() {
  local name=$1 regex=$2 rc t0 t1
  t0=$(date +%s.%N)
  if [ $limit_vm = yes ]; then
    ( ulimit -v 1048576; exec timeout 20 "$sim" --duration 0.01 -o out.csv --robot "$name.urdf" ) >stdout 2>stderr </dev/null
  else
    timeout 60 "$sim" --duration 0.01 -o out.csv --robot "$name.urdf" >stdout 2>stderr </dev/null
  fi
  rc=$?
  t1=$(date +%s.%N)
  printf '%-28s %8s bytes  exit %3d  %5.2f s  %s\n' "$name" "$(stat -c %s "$name.urdf")" "$rc" \
    "$(echo "$t1 - $t0" | bc)" "$(head -c 200 stderr | head -n1)"
  local bad=0
  [ "$rc" -eq 2 ] || { echo "  FAIL: exit $rc, expected 2"; bad=1; }
  [ "$(grep -c 'error:' stderr)" -eq 1 ] || { echo "  FAIL: expected one 'error:' line:"; head -c 600 stderr; bad=1; }
  [ "$(wc -l < stderr)" -eq 1 ] || { echo "  FAIL: stderr has $(wc -l < stderr) lines"; bad=1; }
  grep -Eq -- "$regex" stderr || { echo "  FAIL: stderr does not match /$regex/"; bad=1; }
  [ ! -e out.csv ] || { echo "  FAIL: out.csv written"; bad=1; }
  [ $bad -eq 0 ] || status=1
  if [ -n "$keep" ] && [ "$(stat -c %s "$name.urdf")" -le 65536 ]; then cp "$name.urdf" "$keep/bounds-$name.urdf"; fi
}
# accept NAME: the robot still loads (a file just inside a limit)
accept() {
  local name=$1
  timeout 60 "$sim" --duration 0.01 -o out.csv --robot "$name.urdf" >stdout 2>stderr </dev/null
  local rc=$?
  echo "$name: exit $rc (accepted)"
  [ "$rc" -eq 0 ] || { echo "  FAIL: a file inside the limits is refused: $(cat stderr)"; status=1; }
  rm -f out.csv
}

nest() {  # nest DEPTH: DEPTH nested <x> elements inside a <gazebo> (1 + 1 levels above)
  awk -v d="$1" 'BEGIN { for (i = 0; i < d; i++) printf "<x>"; for (i = 0; i < d; i++) printf "</x>"; print "" }'
}

# Depth: 62 levels (robot > gazebo > 62 x = 64) is accepted, 65 and 10k refused.
valid_with "<gazebo>$(nest 62)</gazebo>" > depth_ok.urdf
accept depth_ok
for d in 63 1000 10000 200000; do
  valid_with "<gazebo>$(nest "$d")</gazebo>" > "depth_$d.urdf"
  expect "depth_$d" "nested more than 64 levels deep"
done

# Attributes of one element: 100 accepted, 101 and 200k refused (TinyXML's duplicate check is quadratic).
attrs() { awk -v n="$1" 'BEGIN { printf "<gazebo"; for (i = 0; i < n; i++) printf " a%d=\"%d\"", i, i; print "/>" }'; }
valid_with "$(attrs 100)" > attrs_ok.urdf
accept attrs_ok
for n in 101 200000; do
  valid_with "$(attrs "$n")" > "attrs_$n.urdf"
  expect "attrs_$n" "more than 100 attributes"
done

# Elements: more than 200,000 (flat, under the depth limit).
awk 'BEGIN { for (i = 0; i < 200001; i++) printf "<e/>"; print "" }' > flat.txt
valid_with "<gazebo>$(cat flat.txt)</gazebo>" > elements_200001.urdf
expect elements_200001 "more than 200000 XML elements"

# Links and joints: a chain of links (urdfdom destroys its model recursively along it).
chain() {  # chain N: N more (massless) links, each hanging from the previous one
  awk -v n="$1" 'BEGIN { p = "base_link"; for (i = 0; i < n; i++) {
    printf "<link name=\"%d\"/><joint name=\"j%d\" type=\"fixed\"><parent link=\"%s\"/><child link=\"%d\"/></joint>\n", i, i, p, i
    p = i } }'
}
valid_with "$(chain 990)" > chain_ok.urdf
accept chain_ok
for n in 1000 150000; do
  valid_with "$(chain "$n")" > "chain_$n.urdf"
  expect "chain_$n" "more than 1000 <link> elements"
done
awk 'BEGIN { for (i = 0; i < 1001; i++) printf "<joint name=\"j%d\" type=\"fixed\"/>\n", i }' > joints.txt
valid_with "$(cat joints.txt)" > joints_1001.urdf
expect joints_1001 "more than 1000 <joint> elements"

# Not one well-formed document.
{ cat "$robot"; echo '<robot name="second"/>'; } > two_roots.urdf
expect two_roots "a second root element <robot>"
{ cat "$robot"; echo 'garbage'; } > trailing_text.urdf
expect trailing_text "text after the end of the root element"
{ echo '<?xml version="1.0"?>'; echo '<!DOCTYPE robot [ <!ENTITY m "2"> ]>'; sed '1,/^-->/d' "$robot"; } > doctype.urdf
expect doctype "<!DOCTYPE declaration .*not supported"
{ head_part; echo '<!ENTITY x "y">'; body_part; echo '</robot>'; } > entity.urdf
expect entity "<!ENTITY declaration"

# The tree: one root, every joint's links exist, one parent per link, no cycle.
valid_with '<joint name="ghost_joint" type="fixed"><parent link="base_link"/><child link="nowhere"/></joint>' > missing_child.urdf
expect missing_child "joint 'ghost_joint' .*child link 'nowhere', which is not a <link>"
valid_with '<link name="p"/><joint name="ghost_joint" type="fixed"><parent link="nowhere"/><child link="p"/></joint>' > missing_parent.urdf
expect missing_parent "joint 'ghost_joint' .*parent link 'nowhere', which is not a <link>"
valid_with '<joint name="again" type="fixed"><parent link="base_link"/><child link="caster_link"/></joint>' > two_parents.urdf
expect two_parents "link 'caster_link' is the child of two joints, 'caster_joint' and 'again'"
valid_with '<joint name="self" type="fixed"><parent link="base_link"/><child link="base_link"/></joint>' > self_loop.urdf
expect self_loop "joint 'self' .*connects link 'base_link' to itself"
cyc='<link name="m1"><inertial><mass value="100"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link><link name="m2"/>
<joint name="k1" type="fixed"><parent link="m1"/><child link="m2"/></joint><joint name="k2" type="fixed"><parent link="m2"/><child link="m1"/></joint>'
valid_with "$cyc" > detached_cycle.urdf
expect detached_cycle "links 'm1', 'm2' cannot be reached from the root link 'base_link': their joints form a cycle"
valid_with '<link name="loose"/>' > two_trees.urdf
expect two_trees "not one tree: 2 links have no parent joint \('base_link', 'loose'\)"

# Comments, processing instructions and CDATA: nodes of the parser's tree too (issue 26 I).
flood() { awk -v n="$2" -v t="$1" 'BEGIN { for (i = 0; i < n; i++) printf "%s", t; print "" }'; }
valid_with "$(flood '<!-- c -->' 199000)" > comments_ok.urdf  # and the robot's own comments
accept comments_ok
for n in 200001 2300000; do
  valid_with "$(flood '<!---->' "$n")" > "comments_$n.urdf"
  expect "comments_$n" "more than 200000 XML comments"
  valid_with "$(flood '<?a?>' "$n")" > "pis_$n.urdf"
  expect "pis_$n" "more than 200000 XML processing instructions and CDATA sections"
done
valid_with "$(flood '<![CDATA[x]]>' 300000)" > cdata_300000.urdf
expect cdata_300000 "more than 200000 XML processing instructions and CDATA sections"

[ $status -eq 0 ] && echo "every adversarial robot file refused with one line, in bounded time"
exit $status
