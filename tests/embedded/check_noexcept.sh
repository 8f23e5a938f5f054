#!/usr/bin/env bash
# check_noexcept.sh CMAKE BUILD_DIR NM OBJECT... 
#
# Compiles the no-exceptions/no-RTTI translation units of the core (the
# targets wmr_noexcept_float and wmr_noexcept_double: -fno-exceptions
# -fno-rtti -Wall -Wextra -Wpedantic -Wdouble-promotion -Wconversion -Wshadow
# -Werror, not part of
# `all`), then checks with nm that the objects reference no exception
# machinery, no RTTI and no heap: the core can link into firmware that
# provides none of them.
set -u
cmake=$1
build=$2
nm=$3
shift 3
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! "$cmake" --build "$build" --target wmr_noexcept_float wmr_noexcept_double --parallel 2 >"$log" 2>&1; then
  grep -vE '^(\[|gmake|make)' "$log"
  echo "FAIL: the core does not compile warning-free with -fno-exceptions -fno-rtti -Wconversion -Wshadow -Werror"
  exit 1
fi
forbidden='^(__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__cxa_end_catch|__cxa_rethrow|__gxx_personality_v0|_Unwind_Resume|_Unwind_RaiseException|__cxa_bad_cast|__cxa_bad_typeid|__dynamic_cast|_ZTI.*|_ZTS.*|_ZTV.*|_Znwm.*|_Znam.*|_ZdlPv.*|_ZdaPv.*|malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign)$'
status=0
for obj in "$@"; do
  [ -f "$obj" ] || { echo "FAIL: $obj was not built"; exit 1; }
  bad=$("$nm" -u "$obj" | awk '{print $NF}' | grep -E "$forbidden" || true)
  defined=$("$nm" --defined-only "$obj" | awk '{print $NF}' | grep -E '^(_ZTI|_ZTV|_ZTS)' || true)
  if [ -n "$bad$defined" ]; then
    echo "FAIL: $(basename "$obj") uses exception, RTTI or heap symbols:"
    echo "$bad $defined" | tr ' ' '\n' | grep . | sed 's/^/  /'
    status=1
  else
    echo "$(basename "$obj"): compiled with -fno-exceptions -fno-rtti -Werror; references only: $("$nm" -u "$obj" | awk '{print $NF}' | tr '\n' ' ')"
  fi
done
exit $status
