#!/usr/bin/env bash
# scripts/valgrind-suite.sh: the test suite under valgrind memcheck (Release
# build, preset release, build dir build-rel). Any memcheck error or definite
# or indirect leak fails it (--error-exitcode). Run under valgrind:
#   * every Catch2 test program, all its test cases, except two pure-arithmetic
#     loops of test_csv ("format_double: round trip is bit-exact and shortest",
#     "format_float: round trips as float, shortest float form": 12 s natively,
#     ~10 min under valgrind, no memory management inside the loop); the soak
#     with WMR_SOAK_SECONDS=480 (12 slip cycles instead of 90); test_no_alloc
#     without the mismatched-free check (it replaces the global allocator);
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
cmake --preset release
cmake --build --preset release
bin=$root/build-rel/bin
vg=(valgrind --tool=memcheck --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect
    --errors-for-leak-kinds=definite,indirect --num-callers=30 --quiet)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=()
run() {  # name, command...
  local name=$1; shift
  local t0=$SECONDS rc=0
  "$@" >"$work/log" 2>&1 || rc=$?
  if [ "$rc" -eq 0 ]; then
    echo "valgrind: PASS $name ($((SECONDS - t0)) s)"
  else
    echo "valgrind: FAIL $name (exit $rc)"; tail -40 "$work/log"; failed+=("$name")
  fi
}

for t in "$bin"/test_*; do
  name=$(basename "$t")
  case $name in
    test_csv)
      run "$name" "${vg[@]}" "$t" "~format_double: round trip is bit-exact and shortest" \
                                  "~format_float: round trips as float, shortest float form" ;;
    test_soak) run "$name (480 s)" env WMR_SOAK_SECONDS=480 "${vg[@]}" "$t" ;;
    # It replaces the global operator new/delete and malloc/free with counting
    # versions; valgrind replaces operator new too, so every delete looks
    # "mismatched". Everything else is still checked.
    test_no_alloc) run "$name (mismatched-free check off)" "${vg[@]}" --show-mismatched-frees=no "$t" ;;
    *) run "$name" "${vg[@]}" "$t" ;;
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
run "wmr_sim: check_run.sh" tests/cli/check_run.sh "$work/wmr_sim"
expect=tests/cli/expect_error.sh
run "wmr_sim refuses --bogus" $expect "--bogus" -- "$work/wmr_sim_err" -o @OUT@ --bogus
run "wmr_sim refuses --gain-k nan" $expect "--gain-k" -- "$work/wmr_sim_err" -o @OUT@ --gain-k nan
run "wmr_sim refuses a missing directory" $expect "does not exist" -- "$work/wmr_sim_err" -o /nonexistent-dir/x.csv
run "wmr_sim refuses bad/skid_steer.urdf" $expect "skid" -- "$work/wmr_sim_err" -o @OUT@ --duration 0.1 \
    --robot "$root/tests/data/urdf/bad/skid_steer.urdf"
run "wmr_sim refuses bad/nan_mass.urdf" $expect "non-finite" -- "$work/wmr_sim_err" -o @OUT@ --duration 0.1 \
    --robot "$root/tests/data/urdf/bad/nan_mass.urdf"
if ls "$work"/vg.*.log >/dev/null 2>&1 && [ -n "$(cat "$work"/vg.*.log)" ]; then
  echo "valgrind: FAIL memcheck reports from refused runs:"; cat "$work"/vg.*.log; failed+=("refused runs")
fi
run "fuzz replay: urdf" "${vg[@]}" "$bin/fuzz_urdf_replay" tests/fuzz/corpus/urdf tests/fuzz/regressions/urdf data tests/data/urdf
run "fuzz replay: sim_cli" "${vg[@]}" "$bin/fuzz_sim_cli_replay" tests/fuzz/corpus/sim_cli tests/fuzz/regressions/sim_cli

if [ ${#failed[@]} -gt 0 ]; then
  echo "valgrind: ${#failed[@]} failed: ${failed[*]}"
  exit 1
fi
echo "valgrind: all clean"
