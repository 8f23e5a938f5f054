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
