# The fast subset of the stress matrix (docs/robustness.md): the rows of
# tests/stress/stress.py marked fast, each checked against its stated expectation.
# The full matrix is scripts/stress.sh (not part of ctest: 12 to 25 minutes).
add_test(NAME stress_fast COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stress.py ${NM_EXE} --fast)
set_tests_properties(stress_fast PROPERTIES LABELS "stress" TIMEOUT 120 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
nm_sanitize_tests()
