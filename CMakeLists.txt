cmake_minimum_required(VERSION 3.25)
project(wmr VERSION 0.3.0 DESCRIPTION "SRWNN adaptive sliding-mode control of a slipping wheeled mobile robot" LANGUAGES CXX)

# Libraries in Debian's multiarch folder (lib/x86_64-linux-gnu), as Debian's own packages have them,
# whatever the prefix (GNUInstallDirs does so only for /usr); -DCMAKE_INSTALL_LIBDIR=lib overrides.
if(NOT DEFINED CMAKE_INSTALL_LIBDIR AND CMAKE_LIBRARY_ARCHITECTURE)
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE} CACHE PATH "Object code libraries (lib/<multiarch>)")
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# What is built. The defaults build what `wmr_sim` needs and nothing else: the
# tests (with the firmware cross build, fuzz replays, the -O0 copy of wmr_sim,
# the -fno-exceptions check), the examples and the benchmarks are opt-in
# (README, "Two commands": -DWMR_BUILD_TESTS=ON). Inside another project
# (add_subdirectory) or when cross-compiling only the libraries are built: the
# compiled ones (wmr::io, wmr::urdf, wmr::tools: urdfdom, CLI11, toml++) not
# when cross-compiling, where only the header-only wmr::core is.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_CROSSCOMPILING)
  set(_wmr_host_top ON)
else()
  set(_wmr_host_top OFF)
endif()
if(CMAKE_CROSSCOMPILING)
  set(_wmr_libs_default OFF)
else()
  set(_wmr_libs_default ON)
endif()
option(WMR_BUILD_LIBRARIES "Build the compiled libraries wmr::io, wmr::urdf (needs urdfdom) and wmr::tools (needs CLI11, toml++)"
       ${_wmr_libs_default})
option(WMR_BUILD_APPS "Build the apps wmr_sim, wmr_batch (need WMR_BUILD_LIBRARIES)" ${_wmr_host_top})
option(WMR_BUILD_TESTS "Build the Catch2 test suite (with the firmware cross build, fuzz replays, package tests)" OFF)
# Empty (the default): follow WMR_BUILD_TESTS, also when a build tree made
# without tests is reconfigured with -DWMR_BUILD_TESTS=ON.
set(WMR_BUILD_EXAMPLES "" CACHE STRING "Build examples/ (run as ctest tests with WMR_BUILD_TESTS): ON, OFF, empty = as WMR_BUILD_TESTS")
if("${WMR_BUILD_EXAMPLES}" STREQUAL "")
  set(_wmr_examples ${WMR_BUILD_TESTS})
else()
  set(_wmr_examples ${WMR_BUILD_EXAMPLES})
endif()
option(WMR_INSTALL "Install rules, the CMake package, pkg-config files and CPack" ${PROJECT_IS_TOP_LEVEL})
if(WMR_BUILD_APPS AND NOT WMR_BUILD_LIBRARIES)
  message(FATAL_ERROR "WMR_BUILD_APPS needs WMR_BUILD_LIBRARIES=ON")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Executables (apps, tests, examples) in build/bin, data in build/share/wmr: the same relative layout
# as an install, so wmr_sim finds data/wmr.urdf from its own location.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# ---- the version: one project(VERSION), one generated header --------------
# build/generated/wmr/version.hpp (installed as <wmr/version.hpp>):
# WMR_VERSION_STRING, wmr::version(); the apps' --version prints it.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/wmr/version.hpp @ONLY)

# ---- wmr::core: the header-only core (Eigen only) -------------------------
add_library(wmr_core INTERFACE)
add_library(wmr::core ALIAS wmr_core)
set_target_properties(wmr_core PROPERTIES EXPORT_NAME core)
target_include_directories(wmr_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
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

# ---- compiled parts: CSV output, URDF loading, the tools --------------------
# Only wmr::urdf links urdfdom, only wmr::tools (and the apps) CLI11 and toml++.
if(WMR_BUILD_LIBRARIES)
  find_package(urdfdom REQUIRED)  # Debian's urdfdom config has no version file
  find_package(CLI11 REQUIRED)
  find_package(Threads REQUIRED)
  # Scenario files (--config) are TOML, read with Debian's libtomlplusplus-dev.
  find_package(tomlplusplus 3 REQUIRED)

  # wmr::io: number formatting, crash-safe output, temp-file cleanup on
  # signals, the CSV writer (POSIX only, no third-party dependency).
  add_library(wmr_io STATIC src/wmr/io/number_format.cpp src/wmr/io/number_read.cpp src/wmr/io/file_claims.cpp src/wmr/io/atomic_output.cpp src/wmr/io/cleanup.cpp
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
  target_link_libraries(wmr_urdf PUBLIC wmr::core wmr::io PRIVATE urdfdom::urdfdom_model
                                                                  $<BUILD_INTERFACE:wmr_warnings>)

  # wmr::tools: the option table, scenario files and the scenario runner,
  # simulated sensors, fit-robot, real-time pacing, batches, wmr_sim's command
  # line. CLI11 is header-only and used inside the .cpp files only: a user of
  # the installed library needs toml++ (a shared library), not CLI11.
  add_library(wmr_tools STATIC src/wmr/tools/scenario.cpp src/wmr/tools/realtime.cpp src/wmr/tools/batch.cpp
                               src/wmr/tools/sim_cli.cpp src/wmr/tools/options.cpp src/wmr/tools/sensors.cpp
                               src/wmr/tools/config_file.cpp src/wmr/tools/path_file.cpp src/wmr/tools/waypoints.cpp src/wmr/tools/outcome_tally.cpp src/wmr/tools/fit_robot.cpp
                               src/wmr/tools/prepare.cpp src/wmr/tools/registry.cpp src/wmr/tools/plan_cli.cpp
                               src/wmr/tools/shared_exogenous.cpp)
  # The closed loop is instantiated here for every controller and scalar (registry.cpp): GCC's
  # default inline limits leave parts of the step out of line there (issue 27, item 1). Release
  # only: under the sanitizers (RelWithDebInfo, -O1) the raised limits make this one file take
  # many minutes to compile, for no use.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(wmr_inline_params --param=max-inline-insns-single=2000 --param=max-inline-insns-auto=200
                          --param=large-function-growth=2000 --param=inline-unit-growth=400
                          --param=large-stack-frame-growth=2000)
    set_source_files_properties(src/wmr/tools/registry.cpp PROPERTIES COMPILE_OPTIONS
                                "$<$<CONFIG:Release>:${wmr_inline_params}>")
  endif()
  add_library(wmr::tools ALIAS wmr_tools)
  set_target_properties(wmr_tools PROPERTIES EXPORT_NAME tools)
  target_include_directories(wmr_tools PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(wmr_tools PRIVATE ${CMAKE_DL_LIBS})  # dladdr: prepare.cpp, default_robot_file_for
  target_link_libraries(wmr_tools PUBLIC wmr::core wmr::io wmr::urdf Threads::Threads
                                  PRIVATE $<BUILD_INTERFACE:CLI11::CLI11> tomlplusplus::tomlplusplus
                                          $<BUILD_INTERFACE:wmr_warnings>)
  # The front end (prepare.cpp) finds the default robot beside the executable:
  # share/wmr relative to bin (the build tree has the install tree's layout).
  file(RELATIVE_PATH WMR_BIN_TO_DATA
       ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/wmr)
  target_compile_definitions(wmr_tools PRIVATE WMR_BIN_TO_DATA="${WMR_BIN_TO_DATA}")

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
    # MuJoCo itself is opened on first use (dlopen: src/wmr/mujoco/mujoco_api.hpp), not
    # linked: its headers are compiled against, its library is named for the loader.
    add_library(wmr_mujoco STATIC src/wmr/mujoco/mjcf.cpp src/wmr/mujoco/mujoco_api.cpp
                                  src/wmr/mujoco/mujoco_plant.cpp)
    add_library(wmr::mujoco ALIAS wmr_mujoco)
    set_target_properties(wmr_mujoco PROPERTIES EXPORT_NAME mujoco)
    target_include_directories(wmr_mujoco PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                               PRIVATE $<TARGET_PROPERTY:mujoco::mujoco,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_definitions(wmr_mujoco PRIVATE WMR_MUJOCO_SONAME="$<TARGET_SONAME_FILE_NAME:mujoco::mujoco>"
                                                  WMR_MUJOCO_LIBRARY="$<TARGET_FILE:mujoco::mujoco>")
    target_link_libraries(wmr_mujoco PUBLIC wmr::core PRIVATE ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:wmr_warnings>)
    target_link_libraries(wmr_tools PUBLIC wmr::mujoco)
    target_compile_definitions(wmr_tools PUBLIC WMR_HAVE_MUJOCO=1)
  endif()

  # wmr::tuning: wmr_tune's search, cost and trial log (src/wmr/tune), an
  # optional dependency on NLopt (Debian: libnlopt-dev; its C interface).
  # AUTO: on when find_package(NLopt) succeeds; ON: required; OFF: left out.
  set(WMR_WITH_NLOPT AUTO CACHE STRING "Build wmr_tune and wmr::tuning with NLopt (AUTO, ON or OFF)")
  set_property(CACHE WMR_WITH_NLOPT PROPERTY STRINGS AUTO ON OFF)
  set(WMR_HAVE_NLOPT OFF)
  if(WMR_WITH_NLOPT STREQUAL "ON")
    find_package(NLopt CONFIG REQUIRED)
    set(WMR_HAVE_NLOPT ON)
  elseif(WMR_WITH_NLOPT STREQUAL "AUTO")
    find_package(NLopt CONFIG QUIET)
    if(NLopt_FOUND AND TARGET NLopt::nlopt)
      set(WMR_HAVE_NLOPT ON)
    else()
      list(APPEND WMR_LEFT_OUT "wmr_tune and wmr::tuning (NLopt not found: install libnlopt-dev)")
    endif()
  else()
    list(APPEND WMR_LEFT_OUT "wmr_tune and wmr::tuning (WMR_WITH_NLOPT=OFF)")
  endif()
  if(WMR_HAVE_NLOPT)
    add_library(wmr_tuning STATIC src/wmr/tune/search.cpp src/wmr/tune/cost.cpp src/wmr/tune/tuning.cpp)
    add_library(wmr::tuning ALIAS wmr_tuning)
    target_include_directories(wmr_tuning PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
    target_link_libraries(wmr_tuning PUBLIC wmr::tools PRIVATE NLopt::nlopt $<BUILD_INTERFACE:wmr_warnings>)
  endif()
else()
  list(APPEND WMR_LEFT_OUT "wmr::io, wmr::urdf, wmr::tools (WMR_BUILD_LIBRARIES=OFF)")
endif()

# ---- the apps -----------------------------------------------------------------
if(WMR_BUILD_APPS)
  configure_file(data/wmr.urdf ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/wmr/wmr.urdf COPYONLY)

  add_executable(wmr_sim apps/wmr_sim.cpp)
  target_link_libraries(wmr_sim PRIVATE wmr::tools wmr::urdf CLI11::CLI11 wmr_warnings)

  # wmr_batch: grids or random samples of scenarios on all cores, shardable.
  add_executable(wmr_batch apps/wmr_batch.cpp)
  target_link_libraries(wmr_batch PRIVATE wmr::tools wmr::urdf CLI11::CLI11 wmr_warnings Threads::Threads)

  # wmr_tune: a controller's settings tuned over a training set (NLopt).
  if(WMR_HAVE_NLOPT)
    add_executable(wmr_tune apps/wmr_tune.cpp)
    target_link_libraries(wmr_tune PRIVATE wmr::tuning wmr::tools CLI11::CLI11 wmr_warnings Threads::Threads)
  endif()
else()
  list(APPEND WMR_LEFT_OUT "the apps wmr_sim, wmr_batch (WMR_BUILD_APPS=OFF)")
endif()

if(WMR_BUILD_TESTS)
  enable_testing()
  include(bench/plain_reference.cmake)  # wmr_plain_reference, which a ctest of tests/ checks against wmr_sim
  add_subdirectory(tests)
else()
  list(APPEND WMR_LEFT_OUT "the tests (WMR_BUILD_TESTS=OFF: the README's second command turns them on)")
endif()

if(_wmr_examples)
  add_subdirectory(examples)
else()
  list(APPEND WMR_LEFT_OUT "the examples (WMR_BUILD_EXAMPLES=OFF)")
endif()

add_subdirectory(python)  # the Python module and wmr_plot: option WMR_BUILD_PYTHON (python/CMakeLists.txt)

if(WMR_INSTALL)  # after python/: the packages know whether the module is built
  include(cmake/install.cmake)
endif()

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
