# The robustness study's smoke test: scripts/robustness-study.sh --quick runs
# ~1/20 of the study (wmr_batch of this build, no build of its own) into a
# temporary directory, without touching docs/ or README.md, and checks its own
# outputs (row counts, the tables of the report, the PNGs, the README block).
# Needs Debian's python3-matplotlib and python3-numpy (the script installs them
# when missing). Included from tests/CMakeLists.txt: include(study.cmake)
add_test(NAME "study: scripts/robustness-study.sh --quick runs and writes its table"
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/robustness-study.sh --quick)
set_tests_properties("study: scripts/robustness-study.sh --quick runs and writes its table" PROPERTIES
  ENVIRONMENT "WMR_STUDY_BIN=$<TARGET_FILE_DIR:wmr_batch>;WMR_BUILD_DIR=${PROJECT_BINARY_DIR};WMR_STUDY_QUICK=1"
  TIMEOUT 180
  COST 500  # one of the longest; started first under ctest -j (tests/package.cmake)
  LABELS "study")

# The contest's smoke test (issue 23): scripts/contest.sh --quick tunes three
# controllers with a budget of 8 on the training set, evaluates them on 2 draws
# per held-out cell, into a temporary directory, and checks its outputs.
if(TARGET wmr_tune)
  add_test(NAME "study: scripts/contest.sh --quick tunes, evaluates and writes its report"
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/contest.sh --quick)
  set_tests_properties("study: scripts/contest.sh --quick tunes, evaluates and writes its report" PROPERTIES
    ENVIRONMENT "WMR_BUILD_DIR=${PROJECT_BINARY_DIR};WMR_CONTEST_QUICK=1"
    TIMEOUT 300
    COST 400
    LABELS "study")
endif()
