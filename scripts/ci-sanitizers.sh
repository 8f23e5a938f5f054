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
# than the sanitized build's, or no code of ours runs in them); the Python
# tests (an ASan-built module needs libasan preloaded into python3; the preset
# does not build the module: WMR_BUILD_PYTHON=OFF) and the Slurm test (it
# tests Slurm's job array around wmr_batch, whose code the batch tests cover).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan-ubsan
cmake --build --preset asan-ubsan
ctest --preset asan-ubsan -E '^(firmware|embedded|package|determinism|python|slurm|study):' "$@"
