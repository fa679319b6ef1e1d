/* Private declarations of the solve module. */
#ifndef NEMAMORPH_PRIVATE_SOLVE_H
#define NEMAMORPH_PRIVATE_SOLVE_H

#include "nemamorph.h"

typedef enum { NM_START_FLAT, NM_START_CONE, NM_START_DOME, NM_START_POINTY, NM_START_INVERTED } NMStartShape;
PETSC_EXTERN const char *const NMStartShapes[];

/* One start: a tangent-angle profile with its sign and amplitude, and a uniform phase. */
typedef struct {
  NMStartShape shape;
  PetscReal    sign, amplitude, phase;
} NMStart;

PETSC_EXTERN PetscErrorCode NMStartListFromOptions(NMProblem, NMStart **, PetscInt *);
PETSC_EXTERN PetscErrorCode NMStartFill(NMProblem, const NMStart *, Vec);
PETSC_EXTERN PetscErrorCode NMStartName(const NMStart *, char *, size_t);

#endif
