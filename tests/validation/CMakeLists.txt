# Validation against closed forms (docs/validation.md, "The offset from Eq. 5", Fig. 1c):
# facts the offset study (scripts/offset_study.py) rests on, checked at one point in
# seconds. The parent defines NM_EXE and NM_PYTHON (/usr/bin/python3: h5py, numpy).

add_test(NAME offset_boundary COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/offset_boundary.py ${NM_EXE})
set_tests_properties(offset_boundary PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME core_mode COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/core_mode.py ${NM_EXE})
set_tests_properties(core_mode PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The independent spectral reference solver (docs/validation.md, "An independent spectral
# reference"): its selftest and its Fig. 2c / 2d values against model.md's table.
add_test(NAME spectral_reference COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/spectral_reference.py ${PROJECT_SOURCE_DIR}/scripts/spectral_reference.py)
set_tests_properties(spectral_reference PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME fe_order COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fe_order.py ${NM_EXE})
set_tests_properties(fe_order PROPERTIES LABELS "validation" TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# The same in the arclength gauge (issue 16: the new gauge supports issue 12's element
# orders), with its read-back of order-2 states from solve and sweep files.
add_test(NAME arclength_fe_order COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fe_order.py ${NM_EXE} arclength)
set_tests_properties(arclength_fe_order PROPERTIES LABELS "validation" TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Richardson extrapolation in the grid (-solve_richardson) against continuum values.
add_test(NAME richardson COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/richardson.py ${NM_EXE})
set_tests_properties(richardson PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The independent arclength-gauge reference solver (issue 16; docs/validation.md, "An
# arclength reference (issue 16)"): its selftest (closed forms of overhanging shapes) and
# Fig. 2c against model.md's 14-digit values from the Monge-gauge spectral solver.
add_test(NAME arclength_reference COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/arclength_reference.py ${PROJECT_SOURCE_DIR}/scripts/arclength_reference.py)
set_tests_properties(arclength_reference PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The arclength gauge (issue 16, docs/validation.md "The arclength gauge"): the closed
# forms of overhanging spherical zones (scripts/arclength_closed_forms.py, also behind the
# C test arclength_discrete), the interior scenes against the Monge gauge and model.md's
# continuum values, the overhanging states of Fig. 3d, 4c and 4e, the flat spectra and
# thresholds of both gauges, and Fig. 4b and 4c as the main text describes them.
add_test(NAME arclength_closed_forms COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/arclength_closed_forms.py ${PROJECT_SOURCE_DIR}/scripts/arclength_closed_forms.py ${PROJECT_SOURCE_DIR}/scripts/arclength_reference.py)
set_tests_properties(arclength_closed_forms PROPERTIES LABELS "validation" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
foreach(t arclength_monge arclength_overhang arclength_stability arclength_self_contact paper_text_panels)
  add_test(NAME ${t} COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py ${NM_EXE} ${PROJECT_SOURCE_DIR}/options)
  set_tests_properties(${t} PROPERTIES LABELS "validation" TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endforeach()
