# ctest driver of the package tests (tests/package.cmake), one ROUTE each:
#   install       cmake --install into a temporary prefix, then tests/consumer with
#                 find_package(wmr CONFIG COMPONENTS core urdf tools); run it
#   pkgconfig     the same install, then g++ with `pkg-config --cflags --libs wmr / wmr-urdf`
#   subdirectory  tests/consumer with add_subdirectory(<source>) (libraries only)
#   cross         the same with the arm-none-eabi toolchain, for the M0+, M3, M4F and M7, Release
#                 and Debug: a core-only static library, the image a heap-less board links, examples/01
#   deb           cpack -G DEB (libwmr-dev, wmr-tools, python3-wmr), each dpkg-deb -x into one
#                 temporary root (never the system) and lintian-checked, tests/consumer against
#                 it (CMAKE_PREFIX_PATH), its apps and module run from there
# Variables: ROUTE BUILD_DIR SOURCE_DIR WORK_DIR VERSION CXX; CI (environment): a
# missing cross compiler fails instead of skipping.
foreach(v ROUTE BUILD_DIR SOURCE_DIR WORK_DIR VERSION CXX)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(consumer ${SOURCE_DIR}/tests/consumer)

function(run what)  # run(<what> COMMAND...): fail the test with its output on error
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
endfunction()

function(install_to prefix)
  run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
  foreach(f share/cmake/wmr/wmrConfig.cmake share/cmake/wmr/wmrConfigVersion.cmake include/wmr/version.hpp
            include/wmr/wmr.hpp include/wmr/urdf/loader.hpp include/wmr/tools/scenario.hpp share/wmr/wmr.urdf)
    if(NOT EXISTS ${prefix}/${f})
      message(FATAL_ERROR "not installed: ${f}")
    endif()
  endforeach()
endfunction()

# Configure, build and run tests/consumer (fw, tool, tools) against `prefix`.
function(consume prefix)
  run("configuring the consumer" ${CMAKE_COMMAND} -S ${consumer} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} ${ARGN})
  run("building the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
  check_outputs(${WORK_DIR}/build)
endfunction()

# Run fw, tool and tools from `dir`.
function(check_outputs dir)
  run("the consumer (wmr::core)" ${dir}/fw ${VERSION})
  message(STATUS "${run_out}")
  run("the consumer's tool (wmr::urdf, wmr::io)" ${dir}/tool ${SOURCE_DIR}/data/wmr.urdf ${WORK_DIR}/table1.csv)
  file(READ ${WORK_DIR}/table1.csv csv)
  if(NOT csv STREQUAL "m_G,r\n10,0.15\n")
    message(FATAL_ERROR "the consumer's tool wrote '${csv}'")
  endif()
  run("the consumer's tools (wmr::tools)" ${dir}/tools)
  message(STATUS "${run_out}")
endfunction()

if(ROUTE STREQUAL "install")
  install_to(${WORK_DIR}/prefix)
  consume(${WORK_DIR}/prefix)

elseif(ROUTE STREQUAL "pkgconfig")
  set(prefix ${WORK_DIR}/prefix)
  install_to(${prefix})
  file(GLOB_RECURSE pcdir LIST_DIRECTORIES false ${prefix}/*/wmr.pc)
  if(NOT pcdir)
    message(FATAL_ERROR "no wmr.pc installed")
  endif()
  get_filename_component(pcdir "${pcdir}" DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} "${pcdir}")
  find_program(PKG_CONFIG pkg-config REQUIRED)
  run("pkg-config --modversion wmr" ${PKG_CONFIG} --modversion wmr)
  string(STRIP "${run_out}" v)
  if(NOT v STREQUAL VERSION)
    message(FATAL_ERROR "pkg-config says wmr ${v}, expected ${VERSION}")
  endif()
  set(bin ${WORK_DIR}/bin)
  file(MAKE_DIRECTORY ${bin})
  # fw: g++ main.cpp $(pkg-config --cflags wmr); tool, tools: --cflags --libs wmr-urdf / wmr-tools
  foreach(t "fw;main.cpp;wmr;--cflags" "tool;tool.cpp;wmr-urdf;--cflags;--libs" "tools;tools.cpp;wmr-tools;--cflags;--libs")
    list(POP_FRONT t exe src pc)
    run("pkg-config ${t} ${pc}" ${PKG_CONFIG} ${t} ${pc})
    separate_arguments(flags UNIX_COMMAND "${run_out}")
    # The flags after the source file, as a user writes them (static libraries last).
    run("g++ ${src} $(pkg-config ${t} ${pc})" ${CXX} -std=c++17 -O2 ${consumer}/${src} ${flags} -o ${bin}/${exe})
  endforeach()
  check_outputs(${bin})

elseif(ROUTE STREQUAL "subdirectory")
  run("configuring the consumer" ${CMAKE_COMMAND} -S ${consumer} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_CXX_COMPILER=${CXX} -DWMR_CONSUMER_MODE=subdirectory -DWMR_SOURCE_DIR=${SOURCE_DIR})
  # Libraries only (issue 25): neither the Python module nor wmr_plot in a parent's build and prefix.
  if(NOT run_out MATCHES "not building the Python module, wmr_plot")
    message(FATAL_ERROR "add_subdirectory(wmr) configured the Python parts:\n${run_out}")
  endif()
  # fw and tool only: wmr::tools is the same code the install route builds and runs.
  run("building the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2 --target fw tool)
  run("the consumer (wmr::core)" ${WORK_DIR}/build/fw ${VERSION})
  run("the consumer's tool" ${WORK_DIR}/build/tool ${SOURCE_DIR}/data/wmr.urdf ${WORK_DIR}/table1.csv)

elseif(ROUTE STREQUAL "cross")
  find_program(ARM_GCC arm-none-eabi-gcc)
  if(NOT ARM_GCC)
    set(why "arm-none-eabi-gcc not found: install Debian's gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib")
    if("$ENV{CI}" STREQUAL "true")
      message(FATAL_ERROR "CI=true: ${why}")
    endif()
    message("SKIP: ${why}")  # the test's SKIP_REGULAR_EXPRESSION
    return()
  endif()
  # Every CPU of cmake/arm-none-eabi.cmake, in Release and in Debug (NDEBUG undefined: Eigen's
  # asserts on, routed by include/wmr/eigen_config.hpp): the consumer compiles with -Werror and the
  # strict warnings; its image links with no heap, no syscalls, no stdio, no start files; the
  # controller's object calls no soft-double routine (__aeabi_d*, conversions to double) and, on
  # the M0+, no 64-bit integer to float conversion (libgcc's is written in double on Armv6-M,
  # in single-precision assembly on Armv7-M); and the image
  # holds none either, except on the M7, whose newlib cosf/sinf convert to double themselves
  # (__aeabi_l2d in their argument reduction: the library's code, on a double-precision FPU).
  get_filename_component(arm_bin ${ARM_GCC} DIRECTORY)
  set(soft_double "__aeabi_d[a-z0-9]*|__aeabi_[iu]?i2d|__aeabi_u?l2d|__aeabi_f2d")
  set(no_board "_sbrk|_sbrk_r|malloc|_malloc_r|free|__assert_func|_exit|abort|printf|fiprintf|_write")
  foreach(cpu cortex-m0plus cortex-m3 cortex-m4f cortex-m7)
    foreach(type Release Debug)
      set(b ${WORK_DIR}/${cpu}-${type})
      run("configuring the cross consumer (${cpu}, ${type})" ${CMAKE_COMMAND} -S ${consumer} -B ${b}
          -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=${type}
          -DWMR_ARM_CPU=${cpu} -DWMR_CONSUMER_MODE=subdirectory -DWMR_SOURCE_DIR=${SOURCE_DIR}
          -DWMR_CONSUMER_COMPONENTS=core)
      run("building the cross consumer (${cpu}, ${type})" ${CMAKE_COMMAND} --build ${b} -j2)
      run("arm-none-eabi-objdump -f" ${arm_bin}/arm-none-eabi-objdump -f ${b}/fw_image)
      if(NOT run_out MATCHES "elf32-littlearm")
        message(FATAL_ERROR "fw_image (${cpu}, ${type}) is not an Arm image:\n${run_out}")
      endif()
      run("arm-none-eabi-nm -u" ${arm_bin}/arm-none-eabi-nm -u ${b}/CMakeFiles/fw.dir/step.cpp.obj)
      set(calls "${soft_double}")
      if(cpu STREQUAL "cortex-m0plus")  # there libgcc's __aeabi_l2f is C through double
        set(calls "${soft_double}|__aeabi_u?l2f")
      endif()
      string(REGEX MATCHALL "U (${calls})\n" bad "${run_out}\n")
      if(bad)
        message(FATAL_ERROR "step.cpp.obj (${cpu}, ${type}): the float controller calls soft double:${bad}")
      endif()
      set(forbidden "${no_board}")
      if(NOT cpu STREQUAL "cortex-m7")
        set(forbidden "${no_board}|${soft_double}")
      endif()
      run("arm-none-eabi-nm" ${arm_bin}/arm-none-eabi-nm ${b}/fw_image)
      string(REGEX MATCHALL "[ \n][TtWwU] (${forbidden})\n" bad "${run_out}\n")
      if(bad)
        message(FATAL_ERROR "fw_image (${cpu}, ${type}) links a heap, stdio or soft double:${bad}")
      endif()
      run("arm-none-eabi-size" ${arm_bin}/arm-none-eabi-size ${b}/fw_image)
      string(REGEX REPLACE "\n$" "" sz "${run_out}")
      message(STATUS "cross consumer ${cpu} ${type}: links with no heap, no syscalls, no soft double\n${sz}")
    endforeach()
  endforeach()

elseif(ROUTE STREQUAL "deb")
  # Three packages (docs/PACKAGING.md): libwmr-dev, wmr-tools and, with the module, python3-wmr;
  # each unpacked into one temporary root (never the system); lintian, where installed
  # (CI: always), reports no error for any of them.
  find_program(DPKG_DEB dpkg-deb REQUIRED)
  run("cpack -G DEB" ${CMAKE_CPACK_COMMAND} -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${WORK_DIR}/cpack)
  file(GLOB debs ${WORK_DIR}/cpack/*.deb)
  set(want libwmr-dev wmr-tools)
  if(EXISTS ${BUILD_DIR}/python)
    file(GLOB module ${BUILD_DIR}/python/wmr*.so)
    if(module)
      list(APPEND want python3-wmr)
    endif()
  endif()
  set(root ${WORK_DIR}/root)
  find_program(LINTIAN lintian)
  if(NOT LINTIAN AND "$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "lintian is not installed (scripts/install-deps.sh installs it)")
  endif()
  foreach(pkg IN LISTS want)
    set(deb "")
    foreach(d IN LISTS debs)
      get_filename_component(n ${d} NAME)
      if(n MATCHES "^${pkg}_${VERSION}_[a-z0-9]+\\.deb$")
        set(deb ${d})
      endif()
    endforeach()
    if(NOT deb)
      message(FATAL_ERROR "cpack made no ${pkg}_${VERSION}_<arch>.deb: ${debs}")
    endif()
    run("dpkg-deb -f ${pkg}" ${DPKG_DEB} -f ${deb} Package Version Depends Maintainer Description)
    message(STATUS "${pkg}:\n${run_out}")
    if(NOT run_out MATCHES "Version: ${VERSION}" OR NOT run_out MATCHES "Maintainer: wmr-asmc maintainers <"
       OR run_out MATCHES "\n ;" OR run_out MATCHES "localhost")
      message(FATAL_ERROR "${pkg}: wrong control fields")
    endif()
    if(pkg STREQUAL "libwmr-dev" AND NOT run_out MATCHES "libeigen3-dev")
      message(FATAL_ERROR "libwmr-dev does not depend on libeigen3-dev")
    endif()
    if(NOT pkg STREQUAL "libwmr-dev" AND (run_out MATCHES "-dev" OR NOT run_out MATCHES "libc6"))
      message(FATAL_ERROR "${pkg}: its dependencies are not the runtime libraries of dpkg-shlibdeps")
    endif()
    run("dpkg-deb -x ${pkg}" ${DPKG_DEB} -x ${deb} ${root})
    if(NOT EXISTS ${root}/usr/share/doc/${pkg}/copyright OR NOT EXISTS ${root}/usr/share/doc/${pkg}/changelog.gz)
      message(FATAL_ERROR "${pkg} lacks its copyright or changelog.gz")
    endif()
    if(LINTIAN)
      execute_process(COMMAND ${LINTIAN} --no-cfg --tag-display-limit 0 ${deb} OUTPUT_VARIABLE lint ERROR_VARIABLE lint_err)
      message(STATUS "lintian ${pkg}:\n${lint}")
      if(lint MATCHES "(^|\n)E: ")
        message(FATAL_ERROR "lintian reports errors for ${pkg}:\n${lint}")
      endif()
    endif()
  endforeach()
  file(GLOB_RECURSE libs ${root}/usr/lib/*/libwmr_tools.a)
  if(NOT libs)
    message(FATAL_ERROR "libwmr-dev's static libraries are not in the multiarch folder usr/lib/<triplet>")
  endif()
  foreach(f usr/bin/wmr_sim usr/bin/wmr_batch usr/include/wmr/wmr.hpp usr/share/cmake/wmr/wmrConfig.cmake
            usr/share/doc/libwmr-dev/LICENSE)
    if(NOT EXISTS ${root}/${f})
      message(FATAL_ERROR "the packages lack ${f}")
    endif()
  endforeach()
  # The packages are relocatable: built and run from the temporary root.
  consume(${root}/usr)
  run("wmr_sim --version from the package" ${root}/usr/bin/wmr_sim --version)
  if(NOT run_out STREQUAL "wmr_sim ${VERSION}\n")
    message(FATAL_ERROR "wmr_sim --version printed '${run_out}'")
  endif()
  run("wmr_sim from the package (its data/wmr.urdf)" ${root}/usr/bin/wmr_sim --duration 0.2 -o /dev/null)
  run("wmr_batch from the package" ${root}/usr/bin/wmr_batch --duration 0.2 --traj line,circle -q -o ${WORK_DIR}/b.csv)
  list(FIND want python3-wmr has_python)
  if(NOT has_python EQUAL -1)
    file(GLOB mod ${root}/usr/lib/python3/dist-packages/wmr*.so)
    if(NOT mod)
      message(FATAL_ERROR "python3-wmr: the module is not in usr/lib/python3/dist-packages")
    endif()
    run("python3-wmr from the package" ${CMAKE_COMMAND} -E env PYTHONPATH=${root}/usr/lib/python3/dist-packages
        /usr/bin/python3 -c "import wmr\nprint(wmr.__version__, wmr.run('circle', duration=0.5)['steps'])")
    if(NOT run_out STREQUAL "${VERSION} 500\n")
      message(FATAL_ERROR "python3-wmr printed '${run_out}'")
    endif()
  endif()

else()
  message(FATAL_ERROR "unknown ROUTE ${ROUTE}")
endif()
