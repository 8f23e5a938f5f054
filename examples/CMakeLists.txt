# Numbered examples (WMR_BUILD_EXAMPLES; on with WMR_BUILD_TESTS): each is
# built, and run as a ctest test "example: NN_name" when the tests are on.
#   01_controller_step  the ASMC in your own 1 kHz loop, caller-owned measurement, no heap (wmr::core)
#   02_closed_loop      ClosedLoop on the paper's plant, the run's metrics (wmr::core)
#   03_batch            a grid of scenarios from C++ through wmr::tools
set(_examples 01_controller_step 02_closed_loop)
if(TARGET wmr::tools)
  list(APPEND _examples 03_batch)
endif()
foreach(ex IN LISTS _examples)
  add_executable(example_${ex} ${ex}/main.cpp)
  target_link_libraries(example_${ex} PRIVATE wmr::core wmr_warnings)
  if(WMR_BUILD_TESTS)
    add_test(NAME "example: ${ex}" COMMAND example_${ex})
  endif()
endforeach()
if(TARGET example_03_batch)
  target_link_libraries(example_03_batch PRIVATE wmr::tools)
endif()
