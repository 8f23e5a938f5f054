#!/usr/bin/env bash
# compare_host_qemu.sh QEMU ELF HOST_EXE [BOARD [CPU_NAME [MODE]]]
#
# Runs the firmware image on an emulated Cortex-M (QEMU BOARD, default
# mps2-an386; output over semihosting) and the native host float build of the
# same firmware sources, and compares every printed `row` (k, t, x_P, y_P, e1,
# e2, tau_R, tau_L, w_norm, status) and the `summary` line.
#
# Both runs are IEEE-754 single precision with the same operations in the same
# order (-ffp-contract=off, no fast-math, correctly rounded + - * / sqrt on
# the FPUs and in libgcc's soft float alike), so they differ only in libm and
# in one diagnostic:
#   * libm. The M7 (double-precision FPU) links newlib's double-based float
#     functions (sinf/cosf/expf/tanhf from Arm's optimized-routines, the same
#     code as glibc's): results identical to the host's. The M4F and the M3
#     link newlib's fdlibm-derived float functions, each within 1 ulp of glibc's
#     but not always equal; and newlib's hard-float multilib (M4F) is compiled
#     with fused multiply-adds (vfma in __kernel_sinf, __kernel_cosf,
#     __ieee754_expf, expm1f, atanf) where the soft-float one (M3) cannot be,
#     so the M4F and the M3 also differ from each other in the last bit now
#     and then. The closed loop is stable: such a perturbation neither grows
#     nor adds up, the runs stay a few ulps apart (measured over the 6 s run:
#     at most 4.8e-7 m in x_P, 7.6e-6 N m in torque, on both).
#   * w_norm, the norm of the weights: the host's Eigen sums it with SSE, in
#     another order than the target's scalar code (a build with
#     -DEIGEN_DONT_VECTORIZE equals the M7 on every line): relative difference
#     measured 1.0e-7.
# MODE exact (the M7): every field bit for bit except w_norm (relative <= 1e-5).
# MODE bound (default; the M4F, the M3), 40 ulps of a coordinate below 8 m:
#   t, k, status     identical (exact in float on both)
#   x_P, y_P, e1, e2 |difference| <= 2e-5 m
#   tau_R, tau_L     |difference| <= 1e-3 N m (2e-5 m through Mhat h^-1 K Lambda, ~60 N m/m, rounded up)
#   w_norm           relative difference <= 1e-5
#   summary errors   |difference| <= 2e-5 m, torque <= 1e-3 N m, faults identical
# A real difference (a gain off by 1e-4, Mhat off by 1e-4 relative) exceeds
# them. The script prints how many lines were bit-identical and the largest
# differences.
set -u
qemu=$1
elf=$2
host=$3
board=${4:-mps2-an386}
cpu=${5:-Cortex-M4F}
mode=${6:-bound}
case $mode in exact) tol_m=0 tol_tau=0 ;; bound) tol_m=2e-5 tol_tau=1e-3 ;; *) echo "FAIL: mode $mode"; exit 1 ;; esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$qemu" -M "$board" -nographic -semihosting -icount shift=10 -kernel "$elf" </dev/null >"$work/qemu.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { cat "$work/qemu.txt"; fail "the firmware exited with status $rc under QEMU $board"; }
"$host" >"$work/host.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { cat "$work/host.txt"; fail "the host float build exited with status $rc"; }

grep -E '^(row|summary) ' "$work/qemu.txt" >"$work/q" || true
grep -E '^(row|summary) ' "$work/host.txt" >"$work/h" || true
nq=$(wc -l <"$work/q")
nh=$(wc -l <"$work/h")
[ "$nq" -gt 10 ] || fail "QEMU printed only $nq result lines"
[ "$nq" -eq "$nh" ] || fail "QEMU printed $nq result lines, the host $nh"

paste -d '\n' "$work/h" "$work/q" | awk -v tm="$tol_m" -v tt="$tol_tau" '
  function abs(v) { return v < 0 ? -v : v }
  function check(name, a, b, tol, rel,   d) {
    d = abs(a - b); if (rel) d = d / (abs(a) > 1e-30 ? abs(a) : 1)
    if (d > worst[name]) worst[name] = d
    if (d > tol) { printf "FAIL: line %d %s host %s qemu %s (|difference| %.3g > %g)\n", NR/2, name, a, b, d, tol; bad = 1 }
  }
  NR % 2 == 1 { split($0, h, " "); hl = $0; next }
  {
    n = split($0, q, " ")
    if (q[1] != h[1] || n != length(h)) { print "FAIL: lines differ in shape: " hl " | " $0; bad = 1; next }
    if ($0 == hl) ++same
    ++lines
    if (q[1] == "row") {
      if (q[2] != h[2] || q[3] != h[3] || q[11] != h[11]) { print "FAIL: k, t or status differ: " hl " | " $0; bad = 1 }
      check("x_P", h[4], q[4], tm, 0); check("y_P", h[5], q[5], tm, 0)
      check("e1", h[6], q[6], tm, 0);  check("e2", h[7], q[7], tm, 0)
      check("tau_R", h[8], q[8], tt, 0); check("tau_L", h[9], q[9], tt, 0)
      check("w_norm", h[10], q[10], 1e-5, 1)
    } else {
      check("rms_e", h[3], q[3], tm, 0); check("mean_e_last_1s", h[5], q[5], tm, 0)
      check("max_e_after_3s", h[7], q[7], tm, 0); check("max_tau_after_1s", h[9], q[9], tt, 0)
      check("w_norm", h[11], q[11], 1e-5, 1)
      if (q[13] != h[13]) { print "FAIL: fault flags differ: " h[13] " vs " q[13]; bad = 1 }
    }
  }
  END {
    printf "%d result lines compared, %d bit-identical; largest differences:", lines, same
    for (k in worst) printf " %s %.3g", k, worst[k]
    printf "\n"
    exit bad
  }' || fail "QEMU and the host float build differ beyond the tolerances"
grep -q '^PASS$' "$work/qemu.txt" || fail "the firmware did not print PASS under QEMU"
grep -q '^PASS$' "$work/host.txt" || fail "the host build did not print PASS"
if [ "$mode" = exact ]; then
  echo "QEMU $board ($cpu, newlib) and the host float build agree bit for bit (w_norm within 1e-5 relative)"
else
  echo "QEMU $board ($cpu, newlib) and the host float build agree within the stated tolerances"
fi
