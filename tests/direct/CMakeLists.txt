# Direct tests of what a mutation run found unguarded (issue 17, docs/validation.md
# "Mutation testing"): the same-state rules of solve and sweep, no early-stopped start
# reported converged, the Sylvester count against LAPACK, and every dataset of every
# output file against the quantity it claims to hold. The parent defines NM_EXE and
# NM_PYTHON (/usr/bin/python3: h5py, numpy).

set(_direct ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(test_inertia test_inertia.c)
target_include_directories(test_inertia PRIVATE ${_direct}/..)
target_link_libraries(test_inertia PRIVATE nemamorph lapack)
add_test(NAME inertia COMMAND test_inertia)
set_tests_properties(inertia PROPERTIES LABELS "unit" TIMEOUT 60)

foreach(_t same_state early_stop output_readback boundary_values threshold_bracket sweep_saddle coupled_blocks verdict missed_eigenvalues)
  add_test(NAME direct_${_t} COMMAND ${NM_PYTHON} ${_direct}/${_t}.py ${NM_EXE})
endforeach()
set_tests_properties(direct_same_state direct_early_stop direct_output_readback direct_boundary_values direct_threshold_bracket direct_sweep_saddle direct_coupled_blocks direct_verdict direct_missed_eigenvalues PROPERTIES LABELS "cli" TIMEOUT 120 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

nm_sanitize_tests()
