#!/usr/bin/env bash
# scripts/ci-bench.sh: the benchmarks (docs/PERFORMANCE.md) build and their
# checks pass; a short timing run shows they run (CI reads no time from it); the
# instruction counts docs/PERFORMANCE.md states are measured again and must agree.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh libbenchmark-dev libboost-dev
cmake -S . -B build -DWMR_BUILD_TESTS=ON -DWMR_BUILD_BENCHMARKS=ON
cmake --build build -j2
ctest --test-dir build -R '^bench: ' --output-on-failure
build/bin/wmr_bench --benchmark_filter='BM_Rk4_Ours/|BM_Rk4_Odeint/|BM_ClosedLoop_Asmc1/' --benchmark_min_time=0.05
# docs/PERFORMANCE.md's instruction counts (callgrind, deterministic) are this tree's.
scripts/perf-report.sh --verify --build build
