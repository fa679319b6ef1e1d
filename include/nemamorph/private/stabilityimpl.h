/* Private declarations of the stability module. */
#ifndef NEMAMORPH_PRIVATE_STABILITYIMPL_H
#define NEMAMORPH_PRIVATE_STABILITYIMPL_H

#include <slepceps.h>

#include "nemamorph/stability.h"

PETSC_EXTERN PetscErrorCode NMPencilCountBelow(Mat, Mat, PetscReal, PetscInt *);
/* spectrum.c's pieces for the mode spectra of modes.c */
PETSC_EXTERN PetscErrorCode NMSpectrumFreeUnknowns(NMProblem, Vec, PetscInt, IS *);
PETSC_EXTERN PetscErrorCode NMPencilLowest(Mat, Vec, IS, PetscInt, const char *, PetscInt *, PetscReal **, Vec **, PetscInt *);
/* the eigen-solver under its options prefix (eps_options.c); the components of its
   objects' options (eps_, st_, bv_, ds_, rg_; NULL-terminated) */
PETSC_EXTERN const char *const NMEigenObjects[];
PETSC_EXTERN PetscErrorCode    NMSpectrumEPSConfigure(EPS, const char *);
PETSC_EXTERN PetscErrorCode    NMSpectrumEPSSetUp(EPS, const char *, PetscReal);
PETSC_EXTERN PetscErrorCode    NMSpectrumEPSSolve(EPS, const char *);

/* A banded LDL^T on rank 0 (band.c): Sylvester counts, and BLMVM's initial matrix. */
typedef struct _n_NMBand {
  MPI_Comm   comm;
  PetscInt   N, b;  /* size and half-bandwidth (rank 0; N = 0 elsewhere) */
  PetscReal *a, *v; /* row i, offset k: entry (i, i - k) of A, and of the factors D and L */
  PetscBool  factored;
  PetscBool *decouple; /* the rows decoupled in the last NMBandRefactorDecoupled() */
  PetscReal  shift;    /* and its shift */
  VecScatter scatter;  /* a distributed vector to rank 0 and back, made on first use */
  Vec        x0, y0;
} * NMBand;

PETSC_EXTERN PetscErrorCode NMBandCreate(Mat, Mat, PetscReal, NMBand *);
PETSC_EXTERN PetscErrorCode NMBandCreateMasked(Mat, const PetscBool *, PetscBool, const PetscReal *, NMBand *);
PETSC_EXTERN PetscErrorCode NMBandFactor(NMBand, PetscBool, const PetscBool *, PetscInt *, PetscInt *);
PETSC_EXTERN PetscErrorCode NMBandFactorShifted(NMBand, PetscBool, const PetscBool *, PetscReal, PetscInt *, PetscInt *);
PETSC_EXTERN PetscErrorCode NMBandRefactorDecoupled(NMBand, Vec, PetscReal, PetscBool *);
PETSC_EXTERN PetscErrorCode NMBandSolve(NMBand, Vec, Vec);
PETSC_EXTERN PetscErrorCode NMBandMult(NMBand, Vec, Vec);
PETSC_EXTERN PetscErrorCode NMBandDestroy(NMBand *);

#endif
