/* The number of eigenvalues of a symmetric pencil (A, B) below a shift, by Sylvester's
   law of inertia: the count of negative pivots of a banded LDL^T of A - shift B
   (the matrices of nemamorph are block tridiagonal, bandwidth at most 3). Rank 0 does
   the factorization on a gathered copy; O(N b^2). */
#include "nemamorph/private/stabilityimpl.h"

/* the whole of A on rank 0, nothing elsewhere */
static PetscErrorCode gather_to_zero(Mat A, Mat *seq)
{
  PetscMPIInt rank;
  PetscInt    N;
  IS          all;
  Mat        *subs;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(PetscObjectComm((PetscObject)A), &rank));
  PetscCall(MatGetSize(A, &N, NULL));
  PetscCall(ISCreateStride(PETSC_COMM_SELF, rank == 0 ? N : 0, 0, 1, &all));
  PetscCall(MatCreateSubMatrices(A, 1, &all, &all, MAT_INITIAL_MATRIX, &subs));
  *seq = subs[0];
  PetscCall(PetscFree(subs));
  PetscCall(ISDestroy(&all));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* negative pivots of the LDL^T of the band matrix `band` (row i, offset k: entry (i, i - k)) */
static PetscInt negative_pivots(PetscInt N, PetscInt b, PetscReal *band)
{
  PetscInt   negative = 0;
  PetscReal *D        = band; /* the diagonal (k = 0) becomes D in place */

  for (PetscInt i = 0; i < N; i++) {
    for (PetscInt j = PetscMax(0, i - b); j < i; j++) {
      PetscReal s = band[i * (b + 1) + (i - j)];
      for (PetscInt k = PetscMax(0, i - b); k < j; k++) {
        if (j - k > b) continue;
        s -= band[i * (b + 1) + (i - k)] * D[k * (b + 1)] * band[j * (b + 1) + (j - k)];
      }
      band[i * (b + 1) + (i - j)] = s / D[j * (b + 1)]; /* L(i, j) */
    }
    PetscReal d = band[i * (b + 1)];
    for (PetscInt k = PetscMax(0, i - b); k < i; k++) d -= band[i * (b + 1) + (i - k)] * band[i * (b + 1) + (i - k)] * D[k * (b + 1)];
    if (d == 0.0) d = PETSC_MACHINE_EPSILON; /* a zero pivot: count it with the non-negative ones */
    D[i * (b + 1)] = d;
    if (d < 0.0) negative++;
  }
  return negative;
}

/*
  NMPencilCountBelow - the number of eigenvalues of A v = lambda B v (B diagonal
  positive, both symmetric) below `shift`. Collective.
*/
PetscErrorCode NMPencilCountBelow(Mat A, Mat B, PetscReal shift, PetscInt *count)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)A);
  PetscMPIInt rank;
  Mat         C, seq;
  PetscInt    N, b = 0, below = 0;

  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(MatDuplicate(A, MAT_COPY_VALUES, &C));
  PetscCall(MatAXPY(C, -shift, B, SUBSET_NONZERO_PATTERN));
  PetscCall(gather_to_zero(C, &seq));
  PetscCall(MatDestroy(&C));
  PetscCall(MatGetSize(seq, &N, NULL));
  for (PetscInt i = 0; i < N; i++) {
    PetscInt        ncols;
    const PetscInt *cols;
    PetscCall(MatGetRow(seq, i, &ncols, &cols, NULL));
    for (PetscInt k = 0; k < ncols; k++) b = PetscMax(b, PetscAbsInt(cols[k] - i));
    PetscCall(MatRestoreRow(seq, i, &ncols, &cols, NULL));
  }
  if (N > 0) {
    PetscReal *band;
    PetscCall(PetscCalloc1(N * (b + 1), &band));
    for (PetscInt i = 0; i < N; i++) {
      PetscInt           ncols;
      const PetscInt    *cols;
      const PetscScalar *vals;
      PetscCall(MatGetRow(seq, i, &ncols, &cols, &vals));
      for (PetscInt k = 0; k < ncols; k++)
        if (cols[k] <= i) band[i * (b + 1) + (i - cols[k])] = PetscRealPart(vals[k]);
      PetscCall(MatRestoreRow(seq, i, &ncols, &cols, &vals));
    }
    below = negative_pivots(N, b, band);
    PetscCall(PetscFree(band));
  }
  PetscCall(MatDestroy(&seq));
  PetscCallMPI(MPI_Bcast(&below, 1, MPIU_INT, 0, comm));
  *count = below;
  PetscFunctionReturn(PETSC_SUCCESS);
}
