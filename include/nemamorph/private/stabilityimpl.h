/* Private declarations of the stability module. */
#ifndef NEMAMORPH_PRIVATE_STABILITYIMPL_H
#define NEMAMORPH_PRIVATE_STABILITYIMPL_H

#include "nemamorph/stability.h"

PETSC_EXTERN PetscErrorCode NMPencilCountBelow(Mat, Mat, PetscReal, PetscInt *);

#endif
