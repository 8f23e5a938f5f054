#!/usr/bin/env bash
# scripts/ci-sanitizers.sh [ctest args...]: configure and build every target
# with AddressSanitizer + UndefinedBehaviorSanitizer (CMakePresets.json, preset
# asan-ubsan: -fsanitize=address,undefined,float-cast-overflow
# -fno-sanitize-recover=all -fno-omit-frame-pointer, build dir build-asan), then
# run the whole ctest suite under it (any sanitizer report aborts the test that
# hit it, so it fails). Extra arguments go to ctest, e.g. -R faults.
# What it is for: the project's host code. Left out: the cross-compiled
# firmware and its QEMU runs, the -fno-exceptions compile check, the installed-
# package test and the Release/-O0 determinism build (they build other code
# than the sanitized build's, or no code of ours runs in them; the preset does
# not even build them: WMR_TEST_FIRMWARE=OFF, WMR_TEST_SIM_O0=OFF); the Python
# tests (an ASan-built module needs libasan preloaded into python3; the preset
# does not build the module: WMR_BUILD_PYTHON=OFF) and the Slurm test (it
# tests Slurm's job array around wmr_batch, whose code the batch tests cover).
#
# Time (CI's budget, .ci/run): the build is most of this stage. The preset
# compiles at -O1 -g1 instead of RelWithDebInfo's -O2 -g: test_faults.cpp, the
# largest test, took 71 s of CPU to compile at -O2 -g, 29 s at -O1 -g1, and
# runs 9% slower (25.9 s against 23.7 s). -O1 is what the sanitizers' own
# documentation asks for; -g1 keeps the line tables, all a report's stack
# trace needs. The tests are all run, except what only repeats arithmetic the
# suite runs natively on every CI run (README command) and that exercises no
# memory code the rest does not:
#   * recovery: "from 16 bearings of the target ..." (128 closed loops of 30 s)
#     and "the feedback-linearisation baselines come back from behind too" (32):
#     85 s and 15 s here; the supervisor's every branch runs in the other
#     recovery cases and in faults: "target straight behind the robot";
#   * the soak runs 480 s per case (WMR_SOAK_SECONDS in the preset, 12 slip
#     cycles), not 3,600 and 1,200: 90, 74 and 36 s here otherwise; the loop
#     allocates nothing after construction (test_no_alloc), so the first 12
#     cycles execute every path the whole hour does.
# And one test runs apart, without ASan's strict_string_checks:
# csv: "CsvWriter: large file parses back bit-exactly" parses its 8 MB file
# back with strtol/strtod, and that option makes ASan scan the rest of the
# string on each of the 400,000 calls (341 s instead of 0.3 s). The string is
# the test's own std::string; everything else (the writer, the output under
# test) is checked as in every other test.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan-ubsan
cmake --build --preset asan-ubsan

apart='^csv: ?CsvWriter: large file parses back bit-exactly$'
exclude='^(firmware|embedded|package|determinism|python|slurm|study):'
exclude+='|^recovery: ?recovery: (from 16 bearings of the target|the feedback-linearisation baselines come back)'
ctest --preset asan-ubsan -E "$exclude|$apart" "$@"
if [ $# -eq 0 ]; then
  # The preset's options (CMakePresets.json) but strict_string_checks.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure --no-tests=error --timeout 600 -R "$apart"
fi
