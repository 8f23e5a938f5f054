# Install rules, the CMake package (find_package(wmr CONFIG COMPONENTS ...)),
# the pkg-config files and CPack (cpack -G DEB), included by CMakeLists.txt when
# WMR_INSTALL is on (the default for the top-level project).
#
# Components, one export file each (wmr-<component>-targets.cmake):
#   core   wmr::core   header-only (Eigen3)
#   io     wmr::io     static (no dependency)
#   urdf   wmr::urdf   static (core, io; links urdfdom)
#   tools  wmr::tools  static (core, io; links toml++ and Threads)
# Everything installed is relocatable: the CMake files, the .pc files (through
# ${pcfiledir}) and the apps (data found relative to the executable).
set(WMR_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/wmr)

install(DIRECTORY include/wmr DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
install(FILES ${PROJECT_BINARY_DIR}/generated/wmr/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr COMPONENT dev)
install(TARGETS wmr_core EXPORT wmr-core-targets COMPONENT dev)
install(EXPORT wmr-core-targets NAMESPACE wmr:: DESTINATION ${WMR_CMAKE_DIR} COMPONENT dev)
set(WMR_EXPORTED_COMPONENTS core)

if(WMR_BUILD_LIBRARIES)
  foreach(c io urdf tools)
    install(TARGETS wmr_${c} EXPORT wmr-${c}-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
    if(c STREQUAL "tools" AND TARGET wmr_mujoco)  # the static tools link the MuJoCo plant
      install(TARGETS wmr_mujoco EXPORT wmr-tools-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
    endif()
    install(EXPORT wmr-${c}-targets NAMESPACE wmr:: DESTINATION ${WMR_CMAKE_DIR} COMPONENT dev)
    list(APPEND WMR_EXPORTED_COMPONENTS ${c})
  endforeach()
  install(FILES src/wmr/io/error.hpp src/wmr/io/number_format.hpp src/wmr/io/number_read.hpp src/wmr/io/file_claims.hpp src/wmr/io/atomic_output.hpp
                src/wmr/io/cleanup.hpp src/wmr/io/csv_writer.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr/io COMPONENT dev)
  # Only the API: preparse.hpp and interpret.hpp are the loader's insides.
  install(FILES src/wmr/urdf/loader.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr/urdf COMPONENT dev)
  # The tools' headers, except cli_numbers.hpp (CLI11 validators of the apps).
  file(GLOB _wmr_tools_headers ${PROJECT_SOURCE_DIR}/src/wmr/tools/*.hpp)
  list(FILTER _wmr_tools_headers EXCLUDE REGEX "/(cli_numbers|scenario_loop)\\.hpp$")  # internal to the library
  install(FILES ${_wmr_tools_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr/tools COMPONENT dev)
endif()

if(WMR_BUILD_APPS)
  install(TARGETS wmr_sim wmr_batch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
  if(TARGET wmr_tune)
    install(TARGETS wmr_tune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
  endif()
  install(FILES data/wmr.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/wmr COMPONENT tools)
  install(DIRECTORY data/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/wmr COMPONENT tools)
endif()
# The documents in libwmr-dev's folder (Debian: /usr/share/doc/<package>).
install(FILES LICENSE README.md CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/libwmr-dev COMPONENT dev)

# ---- the CMake package ----------------------------------------------------------
configure_package_config_file(cmake/wmrConfig.cmake.in ${PROJECT_BINARY_DIR}/wmrConfig.cmake
                              INSTALL_DESTINATION ${WMR_CMAKE_DIR})
# Before 1.0 a minor version may break the API (0.3 did): SameMinorVersion.
# The core alone is header-only and architecture independent; the compiled
# libraries are not.
if(WMR_BUILD_LIBRARIES)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/wmrConfigVersion.cmake COMPATIBILITY SameMinorVersion)
else()
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/wmrConfigVersion.cmake COMPATIBILITY SameMinorVersion
                                   ARCH_INDEPENDENT)
endif()
install(FILES ${PROJECT_BINARY_DIR}/wmrConfig.cmake ${PROJECT_BINARY_DIR}/wmrConfigVersion.cmake
        DESTINATION ${WMR_CMAKE_DIR} COMPONENT dev)

# ---- pkg-config: wmr.pc (the core), wmr-urdf.pc, wmr-tools.pc ------------------
set(WMR_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# prefix relative to the .pc file, so an unpacked or moved tree works too.
file(RELATIVE_PATH WMR_PC_TO_PREFIX /prefix/${WMR_PKGCONFIG_DIR} /prefix)
# Built with the MuJoCo plant: the static tools need wmr_mujoco, which opens MuJoCo on first use
# (dlopen: src/wmr/mujoco/mujoco_api.hpp), so it links the loader's library, not MuJoCo.
set(WMR_PC_TOOLS_MUJOCO "")
if(TARGET wmr_mujoco)
  set(WMR_PC_TOOLS_MUJOCO " -lwmr_mujoco")
  foreach(_l IN LISTS CMAKE_DL_LIBS)
    string(APPEND WMR_PC_TOOLS_MUJOCO " -l${_l}")
  endforeach()
endif()
string(REGEX REPLACE "/$" "" WMR_PC_TO_PREFIX "${WMR_PC_TO_PREFIX}")
set(_wmr_pcs wmr)
if(WMR_BUILD_LIBRARIES)
  list(APPEND _wmr_pcs wmr-urdf wmr-tools)
endif()
foreach(pc IN LISTS _wmr_pcs)
  configure_file(cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc DESTINATION ${WMR_PKGCONFIG_DIR} COMPONENT dev)
endforeach()

# ---- CPack: cpack -G DEB, three Debian packages (docs/PACKAGING.md) ----------------
#   libwmr-dev   component dev:    headers, static libraries, CMake package, pkg-config, docs
#   wmr-tools    component tools:  wmr_sim, wmr_batch, wmr_tune, wmr_plot and the robot data
#   python3-wmr  component python: the module wmr (when the Python module is built)
# Each with /usr/share/doc/<package>/copyright (machine-readable, the MIT licence) and
# changelog.gz (native), stripped binaries, shared-library dependencies from dpkg-shlibdeps.
set(WMR_PACKAGE_MAINTAINER "wmr-asmc maintainers <maintainers@users.noreply.wmrasmc.example>")
set(WMR_RELEASE_DATE "Wed, 23 Dec 2026 00:00:00 +0000")  # the changelog's date: one per release, reproducible
set(_wmr_components dev)
if(WMR_BUILD_APPS)
  list(APPEND _wmr_components tools)
endif()
if(TARGET wmr_python)
  list(APPEND _wmr_components python)
endif()
set(_wmr_pkg_dev libwmr-dev)
set(_wmr_pkg_tools wmr-tools)
set(_wmr_pkg_python python3-wmr)
# copyright (DEP-5) and changelog.gz for every package, made at configure time.
file(READ ${PROJECT_SOURCE_DIR}/LICENSE _wmr_license)
string(REGEX REPLACE "^MIT License\n\n[^\n]*\n\n" "" _wmr_license "${_wmr_license}")
string(REGEX REPLACE "\n$" "" _wmr_license "${_wmr_license}")
string(REPLACE "\n\n" "\n.\n" _wmr_license "${_wmr_license}")
string(REPLACE "\n" "\n " _wmr_license "${_wmr_license}")
find_program(WMR_GZIP gzip)
foreach(c IN LISTS _wmr_components)
  set(pkg ${_wmr_pkg_${c}})
  set(dir ${PROJECT_BINARY_DIR}/debian-doc/${pkg})
  file(WRITE ${dir}/copyright
       "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"
       "Upstream-Name: wmr-asmc\n"
       "Upstream-Contact: ${WMR_PACKAGE_MAINTAINER}\n"
       "\n"
       "Files: *\n"
       "Copyright: 2026 the wmr-asmc authors\n"
       "License: Expat\n"
       " ${_wmr_license}\n")
  file(WRITE ${dir}/changelog
       "wmr (${PROJECT_VERSION}) unstable; urgency=medium\n\n"
       "  * Release ${PROJECT_VERSION}: see /usr/share/doc/libwmr-dev/CHANGELOG.md.\n\n"
       " -- ${WMR_PACKAGE_MAINTAINER}  ${WMR_RELEASE_DATE}\n")
  if(WMR_GZIP)
    execute_process(COMMAND ${WMR_GZIP} -9nf ${dir}/changelog)
    install(FILES ${dir}/copyright ${dir}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${pkg} COMPONENT ${c})
  else()
    install(FILES ${dir}/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${pkg} COMPONENT ${c})
  endif()
endforeach()

set(CPACK_PACKAGE_NAME wmr)
set(CPACK_PACKAGE_VENDOR "the wmr-asmc authors")
set(CPACK_PACKAGE_CONTACT "${WMR_PACKAGE_MAINTAINER}")
# CPack's own default summary: CPackDeb then takes each package's first description line as its synopsis.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${CMAKE_PROJECT_NAME} built using CMake")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL ${_wmr_components})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${WMR_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# libwmr-dev: the static libraries are built against these -dev packages (no shared library of ours).
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libwmr-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_DESCRIPTION
    "SRWNN adaptive sliding-mode control of a slipping WMR: development files\nThe header-only core wmr::core (the adaptive sliding-mode controller with its\nself-recurrent wavelet networks, the baselines, the slipping plant and RK4;\nEigen only), the static libraries wmr::io, wmr::urdf and wmr::tools, their\nCMake package (find_package(wmr CONFIG COMPONENTS core urdf tools)) and\npkg-config files.")
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4)")
if(WMR_BUILD_LIBRARIES)
  string(APPEND CPACK_DEBIAN_DEV_PACKAGE_DEPENDS ", liburdfdom-dev, libtinyxml-dev, libtomlplusplus-dev (>= 3), pkg-config")
else()
  set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE all)
endif()
# wmr-tools: the apps link our libraries statically; their shared libraries come from dpkg-shlibdeps.
set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME wmr-tools)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SECTION science)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_TOOLS_PACKAGE_DEPENDS "python3")  # wmr_plot
set(CPACK_DEBIAN_TOOLS_PACKAGE_RECOMMENDS "python3-matplotlib, python3-numpy")
# The MuJoCo plant opens MuJoCo at run time (dlopen), which dpkg-shlibdeps cannot see: its runtime
# package is recommended (only --plant mujoco needs it), named by dpkg for the library the build found.
set(WMR_MUJOCO_DEB "")
if(TARGET wmr_mujoco)
  get_target_property(_wmr_mj_lib mujoco::mujoco LOCATION)
  find_program(WMR_DPKG_QUERY dpkg-query)
  if(_wmr_mj_lib AND WMR_DPKG_QUERY)
    execute_process(COMMAND ${WMR_DPKG_QUERY} --search ${_wmr_mj_lib} OUTPUT_VARIABLE _wmr_mj_owner
                    ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(REGEX MATCH "^[a-z0-9][a-z0-9.+-]*" WMR_MUJOCO_DEB "${_wmr_mj_owner}")
  endif()
  if(WMR_MUJOCO_DEB)
    string(APPEND CPACK_DEBIAN_TOOLS_PACKAGE_RECOMMENDS ", ${WMR_MUJOCO_DEB}")
  endif()
endif()
set(CPACK_DEBIAN_TOOLS_DESCRIPTION
    "SRWNN adaptive sliding-mode control of a slipping WMR: command-line tools\nwmr_sim runs one scenario (the paper's controller or a baseline on the\nslipping robot, a URDF robot, a path of your own) and writes it as CSV;\nwmr_batch runs grids and random samples of scenarios on every core;\nwmr_tune tunes a controller; wmr_plot draws runs and batch summaries.\nWith the robot gallery (TurtleBot3, Kobuki, Pioneer 3-DX, MiR100, Husky,\nJackal).")
# python3-wmr: the module for Debian's python3 (this build's version; numpy at import).
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-wmr)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)
if(WMR_MUJOCO_DEB)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_RECOMMENDS "${WMR_MUJOCO_DEB}")
endif()
if(TARGET wmr_python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
      "python3 (>= ${WMR_PYTHON_ABI}), python3 (<< ${WMR_PYTHON_ABI}.99), python3-numpy")
endif()
set(CPACK_DEBIAN_PYTHON_DESCRIPTION
    "SRWNN adaptive sliding-mode control of a slipping WMR: Python module\nThe module wmr runs a scenario as wmr_sim does and returns every CSV column\nas a numpy array with the metrics (wmr.run), a Monte Carlo (wmr.monte_carlo),\nand the controller and plant to step in one's own loop (wmr.Asmc, wmr.Plant).")
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/")
include(CPack)
