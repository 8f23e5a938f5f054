# Reliability tests (issue 4), included by tests/CMakeLists.txt:
#   * fault injection in the closed loop (test_faults.cpp) and the one-hour soak
#     (test_soak.cpp);
#   * every refused command-line value and bad robot file not covered by
#     tests/CMakeLists.txt, through tests/cli/expect_error.sh;
#   * output safety: read-only directory, SIGINT/SIGTERM/SIGKILL mid-run, every
#     terminating signal (signals.sh), closed fds 0-2, output paths, failed writes,
#     paths that are not regular files;
#   * the fuzz harnesses' seed corpus and regression inputs replayed with any
#     compiler (tests/fuzz/CMakeLists.txt); the libFuzzer binaries themselves
#     with -DWMR_BUILD_FUZZERS=ON and clang (CMakePresets.json, preset "fuzz").
# Every bug these tests found is fixed; the cases that exposed one are plain
# tests now (the note in each says what was wrong).

option(WMR_BUILD_FUZZERS "Build the libFuzzer harnesses in tests/fuzz (clang; see CMakePresets.json, preset fuzz)" OFF)

wmr_unit_test(faults)
wmr_unit_test(soak)

if(NOT WMR_BUILD_APPS)
  return()
endif()

set(rel_cli ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set(bad_urdf ${CMAKE_CURRENT_SOURCE_DIR}/data/urdf/bad)
# AddressSanitizer reserves terabytes of address space: no `ulimit -v` with it.
set(rel_sanitized OFF)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=([a-z,]*,)?address")
  set(rel_sanitized ON)
endif()

# ---- bad inputs that need the program itself -----------------------------------
# name | regex the single error line must match | arguments, ^-separated.
# -o @OUT@ --duration 0.1 is added unless the arguments start with -o or
# --duration (as in tests/CMakeLists.txt). The flags' own value checks are
# C++ tests (tests/tools/test_sim_cli.cpp, tests/tools/test_options.cpp).
set(rel_cli_cases
  "duration below one step|shorter than one control step|--duration^0.0004"
  "huge duration|--duration: must be positive and at most 1e\\+07|--duration^1e300"
  "unexpected positional argument|not expected: extra|extra"
  "output is a directory|it is a directory|-o^/tmp"
  "output path ends with a slash|names a directory|-o^/tmp/"
  "output in a system directory|will not create a file in the system directory .?/proc|-o^/proc/wmr-sim-test.csv"
  "robot is a directory|is a directory|--robot^/tmp"
  "robot is a device|--robot /dev/null: is empty|--robot^/dev/null"
  "scenario file is a directory|--config /tmp: not a regular file|--config^/tmp"
)

wmr_sim_refusals(rel_cli_cases)
# Empty values cannot travel through the ^-lists above.
add_test(NAME "wmr_sim refuses: empty output name"
         COMMAND ${expect} "--out|empty" -- $<TARGET_FILE:wmr_sim> --duration 0.1 -o "")
add_test(NAME "wmr_sim refuses: empty robot name"
         COMMAND ${expect} "--robot|empty" -- $<TARGET_FILE:wmr_sim> --duration 0.1 -o @OUT@ --robot "")

# ---- bad robot files through the CLI -------------------------------------------
# file in tests/data/urdf/bad | regex naming the problem (the file name is
# checked too: every loader message starts with it)
set(rel_bad_robots
  "zero_platform_mass|platform mass m_G must be positive.*0 kg"
  "negative_wheel_mass|negative mass -2 kg"
  "zero_radius|wheel radius r must be positive.* is 0 m"
  "negative_radius|wheel radius r must be positive.* is -0.15 m"
  "nan_mass|non-finite number 'nan'.*<mass value> of link 'base_link'"
  "nan_inertia|non-finite number 'NaN'.*<inertia iyy> of link 'right_wheel'"
  "inf_origin|non-finite number 'inf'.*<origin xyz> of joint 'left_wheel_joint'"
  "overflow_radius|non-finite number '1e999'"
  "axis_not_lateral|no drive wheel found.*axis"
  "wheels_same_side|every drive wheel is on the left .+y. side.*--left-wheels"
  "skid_steer_unequal_sides|different numbers of drive wheels.*'front_right_wheel_joint', 'rear_right_wheel_joint'.*'front_left_wheel_joint'"
  "sdf_not_urdf|root element is <sdf>, expected <robot>"
  "wrong_root|root element is <launch>, expected <robot>"
  "latin1|not valid UTF-8 text: byte 0xE9 .*line 2, column 7"
)
foreach(c IN LISTS rel_bad_robots)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 f)
  list(GET parts 1 r)
  add_test(NAME "wmr_sim refuses: robot bad/${f}.urdf"
           COMMAND ${expect} "bad/${f}.urdf: .*${r}" -- $<TARGET_FILE:wmr_sim> --duration 0.1 -o @OUT@
                   --robot ${bad_urdf}/${f}.urdf)
endforeach()
add_test(NAME "wmr_sim refuses: robot bad/binary.urdf, printable message"
         COMMAND ${rel_cli}/expect_printable_error.sh "bad/binary.urdf: .*(NUL|binary)" --
                 $<TARGET_FILE:wmr_sim> --duration 0.1 -o @OUT@ --robot ${bad_urdf}/binary.urdf)

add_test(NAME "wmr_sim refuses: control characters in an argument, one printable line"
         COMMAND ${rel_cli}/control_chars.sh $<TARGET_FILE:wmr_sim>)

# ---- adversarial robot files (issue 13): bounded before the XML parsers see them ----
add_test(NAME "wmr_sim refuses: adversarial URDFs (depth, elements, attributes, links, DTD, roots, tree) in bounded time"
         COMMAND ${CMAKE_COMMAND} -E env WMR_SANITIZED=$<IF:$<BOOL:${rel_sanitized}>,1,0>
                 ${rel_cli}/urdf_bounds.sh $<TARGET_FILE:wmr_sim> ${PROJECT_SOURCE_DIR}/data/wmr.urdf)
set_tests_properties("wmr_sim refuses: adversarial URDFs (depth, elements, attributes, links, DTD, roots, tree) in bounded time"
                     PROPERTIES TIMEOUT 300 COST 100)  # started early under ctest -j (COST below)

# ---- closed standard descriptors (issue 13 c) --------------------------------
add_test(NAME "wmr_sim, wmr_batch: with fd 0, 1 or 2 closed the CSV holds only CSV"
         COMMAND ${rel_cli}/closed_fds.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch>)

# ---- where the output goes (issue 13 d; README, "Output files") ---------------
add_test(NAME "wmr_sim, wmr_batch: output paths (/dev/null, /dev/stdout, symlinks, inputs, write-protected, traces, FIFO)"
         COMMAND ${rel_cli}/output_paths.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch> ${PROJECT_SOURCE_DIR}/data/wmr.urdf)

# ---- issue 26: meaningless numbers, outputs that are inputs, closed stdout ----
add_test(NAME "wmr_sim, wmr_batch, wmr_tune: subnormal/hex numbers, path bounds, output collisions, mode kept, closed or full stdout"
         COMMAND ${rel_cli}/hostile_io.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch>
                 $<IF:$<TARGET_EXISTS:wmr_tune>,$<TARGET_FILE:wmr_tune>,"">
                 ${PROJECT_SOURCE_DIR}/data)

# ---- a signal racing 100 threads that create temporaries (issue 26 E) ---------
add_test(NAME "wmr_batch: SIGHUP/SIGTERM while 100 threads write traces leaves no temporary"
         COMMAND ${rel_cli}/signal_race.sh $<TARGET_FILE:wmr_batch>)
set_tests_properties("wmr_batch: SIGHUP/SIGTERM while 100 threads write traces leaves no temporary"
                     PROPERTIES TIMEOUT 300 RUN_SERIAL ON)

# ---- every terminating signal removes every temporary (issue 13 e) ------------
add_test(NAME "wmr_sim, wmr_batch: 12 terminating signals mid-run (48 traces at once) leave no temporary"
         COMMAND ${rel_cli}/signals.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch>)
set_tests_properties("wmr_sim, wmr_batch: 12 terminating signals mid-run (48 traces at once) leave no temporary"
                     PROPERTIES TIMEOUT 400 RUN_SERIAL ON)

# ---- the first failed write stops the run (issue 13 f) --------------------------
add_test(NAME "wmr_sim, wmr_batch: the first failed write (/dev/full, ulimit -f, closed pipe) stops the run"
         COMMAND ${rel_cli}/failed_write.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch>)
set_tests_properties("wmr_sim, wmr_batch: the first failed write (/dev/full, ulimit -f, closed pipe) stops the run"
                     PROPERTIES TIMEOUT 120)

# ---- plans of any size stream; values the machine cannot serve refused (issue 13 b)
add_test(NAME "wmr_batch: memory independent of the plan size, rows in order; --jobs and --realtime bounded"
         COMMAND ${CMAKE_COMMAND} -E env WMR_SANITIZED=$<IF:$<BOOL:${rel_sanitized}>,1,0>
                 ${rel_cli}/batch_stream.sh $<TARGET_FILE:wmr_batch> $<TARGET_FILE:wmr_sim>)
set_tests_properties("wmr_batch: memory independent of the plan size, rows in order; --jobs and --realtime bounded"
                     PROPERTIES TIMEOUT 300)

# ---- bounded messages: warning floods, progress rate, long quotes (issue 13 g) --
add_test(NAME "wmr_sim, wmr_batch: repeated and distinct URDF warnings capped, progress at most 4 lines a second"
         COMMAND ${rel_cli}/warning_floods.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch> ${PROJECT_SOURCE_DIR}/data/wmr.urdf)
# COST: one of the longest (its progress run is 8 scenarios of 600 s on 2 threads:
# 50 s under ASan); started first under ctest -j (a fresh build tree has no cost
# data) instead of running alone at the end (measured under ASan: the last 50 s).
set_tests_properties("wmr_sim, wmr_batch: repeated and distinct URDF warnings capped, progress at most 4 lines a second"
                     PROPERTIES TIMEOUT 120 COST 200)

# ---- output safety -------------------------------------------------------------
add_test(NAME "wmr_sim refuses: output in a read-only directory (as nobody)"
         COMMAND ${rel_cli}/readonly_dir.sh $<TARGET_FILE:wmr_sim>)
# Exit 77: it cannot run here (no way to become nobody, or nobody can write to a
# mode-555 directory): a skip, shown as one; with CI=true the script fails instead.
set_tests_properties("wmr_sim refuses: output in a read-only directory (as nobody)" PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME "wmr_sim output safety: SIGINT, SIGTERM, SIGKILL mid-run"
         COMMAND ${rel_cli}/kill_test.sh $<TARGET_FILE:wmr_sim>)
set(rel_special
  "robot-fifo|robot is a FIFO: refused at once, no hang|load_urdf_file() opens a FIFO and blocks forever (no regular-file check)"
  "out-fifo|output target is a FIFO nobody reads: refused at once, never replaced|AtomicOutput::open() refused only directories: commit() renamed the CSV over a FIFO or device node (as root, -o /dev/null would replace /dev/null): now a FIFO with a reader is written directly (tests/cli/output_paths.sh)"
)
if(NOT rel_sanitized)
  list(APPEND rel_special
    "robot-devzero|robot is /dev/zero: refused, no memory exhaustion|load_urdf_file() reads an endless device until std::bad_alloc ('internal error')")
endif()
foreach(c IN LISTS rel_special)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 case_)
  list(GET parts 1 n)
  list(GET parts 2 note)
  add_test(NAME "wmr_sim special files: ${n}"
           COMMAND ${rel_cli}/special_files.sh ${case_} $<TARGET_FILE:wmr_sim>)
  set_tests_properties("wmr_sim special files: ${n}" PROPERTIES TIMEOUT 60)
endforeach()

# ---- fuzz harnesses: corpus replay (any compiler), libFuzzer binaries (clang) ----
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
