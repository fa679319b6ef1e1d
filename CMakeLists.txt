cmake_minimum_required(VERSION 3.18)
project(nemamorph VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
pkg_check_modules(SLEPC REQUIRED IMPORTED_TARGET SLEPc)
# Debian's PETSc.pc gives neither MPI's nor HDF5's include paths.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
# The dimension scales of the sweep file (H5DSset_scale, src/sweep/sweep_hdf5.c) are in
# HDF5's high-level library, which hdf5-openmpi.pc does not name; Debian's libhdf5-dev has it.
find_library(NM_HDF5_HL NAMES hdf5_hl hdf5_openmpi_hl HINTS ${HDF5_LIBRARY_DIRS} REQUIRED)
find_package(MPI REQUIRED COMPONENTS C)
# The sweep journal's lines are read with jansson (src/sweep/record.c; Debian libjansson-dev).
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)

option(NM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(NM_WERROR "Treat compiler warnings as errors (CI)" OFF)
set(NM_WARNINGS -Wall -Wextra -Wno-unused-parameter)
if(NM_WERROR)
  list(APPEND NM_WARNINGS -Werror)
endif()
if(NM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# The installed binary finds the installed library next to it; in the build tree CMake's
# build RPATH points at the build directory.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# include/nemamorph/version.h: the project VERSION above, generated into the build tree.
configure_file(include/nemamorph/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/nemamorph/version.h @ONLY)
set(NM_INCLUDE_DIRS $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The pointwise physics and the closed forms: pure C, no PETSc. An object library: its
# objects are part of libnemamorph (self-contained when installed) and of the tests
# that link it directly.
add_library(nemamorph_model OBJECT src/model/density.c src/model/density2d.c src/analytic/analytic.c)
target_include_directories(nemamorph_model PUBLIC ${NM_INCLUDE_DIRS})
target_compile_options(nemamorph_model PRIVATE ${NM_WARNINGS} -Wpedantic)
target_compile_definitions(nemamorph_model PRIVATE _DEFAULT_SOURCE)
set_target_properties(nemamorph_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(nemamorph_model PUBLIC m)

# Every C file of these directories belongs to the library (new files are picked up).
file(GLOB NM_LIBRARY_SOURCES CONFIGURE_DEPENDS
  src/problem/*.c src/solve/*.c src/stability/*.c src/sweep/*.c src/io/*.c src/sys/*.c src/tao/*.c)
add_library(nemamorph SHARED ${NM_LIBRARY_SOURCES} $<TARGET_OBJECTS:nemamorph_model>)
add_library(nemamorph::nemamorph ALIAS nemamorph)
set_target_properties(nemamorph PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(nemamorph PUBLIC ${NM_INCLUDE_DIRS})
target_compile_options(nemamorph PRIVATE ${NM_WARNINGS})
target_compile_definitions(nemamorph PUBLIC _POSIX_C_SOURCE=200809L)
target_link_libraries(nemamorph PUBLIC PkgConfig::SLEPC PkgConfig::PETSC PkgConfig::HDF5 MPI::MPI_C m)
# private: no public header names jansson, and the shared library carries its own dependency
target_link_libraries(nemamorph PRIVATE PkgConfig::JANSSON ${NM_HDF5_HL})

file(GLOB NM_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.c)
add_executable(nemamorph_exe ${NM_CLI_SOURCES})
set_target_properties(nemamorph_exe PROPERTIES OUTPUT_NAME nemamorph)
target_compile_options(nemamorph_exe PRIVATE ${NM_WARNINGS})
target_link_libraries(nemamorph_exe PRIVATE nemamorph)

include(cmake/NemamorphInstall.cmake)
include(cmake/NemamorphManPage.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
