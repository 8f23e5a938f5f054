# A tiny outside project that uses wmr-asmc as its users do (tests/package.cmake
# drives it, one ctest test per route):
#   WMR_CONSUMER_MODE=package       find_package(wmr 0.3 CONFIG COMPONENTS ${WMR_CONSUMER_COMPONENTS})
#                                   (an installed tree, or the unpacked .deb, on CMAKE_PREFIX_PATH)
#   WMR_CONSUMER_MODE=subdirectory  add_subdirectory(${WMR_SOURCE_DIR}): the libraries only, no apps or tests
# Targets: fw (wmr::core; a static library when cross-compiling, with fw_image,
# the image a heap-less board links, and example01, examples/01 compiled for the
# board), tool (wmr::urdf + wmr::io), tools (wmr::tools).
cmake_minimum_required(VERSION 3.25)
project(wmr_consumer LANGUAGES CXX)
set(WMR_CONSUMER_MODE package CACHE STRING "package or subdirectory")
set(WMR_CONSUMER_COMPONENTS "core;urdf;tools" CACHE STRING "components the consumer uses")

if(WMR_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${WMR_SOURCE_DIR} wmr)
  # Inside another project wmr builds its libraries and nothing else.
  foreach(t wmr_sim wmr_batch test_asmc wmr_fw_host example_02_closed_loop)
    if(TARGET ${t})
      message(FATAL_ERROR "add_subdirectory(wmr) made the target ${t}: apps, tests and examples must be off")
    endif()
  endforeach()
  if(CMAKE_CROSSCOMPILING AND TARGET wmr::urdf)
    message(FATAL_ERROR "cross-compiling: wmr must not build its host libraries (wmr::urdf needs urdfdom)")
  endif()
else()
  find_package(wmr 0.3 CONFIG REQUIRED COMPONENTS ${WMR_CONSUMER_COMPONENTS})
endif()

if(CMAKE_CROSSCOMPILING)
  # As a firmware team builds: every warning an error, with -Wconversion -Wshadow -Wdouble-promotion
  # (the toolchain file adds -fno-exceptions -fno-rtti); the build type is the caller's (Debug too).
  add_compile_options(-Wall -Wextra -Wpedantic -Werror -Wconversion -Wdouble-promotion -Wshadow)
  add_library(fw STATIC step.cpp)
  # The image a board links (image.cpp): no start files, no syscalls, no heap.
  add_executable(fw_image image.cpp)
  target_link_libraries(fw_image PRIVATE fw wmr::core)
  target_link_options(fw_image PRIVATE -nostartfiles -Wl,-e,consumer_reset -Wl,--gc-sections)
  # examples/01, compiled for the board (linking it needs the board's stdio and clock).
  if(DEFINED WMR_SOURCE_DIR)
    add_library(example01 OBJECT ${WMR_SOURCE_DIR}/examples/01_controller_step/main.cpp)
    target_link_libraries(example01 PRIVATE wmr::core)
  endif()
else()
  add_executable(fw main.cpp)
endif()
target_link_libraries(fw PRIVATE wmr::core)
if("urdf" IN_LIST WMR_CONSUMER_COMPONENTS)
  add_executable(tool tool.cpp)
  target_link_libraries(tool PRIVATE wmr::urdf wmr::io)
endif()
if("tools" IN_LIST WMR_CONSUMER_COMPONENTS)
  add_executable(tools tools.cpp)
  target_link_libraries(tools PRIVATE wmr::tools)
endif()
