# CMake toolchain file: bare-metal Arm Cortex-M with Debian's GNU Arm toolchain
# (gcc-arm-none-eabi, libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-newlib).
#
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake [-DWMR_ARM_CPU=cortex-m7]
#
# CPU (cache variable WMR_ARM_CPU, one of):
#   cortex-m4f     -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard (default;
#                  single-precision FPU, floats in FPU registers)
#   cortex-m7      -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard (double-precision FPU)
#   cortex-m3      -mcpu=cortex-m3 -mthumb -mfloat-abi=soft (no FPU: libgcc's soft float)
#   cortex-m0plus  -mcpu=cortex-m0plus -mthumb -mfloat-abi=soft (Armv6-M, Thumb-1, no FPU)
# newlib's multilib for each is picked by the same flags.
#
# Optimisation, per configuration (CMAKE_<LANG>_FLAGS_<CONFIG>, set here as
# cache entries before CMake's compiler modules run, so the GNU module's own
# defaults, e.g. its " -O3 -DNDEBUG" for Release, never reach the command line;
# a -DCMAKE_CXX_FLAGS_RELEASE=... on the command line still overrides):
#   Release         -O2 -DNDEBUG   (the default of firmware/CMakeLists.txt; what docs/EMBEDDED.md measures)
#   MinSizeRel      -Os -DNDEBUG
#   RelWithDebInfo  -O2 -g -DNDEBUG
#   Debug           -Og -g
# Every configuration: no exceptions, no RTTI, no fused multiply-add
# contraction (bit-reproducible float results, as on the host), no
# unsafe-math flags (-fno-math-errno only drops errno: sqrtf becomes the FPU's
# correctly rounded vsqrt instead of a call, the same value; 27 instructions
# less per controller step on the M4F), one section per function and object so the linker drops
# what is unused. The C library is newlib-nano; the project brings its own
# startup code and linker script, so the link uses -nostartfiles (see
# firmware/CMakeLists.txt).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

# Where to look for the cross tools; override with -DARM_NONE_EABI_ROOT=/opt/...
set(ARM_NONE_EABI_ROOT "" CACHE PATH "Folder holding bin/arm-none-eabi-gcc (empty: search PATH)")
set(_arm_hints)
if(ARM_NONE_EABI_ROOT)
  list(APPEND _arm_hints "${ARM_NONE_EABI_ROOT}/bin")
endif()
find_program(ARM_NONE_EABI_GCC arm-none-eabi-gcc HINTS ${_arm_hints} REQUIRED)
get_filename_component(_arm_bin "${ARM_NONE_EABI_GCC}" DIRECTORY)

set(CMAKE_C_COMPILER   "${_arm_bin}/arm-none-eabi-gcc")
set(CMAKE_CXX_COMPILER "${_arm_bin}/arm-none-eabi-g++")
set(CMAKE_ASM_COMPILER "${_arm_bin}/arm-none-eabi-gcc")
set(CMAKE_AR           "${_arm_bin}/arm-none-eabi-ar" CACHE FILEPATH "")
set(CMAKE_RANLIB       "${_arm_bin}/arm-none-eabi-ranlib" CACHE FILEPATH "")
set(CMAKE_OBJCOPY      "${_arm_bin}/arm-none-eabi-objcopy" CACHE FILEPATH "")
set(CMAKE_OBJDUMP      "${_arm_bin}/arm-none-eabi-objdump" CACHE FILEPATH "")
set(CMAKE_SIZE         "${_arm_bin}/arm-none-eabi-size" CACHE FILEPATH "")
set(CMAKE_NM           "${_arm_bin}/arm-none-eabi-nm" CACHE FILEPATH "")

# No executable can run on the build machine: compiler checks build a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# The CPU. A toolchain file is read again for every try_compile project (the
# compiler checks), which does not see this project's cache: the value goes
# there through CMAKE_TRY_COMPILE_PLATFORM_VARIABLES, and through the
# environment for CMake's own early checks (ENV, as CMake's docs suggest for
# toolchain files).
set(_wmr_arm_cpus cortex-m4f cortex-m7 cortex-m3 cortex-m0plus)
if(NOT DEFINED WMR_ARM_CPU AND DEFINED ENV{_WMR_ARM_CPU})
  set(WMR_ARM_CPU "$ENV{_WMR_ARM_CPU}")
endif()
if(NOT DEFINED WMR_ARM_CPU)
  set(WMR_ARM_CPU cortex-m4f)
endif()
set(WMR_ARM_CPU "${WMR_ARM_CPU}" CACHE STRING "Target CPU: cortex-m4f, cortex-m7, cortex-m3 or cortex-m0plus")
set_property(CACHE WMR_ARM_CPU PROPERTY STRINGS ${_wmr_arm_cpus})
if(WMR_ARM_CPU STREQUAL "cortex-m4f")
  set(WMR_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
elseif(WMR_ARM_CPU STREQUAL "cortex-m7")
  set(WMR_ARM_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
elseif(WMR_ARM_CPU STREQUAL "cortex-m3")
  set(WMR_ARM_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
elseif(WMR_ARM_CPU STREQUAL "cortex-m0plus")
  set(WMR_ARM_CPU_FLAGS "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
else()
  string(REPLACE ";" ", " _wmr_list "${_wmr_arm_cpus}")
  message(FATAL_ERROR "WMR_ARM_CPU='${WMR_ARM_CPU}' is not a known CPU; allowed values: ${_wmr_list}")
endif()
set(ENV{_WMR_ARM_CPU} "${WMR_ARM_CPU}")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES WMR_ARM_CPU)
set(CMAKE_C_FLAGS_INIT   "${WMR_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fno-math-errno")
set(CMAKE_CXX_FLAGS_INIT "${WMR_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fno-math-errno -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${WMR_ARM_CPU_FLAGS}")
# newlib-nano; unused sections are dropped.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${WMR_ARM_CPU_FLAGS} --specs=nano.specs -Wl,--gc-sections")

# The optimisation level, per configuration (see the header): cache entries,
# so CMake's GNU defaults (which it appends to *_INIT) never apply.
foreach(lang C CXX ASM)
  set(CMAKE_${lang}_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "${lang} flags, Release (arm-none-eabi.cmake)")
  set(CMAKE_${lang}_FLAGS_MINSIZEREL "-Os -DNDEBUG" CACHE STRING "${lang} flags, MinSizeRel (arm-none-eabi.cmake)")
  set(CMAKE_${lang}_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG" CACHE STRING "${lang} flags, RelWithDebInfo (arm-none-eabi.cmake)")
  set(CMAKE_${lang}_FLAGS_DEBUG "-Og -g" CACHE STRING "${lang} flags, Debug (arm-none-eabi.cmake)")
endforeach()

# Libraries and headers of the target only; programs (qemu, size) from the host.
# (Debian: /usr/lib/arm-none-eabi; a toolchain unpacked elsewhere: <prefix>/arm-none-eabi)
if(EXISTS "${_arm_bin}/../lib/arm-none-eabi/include")
  set(CMAKE_FIND_ROOT_PATH "${_arm_bin}/../lib/arm-none-eabi")
else()
  set(CMAKE_FIND_ROOT_PATH "${_arm_bin}/../arm-none-eabi")
endif()
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Header-only packages (Eigen) are architecture independent: found on the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
