/* The number of eigenvalues of a symmetric pencil (A, B) below a shift, by Sylvester's
   law of inertia: the count of negative pivots of the banded LDL^T (band.c) of
   A - shift B. Rank 0 does the factorization on a gathered copy; O(N b^2). */
#include "nemamorph/private/stabilityimpl.h"

/*
  NMPencilCountBelow - the number of eigenvalues of A v = lambda B v (B diagonal
  positive, both symmetric) below `shift`. Collective.
*/
PetscErrorCode NMPencilCountBelow(Mat A, Mat B, PetscReal shift, PetscInt *count)
{
  NMBand      band;
  PetscInt    below = 0;
  PetscMPIInt rank;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(PetscObjectComm((PetscObject)A), &rank));
  PetscCall(NMBandCreate(A, B, shift, &band));
  if (rank == 0) PetscCall(NMBandFactor(band, PETSC_FALSE, NULL, &below, NULL));
  PetscCall(NMBandDestroy(&band));
  PetscCallMPI(MPI_Bcast(&below, 1, MPIU_INT, 0, PetscObjectComm((PetscObject)A)));
  *count = below;
  PetscFunctionReturn(PETSC_SUCCESS);
}
