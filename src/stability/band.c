/* Banded LDL^T of nemamorph's symmetric matrices (block tridiagonal: bandwidth at most
   3 in the DMDA's node order), without pivoting, on a copy gathered to rank 0; O(N b^2)
   to factor, O(N b) to solve. Two uses: Sylvester's count of the negative pivots
   (inertia.c) and, with every pivot made positive, an SPD approximation of the
   Hessian that BLMVM takes as its initial matrix (src/solve/lmvm_h0.c). */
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

/* the half-bandwidth of the sequential matrix seq */
static PetscErrorCode half_bandwidth(Mat seq, PetscInt *b)
{
  PetscInt N;

  PetscFunctionBeginUser;
  *b = 0;
  PetscCall(MatGetSize(seq, &N, NULL));
  for (PetscInt i = 0; i < N; i++) {
    PetscInt        ncols;
    const PetscInt *cols;
    PetscCall(MatGetRow(seq, i, &ncols, &cols, NULL));
    for (PetscInt k = 0; k < ncols; k++) *b = PetscMax(*b, PetscAbsInt(cols[k] - i));
    PetscCall(MatRestoreRow(seq, i, &ncols, &cols, NULL));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMBandCreate - the lower band of A - shift B (B diagonal, may be NULL) on rank 0 of A's
  communicator, ready for NMBandFactor(). Collective.
*/
PetscErrorCode NMBandCreate(Mat A, Mat B, PetscReal shift, NMBand *band)
{
  Mat C, seq;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(band));
  (*band)->comm = PetscObjectComm((PetscObject)A);
  if (B && shift != 0.0) {
    PetscCall(MatDuplicate(A, MAT_COPY_VALUES, &C));
    PetscCall(MatAXPY(C, -shift, B, SUBSET_NONZERO_PATTERN));
    PetscCall(gather_to_zero(C, &seq));
    PetscCall(MatDestroy(&C));
  } else PetscCall(gather_to_zero(A, &seq));
  PetscCall(MatGetSize(seq, &(*band)->N, NULL));
  PetscCall(half_bandwidth(seq, &(*band)->b));
  const PetscInt N = (*band)->N, w = (*band)->b + 1;
  PetscCall(PetscCalloc2(N * w, &(*band)->a, N * w, &(*band)->v));
  for (PetscInt i = 0; i < N; i++) {
    PetscInt           ncols;
    const PetscInt    *cols;
    const PetscScalar *vals;
    PetscCall(MatGetRow(seq, i, &ncols, &cols, &vals));
    for (PetscInt k = 0; k < ncols; k++)
      if (cols[k] <= i) (*band)->a[i * w + (i - cols[k])] = PetscRealPart(vals[k]);
    PetscCall(MatRestoreRow(seq, i, &ncols, &cols, &vals));
  }
  PetscCall(MatDestroy(&seq));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMBandCreateMasked - the lower band of the sequential matrix A restricted to the rows
  and columns i with keep[i], minus shift d[i] on the diagonal (the pencil A - shift B,
  d = shift diag(B)), and with `split` without the entries between an even and an odd
  index (the shape-director coupling of the DMDA's interleaved fields): a block-diagonal
  matrix whose LDL^T pivots are those of its two blocks factored apart (the eliminations
  never mix them). The kept unknowns are renumbered in order, so the band is no wider
  than A's. Not collective (A on PETSC_COMM_SELF).
*/
PetscErrorCode NMBandCreateMasked(Mat A, const PetscBool *keep, PetscBool split, const PetscReal *d, NMBand *band)
{
  PetscInt  N, M = 0, b = 0, *renumber;
  NMBand    bd;
  PetscBool seq;

  PetscFunctionBeginUser;
  PetscCall(PetscObjectTypeCompare((PetscObject)A, MATSEQAIJ, &seq));
  PetscCheck(seq, PETSC_COMM_SELF, PETSC_ERR_SUP, "NMBandCreateMasked needs a MATSEQAIJ matrix");
  PetscCall(MatGetSize(A, &N, NULL));
  PetscCall(PetscMalloc1(N + 1, &renumber));
  for (PetscInt i = 0; i < N; i++) renumber[i] = keep[i] ? M++ : -1;
  for (PetscInt pass = 0; pass < 2; pass++) { /* the bandwidth, then the entries */
    const PetscInt w = b + 1;
    for (PetscInt i = 0; i < N; i++) {
      PetscInt           ncols;
      const PetscInt    *cols;
      const PetscScalar *vals;
      if (!keep[i]) continue;
      PetscCall(MatGetRow(A, i, &ncols, &cols, &vals));
      for (PetscInt k = 0; k < ncols; k++) {
        const PetscInt j = cols[k];
        if (j > i || !keep[j] || (split && (i - j) % 2)) continue;
        const PetscInt off = renumber[i] - renumber[j];
        if (pass == 0) b = PetscMax(b, off);
        else bd->a[renumber[i] * w + off] = PetscRealPart(vals[k]) - (j == i ? d[i] : 0.0);
      }
      PetscCall(MatRestoreRow(A, i, &ncols, &cols, &vals));
    }
    if (pass == 0) {
      PetscCall(PetscNew(&bd));
      bd->comm = PETSC_COMM_SELF;
      bd->N    = M;
      bd->b    = b;
      PetscCall(PetscCalloc2(M * (b + 1) + 1, &bd->a, M * (b + 1) + 1, &bd->v));
    }
  }
  PetscCall(PetscFree(renumber));
  *band = bd;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMBandFactor - LDL^T of the band (row i, offset k: entry (i, i - k)) into band->v (D
  on the diagonal, L below), from the matrix band->a, which it keeps: it may be called
  again. By columns, so that a column's entries below the pivot are known when the
  pivot is chosen. Not collective (the band is on rank 0).

  Input:
+ positive  - PETSC_FALSE: the plain factorization (a zero pivot is taken as +eps, so
              it counts with the non-negative ones); PETSC_TRUE: the modified
              factorization of Gill and Murray (Gill, Murray and Wright, Practical
              Optimization, 1981, Sec. 4.4.2.2): pivot d_j = max(|c_jj|, theta_j^2 /
              beta^2, delta), theta_j the largest |c_ij| below it, so that every
              |L_ij| sqrt(d_j) <= beta and L D L^T = A + E with E diagonal and
              non-negative: SPD, equal to A where A is safely positive definite
- decouple  - NULL, or for each row whether to drop its off-diagonal entries (and its
              column's) before factoring: an unknown held on a bound

  Output:
+ negative - the number of negative pivots met (with positive false: by Sylvester's law,
             the number of negative eigenvalues of A)
- changed  - the number of pivots changed (positive only; may be NULL)
*/
PetscErrorCode NMBandFactor(NMBand band, PetscBool positive, const PetscBool *decouple, PetscInt *negative, PetscInt *changed)
{
  PetscFunctionBeginUser;
  PetscCall(NMBandFactorShifted(band, positive, decouple, 0.0, negative, changed));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMBandFactorShifted - NMBandFactor() of A + shift I. */
PetscErrorCode NMBandFactorShifted(NMBand band, PetscBool positive, const PetscBool *decouple, PetscReal shift, PetscInt *negative, PetscInt *changed)
{
  const PetscInt N = band->N, b = band->b, w = b + 1;
  PetscReal     *v = band->v, beta2 = 0.0, delta = 0.0;
  PetscInt       neg = 0, chg = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscArraycpy(v, band->a, N * w));
  if (decouple)
    for (PetscInt i = 0; i < N; i++)
      for (PetscInt k = 1; k <= b && k <= i; k++)
        if (decouple[i] || decouple[i - k]) v[i * w + k] = 0.0;
  if (shift != 0.0)
    for (PetscInt i = 0; i < N; i++) v[i * w] += shift;
  if (positive) {
    PetscReal gamma = 0.0, xi = 0.0; /* the largest diagonal and off-diagonal entries */
    for (PetscInt i = 0; i < N; i++) {
      gamma = PetscMax(gamma, PetscAbsReal(v[i * w]));
      for (PetscInt k = 1; k <= b && k <= i; k++) xi = PetscMax(xi, PetscAbsReal(v[i * w + k]));
    }
    beta2 = PetscMax(PetscMax(gamma, N > 1 ? xi / PetscSqrtReal((PetscReal)N * N - 1.0) : 0.0), PETSC_MACHINE_EPSILON);
    delta = PETSC_MACHINE_EPSILON * PetscMax(gamma + xi, 1.0);
  }
  for (PetscInt j = 0; j < N; j++) {
    PetscReal d = v[j * w], theta = 0.0;
    for (PetscInt k = PetscMax(0, j - b); k < j; k++) d -= v[j * w + (j - k)] * v[j * w + (j - k)] * v[k * w];
    for (PetscInt i = j + 1; i < N && i <= j + b; i++) { /* c_ij, kept in L's place */
      PetscReal c = v[i * w + (i - j)];
      for (PetscInt k = PetscMax(0, i - b); k < j; k++) c -= v[i * w + (i - k)] * v[k * w] * v[j * w + (j - k)];
      v[i * w + (i - j)] = c;
      theta              = PetscMax(theta, PetscAbsReal(c));
    }
    if (d < 0.0) neg++;
    if (positive) {
      const PetscReal dm = PetscMax(PetscMax(PetscAbsReal(d), theta * theta / beta2), delta);
      if (dm != d) chg++;
      d = dm;
    } else if (d == 0.0) d = PETSC_MACHINE_EPSILON;
    v[j * w] = d;
    for (PetscInt i = j + 1; i < N && i <= j + b; i++) v[i * w + (i - j)] /= d; /* L(i, j) */
  }
  band->factored = PETSC_TRUE;
  *negative      = neg;
  if (changed) *changed = chg;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* y = (L D L^T)^{-1} x on rank 0's arrays */
static void band_solve(NMBand band, const PetscScalar *x, PetscScalar *y)
{
  const PetscInt   N = band->N, b = band->b, w = b + 1;
  const PetscReal *v = band->v;

  for (PetscInt i = 0; i < N; i++) {
    PetscScalar s = x[i];
    for (PetscInt j = PetscMax(0, i - b); j < i; j++) s -= v[i * w + (i - j)] * y[j];
    y[i] = s;
  }
  for (PetscInt i = 0; i < N; i++) y[i] /= v[i * w];
  for (PetscInt i = N - 1; i >= 0; i--) {
    PetscScalar s = y[i];
    for (PetscInt j = i + 1; j <= PetscMin(N - 1, i + b); j++) s -= v[j * w + (j - i)] * y[j];
    y[i] = s;
  }
}

/* y = L D L^T x on rank 0's arrays */
static void band_mult(NMBand band, const PetscScalar *x, PetscScalar *y)
{
  const PetscInt   N = band->N, b = band->b, w = b + 1;
  const PetscReal *v = band->v;

  for (PetscInt i = 0; i < N; i++) { /* y = L^T x */
    PetscScalar s = x[i];
    for (PetscInt j = i + 1; j <= PetscMin(N - 1, i + b); j++) s += v[j * w + (j - i)] * x[j];
    y[i] = s * v[i * w];
  }
  for (PetscInt i = N - 1; i >= 0; i--) { /* y = L (D L^T x), in place from the end */
    PetscScalar s = y[i];
    for (PetscInt j = PetscMax(0, i - b); j < i; j++) s += v[i * w + (i - j)] * y[j];
    y[i] = s;
  }
}

/* the scatter of a distributed vector like X to rank 0 and back, made on first use */
static PetscErrorCode band_scatter(NMBand band, Vec X)
{
  PetscFunctionBeginUser;
  if (!band->scatter) {
    PetscCall(VecScatterCreateToZero(X, &band->scatter, &band->x0));
    PetscCall(VecDuplicate(band->x0, &band->y0));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* apply `op` of the factored band to the distributed X, result in Y (through rank 0) */
static PetscErrorCode band_apply(NMBand band, void (*op)(NMBand, const PetscScalar *, PetscScalar *), Vec X, Vec Y)
{
  const PetscScalar *x;
  PetscScalar       *y;

  PetscFunctionBeginUser;
  PetscCheck(band->factored, band->comm, PETSC_ERR_ARG_WRONGSTATE, "NMBandFactor() must be called before the band is applied");
  PetscCall(band_scatter(band, X));
  PetscCall(VecScatterBegin(band->scatter, X, band->x0, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(band->scatter, X, band->x0, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecGetArrayRead(band->x0, &x));
  PetscCall(VecGetArray(band->y0, &y));
  if (band->N > 0) op(band, x, y);
  PetscCall(VecRestoreArray(band->y0, &y));
  PetscCall(VecRestoreArrayRead(band->x0, &x));
  PetscCall(VecScatterBegin(band->scatter, band->y0, Y, INSERT_VALUES, SCATTER_REVERSE));
  PetscCall(VecScatterEnd(band->scatter, band->y0, Y, INSERT_VALUES, SCATTER_REVERSE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMBandRefactorDecoupled - factor (positive) with the rows whose entry of `flags` is
  non-zero decoupled (NMBandFactor's `decouple`), if the band was never factored, or
  the rows are not those of the last factorization, or the shift (NMBandFactorShifted)
  is new. Collective.

  Output:
. refactored - whether it factored (the same on every rank)
*/
PetscErrorCode NMBandRefactorDecoupled(NMBand band, Vec flags, PetscReal shift, PetscBool *refactored)
{
  const PetscScalar *f;
  PetscBool          changed = PETSC_FALSE;
  PetscInt           negative;

  PetscFunctionBeginUser;
  PetscCall(band_scatter(band, flags));
  PetscCall(VecScatterBegin(band->scatter, flags, band->x0, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(band->scatter, flags, band->x0, INSERT_VALUES, SCATTER_FORWARD));
  if (!band->decouple) PetscCall(PetscCalloc1(band->N + 1, &band->decouple));
  PetscCall(VecGetArrayRead(band->x0, &f));
  for (PetscInt i = 0; i < band->N; i++) {
    const PetscBool d = (PetscBool)(PetscRealPart(f[i]) != 0.0);
    if (d != band->decouple[i]) changed = PETSC_TRUE;
    band->decouple[i] = d;
  }
  PetscCall(VecRestoreArrayRead(band->x0, &f));
  if (shift != band->shift || !band->factored) changed = PETSC_TRUE;
  band->shift = shift;
  if (changed) PetscCall(NMBandFactorShifted(band, PETSC_TRUE, band->decouple, shift, &negative, NULL));
  PetscCallMPI(MPI_Bcast(&changed, 1, MPIU_BOOL, 0, band->comm));
  if (changed) band->factored = PETSC_TRUE; /* on every rank: only rank 0 holds the factors */
  *refactored = changed;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMBandSolve - Y = (L D L^T)^{-1} X. Collective. */
PetscErrorCode NMBandSolve(NMBand band, Vec X, Vec Y)
{
  PetscFunctionBeginUser;
  PetscCall(band_apply(band, band_solve, X, Y));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMBandMult - Y = L D L^T X. Collective. */
PetscErrorCode NMBandMult(NMBand band, Vec X, Vec Y)
{
  PetscFunctionBeginUser;
  PetscCall(band_apply(band, band_mult, X, Y));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMBandDestroy - free the band. Not collective. */
PetscErrorCode NMBandDestroy(NMBand *band)
{
  PetscFunctionBeginUser;
  if (!*band) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscFree2((*band)->a, (*band)->v));
  PetscCall(PetscFree((*band)->decouple));
  PetscCall(VecScatterDestroy(&(*band)->scatter));
  PetscCall(VecDestroy(&(*band)->x0));
  PetscCall(VecDestroy(&(*band)->y0));
  PetscCall(PetscFree(*band));
  PetscFunctionReturn(PETSC_SUCCESS);
}
