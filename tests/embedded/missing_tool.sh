#!/usr/bin/env bash
# missing_tool.sh MESSAGE: stands in for a firmware test whose tool is not
# installed. Skips (exit 77, ctest SKIP_RETURN_CODE) on a developer machine;
# fails under CI (CI set), where .ci/run installs the tools.
echo "$1"
if [ -n "${CI:-}" ]; then
  echo "FAIL: CI must install the cross toolchain and QEMU (scripts/install-deps.sh gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)"
  exit 1
fi
exit 77
