# Package tests (issue 15), included by tests/CMakeLists.txt: each way a user
# takes the library, through tests/consumer (driver: tests/consumer/run.cmake).
# Named "package: ..." (label package): the sanitizer run leaves them out (they
# build other code than the sanitized build's).
if(NOT WMR_BUILD_APPS)
  return()
endif()
# The apps' version (project(VERSION)) and help (readable metavars, defaults).
add_test(NAME "wmr_sim, wmr_batch: --version, --help without CLI11 type names and with defaults, -o /dev/null"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/version_help.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch>
                 ${PROJECT_VERSION})

