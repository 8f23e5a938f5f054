cmake_minimum_required(VERSION 3.25)
project(wmr VERSION 0.1.0 DESCRIPTION "SRWNN adaptive sliding-mode control of a slipping wheeled mobile robot" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WMR_BUILD_APPS "Build the compiled libraries wmr::io, wmr::urdf (needs urdfdom), wmr::tools and the apps wmr_sim, wmr_batch (need CLI11)" ON)
option(WMR_BUILD_TESTS "Build the Catch2 test suite" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Executables in build/bin, data in build/share/wmr: the same relative layout
# as an install, so wmr_sim finds data/wmr.urdf from its own location.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# ---- wmr::core: the header-only core (Eigen only) -------------------------
add_library(wmr_core INTERFACE)
add_library(wmr::core ALIAS wmr_core)
set_target_properties(wmr_core PROPERTIES EXPORT_NAME core)
target_include_directories(wmr_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wmr_core INTERFACE Eigen3::Eigen)
target_compile_features(wmr_core INTERFACE cxx_std_17)
# Determinism: no fused multiply-add contraction (results must not depend on
# the compiler's choice). No unsafe-math flags anywhere.
target_compile_options(wmr_core INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)

# Warnings for the project's own targets.
add_library(wmr_warnings INTERFACE)
target_compile_options(wmr_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic>)

install(DIRECTORY include/wmr DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS wmr_core EXPORT wmrTargets)

# ---- compiled parts: CSV output, URDF loading, the tools, the apps ----------
# Only wmr::urdf links urdfdom, only wmr::tools (and the apps) CLI11.
if(WMR_BUILD_APPS)
  find_package(urdfdom REQUIRED)  # Debian's urdfdom config has no version file
  find_package(CLI11 REQUIRED)
  find_package(Threads REQUIRED)

  # wmr::io: number formatting, crash-safe output, temp-file cleanup on
  # signals, the CSV writer (POSIX only, no third-party dependency).
  add_library(wmr_io STATIC src/wmr/io/number_format.cpp src/wmr/io/atomic_output.cpp src/wmr/io/cleanup.cpp
                            src/wmr/io/csv_writer.cpp)
  add_library(wmr::io ALIAS wmr_io)
  set_target_properties(wmr_io PROPERTIES EXPORT_NAME io)
  target_include_directories(wmr_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(wmr_io PUBLIC cxx_std_17)
  target_link_libraries(wmr_io PRIVATE $<BUILD_INTERFACE:wmr_warnings>)

  # wmr::urdf: a URDF file -> the model's RobotParameters (urdfdom, privately).
  add_library(wmr_urdf STATIC src/wmr/urdf/loader.cpp src/wmr/urdf/preparse.cpp src/wmr/urdf/interpret.cpp)
  add_library(wmr::urdf ALIAS wmr_urdf)
  set_target_properties(wmr_urdf PROPERTIES EXPORT_NAME urdf)
  target_include_directories(wmr_urdf PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(wmr_urdf PUBLIC wmr::core wmr::io PRIVATE urdfdom::urdfdom_model $<BUILD_INTERFACE:wmr_warnings>)

  # wmr::tools: the scenario runner, real-time pacing, batches, wmr_sim's
  # command line (build tree only: its headers are the apps' own).
  # Scenario files (--config) are TOML, read with Debian's libtomlplusplus-dev.
  find_package(tomlplusplus 3 REQUIRED)
  add_library(wmr_tools STATIC src/wmr/tools/scenario.cpp src/wmr/tools/realtime.cpp src/wmr/tools/batch.cpp src/wmr/tools/sim_cli.cpp
                               src/wmr/tools/options.cpp src/wmr/tools/sensors.cpp src/wmr/tools/config_file.cpp src/wmr/tools/path_file.cpp src/wmr/tools/fit_robot.cpp)
  add_library(wmr::tools ALIAS wmr_tools)
  target_include_directories(wmr_tools PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_link_libraries(wmr_tools PUBLIC wmr::core wmr::io Threads::Threads PRIVATE CLI11::CLI11 tomlplusplus::tomlplusplus wmr_warnings)

  # wmr::mujoco: the robot as a MuJoCo model (--plant mujoco), an optional
  # dependency (Debian: libmujoco-dev, whose CMake package needs libqhull-dev).
  # AUTO: on when find_package(mujoco) succeeds; ON: required; OFF: left out.
  set(WMR_WITH_MUJOCO AUTO CACHE STRING "Build the MuJoCo plant wmr::mujoco (AUTO, ON or OFF)")
  set_property(CACHE WMR_WITH_MUJOCO PROPERTY STRINGS AUTO ON OFF)
  set(WMR_HAVE_MUJOCO OFF)
  if(WMR_WITH_MUJOCO STREQUAL "ON")
    find_package(mujoco CONFIG REQUIRED)
    set(WMR_HAVE_MUJOCO ON)
  elseif(WMR_WITH_MUJOCO STREQUAL "AUTO")
    find_package(mujoco CONFIG QUIET)
    if(mujoco_FOUND AND TARGET mujoco::mujoco)
      set(WMR_HAVE_MUJOCO ON)
    else()
      list(APPEND WMR_LEFT_OUT "wmr::mujoco and --plant mujoco (MuJoCo not found: install libmujoco-dev libqhull-dev)")
    endif()
  else()
    list(APPEND WMR_LEFT_OUT "wmr::mujoco and --plant mujoco (WMR_WITH_MUJOCO=OFF)")
  endif()
  if(WMR_HAVE_MUJOCO)
    add_library(wmr_mujoco STATIC src/wmr/mujoco/mjcf.cpp src/wmr/mujoco/mujoco_plant.cpp)
    add_library(wmr::mujoco ALIAS wmr_mujoco)
    target_include_directories(wmr_mujoco PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
    target_link_libraries(wmr_mujoco PUBLIC wmr::core PRIVATE mujoco::mujoco wmr_warnings)
    target_link_libraries(wmr_tools PUBLIC wmr::mujoco)
    target_compile_definitions(wmr_tools PUBLIC WMR_HAVE_MUJOCO=1)
  endif()

  install(TARGETS wmr_io wmr_urdf EXPORT wmrTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES src/wmr/io/error.hpp src/wmr/io/number_format.hpp src/wmr/io/atomic_output.hpp
                src/wmr/io/cleanup.hpp src/wmr/io/csv_writer.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr/io)
  # Only the API: preparse.hpp and interpret.hpp are the loader's insides.
  install(FILES src/wmr/urdf/loader.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmr/urdf)
  set(WMR_INSTALLED_URDF ON)  # wmrConfig.cmake: find urdfdom for the static wmr::urdf

  configure_file(data/wmr.urdf ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/wmr/wmr.urdf COPYONLY)

  add_executable(wmr_sim apps/wmr_sim.cpp)
  target_link_libraries(wmr_sim PRIVATE wmr::tools wmr::urdf CLI11::CLI11 wmr_warnings)
  # Relative path from the executable to the data folder (build tree = install tree).
  file(RELATIVE_PATH WMR_BIN_TO_DATA
       ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/wmr)
  target_compile_definitions(wmr_sim PRIVATE WMR_BIN_TO_DATA="${WMR_BIN_TO_DATA}")

  # wmr_batch: grids or random samples of scenarios on all cores, shardable.
  add_executable(wmr_batch apps/wmr_batch.cpp)
  target_link_libraries(wmr_batch PRIVATE wmr::tools wmr::urdf CLI11::CLI11 wmr_warnings Threads::Threads)

  install(TARGETS wmr_sim wmr_batch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES data/wmr.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/wmr)
else()
  set(WMR_INSTALLED_URDF OFF)
  list(APPEND WMR_LEFT_OUT "wmr::io, wmr::urdf, wmr::tools, wmr_sim, wmr_batch (WMR_BUILD_APPS=OFF)")
endif()

# ---- package: find_package(wmr CONFIG REQUIRED) -> wmr::core, wmr::io, wmr::urdf
set(WMR_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/wmr)
install(EXPORT wmrTargets NAMESPACE wmr:: DESTINATION ${WMR_CMAKE_DIR})
configure_package_config_file(cmake/wmrConfig.cmake.in ${PROJECT_BINARY_DIR}/wmrConfig.cmake
  INSTALL_DESTINATION ${WMR_CMAKE_DIR})
# The core alone is header-only and architecture independent; wmr::io and
# wmr::urdf are compiled libraries, so their package is not.
if(WMR_BUILD_APPS)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/wmrConfigVersion.cmake COMPATIBILITY SameMinorVersion)
else()
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/wmrConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
endif()
install(FILES ${PROJECT_BINARY_DIR}/wmrConfig.cmake ${PROJECT_BINARY_DIR}/wmrConfigVersion.cmake
  DESTINATION ${WMR_CMAKE_DIR})

if(WMR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
else()
  list(APPEND WMR_LEFT_OUT "the tests (WMR_BUILD_TESTS=OFF)")
endif()

add_subdirectory(python)  # the Python module and wmr_plot: option WMR_BUILD_PYTHON (python/CMakeLists.txt)

option(WMR_BUILD_BENCHMARKS "Build the Google Benchmark app in bench/ (needs libbenchmark-dev, libboost-dev)" OFF)
if(WMR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
else()
  list(APPEND WMR_LEFT_OUT "the benchmarks (WMR_BUILD_BENCHMARKS=OFF)")
endif()

# Say what this build leaves out, so a missing target is no surprise.
foreach(part IN LISTS WMR_LEFT_OUT)
  message(STATUS "wmr: not building ${part}")
endforeach()
