# CMake toolchain file: bare-metal Arm Cortex-M4F with Debian's GNU Arm toolchain
# (gcc-arm-none-eabi, libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-newlib).
#
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake
#
# Code generation: -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
# (single-precision FPU, floats in FPU registers), -Os, no exceptions, no RTTI,
# no fused multiply-add contraction (bit-reproducible float results, as on the
# host), one section per function and object so the linker drops what is unused.
# The C library is newlib-nano; the project brings its own startup code and
# linker script, so the link uses -nostartfiles (see firmware/CMakeLists.txt).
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

set(WMR_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT   "${WMR_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off")
set(CMAKE_CXX_FLAGS_INIT "${WMR_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${WMR_ARM_CPU_FLAGS}")
# newlib-nano; unused sections are dropped.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${WMR_ARM_CPU_FLAGS} --specs=nano.specs -Wl,--gc-sections")

# -Os in every configuration (firmware is sized, not only timed); no unsafe-math flags.
foreach(lang C CXX ASM)
  set(CMAKE_${lang}_FLAGS_RELEASE_INIT "-Os -DNDEBUG")
  set(CMAKE_${lang}_FLAGS_MINSIZEREL_INIT "-Os -DNDEBUG")
  set(CMAKE_${lang}_FLAGS_RELWITHDEBINFO_INIT "-Os -g -DNDEBUG")
  set(CMAKE_${lang}_FLAGS_DEBUG_INIT "-Os -g")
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
