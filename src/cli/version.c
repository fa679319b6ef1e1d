/* nemamorph -version: the project version and the versions of PETSc, SLEPc and HDF5
   nemamorph was built with. Handled before PetscInitialize, which reacts to -version
   itself. */
#include <stdio.h>
#include <string.h>

#include <H5public.h>
#include <petscversion.h>
#include <slepcversion.h>

#include "commands.h"
#include "nemamorph/version.h"

/*
  NMVersionOption - before PetscInitialize: when an argument is -version or --version,
  print "nemamorph X.Y.Z (PETSc a.b.c, SLEPc a.b.c, HDF5 a.b.c)" on stdout and return 1
  (the program then exits 0); else return 0 and print nothing. Not collective.

  Input:
+ argc - the argument count of main()
- argv - the arguments of main()
*/
int NMVersionOption(int argc, char **argv)
{
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "-version") && strcmp(argv[i], "--version")) continue;
    printf("nemamorph %s (PETSc %d.%d.%d, SLEPc %d.%d.%d, HDF5 %d.%d.%d)\n", NEMAMORPH_VERSION_STRING, PETSC_VERSION_MAJOR, PETSC_VERSION_MINOR, PETSC_VERSION_SUBMINOR, SLEPC_VERSION_MAJOR, SLEPC_VERSION_MINOR, SLEPC_VERSION_SUBMINOR, H5_VERS_MAJOR,
           H5_VERS_MINOR, H5_VERS_RELEASE);
    return 1;
  }
  return 0;
}
