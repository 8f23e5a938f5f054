# Fuzz harnesses (issues 4, 26): the URDF loader, wmr_sim's command line, the
# path CSV reader and the scenario/plan TOML reader.
#   fuzz_urdf_replay, fuzz_sim_cli_replay  -- the harnesses with a plain main()
#       (replay_main.cpp), any compiler: ctest replays the seed corpus and the
#       regression inputs (crashes found, kept in regressions/) on every run.
#   fuzz_urdf, fuzz_sim_cli                -- libFuzzer binaries, with
#       -DWMR_BUILD_FUZZERS=ON and clang (preset "fuzz"); scripts/fuzz.sh runs them.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(urdf_inputs ${fuzz_dir}/corpus/urdf ${fuzz_dir}/regressions/urdf ${PROJECT_SOURCE_DIR}/data
                ${PROJECT_SOURCE_DIR}/tests/data/urdf)
set(sim_cli_inputs ${fuzz_dir}/corpus/sim_cli ${fuzz_dir}/regressions/sim_cli)
set(path_csv_inputs ${fuzz_dir}/corpus/path_csv ${fuzz_dir}/regressions/path_csv)
set(scenario_toml_inputs ${fuzz_dir}/corpus/scenario_toml ${fuzz_dir}/regressions/scenario_toml)

# The library each harness exercises.
set(urdf_lib wmr::urdf)
set(sim_cli_lib wmr::tools)
set(path_csv_lib wmr::tools)
set(scenario_toml_lib wmr::tools)

foreach(h urdf sim_cli path_csv scenario_toml)
  add_executable(fuzz_${h}_replay fuzz_${h}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${h}_replay PRIVATE ${${h}_lib} wmr_warnings)
  add_test(NAME "fuzz replay: ${h} seed corpus and regressions" COMMAND fuzz_${h}_replay ${${h}_inputs})

  if(WMR_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "WMR_BUILD_FUZZERS needs clang (libFuzzer): configure with the 'fuzz' preset")
    endif()
    add_executable(fuzz_${h} fuzz_${h}.cpp)
    target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${h} PRIVATE ${${h}_lib} wmr_warnings)
    # A short smoke run in the fuzz build's own ctest (the timed runs are
    # scripts/fuzz.sh). New inputs go to the first corpus directory, so that
    # is one in the build tree, never the seed corpus.
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/smoke_${h})
    file(MAKE_DIRECTORY ${scratch})
    add_test(NAME "fuzz smoke: ${h} (2000 runs)"
             COMMAND fuzz_${h} -runs=2000 -seed=1 -dict=${fuzz_dir}/${h}.dict -artifact_prefix=${scratch}/
                     ${scratch} ${${h}_inputs})
  endif()
endforeach()
