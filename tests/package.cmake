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

if(NOT WMR_INSTALL)
  return()
endif()
set(_pkg_routes
  "install|find_package(wmr CONFIG COMPONENTS core urdf tools) from an installed tree"
  "pkgconfig|g++ with pkg-config --cflags --libs wmr, wmr-urdf, wmr-tools from an installed tree"
  "subdirectory|add_subdirectory(wmr) builds only the libraries and links them"
  "cross|add_subdirectory(wmr) with the arm-none-eabi toolchain: a core consumer, -Werror, links without a heap or soft double (M0+, M3, M4F, M7, Release and Debug)"
  "deb|cpack -G DEB: libwmr-dev, wmr-tools, python3-wmr, lintian without errors, a consumer, the apps and module from them")
foreach(r IN LISTS _pkg_routes)
  string(REPLACE "|" ";" r "${r}")
  list(GET r 0 route)
  list(GET r 1 what)
  add_test(NAME "package: ${what}"
           COMMAND ${CMAKE_COMMAND} -DROUTE=${route} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package/${route} -DVERSION=${PROJECT_VERSION}
                   -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  # COST: each builds a consumer project; started first under ctest -j (a fresh
  # build tree has no cost data), so none is left running alone at the end.
  set_tests_properties("package: ${what}" PROPERTIES LABELS package TIMEOUT 600 SKIP_REGULAR_EXPRESSION "SKIP: "
                       COST 500)
endforeach()
