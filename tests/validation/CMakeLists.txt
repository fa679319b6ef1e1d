# Validation against closed forms (docs/validation.md, "The offset from Eq. 5", Fig. 1c):
# facts the offset study (scripts/offset_study.py) rests on, checked at one point in
# seconds. The parent defines NM_EXE and NM_PYTHON (/usr/bin/python3: h5py, numpy).

add_test(NAME offset_boundary COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/offset_boundary.py ${NM_EXE})
set_tests_properties(offset_boundary PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME core_mode COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/core_mode.py ${NM_EXE})
set_tests_properties(core_mode PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# Richardson extrapolation in the grid (-solve_richardson) against continuum values.
add_test(NAME richardson COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/richardson.py ${NM_EXE})
set_tests_properties(richardson PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
