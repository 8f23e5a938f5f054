#!/usr/bin/env bash
# scripts/gen-docs.sh — rewrite the generated references docs/CLI.md (every
# option of wmr_sim, wmr_batch, wmr_tune and wmr_plot) and docs/CSV.md (every column of
# the trace and of the batch summary) from the declarations the tools use:
# the option table, csv_columns(), the summary header and the column tables
# of src/wmr/tools/trace_columns.hpp and summary_columns.hpp. It builds tests/docs/gen_reference.cpp, which
# prints them, in a build tree with the tests on; the ctests "docs: docs/CLI.md
# is generated" and "docs: docs/CSV.md is generated" fail until this has run
# after a change to any of those.
#
# Environment: WMR_BUILD_DIR (default build; configured with
# -DWMR_BUILD_TESTS=ON if it is not yet), WMR_JOBS (default 2).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WMR_BUILD_DIR:-$root/build}
jobs=${WMR_JOBS:-2}

say() { echo "gen-docs: $*" >&2; }

if ! grep -qs '^WMR_BUILD_TESTS:BOOL=ON' "$build/CMakeCache.txt"; then
  say "configuring $build with -DWMR_BUILD_TESTS=ON"
  cmake -S "$root" -B "$build" -DWMR_BUILD_TESTS=ON > /dev/null
fi
cmake --build "$build" -j"$jobs" --target gen_reference wmr_sim wmr_batch wmr_tune > /dev/null
bin=$build/bin
trap 'rm -f "$root/docs/CLI.md.tmp" "$root/docs/CSV.md.tmp"' EXIT
apps=(--app "wmr_sim=$bin/wmr_sim" --app "wmr_batch=$bin/wmr_batch" --app "wmr_tune=$bin/wmr_tune"
      --app "wmr_plot=$root/apps/wmr_plot")

write() {  # write FILE ARGS...: the generator's output, replacing FILE only when it is complete
  local file=$1
  shift
  "$bin/gen_reference" "$@" > "$file.tmp"
  mv "$file.tmp" "$file"
  say "wrote ${file#"$root"/}"
}
write "$root/docs/CLI.md" cli "${apps[@]}"
write "$root/docs/CSV.md" csv
