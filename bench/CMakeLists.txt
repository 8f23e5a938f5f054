# Benchmarks (WMR_BUILD_BENCHMARKS=ON). Google Benchmark from libbenchmark-dev,
# Boost.Odeint (header-only) from libboost-dev as the integrator peer.
# Targets:
#   wmr_bench          Google Benchmark suite (plant, RK4 vs odeint, controllers,
#                      closed loop, CSV formatting, whole scenarios)
#   wmr_probe          fixed-work driver for callgrind (instructions per step)
#   wmr_verify_format  format_double/format_float against std::to_chars
#   wmr_plain_reference  the plain reference of the paper's circle run (plain_reference.cmake;
#                      also built with the tests, whose ctest checks it against wmr_sim)
# scripts/perf-report.sh builds and runs them and writes docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)
find_package(Boost 1.71 REQUIRED)

add_executable(wmr_bench bench_wmr.cpp)
target_link_libraries(wmr_bench PRIVATE wmr::core wmr::tools wmr::io Boost::headers benchmark::benchmark wmr_warnings)

add_executable(wmr_probe probe.cpp)
target_link_libraries(wmr_probe PRIVATE wmr::core wmr::tools wmr::io Boost::headers wmr_warnings)

add_executable(wmr_verify_format verify_format.cpp)
target_link_libraries(wmr_verify_format PRIVATE wmr::core wmr::io wmr_warnings)

include(${CMAKE_CURRENT_SOURCE_DIR}/plain_reference.cmake)  # wmr_plain_reference (defined once)

if(WMR_BUILD_TESTS)
  # Cheap correctness checks of the benchmark peers (registered only with the benchmarks).
  add_test(NAME "bench: format_double/format_float equal std::to_chars"
           COMMAND wmr_verify_format --count 2000000)
  add_test(NAME "bench: ours and odeint RK4 agree"
           COMMAND wmr_bench --wmr_check_only)
endif()
