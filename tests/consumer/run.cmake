# ctest driver of the package tests (tests/package.cmake), one ROUTE each:
#   install       cmake --install into a temporary prefix, then tests/consumer with
#                 find_package(wmr CONFIG COMPONENTS core urdf tools); run it
#   pkgconfig     the same install, then g++ with `pkg-config --cflags --libs wmr / wmr-urdf`
#   subdirectory  tests/consumer with add_subdirectory(<source>) (libraries only)
#   cross         the same with the arm-none-eabi toolchain: a core-only static library
#   deb           cpack -G DEB, dpkg-deb -x into a temporary root (never the system),
#                 tests/consumer against it (CMAKE_PREFIX_PATH) and its apps run from there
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
  run("configuring the cross consumer" ${CMAKE_COMMAND} -S ${consumer} -B ${WORK_DIR}/build
      -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release
      -DWMR_CONSUMER_MODE=subdirectory -DWMR_SOURCE_DIR=${SOURCE_DIR} -DWMR_CONSUMER_COMPONENTS=core)
  run("building the cross consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
  get_filename_component(arm_bin ${ARM_GCC} DIRECTORY)
  run("arm-none-eabi-objdump -f" ${arm_bin}/arm-none-eabi-objdump -f ${WORK_DIR}/build/libfw.a)
  if(NOT run_out MATCHES "elf32-littlearm")
    message(FATAL_ERROR "libfw.a is not an Arm object:\n${run_out}")
  endif()
  message(STATUS "cross consumer: libfw.a is elf32-littlearm")

elseif(ROUTE STREQUAL "deb")
  find_program(DPKG_DEB dpkg-deb REQUIRED)
  run("cpack -G DEB" ${CMAKE_CPACK_COMMAND} -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${WORK_DIR}/cpack)
  file(GLOB deb ${WORK_DIR}/cpack/*.deb)
  list(LENGTH deb n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "cpack made ${n} .deb files: ${deb}")
  endif()
  get_filename_component(name ${deb} NAME)
  if(NOT name MATCHES "^wmr_${VERSION}_[a-z0-9]+\\.deb$")
    message(FATAL_ERROR "unexpected package name ${name}")
  endif()
  run("dpkg-deb -f" ${DPKG_DEB} -f ${deb} Package Version Depends Maintainer)
  message(STATUS "${name}:\n${run_out}")
  if(NOT run_out MATCHES "Version: ${VERSION}" OR NOT run_out MATCHES "libeigen3-dev")
    message(FATAL_ERROR "${name}: wrong control fields")
  endif()
  set(root ${WORK_DIR}/root)
  run("dpkg-deb -x" ${DPKG_DEB} -x ${deb} ${root})  # a temporary root, never the system
  foreach(f usr/bin/wmr_sim usr/bin/wmr_batch usr/include/wmr/wmr.hpp usr/share/cmake/wmr/wmrConfig.cmake
            usr/share/doc/wmr/LICENSE)
    if(NOT EXISTS ${root}/${f})
      message(FATAL_ERROR "${name} lacks ${f}")
    endif()
  endforeach()
  # The package is relocatable: built and run from the temporary root.
  consume(${root}/usr)
  run("wmr_sim --version from the package" ${root}/usr/bin/wmr_sim --version)
  if(NOT run_out STREQUAL "wmr_sim ${VERSION}\n")
    message(FATAL_ERROR "wmr_sim --version printed '${run_out}'")
  endif()
  run("wmr_sim from the package (its data/wmr.urdf)" ${root}/usr/bin/wmr_sim --duration 0.2 -o /dev/null)
  run("wmr_batch from the package" ${root}/usr/bin/wmr_batch --duration 0.2 --traj line,circle -q -o ${WORK_DIR}/b.csv)

else()
  message(FATAL_ERROR "unknown ROUTE ${ROUTE}")
endif()
