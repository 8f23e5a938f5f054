#!/usr/bin/env bash
# Rewrite README.md's option table (between <!-- options:begin --> and
# <!-- options:end -->) from the option table (src/wmr/tools/options.cpp), which the
# test "README: its option table is the option table" checks.
set -euo pipefail
cd "$(dirname "$0")/.."
b=${WMR_BUILD_DIR:-build}
cmake -S . -B "$b" -DWMR_BUILD_TESTS=ON >/dev/null
cmake --build "$b" --target test_options >/dev/null
WMR_WRITE_README=1 "$b"/bin/test_options "README*" >/dev/null
echo "README.md: option table rewritten"
