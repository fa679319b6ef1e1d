find_program(NM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(NM_MPIEXEC mpiexec REQUIRED)
set(NM_EXE $<TARGET_FILE:nemamorph_exe>)

# With -DNM_SANITIZE=ON the fast tests also carry the label `sanitize` (scripts/sanitize.sh
# runs them): every test of these labels, i.e. all but the reference study and the plots.
# ASan stops at the first error (halt_on_error, exit status non-zero) and UBSan is made
# to do the same; leak detection is off (OpenMPI's initialization leaks are not ours;
# scripts/memcheck.sh checks leaks with valgrind). Call at the end of each CMakeLists.txt
# that adds tests (CMake 3.25 cannot set properties of another directory's tests).
set(NM_SANITIZE_LABELS unit cli stress stability anneal sweep)
function(nm_sanitize_tests)
  if(NOT NM_SANITIZE)
    return()
  endif()
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_t IN LISTS _tests)
    get_test_property(${_t} LABELS _labels)
    foreach(_l IN LISTS NM_SANITIZE_LABELS)
      if(_l IN_LIST _labels)
        set_property(TEST ${_t} APPEND PROPERTY LABELS sanitize)
        set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT
          "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=0:exitcode=86"
          "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=87")
        break()
      endif()
    endforeach()
  endforeach()
endfunction()

add_executable(test_density test_density.c)
target_include_directories(test_density PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_density PRIVATE nemamorph_model)
add_test(NAME density COMMAND test_density)

add_executable(test_analytic test_analytic.c)
target_link_libraries(test_analytic PRIVATE nemamorph_model)
add_test(NAME analytic COMMAND test_analytic)

add_executable(test_discrete test_discrete.c)
target_include_directories(test_discrete PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_discrete PRIVATE nemamorph)
add_test(NAME discrete COMMAND test_discrete)
# the same on 2 ranks: elements of order k > 1 cross the ranks' ownership boundaries
add_test(NAME discrete_mpi COMMAND ${NM_MPIEXEC} -n 2 $<TARGET_FILE:test_discrete>)
add_executable(test_arclength test_arclength.c)
target_include_directories(test_arclength PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_arclength PRIVATE nemamorph)
# The arclength gauge: Taylor tests of its gradient and Hessian product, closed-form spheres
add_test(NAME arclength_discrete COMMAND test_arclength)
add_test(NAME arclength_discrete_mpi COMMAND ${NM_MPIEXEC} -n 2 $<TARGET_FILE:test_arclength>)
set_tests_properties(discrete_mpi arclength_discrete_mpi PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# No odd-even director modes with Gauss quadrature; the midpoint rule has them.
add_executable(test_oddeven test_oddeven.c)
target_include_directories(test_oddeven PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_oddeven PRIVATE nemamorph)
add_test(NAME discrete_oddeven COMMAND test_oddeven)

# The two-dimensional density and the mode Hessian of issue 13 (src/model/density2d.c).
add_executable(test_modes_density test_modes_density.c)
target_include_directories(test_modes_density PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_modes_density PRIVATE nemamorph_model)
add_test(NAME modes_density COMMAND test_modes_density)
set_tests_properties(modes_density PROPERTIES LABELS "unit" TIMEOUT 60)
# The per-mode reduction against the full 2-D energy by finite differences (test-only tool).
add_executable(modes_form modes_form.c)
target_link_libraries(modes_form PRIVATE nemamorph_model)
add_test(NAME modes_fd2d COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_modes_fd2d.py $<TARGET_FILE:modes_form>)
set_tests_properties(modes_fd2d PROPERTIES LABELS "unit" TIMEOUT 120)
# the assembled mode Hessian about a deformed state against the continuous form.
add_executable(test_modes_assembly test_modes_assembly.c)
target_include_directories(test_modes_assembly PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_modes_assembly PRIVATE nemamorph)
add_test(NAME modes_assembly COMMAND test_modes_assembly)
set_tests_properties(modes_assembly PROPERTIES LABELS "unit" TIMEOUT 60)
# stability -stability_modes: m = 0 = today, closed forms, zero modes, errors.
add_test(NAME modes_spectrum COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_modes_spectrum.py ${NM_EXE})
set_tests_properties(modes_spectrum PROPERTIES LABELS "stability" TIMEOUT 300 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# stability -stability_state solved -stability_modes: m = 0 = today, convergence, refusal.
add_test(NAME modes_solved COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_modes_solved.py ${NM_EXE})
set_tests_properties(modes_solved PROPERTIES LABELS "stability" TIMEOUT 120 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

set_tests_properties(density analytic discrete discrete_mpi discrete_oddeven PROPERTIES LABELS "unit" TIMEOUT 120)

# The layer order of docs/architecture.md: no #include of a higher layer (tests/layers.py).
add_test(NAME layers COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS "unit" TIMEOUT 60)

add_test(NAME reference COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_reference.py ${NM_EXE})
set_tests_properties(reference PROPERTIES LABELS "reference" TIMEOUT 300)

add_subdirectory(cli)
add_subdirectory(anneal)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plots/CMakeLists.txt)
  add_subdirectory(plots)
endif()

add_executable(test_stability test_stability.c)
target_include_directories(test_stability PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_stability PRIVATE nemamorph lapack)
add_test(NAME stability COMMAND test_stability)
set_tests_properties(stability PROPERTIES LABELS "unit" TIMEOUT 120)

# the stability check by Sylvester's count against the spectrum, on 1 rank (the sweep's
# sequential band) and on 2 (the gathered sub-matrices)
add_executable(test_stability_check test_stability_check.c)
target_include_directories(test_stability_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_stability_check PRIVATE nemamorph)
add_test(NAME stability_check COMMAND test_stability_check)
add_test(NAME stability_check_2ranks COMMAND ${NM_MPIEXEC} --oversubscribe -n 2 $<TARGET_FILE:test_stability_check>)
set_tests_properties(stability_check stability_check_2ranks PROPERTIES LABELS "unit" TIMEOUT 120 ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

add_test(NAME threshold COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_threshold.py ${NM_EXE})
set_tests_properties(threshold PROPERTIES LABELS "stability" TIMEOUT 300)
# threshold -stability_modes: a critical value per angular mode (issue 13, item 4)
add_test(NAME threshold_modes COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_threshold_modes.py ${NM_EXE})
set_tests_properties(threshold_modes PROPERTIES LABELS "stability" TIMEOUT 120)

add_test(NAME analytic_cli COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_analytic_cli.py ${NM_EXE})
set_tests_properties(analytic_cli PROPERTIES LABELS "cli" TIMEOUT 60)

add_test(NAME crash_safety COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_crash_safety.py ${NM_EXE})
set_tests_properties(crash_safety PROPERTIES LABELS "stress" TIMEOUT 300 RUN_SERIAL TRUE)

# Output targets (docs/robustness.md, "Hardening: outputs"): not regular files, a full
# disk (a small tmpfs when root), long paths, aliases, signals and stale temporaries.
add_test(NAME output_targets COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_output_targets.py ${NM_EXE})
set_tests_properties(output_targets PROPERTIES LABELS "stress" TIMEOUT 300 RUN_SERIAL TRUE)

# NMInitializePackage: the SLEPc check, registration, a second initialize/finalize cycle.
add_executable(test_package test_package.c)
target_include_directories(test_package PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_package PRIVATE nemamorph)
add_test(NAME package COMMAND test_package)
set_tests_properties(package PROPERTIES LABELS "unit" TIMEOUT 60)

add_executable(test_label test_label.c)
target_include_directories(test_label PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_label PRIVATE nemamorph)
add_test(NAME label COMMAND test_label)
set_tests_properties(label PROPERTIES LABELS "unit" TIMEOUT 60)
add_subdirectory(sweep)
add_subdirectory(validation)
add_subdirectory(stress)
add_subdirectory(install)
add_subdirectory(python)

add_test(NAME strict COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_strict.py ${NM_EXE})
set_tests_properties(strict PROPERTIES LABELS "cli" TIMEOUT 60)

# Issue 14, classes 2, 3, 4, 10, 11: integers that wrap, lists that truncate, options
# files that hang or crash PetscInitialize, misleading messages, degenerate scenes
add_test(NAME input_hardening COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_input_hardening.py ${NM_EXE})
set_tests_properties(input_hardening PROPERTIES LABELS "cli" TIMEOUT 400)

add_test(NAME solver_paths COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_solver_paths.py ${NM_EXE})
set_tests_properties(solver_paths PROPERTIES LABELS "solve" TIMEOUT 300)

# Fig. 4f's inverted vortex-to-aster: a stable minimum with Gauss, a saddle with the midpoint rule.
add_test(NAME stability_fig4f COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_fig4f_stable.py ${NM_EXE} ${PROJECT_SOURCE_DIR}/options/fig4f.opts)
set_tests_properties(stability_fig4f PROPERTIES LABELS "stability" TIMEOUT 180)
nm_sanitize_tests()

# direct tests of issue 17 (tests/direct/CMakeLists.txt)
add_subdirectory(direct)
