# Tests of `nemamorph sweep` (docs/sweep.md): a line sweep against single solves, the
# same file on 1 and 2 ranks, a sweep killed with SIGKILL and resumed, the plot script
# headless (every panel layout of docs/figures.md), the analytic sweep against closed
# forms worked by hand, one-line errors for bad options, and the journal's lock and
# checksums (raced and damaged journals refused, issue 14 classes 5, 6, 11), and the answers'
# states kept per point (-sweep_store_fields) and a sweep continued from one
# (-sweep_initial_state), and -stability_modes in solve and sweep against stability's
# solved-state modes (sweep_modes). The parent defines NM_EXE (the executable, possibly a generator
# expression), NM_PYTHON (/usr/bin/python3: h5py, numpy, matplotlib) and NM_MPIEXEC
# (mpiexec, may be empty or NOTFOUND).

set(_sweep ${CMAKE_CURRENT_SOURCE_DIR})
set(_sweep_plot ${CMAKE_CURRENT_SOURCE_DIR}/../../scripts/plot_phase.py)

set(_sweep_mpiexec "")
if(NM_MPIEXEC)
  set(_sweep_mpiexec "${NM_MPIEXEC}")
endif()

add_test(NAME sweep_line_vs_solve COMMAND ${NM_PYTHON} ${_sweep}/line_vs_solve.py ${NM_EXE})
add_test(NAME sweep_kill_resume COMMAND ${NM_PYTHON} ${_sweep}/kill_resume.py ${NM_EXE} "${_sweep_mpiexec}")
add_test(NAME sweep_plot COMMAND ${NM_PYTHON} ${_sweep}/plot_headless.py ${NM_EXE} ${_sweep_plot})
add_test(NAME sweep_bad_input COMMAND ${NM_PYTHON} ${_sweep}/bad_input.py ${NM_EXE})
add_test(NAME sweep_analytic COMMAND ${NM_PYTHON} ${_sweep}/analytic_sweep.py ${NM_EXE} "${_sweep_mpiexec}")
add_test(NAME sweep_journal_hardening COMMAND ${NM_PYTHON} ${_sweep}/journal_hardening.py ${NM_EXE})
add_test(NAME sweep_check COMMAND ${NM_PYTHON} ${_sweep}/check_inertia.py ${NM_EXE})
add_test(NAME sweep_store_fields COMMAND ${NM_PYTHON} ${_sweep}/store_fields.py ${NM_EXE} "${_sweep_mpiexec}")
add_test(NAME sweep_modes COMMAND ${NM_PYTHON} ${_sweep}/modes.py ${NM_EXE} "${_sweep_mpiexec}")
set(_sweep_tests sweep_line_vs_solve sweep_kill_resume sweep_plot sweep_bad_input sweep_analytic sweep_journal_hardening sweep_check sweep_store_fields sweep_modes)

if(NM_MPIEXEC)
  add_test(NAME sweep_ranks COMMAND ${NM_PYTHON} ${_sweep}/ranks_identical.py ${NM_EXE} ${NM_MPIEXEC})
  add_test(NAME sweep_track COMMAND ${NM_PYTHON} ${_sweep}/track_vs_full.py ${NM_EXE} ${NM_MPIEXEC})
  list(APPEND _sweep_tests sweep_ranks sweep_track)
  # runs 2 ranks (and 3, oversubscribed) on 2 cores: keep other tests off the machine meanwhile
  set_tests_properties(sweep_ranks sweep_track PROPERTIES RUN_SERIAL TRUE)
else()
  message(STATUS "nemamorph: no mpiexec, sweep_ranks and sweep_track not registered")
endif()

set_tests_properties(${_sweep_tests} PROPERTIES LABELS "sweep" TIMEOUT 180 ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
nm_sanitize_tests()
