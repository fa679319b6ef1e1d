# install: cmake --install into a temporary prefix, the examples built against it with
# find_package(nemamorph) and with pkg-config, run and checked (test_install.py).
add_test(NAME install COMMAND ${NM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_install.py ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${NM_EXE})
set_tests_properties(install PROPERTIES LABELS "install" TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
