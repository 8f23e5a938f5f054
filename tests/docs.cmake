# The documents' tests (issue 21, item 7): docs/CLI.md and docs/CSV.md are
# what tests/docs/gen_reference.cpp prints (scripts/gen-docs.sh rewrites
# them), the column tables they come from name the columns the tools write
# (test_columns), every name a document gives exists (check_names.py), and
# the README is short and quotes generated documents exactly
# (check_readme.py). Included from tests/CMakeLists.txt inside
# if(WMR_BUILD_APPS): it needs wmr_sim, wmr_batch and wmr::tools.

wmr_unit_test(columns wmr::tools)

add_executable(gen_reference ${CMAKE_CURRENT_SOURCE_DIR}/docs/gen_reference.cpp)
target_link_libraries(gen_reference PRIVATE wmr::tools wmr_warnings)

set(wmr_doc_apps --app wmr_sim=$<TARGET_FILE:wmr_sim> --app wmr_batch=$<TARGET_FILE:wmr_batch>
                 --app wmr_plot=${PROJECT_SOURCE_DIR}/apps/wmr_plot)
# docs/CLI.md has wmr_tune's options too: checked where wmr_tune is built (NLopt found).
if(TARGET wmr_tune)
  list(APPEND wmr_doc_apps --app wmr_tune=$<TARGET_FILE:wmr_tune>)
endif()
add_test(NAME "docs: docs/CSV.md is generated (scripts/gen-docs.sh rewrites it)"
         COMMAND gen_reference --check ${PROJECT_SOURCE_DIR}/docs/CSV.md csv)

find_program(WMR_PYTHON3 python3)
if(WMR_PYTHON3)
  # docs/CLI.md includes wmr_plot's --help (a Python program).
  if(TARGET wmr_tune)
    add_test(NAME "docs: docs/CLI.md is generated (scripts/gen-docs.sh rewrites it)"
             COMMAND gen_reference --check ${PROJECT_SOURCE_DIR}/docs/CLI.md cli ${wmr_doc_apps})
  else()
    add_test(NAME "docs: docs/CLI.md not checked (no wmr_tune in this build: NLopt not found)" COMMAND true)
  endif()
  add_test(NAME "docs: every path, flag, C++ name and link a document names exists"
           COMMAND ${WMR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_names.py ${PROJECT_SOURCE_DIR}
                   ${wmr_doc_apps})
  add_test(NAME "docs: README.md is at most 300 lines and quotes generated documents exactly"
           COMMAND ${WMR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme.py ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME "docs: skipped (no python3)"
           COMMAND sh -c "echo 'docs: skipped: no python3 to check the documents'; [ \"$CI\" != true ]")
endif()

# The README's C++ example (its one ```cpp block) is a whole program: extracted
# at configure time (README.md is a configure dependency), built against
# wmr::core with the project's warnings, and run.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
file(READ ${PROJECT_SOURCE_DIR}/README.md wmr_readme)
string(FIND "${wmr_readme}" "\n```cpp\n" wmr_cpp_at)
if(wmr_cpp_at LESS 0)
  add_test(NAME "docs: the README's C++ example compiles and runs"
           COMMAND sh -c "echo 'README.md has no ```cpp block'; exit 1")
else()
  math(EXPR wmr_cpp_at "${wmr_cpp_at} + 8")
  string(SUBSTRING "${wmr_readme}" ${wmr_cpp_at} -1 wmr_cpp_rest)
  string(FIND "${wmr_cpp_rest}" "\n```" wmr_cpp_len)
  string(SUBSTRING "${wmr_cpp_rest}" 0 ${wmr_cpp_len} wmr_cpp_code)
  set(wmr_cpp_file ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
  file(CONFIGURE OUTPUT ${wmr_cpp_file} CONTENT "${wmr_cpp_code}\n" @ONLY)  # rewritten only when it changes
  add_executable(readme_example ${wmr_cpp_file})
  target_link_libraries(readme_example PRIVATE wmr::core wmr_warnings)
  add_test(NAME "docs: the README's C++ example compiles and runs" COMMAND readme_example)
endif()
