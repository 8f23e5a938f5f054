#!/usr/bin/env bash
# scripts/provenance.sh ROOT BUILD_DIR: where generated results come from, as
# key=value lines on stdout (read by the figures and robustness scripts):
# commit (and whether the tree is dirty), compiler and its version, build type,
# CMAKE_CXX_FLAGS_RELEASE and the flags wmr_batch was compiled with (read from
# the build), machine, CPU and cores.
set -euo pipefail
root=$1
build=$2
commit=$(git -C "$root" rev-parse HEAD 2> /dev/null || echo unknown)
dirty=clean
[ -z "$(git -C "$root" status --porcelain --untracked-files=no 2> /dev/null)" ] || dirty=dirty
echo "commit=$commit"
echo "tree=$dirty"
cache=$build/CMakeCache.txt
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache" 2> /dev/null || true)
echo "cxx=${cxx:-unknown}"
echo "cxx_version=$( ("${cxx:-c++}" --version 2> /dev/null || echo unknown) | head -n1)"
echo "build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$cache" 2> /dev/null || true)"
echo "cxx_flags_release=$(sed -n 's/^CMAKE_CXX_FLAGS_RELEASE:[A-Z]*=//p' "$cache" 2> /dev/null || true)"
# The flags wmr_batch was compiled with, as the build wrote them (project flags included).
flags=$(find "$build" -path '*wmr_batch.dir/flags.make' 2> /dev/null | head -n1)
echo "compile_flags=$( [ -n "$flags" ] && sed -n 's/^CXX_FLAGS = //p' "$flags" || echo unknown)"
echo "machine=$(uname -m)"
echo "cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2> /dev/null | head -n1)"
echo "cores=$(nproc)"
