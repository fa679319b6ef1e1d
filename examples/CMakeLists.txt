# The examples, built against an INSTALLED nemamorph:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-examples
# find_package(nemamorph) also finds PETSc, SLEPc, HDF5 and MPI; nemamorph::nemamorph
# carries their include paths and libraries.
cmake_minimum_required(VERSION 3.18)
project(nemamorph_examples LANGUAGES C)

find_package(nemamorph 0.1 REQUIRED)

foreach(example ex1 ex2 ex3)
  add_executable(${example} ${example}.c)
  target_link_libraries(${example} PRIVATE nemamorph::nemamorph)
endforeach()
