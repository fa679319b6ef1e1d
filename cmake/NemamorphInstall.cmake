# cmake --install: the binary, the versioned shared library, the public headers (never
# include/nemamorph/private/), nemamorph.pc and the CMake package nemamorph::nemamorph.
include(CMakePackageConfigHelpers)
set(NM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/nemamorph)

install(TARGETS nemamorph_exe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS nemamorph EXPORT nemamorphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Unspecified
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h" PATTERN "private" EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/nemamorph/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nemamorph)

install(EXPORT nemamorphTargets NAMESPACE nemamorph:: DESTINATION ${NM_CMAKE_DIR})
configure_package_config_file(cmake/nemamorphConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/nemamorphConfig.cmake
  INSTALL_DESTINATION ${NM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nemamorphConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nemamorphConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/nemamorphConfigVersion.cmake
  DESTINATION ${NM_CMAKE_DIR})

# pkg-config: relocatable (prefix from the .pc file's own place, so that
# `cmake --install --prefix P` works for any P). Debian's PETSc.pc lacks MPI's include
# path, so the Cflags and Libs carry MPI's from FindMPI.
list(JOIN MPI_C_INCLUDE_DIRS " -I" NM_PC_MPI_CFLAGS)
set(NM_PC_MPI_CFLAGS "-I${NM_PC_MPI_CFLAGS}")
list(JOIN MPI_C_LIBRARIES " " NM_PC_MPI_LIBS)
configure_file(cmake/nemamorph.pc.in ${CMAKE_CURRENT_BINARY_DIR}/nemamorph.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nemamorph.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The Python module python/nemamorph (docs/python.md), into PREFIX/lib/pythonX.Y/dist-packages
# of /usr/bin/python3 (X.Y its version): on Debian that directory is on python3's path for
# the prefix /usr/local (and /usr); for another prefix set PYTHONPATH to it.
find_program(NM_INSTALL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(_nm_python_version python3)
if(NM_INSTALL_PYTHON)
  execute_process(COMMAND ${NM_INSTALL_PYTHON} -c "import sys; print('python%d.%d' % sys.version_info[:2])"
    OUTPUT_VARIABLE _nm_python_version OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
set(NM_INSTALL_PYTHONDIR lib/${_nm_python_version}/dist-packages CACHE STRING "Where cmake --install puts the Python module nemamorph, relative to the prefix")
install(DIRECTORY python/nemamorph DESTINATION ${NM_INSTALL_PYTHONDIR} FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
