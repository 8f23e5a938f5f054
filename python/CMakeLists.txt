# The Python parts (README, "Python"): the pybind11 module `wmr` and its pytest
# suite, and the plotting program wmr_plot (apps/wmr_plot). Included from the
# top-level CMakeLists.txt; option WMR_BUILD_PYTHON (default: on when Debian's
# pybind11-dev is found). Debian's /usr/bin/python3 is used, not another
# python3 on PATH (pyenv, venv): its numpy, pytest and matplotlib are Debian's.
# Used as a subproject (add_subdirectory, FetchContent) wmr builds its libraries only
# (WMR_BUILD_APPS defaults to OFF there): no module, no wmr_plot in the parent's prefix,
# unless the parent sets WMR_BUILD_APPS=ON (issue 25).
if(NOT WMR_BUILD_APPS OR NOT TARGET wmr_tools)
  message(STATUS "wmr: not building the Python module, wmr_plot (WMR_BUILD_APPS=OFF)")
  return()
endif()

if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)

# ---- wmr_plot: Python + matplotlib, no build step -------------------------
if(Python_Interpreter_FOUND)
  # configure_file, not file(COPY): an edited apps/wmr_plot reaches build/bin at the next build.
  configure_file(${PROJECT_SOURCE_DIR}/apps/wmr_plot ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/wmr_plot COPYONLY)
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/apps/wmr_plot DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
  if(WMR_BUILD_TESTS)
    add_test(NAME "python: wmr_plot renders a run and a comparison (PNG of the expected size), refuses bad files"
             COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_wmr_plot.py
                     ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/wmr_plot $<TARGET_FILE:wmr_sim>
                     ${CMAKE_CURRENT_BINARY_DIR}/plot_test)
    set_tests_properties("python: wmr_plot renders a run and a comparison (PNG of the expected size), refuses bad files"
                         PROPERTIES LABELS python SKIP_RETURN_CODE 77)
  endif()
else()
  message(STATUS "wmr: not installing wmr_plot (no Python 3 interpreter found)")
endif()

# ---- the module ------------------------------------------------------------
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(pybind11_FOUND AND Python_Development.Module_FOUND)
  set(wmr_python_default ON)
else()
  set(wmr_python_default OFF)
endif()
option(WMR_BUILD_PYTHON "Build the Python module wmr (pybind11-dev, python3-pybind11, python3-numpy)" ${wmr_python_default})
if(NOT WMR_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(STATUS "wmr: not building the Python module (pybind11 not found: apt-get install pybind11-dev python3-pybind11 python3-numpy)")
  else()
    message(STATUS "wmr: not building the Python module (WMR_BUILD_PYTHON=OFF)")
  endif()
  return()
endif()

# The compiled libraries go into a shared object: position-independent code.
set_target_properties(wmr_io wmr_urdf wmr_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(TARGET wmr_mujoco)
  set_target_properties(wmr_mujoco PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# NO_EXTRAS: no LTO (minutes of link time on 2 cores for no gain here).
pybind11_add_module(wmr_python MODULE NO_EXTRAS wmr_module.cpp)
set_target_properties(wmr_python PROPERTIES CXX_VISIBILITY_PRESET hidden)
set_target_properties(wmr_python PROPERTIES OUTPUT_NAME wmr LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(wmr_python PRIVATE wmr::tools wmr::urdf wmr_warnings)
# The robot of an option-less run: the front end finds it beside the module
# (tools::default_robot_file_beside: wmr_data/ installed, share/wmr in the build tree).

# cmake --install: the module where Debian's python3 finds it (/usr: lib/python3/dist-packages;
# another prefix such as /usr/local: lib/python3.X/dist-packages), its data beside it.
# The folder is chosen when installing, from the prefix then in force: the .deb (cpack, prefix
# /usr) and `cmake --install --prefix /usr` get Debian's lib/python3/dist-packages, any other
# prefix lib/python3.X/dist-packages; -DWMR_PYTHON_INSTALL_DIR=... fixes one.
set(WMR_PYTHON_ABI "${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}" CACHE INTERNAL "the module's Python (python3-wmr)")
if(WMR_INSTALL)
  set(WMR_PYTHON_INSTALL_DIR "" CACHE STRING "Where cmake --install puts the Python module (relative to the prefix; empty: by the prefix)")
  if(WMR_PYTHON_INSTALL_DIR)
    install(CODE "set(_wmr_py_dir \"${WMR_PYTHON_INSTALL_DIR}\")" COMPONENT python)
  else()
    install(CODE "if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
  set(_wmr_py_dir lib/python3/dist-packages)
else()
  set(_wmr_py_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()" COMPONENT python)
  endif()
  install(TARGETS wmr_python LIBRARY DESTINATION \${_wmr_py_dir} COMPONENT python)
  install(FILES ${PROJECT_SOURCE_DIR}/data/wmr.urdf DESTINATION \${_wmr_py_dir}/wmr_data COMPONENT python)
endif()

# The README's install line (issue 25): pip into a venv from a copy of the tree, offline.
if(WMR_BUILD_TESTS)
  add_test(NAME "python: pip install --no-build-isolation . into a venv, offline; import from another folder"
           COMMAND ${CMAKE_COMMAND} -E env WMR_BUILD_PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/tests/python/pip_install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
  set_tests_properties("python: pip install --no-build-isolation . into a venv, offline; import from another folder"
                       PROPERTIES LABELS python TIMEOUT 900 SKIP_RETURN_CODE 77 COST 1000)
endif()

# One ctest test per pytest file: "python: <file>: <what it checks>".
if(WMR_BUILD_TESTS)
  foreach(case IN ITEMS
      "test_run|wmr.run equals wmr_sim's CSV bit for bit, summary metrics, the size limit"
      "test_errors|bad arguments raise ValueError with wmr_sim's messages"
      "test_loop|Asmc and Plant stepped from Python equal the C++ closed loop"
      "test_urdf|load_urdf: parameters, motors, the loader's errors"
      "test_front_ends|wmr_sim, wmr_batch and wmr.run run one scenario bit for bit and refuse alike"
      "test_paths|paths as numpy arrays and dicts run as their CSV would, bit for bit, refused alike"
      "test_result|wmr.Result: attributes, to_csv as wmr_sim's CSV, plot, DataFrame, monte_carlo reproducible, read_summary and MonteCarlo.plot")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 file)
    list(GET parts 1 what)
    set(name "python: ${file}.py: ${what}")
    add_test(NAME "${name}" COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                    ${CMAKE_CURRENT_SOURCE_DIR}/tests/${file}.py)
    set_tests_properties("${name}" PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};WMR_SIM=$<TARGET_FILE:wmr_sim>;WMR_BATCH=$<TARGET_FILE:wmr_batch>;WMR_DATA=${PROJECT_SOURCE_DIR}/data;WMR_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  if(TARGET wmr_mujoco)  # the module, like the apps, opens MuJoCo only for --plant mujoco (tests/cli/lazy_mujoco.sh)
    add_test(NAME "python: the module does not link MuJoCo (it opens it for plant mujoco)"
             COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/lazy_mujoco.sh $<TARGET_FILE:wmr_sim> $<TARGET_FILE:wmr_python>)
    set_tests_properties("python: the module does not link MuJoCo (it opens it for plant mujoco)" PROPERTIES LABELS python)
  endif()
endif()
