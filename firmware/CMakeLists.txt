# wmr-asmc firmware example for Cortex-M: the float SRWNN-ASMC at 1 kHz
# against the float RK4 plant, run under QEMU (an MPS2 board) with semihosting.
# A standalone project, configured with the cross toolchain file:
#
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=$PWD/cmake/arm-none-eabi.cmake [-DWMR_ARM_CPU=cortex-m7]
#   cmake --build build-fw && ctest --test-dir build-fw --output-on-failure
#
# The CPU (WMR_ARM_CPU, the toolchain file's cache variable) picks the board:
#   cortex-m4f     QEMU mps2-an386 (the default)
#   cortex-m7      QEMU mps2-an500
#   cortex-m3      QEMU mps2-an385
#   cortex-m0plus  no QEMU MPS2 board: built only (no test)
# The three boards share the memory map the image uses (4 MB SSRAM1 at 0x0 as
# code memory, 4 MB SSRAM2/3 at 0x20000000 as RAM): one linker script, mps2.ld.
#
# Options:
#   WMR_CORE_INCLUDE_DIR  the core headers (default: ../include); point it at a
#                         patched copy to measure a proposed core change
#   WMR_FW_DURATION_MS    simulated milliseconds (default 6000)
#   WMR_FW_STACK_SIZE     bytes reserved for the main stack (default 8192)
#   WMR_FW_SETUP          paper (default): Asmc<float, 1, NoTractionControl<float>>, the
#                         plant's cos/sin of the heading handed over; user: wmr::Asmc<float>
#                         as the README names it, the heading as an angle only (src/app.hpp)
cmake_minimum_required(VERSION 3.25)
project(wmr_firmware VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "firmware/ is cross-built: configure it with -DCMAKE_TOOLCHAIN_FILE=<project>/cmake/arm-none-eabi.cmake")
endif()
if(NOT CMAKE_BUILD_TYPE)
  # -O2; MinSizeRel is -Os (cmake/arm-none-eabi.cmake sets the flags of each type)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release (-O2), MinSizeRel (-Os), RelWithDebInfo, Debug" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(WMR_CORE_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../include" CACHE PATH "wmr core headers")
set(WMR_FW_DURATION_MS 6000 CACHE STRING "simulated milliseconds")
set(WMR_FW_STACK_SIZE 8192 CACHE STRING "main stack bytes")
set(WMR_FW_SETUP paper CACHE STRING "the measured set-up: paper or user (src/app.hpp)")
set_property(CACHE WMR_FW_SETUP PROPERTY STRINGS paper user)
if(NOT WMR_FW_SETUP MATCHES "^(paper|user)$")
  message(FATAL_ERROR "WMR_FW_SETUP='${WMR_FW_SETUP}': paper or user")
endif()
if(NOT EXISTS "${WMR_CORE_INCLUDE_DIR}/wmr/asmc.hpp")
  message(FATAL_ERROR "no wmr core headers in WMR_CORE_INCLUDE_DIR=${WMR_CORE_INCLUDE_DIR}")
endif()
if(WMR_ARM_CPU STREQUAL "cortex-m4f")
  set(WMR_FW_BOARD mps2-an386)
  set(WMR_FW_CPU_NAME "Cortex-M4F")
elseif(WMR_ARM_CPU STREQUAL "cortex-m7")
  set(WMR_FW_BOARD mps2-an500)
  set(WMR_FW_CPU_NAME "Cortex-M7")
elseif(WMR_ARM_CPU STREQUAL "cortex-m3")
  set(WMR_FW_BOARD mps2-an385)
  set(WMR_FW_CPU_NAME "Cortex-M3")
elseif(WMR_ARM_CPU STREQUAL "cortex-m0plus")
  set(WMR_FW_BOARD "")  # QEMU has no MPS2 board with a Cortex-M0+
  set(WMR_FW_CPU_NAME "Cortex-M0+")
else()
  message(FATAL_ERROR "WMR_ARM_CPU='${WMR_ARM_CPU}' (set by cmake/arm-none-eabi.cmake) is not known here")
endif()
if(WMR_FW_BOARD)
  set(WMR_FW_PLATFORM "${WMR_FW_CPU_NAME} (QEMU ${WMR_FW_BOARD})")
else()
  set(WMR_FW_PLATFORM "${WMR_FW_CPU_NAME} (no QEMU board: built only)")
endif()
message(STATUS "wmr firmware: ${WMR_FW_PLATFORM}")
# Eigen is header-only: the host's headers serve the target.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The emulator that runs the image for `add_test(... COMMAND wmr_fw)`; set
# before add_executable so it initialises the target's CROSSCOMPILING_EMULATOR.
# -icount shift=10: every instruction advances virtual time by 2^10 ns, so the
# SysTick count around a call gives its exact instruction count.
find_program(WMR_QEMU_SYSTEM_ARM qemu-system-arm)
if(WMR_QEMU_SYSTEM_ARM AND WMR_FW_BOARD)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${WMR_QEMU_SYSTEM_ARM} -M ${WMR_FW_BOARD} -nographic -semihosting -icount shift=10 -kernel)
endif()

set(fw_src ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(fw_ld ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
add_executable(wmr_fw
  ${fw_src}/startup_mps2.cpp ${fw_src}/port_mps2.cpp ${fw_src}/format.cpp ${fw_src}/main.cpp
  ${fw_src}/controller.cpp ${fw_src}/baseline.cpp ${fw_src}/plant.cpp)
set_target_properties(wmr_fw PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${fw_ld})
target_include_directories(wmr_fw PRIVATE ${fw_src} ${WMR_CORE_INCLUDE_DIR})
target_link_libraries(wmr_fw PRIVATE Eigen3::Eigen)
target_compile_definitions(wmr_fw PRIVATE FW_TARGET_MPS2 FW_DURATION_MS=${WMR_FW_DURATION_MS}
                           "FW_PLATFORM_NAME=\"${WMR_FW_PLATFORM}\"")
if(WMR_FW_SETUP STREQUAL "user")
  target_compile_definitions(wmr_fw PRIVATE FW_SETUP_USER)
endif()
# Warnings are errors here, as in a careful user's firmware: -Wdouble-promotion
# catches any float silently widened to (soft-float) double in the float core,
# -Wconversion a double constant or value narrowed to float unsaid, -Wshadow a
# name hiding another; the core headers are clean under all three. -fstack-usage writes one
# .su file per object, -fcallgraph-info a .ci call graph (the report script
# reads both).
target_compile_options(wmr_fw PRIVATE -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion -Wconversion -Wshadow -fstack-usage -fcallgraph-info=su)
target_link_options(wmr_fw PRIVATE -T${fw_ld} -nostartfiles -Wl,--defsym=STACK_SIZE=${WMR_FW_STACK_SIZE}
                    -Wl,-Map=$<TARGET_FILE_DIR:wmr_fw>/wmr_fw.map -Wl,--cref -Wl,--print-memory-usage)
add_custom_command(TARGET wmr_fw POST_BUILD
  COMMAND ${CMAKE_SIZE} $<TARGET_FILE:wmr_fw>
  COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:wmr_fw> $<TARGET_FILE_DIR:wmr_fw>/wmr_fw.bin
  VERBATIM)

# ---- examples/01 linked for the board ----------------------------------------
# The program a user starts from (examples/01_controller_step/main.cpp), unchanged, as
# firmware links it: -fno-exceptions -fno-rtti and the same warnings as errors, with the
# newlib system calls a hosted program needs (src/newlib_mps2.cpp: printf over semihosting,
# a fixed 16 KB arena for malloc, exit and abort with a status) and newlib-nano's float printf.
add_executable(wmr_example01
  ${fw_src}/startup_mps2.cpp ${fw_src}/port_mps2.cpp ${fw_src}/newlib_mps2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../examples/01_controller_step/main.cpp)
set_target_properties(wmr_example01 PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${fw_ld})
target_include_directories(wmr_example01 PRIVATE ${fw_src} ${WMR_CORE_INCLUDE_DIR})
target_link_libraries(wmr_example01 PRIVATE Eigen3::Eigen)
target_compile_definitions(wmr_example01 PRIVATE FW_TARGET_MPS2 "FW_PLATFORM_NAME=\"${WMR_FW_PLATFORM}\"")
target_compile_options(wmr_example01 PRIVATE -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion -Wconversion -Wshadow)
# The example's own `double` (its |e| for printf) is the only double: -Wdouble-promotion is clean.
target_link_options(wmr_example01 PRIVATE -T${fw_ld} -nostartfiles -u _printf_float
                    -Wl,--defsym=STACK_SIZE=${WMR_FW_STACK_SIZE} -Wl,-Map=$<TARGET_FILE_DIR:wmr_example01>/wmr_example01.map)

# ---- run it on the emulated CPU ----------------------------------------------
# Semihosting output arrives on QEMU's stderr; the exit status is the firmware's.
enable_testing()
if(NOT WMR_FW_BOARD)
  message(STATUS "wmr firmware: ${WMR_FW_CPU_NAME} has no QEMU MPS2 board: the image is built, not run")
elseif(WMR_QEMU_SYSTEM_ARM)
  set(_t "firmware: float ASMC at 1 kHz on the emulated ${WMR_FW_CPU_NAME} (QEMU ${WMR_FW_BOARD})")
  add_test(NAME "${_t}" COMMAND wmr_fw)
  set_tests_properties("${_t}" PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL|FAULT|qemu: fatal" TIMEOUT 120)
  # examples/01 on the board: its exit status says 0 heap allocations in the loop and |e| < 0.5 m at 20 s.
  set(_t "firmware: examples/01_controller_step linked and run on the emulated ${WMR_FW_CPU_NAME} (QEMU ${WMR_FW_BOARD})")
  add_test(NAME "${_t}" COMMAND wmr_example01)
  set_tests_properties("${_t}" PROPERTIES FAIL_REGULAR_EXPRESSION "FAULT|qemu: fatal" TIMEOUT 120)
else()
  message(WARNING "qemu-system-arm not found (Debian: qemu-system-arm): the firmware builds but its test is not registered")
endif()
