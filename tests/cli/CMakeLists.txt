# Tests of the nemamorph command line: errors, -help, JSON summary, HDF5 output,
# MPI consistency and PETSc's derivative checks. The parent defines NM_EXE (the
# executable, possibly a generator expression), NM_PYTHON (a python3 with h5py and
# numpy) and NM_MPIEXEC (mpiexec, may be empty).

set(_cli ${CMAKE_CURRENT_SOURCE_DIR})

# (a find_program miss is "NM_MPIEXEC-NOTFOUND", which is false in if())
set(_cli_mpiexec "")
if(NM_MPIEXEC)
  set(_cli_mpiexec "${NM_MPIEXEC}")
endif()

add_test(NAME cli_bad_input COMMAND ${NM_PYTHON} ${_cli}/bad_input.py ${NM_EXE} "${_cli_mpiexec}")
add_test(NAME cli_hdf5_readback COMMAND ${NM_PYTHON} ${_cli}/hdf5_readback.py ${NM_EXE})
add_test(NAME cli_hdf5_meta COMMAND ${NM_PYTHON} ${_cli}/hdf5_meta.py ${NM_EXE} "${_cli_mpiexec}")
add_test(NAME cli_tao_test_derivatives COMMAND ${NM_PYTHON} ${_cli}/tao_test_derivatives.py ${NM_EXE})
add_test(NAME cli_help COMMAND sh ${_cli}/help.sh ${NM_EXE})
add_test(NAME cli_json COMMAND ${NM_PYTHON} ${_cli}/json_summary.py ${NM_EXE})
add_test(NAME cli_json_schema COMMAND ${NM_PYTHON} ${_cli}/json_schema.py ${NM_EXE} ${PROJECT_SOURCE_DIR})
add_test(NAME cli_blmvm_h0 COMMAND ${NM_PYTHON} ${_cli}/blmvm_h0.py ${NM_EXE} "${_cli_mpiexec}")
add_test(NAME cli_unused_options COMMAND ${NM_PYTHON} ${_cli}/unused_options.py ${NM_EXE} "${_cli_mpiexec}")
add_test(NAME cli_help_defaults COMMAND ${NM_PYTHON} ${_cli}/help_defaults.py ${NM_EXE})
add_test(NAME cli_release_files COMMAND ${NM_PYTHON} ${_cli}/release_files.py ${NM_EXE} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME cli_yaml_options COMMAND ${NM_PYTHON} ${_cli}/yaml_options.py ${NM_EXE} ${PROJECT_SOURCE_DIR})
add_test(NAME cli_feedback COMMAND ${NM_PYTHON} ${_cli}/feedback.py ${NM_EXE})
add_test(NAME cli_eps_prefix COMMAND ${NM_PYTHON} ${_cli}/eps_prefix.py ${NM_EXE})
add_test(NAME cli_stability_modes_hdf5 COMMAND ${NM_PYTHON} ${_cli}/stability_modes_hdf5.py ${NM_EXE})
# -initial_state round-trips: solve and stability from a stored state, on 1 and 2 ranks
add_test(NAME cli_restart COMMAND ${NM_PYTHON} ${_cli}/restart.py ${NM_EXE} "${_cli_mpiexec}")
# an answer within 5 degrees of the Monge gauge's bound is said so (Fig. 3d; issue 16)
add_test(NAME cli_near_gauge_bound COMMAND ${NM_PYTHON} ${_cli}/near_gauge.py ${NM_EXE} ${PROJECT_SOURCE_DIR}/options)
set(_cli_tests cli_bad_input cli_hdf5_readback cli_hdf5_meta cli_tao_test_derivatives cli_help cli_json cli_json_schema cli_blmvm_h0 cli_unused_options cli_help_defaults cli_release_files cli_yaml_options cli_feedback cli_eps_prefix cli_stability_modes_hdf5 cli_restart cli_near_gauge_bound)

if(NM_MPIEXEC)
  add_test(NAME cli_mpi_consistency COMMAND ${NM_PYTHON} ${_cli}/mpi_consistency.py ${NM_EXE} ${NM_MPIEXEC})
  list(APPEND _cli_tests cli_mpi_consistency)
  # runs 3 ranks on 2 cores: keep other tests off the machine meanwhile
  set_tests_properties(cli_mpi_consistency PROPERTIES RUN_SERIAL TRUE)
else()
  message(STATUS "nemamorph: no mpiexec, cli_mpi_consistency not registered")
endif()

set_tests_properties(${_cli_tests} PROPERTIES LABELS "cli" TIMEOUT 120 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# about 150 bad runs, three at a time
set_tests_properties(cli_bad_input PROPERTIES TIMEOUT 300)
# The tables of options against -help and docs/options.md.
add_executable(test_options_table ${CMAKE_SOURCE_DIR}/tests/test_options_table.c)
target_link_libraries(test_options_table PRIVATE nemamorph)
add_test(NAME options_doc COMMAND ${NM_PYTHON} ${_cli}/options_doc.py ${NM_EXE} $<TARGET_FILE:test_options_table> ${CMAKE_SOURCE_DIR}/docs/options.md)
set_tests_properties(options_doc PROPERTIES LABELS "cli" TIMEOUT 120 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
nm_sanitize_tests()

