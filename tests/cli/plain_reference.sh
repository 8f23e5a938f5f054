#!/usr/bin/env bash
# plain_reference.sh WMR_PLAIN_REFERENCE WMR_SIM: the plain reference of the
# paper's circle run (bench/plain_reference.cpp, issue 27), the denominator of
# docs/PERFORMANCE.md's ratios, runs the scenario wmr_sim runs: over 5 s every
# one of wmr_sim's first 14 CSV columns (t, x_D, y_D, x_P, y_P, x_M, y_M,
# theta, e1, e2, s1, s2, tau_R, tau_L) within 1e-9 of
# `wmr_sim --traj circle --preset paper`'s at every step (it is bit-identical
# where this was written; a wrong sign or term anywhere in its equations moves
# them by far more), its final line is its last row, and it refuses a bad
# duration. The comparison itself is checked on a made difference first.
set -eu
ref=$1
sim=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$ref" 5 --csv >"$work/ref.csv" 2>"$work/ref.final" || fail "wmr_plain_reference 5 --csv: $(cat "$work/ref.final")"
"$sim" --traj circle --preset paper --duration 5 -o "$work/sim.csv" 2>"$work/sim.err" ||
  fail "wmr_sim: $(cat "$work/sim.err")"
"$ref" 5 >"$work/ref.line" 2>"$work/err" || fail "wmr_plain_reference 5: $(cat "$work/err")"
cmp -s "$work/ref.line" "$work/ref.final" || fail "the final line differs with and without --csv"

python3 - "$work/ref.csv" "$work/sim.csv" "$work/ref.final" <<'PY' || exit 1
import math, sys

TOL = 1e-9
ref_path, sim_path, final_path = sys.argv[1:4]


def load(path, ncols):
    with open(path) as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    return rows[0][:ncols], [[float(v) for v in r[:ncols]] for r in rows[1:]]


def worst(a, b, names):
    """Per column: the largest |difference| and its row; None when the layouts differ."""
    if len(a) != len(b):
        return None
    out = []
    for j, name in enumerate(names):
        d, at = max((abs(x[j] - y[j]), i) for i, (x, y) in enumerate(zip(a, b)))
        out.append((name, d, at))
    return out


names, ref = load(ref_path, 14)
sim_names, sim = load(sim_path, 14)
expected = "t,x_D,y_D,x_P,y_P,x_M,y_M,theta,e1,e2,s1,s2,tau_R,tau_L".split(",")
if names != expected or sim_names != expected:
    sys.exit(f"FAIL: columns: reference {names}, wmr_sim {sim_names}, expected {expected}")
if len(ref) != 5000 or len(sim) != 5000:
    sys.exit(f"FAIL: {len(ref)} reference rows and {len(sim)} wmr_sim rows, expected 5000 each")

# The comparison first: a copy with one value moved by 2e-9 must fail it.
moved = [r[:] for r in ref]
moved[2500][12] += 2e-9
if all(d <= TOL for _, d, _ in worst(moved, ref, names)):
    sys.exit("FAIL: the comparison does not see a difference of 2e-9 (self-test)")

bad = []
for name, d, at in worst(ref, sim, names):
    print(f"{name}: max |reference - wmr_sim| = {d:.3g}" + (f" (row {at + 1}, t = {ref[at][0]:g} s)" if d else ""))
    if not d <= TOL:
        bad.append(name)
if bad:
    sys.exit(f"FAIL: columns beyond {TOL:g}: {' '.join(bad)}")

# The final line: the last row's t, x_M, y_M, theta, tau_R, tau_L and |e|.
p = open(final_path).read().split()
final = dict(zip(p[0::2], (float(v) for v in p[1::2])))
last = dict(zip(names, ref[-1]))
want = {"t": last["t"], "x_M": last["x_M"], "y_M": last["y_M"], "theta": last["theta"], "tau_R": last["tau_R"],
        "tau_L": last["tau_L"], "|e|": math.hypot(last["e1"], last["e2"])}
for k, v in want.items():
    if k not in final or not abs(final[k] - v) <= 1e-12 * max(1.0, abs(v)):
        sys.exit(f"FAIL: final line {k} = {final.get(k)}, the last row's {v}: {open(final_path).read().strip()}")
print("ok: 5000 rows, 14 columns within 1e-9; final line = last row")
PY

# Refusals: no duration, a duration that is not a positive number, two durations.
for args in "" "0" "-1" "abc" "5x" "5 6"; do
  # shellcheck disable=SC2086
  if "$ref" $args >"$work/out" 2>"$work/err"; then fail "wmr_plain_reference $args ran"; fi
  grep -q "usage: wmr_plain_reference" "$work/err" || fail "wmr_plain_reference $args: $(cat "$work/err")"
done
echo "ok: refusals"
