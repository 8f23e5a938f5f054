#!/usr/bin/env bash
# scripts/valgrind-suite.sh: the test suite under valgrind memcheck, on a
# Release build with the tests. Any memcheck error or definite or indirect leak
# fails it (--error-exitcode).
#
# The build: the README command's tree build/ when it is configured as this
# needs (CMAKE_BUILD_TYPE Release, WMR_BUILD_TESTS ON, no -fsanitize in
# CMAKE_CXX_FLAGS): in CI the README stage has just built it, so the build here
# is a no-op check instead of a third whole build; otherwise (a developer
# running this alone, or a build/ configured otherwise) preset release, build
# dir build-rel (the same configuration). WMR_VALGRIND_BUILD=DIR takes the
# tree DIR as it is (configured as above; not rebuilt).
#
# The programs run WMR_VALGRIND_JOBS at a time (default: nproc), longest first;
# each result is printed when all have ended, a failure with its log's tail.
#
# Run under valgrind:
#   * every Catch2 test program, all its test cases, except these, whose work
#     is arithmetic on fixed-size objects, repeated (the normal suite runs each
#     of them natively on every CI run; memcheck finds nothing in a loop that
#     a shorter run of the same loop does not show, since nothing in them
#     allocates or frees per iteration):
#       - test_csv "format_double: round trip is bit-exact and shortest" and
#         "format_float: round trips as float, shortest float form" (12 s
#         natively, ~10 min under valgrind; the formatters' buffer handling is
#         covered by the other format cases and every CSV written below);
#       - test_recovery "recovery: from 16 bearings of the target at 1 and 3 m
#         the ASMC settles on line and circle" (128 closed loops of 30 s) and
#         "recovery: the feedback-linearisation baselines come back from
#         behind too" (32 of 30 s): 13 s natively, ~15 min under valgrind on
#         one core; the supervisor's every branch (in charge, the hand-over
#         ramp, handing back) runs in the program's other cases and in
#         test_faults' "target straight behind the robot", each once;
#       - test_faults "one NaN or Inf measurement entry for one step" (24
#         runs of 40 s that differ only in which entry is bad; the guard,
#         all_finite() over the measurement and reference, is the same code
#         for every entry): the NaN/Inf bursts of the next case (random
#         entries, double and float) take that guard and the held-torque
#         path under valgrind.
#       - test_srwnn "float wavelet exp: within 2 ulp of e^x over [-96 ln 2,
#         0], 0 below, NaN stays NaN" (17 million arguments through a scalar
#         function of one float: no memory but its locals) and test_trajectory
#         "reference generator: stepped through 24 h at 1 kHz, ..." (86 million
#         steps of a scalar phase accumulator): 0.1-0.3 s natively, 1-2 min
#         each under valgrind; the same functions run under valgrind in every
#         closed loop of the other programs.
#       - test_outcomes "far starts ..." (12 runs of 65 s) and "traction control
#         over a gain grid ..." (up to 36 runs of 40 s), "tipped on MuJoCo ..." (two
#         40 s MuJoCo runs; test_mujoco runs the plant under valgrind), test_delay_compensation
#         "closed loop: a 20 ms delay's gap ..." (18 runs of 40 s): 4 s natively,
#         several minutes under valgrind; every outcome class, the recovery's
#         braking curves, the friction plant and the compensator run in the
#         programs' other cases.
#       - test_friction_plant "ROS2 on a stiff robot: ... order 2 against a fine
#         RK4 reference" (RK4 at 1,024 substeps a millisecond for the reference: 0.8 s
#         natively, about 40 s under valgrind); ROS2 and RK4 run under valgrind
#         in the program's other cases and in every friction-plant closed loop.
#       - test_float "scalar_of_count and float_of_i64 (the target's own
#         conversion) ...": not for its length but because valgrind converts a
#         64-bit integer to float through double and so rounds twice (2^60 +
#         2^36 + 1 becomes 2^60); the native suite checks the compiler's
#         conversion, and the case before it checks the soft path against an
#         integer reference under valgrind too.
#     A name here that matches no test case is reported (the list is stale).
#   * test_soak with WMR_SOAK_SECONDS=480, the least the test accepts (12 slip
#     cycles of 40 s instead of 90; the loop allocates nothing after its
#     construction, test_no_alloc proves it, so the first 12 cycles execute
#     every path the 90 do; drift over the hour is the native run's job);
#   * test_no_alloc without the mismatched-free check (it replaces the global
#     allocator);
#   * wmr_sim through tests/cli/check_run.sh (all its successful runs) and
#     through expect_error.sh for a bad flag, a bad value, a missing output
#     directory and a bad robot file;
#   * the fuzz harnesses' corpus replay.
# Not under valgrind (plain runs in the normal suite only): the kill test (its
# signals would hit valgrind's start-up), the read-only-directory and special-
# file tests, and the installed-package test (cmake, no project code).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
scripts/install-deps.sh valgrind

# The build tree: build/ when configured as required, else the release preset.
configured_as_required() {  # dir
  local cache=$1/CMakeCache.txt
  [ -f "$cache" ] || return 1
  grep -Eqx 'CMAKE_BUILD_TYPE:STRING=Release' "$cache" || return 1
  grep -Eqix 'WMR_BUILD_TESTS:BOOL=(ON|TRUE|YES|1)' "$cache" || return 1
  ! grep -Eq '^CMAKE_CXX_FLAGS:STRING=.*-fsanitize' "$cache"
}
if [ -n "${WMR_VALGRIND_BUILD:-}" ]; then
  tree=$WMR_VALGRIND_BUILD
  configured_as_required "$tree" || { echo "valgrind: $tree is not a Release build with WMR_BUILD_TESTS=ON"; exit 1; }
  echo "valgrind: using $tree as it is (WMR_VALGRIND_BUILD)"
elif configured_as_required build; then
  tree=build
  echo "valgrind: using build/ (Release, WMR_BUILD_TESTS=ON: the README command's tree)"
  cmake --build build -j2
else
  tree=build-rel
  echo "valgrind: build/ is absent or not a Release build with the tests: preset release (build-rel)"
  cmake --preset release
  cmake --build --preset release
fi
bin=$(cd "$tree" && pwd)/bin

vg=(valgrind --tool=memcheck --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect
    --errors-for-leak-kinds=definite,indirect --num-callers=30 --quiet)
# A hung program fails with its name (exit 124) before CI's 600 s stage budget
# ends the whole script; WMR_VALGRIND_TIMEOUT (seconds) for slower machines.
limit=(timeout --kill-after=10 "${WMR_VALGRIND_TIMEOUT:-500}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
jobs_max=${WMR_VALGRIND_JOBS:-$(nproc)}
names=()
# Each job writes its log and "exit seconds" to $work/job.N.*; results are
# printed in launch order once all have ended.
run() {  # name, command...
  local name=$1 n=${#names[@]}; shift
  names+=("$name")
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
  (
    t0=$SECONDS rc=0
    "$@" >"$work/job.$n.log" 2>&1 || rc=$?
    echo "$rc $((SECONDS - t0))" >"$work/job.$n.rc"
  ) &
}

# Longest first (memcheck seconds of one run on 2 cores shared with other
# builds, 940 s in all: controller_conformance 433, mujoco 255, friction_plant
# 139, faults 135, pose_rate_estimator 134, soak 107, batch 85, backstepping 70,
# csv 60, float 52; every other run below 50), then the rest in name order; a
# program not built here is passed over.
first=(test_controller_conformance test_mujoco test_friction_plant test_faults test_pose_rate_estimator
       test_soak test_batch test_backstepping test_csv test_float)
programs=()
for t in "${first[@]}"; do
  if [ -x "$bin/$t" ]; then programs+=("$bin/$t"); fi
done
for t in "$bin"/test_*; do
  case " ${first[*]} " in *" $(basename "$t") "*) ;; *) programs+=("$t") ;; esac
done

# The test cases left out under valgrind (see the header), by program.
declare -A leave_out
leave_out[test_csv]="format_double: round trip is bit-exact and shortest
format_float: round trips as float, shortest float form"
leave_out[test_recovery]="recovery: from 16 bearings of the target at 1 and 3 m the ASMC settles on line and circle
recovery: the feedback-linearisation baselines come back from behind too"
leave_out[test_faults]="one NaN or Inf measurement entry for one step: reported, torque held, nothing learnt, no trace left"
leave_out[test_srwnn]="float wavelet exp: within 2 ulp of e^x over [-96 ln 2, 0], 0 below, NaN stays NaN"
leave_out[test_trajectory]="reference generator: stepped through 24 h at 1 kHz, the float circle is as accurate at the end as at the start, and a float time is not"
# Issue 22's long closed loops (12 runs of 65 s, a gain grid of 36 runs of 40 s, 18 runs of 40 s):
# the same code paths as the cases kept (one of each outcome, the compensator's unit cases).
leave_out[test_outcomes]="far starts: 20 m from the path, target ahead or behind, no controller diverges with its defaults
traction control over a gain grid: ok on friction wherever the paper plant without slip is ok
tipped on MuJoCo: fl-i without traction control or torque limit pitches past the tip-over angle
delay compensation with a robot's sensors: 20 ms no worse than twice the undelayed run"
leave_out[test_friction_plant]="ROS2 on a stiff robot: stable at 31 times RK4's step, order 2 against a fine RK4 reference"
leave_out[test_float]="scalar_of_count and float_of_i64 (the target's own conversion) round to nearest even"
leave_out[test_tune]="tuning: a deliberately bad gain set (fl, K = 0.8, Lambda 0.3) is improved 5 times on a short run"
leave_out[test_delay_compensation]="closed loop: a 20 ms delay's gap is mostly closed, also with the delay assumed off by 1 period or 25%"

for t in "${programs[@]}"; do
  name=$(basename "$t")
  args=()
  if [ -n "${leave_out[$name]:-}" ]; then
    listed=$("$t" --list-test-names-only 2>/dev/null || true)
    while IFS= read -r c; do
      grep -Fqx -- "$c" <<<"$listed" || echo "valgrind: note: '$c' is not a test case of $name (update the list)"
      c=${c//\\/\\\\}; c=${c//,/\\,}; c=${c//\[/\\[}; c=${c//]/\\]}
      args+=("~$c")  # escaped: a comma separates Catch2 test specs, [ starts a tag
    done <<<"${leave_out[$name]}"
  fi
  case $name in
    test_soak) run "$name (480 s)" env WMR_SOAK_SECONDS=480 "${limit[@]}" "${vg[@]}" "$t" ;;
    # It replaces the global operator new/delete and malloc/free with counting
    # versions; valgrind replaces operator new too, so every delete looks
    # "mismatched". Everything else is still checked.
    test_no_alloc) run "$name (mismatched-free check off)" "${limit[@]}" "${vg[@]}" --show-mismatched-frees=no "$t" ;;
    *) if [ ${#args[@]} -gt 0 ]; then
         run "$name (${#args[@]} cases left out)" "${limit[@]}" "${vg[@]}" "$t" "${args[@]}"
       else
         run "$name" "${limit[@]}" "${vg[@]}" "$t"
       fi ;;
  esac
done

# wmr_sim through a wrapper, so that the CLI scripts run it under valgrind.
cat >"$work/wmr_sim" <<WRAP
#!/usr/bin/env bash
exec ${vg[*]} $bin/wmr_sim "\$@"
WRAP
chmod +x "$work/wmr_sim"
# valgrind exits 99 on an error, which expect_error.sh would take for a refusal:
# its log is checked for memcheck output as well.
vgw=(${vg[*]} --log-file=$work/vg.%p.log)
cat >"$work/wmr_sim_err" <<WRAP
#!/usr/bin/env bash
exec ${vgw[*]} $bin/wmr_sim "\$@"
WRAP
chmod +x "$work/wmr_sim_err"
run "wmr_sim: check_run.sh" "${limit[@]}" tests/cli/check_run.sh "$work/wmr_sim"
expect=tests/cli/expect_error.sh
run "wmr_sim refuses --bogus" $expect "--bogus" -- "$work/wmr_sim_err" -o @OUT@ --bogus
run "wmr_sim refuses --gain-k nan" $expect "--gain-k" -- "$work/wmr_sim_err" -o @OUT@ --gain-k nan
run "wmr_sim refuses a missing directory" $expect "does not exist" -- "$work/wmr_sim_err" -o /nonexistent-dir/x.csv
run "wmr_sim refuses bad/skid_steer_unequal_sides.urdf" $expect "different numbers" -- "$work/wmr_sim_err" -o @OUT@ \
    --duration 0.1 --robot "$root/tests/data/urdf/bad/skid_steer_unequal_sides.urdf"
run "wmr_sim refuses bad/nan_mass.urdf" $expect "non-finite" -- "$work/wmr_sim_err" -o @OUT@ --duration 0.1 \
    --robot "$root/tests/data/urdf/bad/nan_mass.urdf"
run "fuzz replay: urdf" "${limit[@]}" "${vg[@]}" "$bin/fuzz_urdf_replay" tests/fuzz/corpus/urdf \
    tests/fuzz/regressions/urdf data tests/data/urdf
run "fuzz replay: sim_cli" "${limit[@]}" "${vg[@]}" "$bin/fuzz_sim_cli_replay" tests/fuzz/corpus/sim_cli \
    tests/fuzz/regressions/sim_cli
wait

failed=()
for n in "${!names[@]}"; do
  read -r rc secs <"$work/job.$n.rc" || { rc=? secs=?; }
  if [ "$rc" = 0 ]; then
    echo "valgrind: PASS ${names[$n]} ($secs s)"
  else
    why="exit $rc"
    [ "$rc" != 124 ] || why="over WMR_VALGRIND_TIMEOUT (${WMR_VALGRIND_TIMEOUT:-500} s)"
    echo "valgrind: FAIL ${names[$n]} ($why, $secs s)"; tail -40 "$work/job.$n.log"; failed+=("${names[$n]}")
  fi
done
if ls "$work"/vg.*.log >/dev/null 2>&1 && [ -n "$(cat "$work"/vg.*.log)" ]; then
  echo "valgrind: FAIL memcheck reports from refused runs:"; cat "$work"/vg.*.log; failed+=("refused runs")
fi

if [ ${#failed[@]} -gt 0 ]; then
  echo "valgrind: ${#failed[@]} failed: ${failed[*]}"
  exit 1
fi
echo "valgrind: all clean ($tree, ${#names[@]} runs, $jobs_max at a time)"
