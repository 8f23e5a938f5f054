# Firmware-grade tests (issue 5), included by tests/CMakeLists.txt. See
# docs/EMBEDDED.md for what each one proves.
#   no_alloc     zero heap after construction (Eigen's runtime guard + counting new/malloc)
#   float        float vs double on both examples, ASMC and baseline, with a stated bound
#   realtime     the host pacer's lateness statistics (injected samples)
#   noexcept     the core compiles with -fno-exceptions -fno-rtti -Werror (float and double)
#   firmware     cross-build for the Cortex-M4F, M7 and M3, run each under QEMU (mps2-an386,
#                mps2-an500, mps2-an385), compare each with the host float build; cross-build
#                the Cortex-M0+ (no QEMU board)
#   determinism  bit-identical CSV: two Release runs and a -O0 (Debug-flags) build of wmr_sim
set(_emb ${CMAKE_CURRENT_SOURCE_DIR}/embedded)
# Builds that run none of these tests can leave their code out (the sanitizer
# preset asan-ubsan does: ctest there excludes firmware: and determinism:, and
# building the four cross images and the -O0 copy of wmr_sim took it minutes).
option(WMR_TEST_FIRMWARE "Build the firmware's host float build and cross builds (firmware: tests)" ON)
option(WMR_TEST_SIM_O0 "Build wmr_sim_O0, the -O0 copy of wmr_sim (determinism: test)" ON)

# ---- unit tests ---------------------------------------------------------------
wmr_unit_test(no_alloc)
target_sources(test_no_alloc PRIVATE ${PROJECT_SOURCE_DIR}/src/wmr/tools/realtime.cpp)
target_include_directories(test_no_alloc PRIVATE ${PROJECT_SOURCE_DIR}/src)
wmr_unit_test(float)
wmr_unit_test(realtime)
target_sources(test_realtime PRIVATE ${PROJECT_SOURCE_DIR}/src/wmr/tools/realtime.cpp)
target_include_directories(test_realtime PRIVATE ${PROJECT_SOURCE_DIR}/src)

# ---- the core without exceptions and RTTI -----------------------------------
# Two objects (float, double) outside `all`: the ctest test compiles them, with the warnings a
# careful firmware user turns on (-Wconversion: a double constant narrowed to float unsaid;
# -Wshadow; -Wdouble-promotion), every class template of the core instantiated whole.
foreach(_s float double)
  add_library(wmr_noexcept_${_s} OBJECT EXCLUDE_FROM_ALL ${_emb}/noexcept_core.cpp)
  target_link_libraries(wmr_noexcept_${_s} PRIVATE wmr::core)
  target_compile_definitions(wmr_noexcept_${_s} PRIVATE WMR_NOEXCEPT_SCALAR=${_s})
  target_compile_options(wmr_noexcept_${_s} PRIVATE
    -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Wdouble-promotion -Wconversion -Wshadow -Werror)
endforeach()
add_test(NAME "embedded: core compiles with -fno-exceptions -fno-rtti -Werror (float, double)"
         COMMAND ${_emb}/check_noexcept.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_NM}
                 $<TARGET_OBJECTS:wmr_noexcept_float> $<TARGET_OBJECTS:wmr_noexcept_double>)
# The longest of these tests (two compilations, ~6-15 s): started first so it
# overlaps the others under ctest -j.
set_tests_properties("embedded: core compiles with -fno-exceptions -fno-rtti -Werror (float, double)"
                     PROPERTIES TIMEOUT 300 COST 1000)
# examples/01 as firmware builds it (-fno-exceptions -fno-rtti -Werror and the strict warnings),
# outside `all`: the ctest test compiles it.
add_library(wmr_example01_noexcept OBJECT EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/examples/01_controller_step/main.cpp)
target_link_libraries(wmr_example01_noexcept PRIVATE wmr::core)
target_compile_options(wmr_example01_noexcept PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Werror
                                                      -Wconversion -Wdouble-promotion -Wshadow)
add_test(NAME "embedded: examples/01_controller_step compiles with -fno-exceptions -fno-rtti -Werror -Wconversion"
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target wmr_example01_noexcept)
set_tests_properties("embedded: examples/01_controller_step compiles with -fno-exceptions -fno-rtti -Werror -Wconversion"
                     PROPERTIES TIMEOUT 300)

# ---- the firmware example ------------------------------------------------------
if(WMR_TEST_FIRMWARE)
# The host float build of the firmware application (same sources, stdout, no
# counter): it also checks, step by step, that its loop equals wmr::ClosedLoop.
set(_fw ${PROJECT_SOURCE_DIR}/firmware)
add_executable(wmr_fw_host ${_fw}/src/main.cpp ${_fw}/src/controller.cpp ${_fw}/src/baseline.cpp
               ${_fw}/src/plant.cpp ${_fw}/src/format.cpp ${_fw}/src/port_host.cpp)
target_include_directories(wmr_fw_host PRIVATE ${_fw}/src)
target_link_libraries(wmr_fw_host PRIVATE wmr::core wmr_warnings)
target_compile_definitions(wmr_fw_host PRIVATE FW_HOST_CROSSCHECK)
target_compile_options(wmr_fw_host PRIVATE -Werror -Wdouble-promotion)
add_test(NAME "firmware: host float build equals wmr::ClosedLoop<float> bit for bit" COMMAND wmr_fw_host)
set_tests_properties("firmware: host float build equals wmr::ClosedLoop<float> bit for bit" PROPERTIES
                     FAIL_REGULAR_EXPRESSION "FAIL")
# The same in a user's set-up (firmware/src/app.hpp, WMR_FW_SETUP=user): wmr::Asmc<float> and a
# heading sensor without cos/sin, over the whole 40 s run (the set-up docs/EMBEDDED.md measures).
add_executable(wmr_fw_host_user ${_fw}/src/main.cpp ${_fw}/src/controller.cpp ${_fw}/src/baseline.cpp
               ${_fw}/src/plant.cpp ${_fw}/src/format.cpp ${_fw}/src/port_host.cpp)
target_include_directories(wmr_fw_host_user PRIVATE ${_fw}/src)
target_link_libraries(wmr_fw_host_user PRIVATE wmr::core wmr_warnings)
target_compile_definitions(wmr_fw_host_user PRIVATE FW_HOST_CROSSCHECK FW_SETUP_USER FW_DURATION_MS=40000)
target_compile_options(wmr_fw_host_user PRIVATE -Werror -Wdouble-promotion)
set(_t_user "firmware: host float build, user set-up (wmr::Asmc<float>, heading angle only, 40 s), equals wmr::ClosedLoop<float> bit for bit")
add_test(NAME "${_t_user}" COMMAND wmr_fw_host_user)
set_tests_properties("${_t_user}" PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")

# The cross builds: a separate CMake project (firmware/) configured with
# cmake/arm-none-eabi.cmake, one build directory per CPU (WMR_ARM_CPU), each
# built as part of `all` when the cross compiler is installed. Without it (or
# without QEMU) the tests below skip on a developer machine and fail under CI.
#   CPU            build dir            board       host comparison
#   cortex-m4f     firmware/            mps2-an386  within the measured bound (newlib's float libm, with FMA)
#   cortex-m7      firmware-m7/         mps2-an500  bit for bit (newlib's double-based float libm, as glibc's)
#   cortex-m3      firmware-m3/         mps2-an385  within the measured bound (newlib's float libm, soft float)
#   cortex-m0plus  firmware-m0plus/     none        built only (the build is the test)
# (tests/embedded/compare_host_qemu.sh says what each comparison checks.)
find_program(WMR_ARM_NONE_EABI_GCC arm-none-eabi-gcc)
find_program(WMR_QEMU_SYSTEM_ARM qemu-system-arm)
set(_fw_cpus cortex-m4f cortex-m7 cortex-m3 cortex-m0plus)
set(_fw_dir_cortex-m4f firmware)
set(_fw_dir_cortex-m7 firmware-m7)
set(_fw_dir_cortex-m3 firmware-m3)
set(_fw_dir_cortex-m0plus firmware-m0plus)
set(_fw_board_cortex-m4f mps2-an386)
set(_fw_board_cortex-m7 mps2-an500)
set(_fw_board_cortex-m3 mps2-an385)
set(_fw_name_cortex-m4f "Cortex-M4F")
set(_fw_name_cortex-m7 "Cortex-M7")
set(_fw_name_cortex-m3 "Cortex-M3")
set(_fw_name_cortex-m0plus "Cortex-M0+")
set(_fw_cmp_cortex-m4f bound)
set(_fw_cmp_cortex-m7 exact)
set(_fw_cmp_cortex-m3 bound)
foreach(_cpu IN LISTS _fw_cpus)
  set(_n "${_fw_name_${_cpu}}")
  set(_b "${_fw_board_${_cpu}}")
  if(_b)
    set(_t_qemu_${_cpu} "firmware: float ASMC at 1 kHz on the emulated ${_n} (QEMU ${_b})")
    set(_t_ex01_${_cpu} "firmware: examples/01_controller_step linked for the ${_n} and run on QEMU ${_b}")
    if(_fw_cmp_${_cpu} STREQUAL "exact")
      set(_t_cmp_${_cpu} "firmware: QEMU ${_b} (${_n}) results equal the host float build bit for bit")
    else()
      set(_t_cmp_${_cpu} "firmware: QEMU ${_b} (${_n}) results match the host float build within the measured bound")
    endif()
  else()
    set(_t_build_${_cpu} "firmware: cross-builds for the ${_n} (no QEMU board: built only)")
  endif()
endforeach()
if(WMR_ARM_NONE_EABI_GCC)
  include(ExternalProject)
  set(_fw_qemu_arg)
  if(WMR_QEMU_SYSTEM_ARM)
    set(_fw_qemu_arg -DWMR_QEMU_SYSTEM_ARM=${WMR_QEMU_SYSTEM_ARM})
  endif()
  foreach(_cpu IN LISTS _fw_cpus)
    set(_fw_bin ${PROJECT_BINARY_DIR}/${_fw_dir_${_cpu}})
    if(_cpu STREQUAL "cortex-m4f")
      set(_ep wmr_firmware)
    else()
      string(REPLACE "cortex-" "" _ep "${_cpu}")
      set(_ep wmr_firmware_${_ep})
    endif()
    ExternalProject_Add(${_ep}
      SOURCE_DIR ${_fw}
      BINARY_DIR ${_fw_bin}
      CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release
                 -DWMR_ARM_CPU=${_cpu} -DEigen3_DIR=${Eigen3_DIR} ${_fw_qemu_arg}
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON  # the sub-build decides what is out of date (sources, core headers)
      USES_TERMINAL_BUILD ON)
    if(DEFINED _t_build_${_cpu})
      # Built only: the test rebuilds the image (up to date after `all`: a no-op)
      # and checks it linked; a compile or link error fails it.
      add_test(NAME "${_t_build_${_cpu}}" COMMAND ${CMAKE_COMMAND} --build ${_fw_bin})
      set_tests_properties("${_t_build_${_cpu}}" PROPERTIES TIMEOUT 300)
    elseif(WMR_QEMU_SYSTEM_ARM)
      # The firmware project's own test (CMAKE_CROSSCOMPILING_EMULATOR = QEMU).
      add_test(NAME "${_t_qemu_${_cpu}}" COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${_fw_bin} --output-on-failure
                                                --no-tests=error -E examples/01)
      # examples/01 linked unchanged for the board (firmware/src/newlib_mps2.cpp) and run there.
      add_test(NAME "${_t_ex01_${_cpu}}" COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${_fw_bin} --output-on-failure
                                                 --no-tests=error -R examples/01)
      # Both run a ctest in the same build directory (its Testing/ files): one at a time.
      set_tests_properties("${_t_qemu_${_cpu}}" "${_t_ex01_${_cpu}}" PROPERTIES RESOURCE_LOCK ${_fw_dir_${_cpu}})
      set_tests_properties("${_t_ex01_${_cpu}}" PROPERTIES TIMEOUT 180 COST 300)
      add_test(NAME "${_t_cmp_${_cpu}}" COMMAND ${_emb}/compare_host_qemu.sh ${WMR_QEMU_SYSTEM_ARM} ${_fw_bin}/wmr_fw.elf
                                                $<TARGET_FILE:wmr_fw_host> ${_fw_board_${_cpu}} "${_fw_name_${_cpu}}"
                                                ${_fw_cmp_${_cpu}})
      set_tests_properties("${_t_qemu_${_cpu}}" "${_t_cmp_${_cpu}}" PROPERTIES TIMEOUT 180 COST 300)
    else()
      set(_why "qemu-system-arm not found: install Debian's qemu-system-arm to run the firmware")
      set(_skip_${_cpu} ON)
    endif()
  endforeach()
  # The float controllers link no soft double on the Cortex-M0+ (no FPU: every double operation and
  # every 64-bit integer to float conversion is a libgcc routine written in soft double).
  find_program(WMR_ARM_NONE_EABI_NM arm-none-eabi-nm REQUIRED)  # binutils-arm-none-eabi, with the compiler
  set(_m0 ${PROJECT_BINARY_DIR}/${_fw_dir_cortex-m0plus}/CMakeFiles/wmr_fw.dir/src)
  set(_t_m0 "firmware: the float ASMC and the baselines link no soft double on the Cortex-M0+")
  add_test(NAME "${_t_m0}" COMMAND ${_emb}/check_no_soft_double.sh ${WMR_ARM_NONE_EABI_NM} ${_m0}/controller.cpp.obj
                                   ${_m0}/baseline.cpp.obj ${_m0}/plant.cpp.obj)
  set_tests_properties("${_t_m0}" PROPERTIES DEPENDS "${_t_build_cortex-m0plus}")
  # A user's Debug build (-Og -g, NDEBUG undefined: Eigen's asserts on) for the Cortex-M4F: it
  # links on the heap-less board (mps2.ld defines no heap: newlib's assert would pull malloc's
  # _sbrk; include/wmr/eigen_config.hpp routes Eigen's asserts to a trap) and, with QEMU, runs.
  set(_fw_dbg ${PROJECT_BINARY_DIR}/firmware-debug)
  ExternalProject_Add(wmr_firmware_debug
    SOURCE_DIR ${_fw}
    BINARY_DIR ${_fw_dbg}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Debug
               -DWMR_ARM_CPU=cortex-m4f -DEigen3_DIR=${Eigen3_DIR} ${_fw_qemu_arg}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    USES_TERMINAL_BUILD ON)
  set(_t_dbg "firmware: a Debug build (Eigen's asserts on) links without a heap for the Cortex-M4F")
  add_test(NAME "${_t_dbg}" COMMAND ${CMAKE_COMMAND} --build ${_fw_dbg})
  set_tests_properties("${_t_dbg}" PROPERTIES TIMEOUT 300)
  if(WMR_QEMU_SYSTEM_ARM)
    set(_t_dbg_run "firmware: the Debug build runs on the emulated Cortex-M4F (QEMU mps2-an386)")
    add_test(NAME "${_t_dbg_run}" COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${_fw_dbg} --output-on-failure
                                          --no-tests=error)
    set_tests_properties("${_t_dbg_run}" PROPERTIES TIMEOUT 180 DEPENDS "${_t_dbg}")
  endif()
else()
  set(_why "arm-none-eabi-gcc not found: install Debian's gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib (and qemu-system-arm) to cross-build and run the firmware")
  foreach(_cpu IN LISTS _fw_cpus)
    set(_skip_${_cpu} ON)
  endforeach()
endif()
if(DEFINED _why)
  message(STATUS "wmr firmware tests: ${_why}")
  foreach(_cpu IN LISTS _fw_cpus)
    if(NOT _skip_${_cpu})
      continue()
    endif()
    foreach(_t "${_t_qemu_${_cpu}}" "${_t_ex01_${_cpu}}" "${_t_cmp_${_cpu}}" "${_t_build_${_cpu}}")
      if(_t)
        add_test(NAME "${_t}" COMMAND ${_emb}/missing_tool.sh "SKIP: ${_why}")
        set_tests_properties("${_t}" PROPERTIES SKIP_RETURN_CODE 77)
      endif()
    endforeach()
  endforeach()
endif()
endif()  # WMR_TEST_FIRMWARE

# ---- determinism: Release vs -O0, and --realtime ------------------------------
# wmr_sim_O0: wmr_sim and the libraries it is made of (wmr::tools, wmr::io,
# wmr::urdf) rebuilt from the same sources with Debug
# flags (-O0 -g, NDEBUG undefined) in this build tree, so ctest needs no second
# configure. Deferred to the end of tests/ so every source the other groups add
# to wmr_tools (and the owner's additions) is included.
function(wmr_embedded_add_sim_O0)
  if(NOT TARGET wmr_sim OR NOT TARGET wmr_tools)
    return()
  endif()
  add_test(NAME "wmr_sim --realtime: same CSV as unpaced, lateness report"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/embedded/check_realtime_csv.sh $<TARGET_FILE:wmr_sim>)
  if(NOT WMR_TEST_SIM_O0)
    return()
  endif()
  set(_own wmr_sim wmr_tools wmr_io wmr_urdf)
  set(_srcs)
  foreach(_tgt IN LISTS _own)
    get_target_property(_dir ${_tgt} SOURCE_DIR)
    get_target_property(_list ${_tgt} SOURCES)
    foreach(_f IN LISTS _list)
      if(NOT IS_ABSOLUTE "${_f}")
        set(_f "${_dir}/${_f}")
      endif()
      list(APPEND _srcs "${_f}")
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES _srcs)
  add_executable(wmr_sim_O0 ${_srcs})
  foreach(_tgt IN LISTS _own)
    get_target_property(_libs ${_tgt} LINK_LIBRARIES)
    foreach(_l IN LISTS _libs)
      string(REGEX REPLACE "^wmr::" "wmr_" _name "${_l}")
      if(_l AND NOT _name IN_LIST _own)
        target_link_libraries(wmr_sim_O0 PRIVATE ${_l})
      endif()
    endforeach()
    foreach(_p INCLUDE_DIRECTORIES COMPILE_DEFINITIONS)
      get_target_property(_v ${_tgt} ${_p})
      if(_v)
        set_property(TARGET wmr_sim_O0 APPEND PROPERTY ${_p} ${_v})
      endif()
    endforeach()
  endforeach()
  # After CMAKE_CXX_FLAGS_RELEASE on the command line: the last -O wins.
  target_compile_options(wmr_sim_O0 PRIVATE -O0 -g -UNDEBUG)
  add_test(NAME "determinism: bit-identical CSV across runs and a Release and a -O0 build of wmr_sim"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/embedded/check_determinism.sh $<TARGET_FILE:wmr_sim>
                   $<TARGET_FILE:wmr_sim_O0>)
  set_tests_properties("determinism: bit-identical CSV across runs and a Release and a -O0 build of wmr_sim"
                       PROPERTIES TIMEOUT 300)
endfunction()
cmake_language(DEFER CALL wmr_embedded_add_sim_O0)
