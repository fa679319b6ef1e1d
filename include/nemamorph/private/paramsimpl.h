/* The scene-parameter table of src/problem/params.c, seen from the layers above (the
   threshold's and the sweep's parameter names, the option checks of src/cli). */
#ifndef NEMAMORPH_PRIVATE_PARAMSIMPL_H
#define NEMAMORPH_PRIVATE_PARAMSIMPL_H

#include "nemamorph/private/optionstable.h"
#include "nemamorph/problem.h"

/* its k-th option (NULL past the last one). Not collective. */
PETSC_EXTERN PetscErrorCode NMParamsOptionGet(PetscInt, const NMOptionInfo **);
/* its NMParamName, or -1 when the option is not a real parameter (-grid, -n, -bc_*, ...) */
PETSC_EXTERN PetscErrorCode NMParamsOptionParam(PetscInt, PetscInt *);
/* PetscOptionsEnum() over the parameters (with threshold, only those a threshold search varies) */
PETSC_EXTERN PetscErrorCode NMParamsOptionsEnum(PetscOptionItems *, const char *, const char *, PetscBool threshold, NMParamName *, PetscBool *);
/* the parameter of a name (with threshold, only one a threshold search varies) */
PETSC_EXTERN PetscErrorCode NMParamsFind(const char *, PetscBool threshold, NMParamName *, PetscBool *);
/* the ends of a sweep's interval must be admissible values of the parameter (range[1] just above pi/2 becomes pi/2) */
PETSC_EXTERN PetscErrorCode NMParamsCheckMemory(MPI_Comm, const NMParams *);
PETSC_EXTERN PetscErrorCode NMParamsCheckInterval(MPI_Comm, const char *, NMParamName, PetscReal[2]);
/* a parameter can vary only when the scene's boundary conditions give it a meaning */
PETSC_EXTERN PetscErrorCode NMParamsCheckApplies(MPI_Comm, const char *, NMParamName, const NMParams *);

#endif
