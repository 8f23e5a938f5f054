# wmr_plain_reference: the plain reference of `wmr_sim --traj circle --preset paper`
# (bench/plain_reference.cpp, issue 27): one C++17 file, no library, no Eigen.
# Built with the tests (CMakeLists.txt: ctest checks that it tracks wmr_sim,
# tests/cli/plain_reference.sh) and with the benchmarks (bench/CMakeLists.txt:
# scripts/perf-report.sh counts its instructions per step beside wmr_sim's).
# -ffp-contract=off as wmr::core's users get it (no fused multiply-add: the
# same bits as the library's arithmetic).
if(NOT TARGET wmr_plain_reference)
  add_executable(wmr_plain_reference ${CMAKE_CURRENT_LIST_DIR}/plain_reference.cpp)
  target_link_libraries(wmr_plain_reference PRIVATE wmr_warnings)
  target_compile_features(wmr_plain_reference PRIVATE cxx_std_17)
  target_compile_options(wmr_plain_reference PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
endif()
