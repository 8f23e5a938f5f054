find_package(Catch2 2 REQUIRED)
include(Catch)

# One test program per header; each Catch2 test case becomes a ctest test. The
# programs mirror the layers (docs/LAYOUT.md): tests/<layer>/test_<name>.cpp for the
# layer of the highest header it tests (core io urdf mujoco tools tune); the helpers
# they share are in tests/support/.
set(WMR_TEST_LAYERS core io urdf mujoco tools tune)
function(wmr_unit_test name)
  set(src "")
  foreach(layer IN LISTS WMR_TEST_LAYERS)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_${name}.cpp)
      list(APPEND src ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_${name}.cpp)
    endif()
  endforeach()
  list(LENGTH src n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "wmr_unit_test(${name}): expected one tests/<layer>/test_${name}.cpp, found ${n}")
  endif()
  add_executable(test_${name} ${src})
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(test_${name} PRIVATE wmr::core Catch2::Catch2WithMain wmr_warnings ${ARGN})
  target_compile_definitions(test_${name} PRIVATE
    WMR_DATA_DIR="${PROJECT_SOURCE_DIR}/data/" WMR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/")
  # -w NoTests: a name that the discovered filter does not match (a ; or [ in it)
  # fails instead of passing with "No test cases matched".
  catch_discover_tests(test_${name} TEST_PREFIX "${name}: " EXTRA_ARGS -w NoTests)
endfunction()

foreach(t robot_parameters rk4 plant motor slip trajectory srwnn tracking asmc feedback_linearization
          feedback_linearization_integral backstepping boundary_layer_smc recovery closed_loop metrics
          pose_rate_estimator friction_plant controller_conformance pure_pursuit robot_limits
          delay_compensation skid_steer bearing_friction eigen_config exogenous_recording field)
  wmr_unit_test(${t})
endforeach()

# The include layers (core < io < urdf, mujoco < tools < tune; docs/LAYOUT.md; tests/<layer>/ too): an include up a
# layer or an include circle fails; the checker's own self-test first.
add_test(NAME "layers: the checker finds a made violation and a made circle (self-test)"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py --self-test)
add_test(NAME "layers: every include of include/ src/ firmware/ tests/<layer>/ stays in its layer or below, no circle"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${PROJECT_SOURCE_DIR})

if(WMR_BUILD_APPS)
  wmr_unit_test(urdf wmr::urdf)
  wmr_unit_test(csv wmr::io)
  wmr_unit_test(options wmr::tools)
  wmr_unit_test(sim_cli wmr::tools)
  wmr_unit_test(path_file wmr::tools)
  wmr_unit_test(waypoints wmr::tools)
  wmr_unit_test(outcome_tally wmr::tools)
  wmr_unit_test(fit_robot wmr::tools)
  wmr_unit_test(prepare wmr::tools)
  wmr_unit_test(registry wmr::tools)
  wmr_unit_test(sensors wmr::tools)
  wmr_unit_test(outcomes wmr::tools)
  # wmr_tune (NLopt): its parts, and the program's reruns, resume and refusals.
  if(TARGET wmr_tuning)
    wmr_unit_test(tune wmr::tuning wmr::tools)
    add_test(NAME "wmr_tune: byte-identical across reruns and --jobs, resumes from its log, refuses bad input"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/tune.sh $<TARGET_FILE:wmr_tune>)
  endif()
  include(${CMAKE_CURRENT_SOURCE_DIR}/docs.cmake)  # the documents' tests (tests/docs/)

  set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
  # One ctest test per "name|regex|args" case (args ^-separated): wmr_sim must
  # refuse with one error line matching regex and write nothing; `-o @OUT@` and
  # `--duration 0.1` are added unless the case sets them itself. Only what
  # needs the program itself (files, the output) is here: the flags' own
  # checks are C++ tests (test_options, test_sim_cli).
  function(wmr_sim_refusals list_var)
    foreach(c IN LISTS ${list_var})
      string(REPLACE "|" ";" parts "${c}")
      list(GET parts 0 name)
      list(GET parts 1 regex)
      list(GET parts 2 args)
      string(REPLACE "^" ";" args "${args}")
      set(extra -o @OUT@ --duration 0.1)
      if("${args}" MATCHES "^-o;")
        set(extra --duration 0.1)
      elseif("${args}" MATCHES "^--duration;")
        set(extra -o @OUT@)
      endif()
      add_test(NAME "wmr_sim refuses: ${name}"
               COMMAND ${expect} "${regex}" -- $<TARGET_FILE:wmr_sim> ${extra} ${args})
    endforeach()
  endfunction()

  # The MuJoCo plant (docs/MUJOCO.md): only in a build with MuJoCo; without,
  # one test says so (and fails under CI=true, where MuJoCo must be there).
  if(WMR_HAVE_MUJOCO)
    wmr_unit_test(mujoco wmr::mujoco mujoco::mujoco)
    set(_wmr_programs $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch>)
    foreach(_t wmr_tune)  # the Python module's own check: python/CMakeLists.txt
      if(TARGET ${_t})
        list(APPEND _wmr_programs $<TARGET_FILE:${_t}>)
      endif()
    endforeach()
    add_test(NAME "mujoco: loaded only when --plant mujoco runs (no program links it; paper and friction runs never open it)"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/lazy_mujoco.sh ${_wmr_programs})
    add_test(NAME "mujoco: wmr_sim --plant mujoco tracks the circle (fl-i, tau-max 6), deterministic, f1 f2 empty"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/mujoco.sh $<TARGET_FILE:wmr_sim>)
    set(mujoco_cases
      "mujoco: --slip paper with --plant mujoco|--slip paper .*--plant mujoco|--plant^mujoco^--slip^paper"
      "mujoco: --slip-scale with --plant mujoco|--slip-scale .*--plant mujoco|--plant^mujoco^--slip-scale^2"
      "mujoco: --scalar float with --plant mujoco|--scalar float|--plant^mujoco^--scalar^float"
      "mujoco: a friction coefficient <= 0|--floor-friction: must be positive|--plant^mujoco^--floor-friction^0"
      "mujoco: a patch outside the floor|--patch-x: must be in|--plant^mujoco^--patch-x^2e4^3e4"
      "mujoco: a patch with X0 > X1|--patch-x X0 X1 needs X0 <= X1|--plant^mujoco^--patch-x^3^1"
      "mujoco: G not inside the support (caster behind G)|--plant mujoco: .*G .*not inside its support: casters at --caster-front 0.1 and --caster-back 0|--plant^mujoco^--caster-front^0.1"
      "mujoco: a robot with no caster|not inside its support: casters at --caster-front 0 and --caster-back 0|--plant^mujoco^--caster-front^0"
    )
    wmr_sim_refusals(mujoco_cases)
  else()
    # A skip that ctest shows as one (exit 77); under CI=true, where MuJoCo must be there, a failure.
    add_test(NAME "mujoco: skipped (built without MuJoCo)"
             COMMAND sh -c "echo 'mujoco: skipped: this build has no MuJoCo (install libmujoco-dev libqhull-dev)'; [ \"$CI\" = true ] && exit 1; exit 77")
    set_tests_properties("mujoco: skipped (built without MuJoCo)" PROPERTIES SKIP_RETURN_CODE 77)
  endif()

  # The friction-limited plant (docs/MODEL.md 13): always built (header-only core).
  add_test(NAME "friction: wmr_sim --plant friction tracks the circle with traction control, rears up without"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/friction.sh $<TARGET_FILE:wmr_sim>)
  set(friction_cases
    "friction: --slip paper with --plant friction|--slip paper .*--plant friction|--plant^friction^--slip^paper"
    "friction: --slip-scale with --plant friction|--slip-scale .*--plant friction|--plant^friction^--slip-scale^2"
    "friction: --scalar float with --plant friction|--plant friction runs in double only|--plant^friction^--scalar^float"
    "friction: a friction coefficient <= 0|--patch-friction: must be positive|--plant^friction^--patch-friction^-1"
    "friction: G not inside the support|--plant friction: .*not inside its support|--plant^friction^--caster-front^0.1"
  )
  wmr_sim_refusals(friction_cases)

  set(skid_mujoco "")
  if(WMR_HAVE_MUJOCO)
    set(skid_mujoco mujoco)
  endif()
  add_test(NAME "skid steer: Husky-shaped robot without motor limits ok on every plant, named joints, stdin, chi, refusals"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/skid_steer.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_batch>
                   ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/data ${skid_mujoco})

  # wmr_sim: successful runs, then every refused input.
  # The plain reference of the paper's circle run (bench/plain_reference.cpp, issue 27; the
  # target: bench/plain_reference.cmake), the denominator of docs/PERFORMANCE.md's ratios.
  add_test(NAME "bench: the plain reference (bench/plain_reference.cpp) tracks wmr_sim --traj circle --preset paper within 1e-9"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plain_reference.sh $<TARGET_FILE:wmr_plain_reference>
                   $<TARGET_FILE:wmr_sim>)
  add_test(NAME "wmr_sim: runs, CSV layout, determinism"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_run.sh $<TARGET_FILE:wmr_sim>)
  add_test(NAME "wmr_sim: the paper's Example 2 (golden circle CSV, sha256) and --write-config / --config round trip"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden_and_config.sh $<TARGET_FILE:wmr_sim>)
  add_test(NAME "wmr_sim: scenario options (neutral values bit-identical, start pose, scale, a user's path)"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/scenario_options.sh $<TARGET_FILE:wmr_sim>)
  add_test(NAME "wmr_sim: the gallery robots track line, circle and figure8 within their motors' limits"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/gallery.sh $<TARGET_FILE:wmr_sim> ${PROJECT_SOURCE_DIR}/data
                   ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME "wmr_sim: the CSV with a helper thread is the CSV formatted in the loop"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/threaded_csv.sh $<TARGET_FILE:wmr_sim>)

  set(urdf_dir ${CMAKE_CURRENT_SOURCE_DIR}/data/urdf)
  # name | regex the single error line must match | arguments, ^-separated (-o @OUT@ is added)
  set(cli_cases
    "unknown flag|--bogus|--bogus"
    "repeated flag|--gain-k is given more than once|--gain-k^1^--gain-k^50"
    "bad value in a scenario file|bad_value.toml:3: gain-k: must be positive|--config^${CMAKE_CURRENT_SOURCE_DIR}/data/config/bad_value.toml"
    "missing output directory|directory .*does not exist|-o^/nonexistent-dir/x.csv"
    "output under a file|not a directory|-o^/etc/hostname/x.csv"
    "missing robot file|no-such-robot.urdf|--robot^/nonexistent/no-such-robot.urdf"
    "unwritable --write-config|--write-config|--write-config^/nonexistent-dir/x.toml"
  )
  wmr_sim_refusals(cli_cases)
  # Bad robots through the CLI (the loader's own tests cover every case).
  foreach(f IN ITEMS empty not_xml truncated xacro one_wheel)
    if(EXISTS ${urdf_dir}/${f}.urdf)
      add_test(NAME "wmr_sim refuses: robot ${f}.urdf"
               COMMAND ${expect} "${f}.urdf" -- $<TARGET_FILE:wmr_sim> --duration 0.1 -o @OUT@ --robot ${urdf_dir}/${f}.urdf)
    endif()
  endforeach()
  # xacro output: accepted as it is, but a mesh wheel collision has no radius.
  add_test(NAME "wmr_sim runs: robot xacro_shaped/diff_drive.urdf (xmlns:xacro kept)"
           COMMAND $<TARGET_FILE:wmr_sim> --duration 0.1 -o - --robot ${urdf_dir}/xacro_shaped/diff_drive.urdf)
  set_tests_properties("wmr_sim runs: robot xacro_shaped/diff_drive.urdf (xmlns:xacro kept)" PROPERTIES
                       PASS_REGULAR_EXPRESSION "(^|\n)t,")  # after the fit-robot line on stderr
  add_test(NAME "wmr_sim refuses: robot xacro_shaped/mesh_wheels.urdf"
           COMMAND ${expect} "mesh_wheels.urdf: .*mesh has no radius.*give --wheel-radius" --
                   $<TARGET_FILE:wmr_sim> --duration 0.1 -o @OUT@ --robot ${urdf_dir}/xacro_shaped/mesh_wheels.urdf)

endif()

# Test groups kept in their own files (one owner each).
foreach(group embedded batch reliability cluster study package)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${group}.cmake OPTIONAL)
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/examples.cmake OPTIONAL)  # examples/ built on their own (issue 25 item 7)
