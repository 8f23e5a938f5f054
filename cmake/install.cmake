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

install(DIRECTORY include/wmr DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/wmr/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr)
install(TARGETS wmr_core EXPORT wmr-core-targets)
install(EXPORT wmr-core-targets NAMESPACE wmr:: DESTINATION ${WMR_CMAKE_DIR})
set(WMR_EXPORTED_COMPONENTS core)

if(WMR_BUILD_LIBRARIES)
  foreach(c io urdf tools)
    install(TARGETS wmr_${c} EXPORT wmr-${c}-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    if(c STREQUAL "tools" AND TARGET wmr_mujoco)  # the static tools link the MuJoCo plant
      install(TARGETS wmr_mujoco EXPORT wmr-tools-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    endif()
    install(EXPORT wmr-${c}-targets NAMESPACE wmr:: DESTINATION ${WMR_CMAKE_DIR})
    list(APPEND WMR_EXPORTED_COMPONENTS ${c})
  endforeach()
  install(FILES src/wmr/io/error.hpp src/wmr/io/number_format.hpp src/wmr/io/number_read.hpp src/wmr/io/file_claims.hpp src/wmr/io/atomic_output.hpp
                src/wmr/io/cleanup.hpp src/wmr/io/csv_writer.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr/io)
  # Only the API: preparse.hpp and interpret.hpp are the loader's insides.
  install(FILES src/wmr/urdf/loader.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr/urdf)
  # The tools' headers, except cli_numbers.hpp (CLI11 validators of the apps).
  file(GLOB _wmr_tools_headers ${PROJECT_SOURCE_DIR}/src/wmr/tools/*.hpp)
  list(FILTER _wmr_tools_headers EXCLUDE REGEX "/(cli_numbers|scenario_loop)\\.hpp$")  # internal to the library
  install(FILES ${_wmr_tools_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr/tools)
endif()

if(WMR_BUILD_APPS)
  install(TARGETS wmr_sim wmr_batch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(TARGET wmr_tune)
    install(TARGETS wmr_tune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  install(FILES data/wmr.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/wmr)
  install(DIRECTORY data/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/wmr)
endif()
install(FILES LICENSE README.md CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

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
        DESTINATION ${WMR_CMAKE_DIR})

# ---- pkg-config: wmr.pc (the core), wmr-urdf.pc, wmr-tools.pc ------------------
set(WMR_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# prefix relative to the .pc file, so an unpacked or moved tree works too.
file(RELATIVE_PATH WMR_PC_TO_PREFIX /prefix/${WMR_PKGCONFIG_DIR} /prefix)
# Built with the MuJoCo plant: the static tools need wmr_mujoco and MuJoCo (no .pc of its own in Debian).
set(WMR_PC_TOOLS_MUJOCO "")
if(TARGET wmr_mujoco)
  set(WMR_PC_TOOLS_MUJOCO " -lwmr_mujoco -lmujoco")
endif()
string(REGEX REPLACE "/$" "" WMR_PC_TO_PREFIX "${WMR_PC_TO_PREFIX}")
set(_wmr_pcs wmr)
if(WMR_BUILD_LIBRARIES)
  list(APPEND _wmr_pcs wmr-urdf wmr-tools)
endif()
foreach(pc IN LISTS _wmr_pcs)
  configure_file(cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc DESTINATION ${WMR_PKGCONFIG_DIR})
endforeach()

# ---- CPack: cpack -G DEB (build/wmr_<version>_<arch>.deb) -------------------------
set(CPACK_PACKAGE_NAME wmr)
set(CPACK_PACKAGE_VENDOR "the wmr-asmc authors")
set(CPACK_PACKAGE_CONTACT "the wmr-asmc authors <wmr@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "The header-only core (wmr::core: the SRWNN adaptive sliding-mode controller, baselines, the slipping\n"
    "plant and RK4, Eigen only), the static libraries wmr::io, wmr::urdf and wmr::tools, their CMake\n"
    "package (find_package(wmr CONFIG COMPONENTS core urdf tools)) and pkg-config files, and the apps\n"
    "wmr_sim and wmr_batch.")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.invalid/wmr-asmc")
if(WMR_BUILD_LIBRARIES)
  # -dev packages: the headers and CMake configs a user of the static libraries
  # needs (they bring the shared libraries the apps run with).
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libeigen3-dev (>= 3.4), liburdfdom-dev, libtinyxml-dev, libtomlplusplus-dev (>= 3), pkg-config")
  if(TARGET wmr_mujoco)  # the static tools link the MuJoCo plant
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libmujoco-dev, libqhull-dev")
  endif()
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4)")
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE all)
endif()
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/")
include(CPack)
