# python_module: the Python module python/nemamorph (readers of every output file, run())
# on files the program writes in the test, and examples/fig2c.py (docs/python.md).
add_test(NAME python_module COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_module.py ${NM_EXE} ${PROJECT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES LABELS "cli" TIMEOUT 120
  ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
nm_sanitize_tests()
