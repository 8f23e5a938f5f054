#!/usr/bin/env bash
# scripts/ci-sanitizers.sh [ctest args...]: configure and build every target
# with AddressSanitizer + UndefinedBehaviorSanitizer (CMakePresets.json, preset
# asan-ubsan: -fsanitize=address,undefined,float-cast-overflow
# -fno-sanitize-recover=all -fno-omit-frame-pointer, build dir build-asan), then
# run the whole ctest suite under it (any sanitizer report aborts the test that
# hit it, so it fails). Extra arguments go to ctest, e.g. -R faults.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan-ubsan
cmake --build --preset asan-ubsan
ctest --preset asan-ubsan "$@"
