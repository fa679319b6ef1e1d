/* The Sylvester count NMPencilCountBelow (the number of eigenvalues of A v = lambda B v
   below a shift, from the negative pivots of an LDL^T of A - shift B) against LAPACK's
   dsygv eigenvalues of the same dense pencil, on the matrices where an off-by-one or a
   dropped band entry shows: the negative eigenvalue at the first row, at the last row,
   a multiple negative eigenvalue (several equal pivots and a zero pivot on the way), and
   random symmetric band matrices of the bandwidths nemamorph assembles (1 and 3), with
   unit and non-unit diagonal B, at shifts between the eigenvalues. Then the same banded
   LDL^T as a solver (NMBandSolve, NMBandMult: BLMVM's initial Hessian): on positive
   definite band matrices it changes no pivot and solves A y = x to rounding; on
   indefinite ones L D L^T - A is diagonal and non-negative and L D L^T is positive
   definite (LAPACK's eigenvalues). */
#include <petscmat.h>

#include "nemamorph/private/stabilityimpl.h"
#include "nm_test.h"
#include <petscblaslapack.h>

#define NM_MAXN 24

/* a deterministic generator in [-1, 1) (no dependence on the C library's rand) */
static double uniform(unsigned long long *state)
{
  *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*state >> 11) / 4503599627370496.0 - 1.0;
}

/* dense symmetric a (row major, N x N) and positive diagonal b as PETSc AIJ matrices; A
   keeps its whole diagonal (B's pattern must be a subset of A's, as in nemamorph's pencils) */
static PetscErrorCode to_petsc(PetscInt N, const double *a, const double *b, Mat *A, Mat *B)
{
  PetscFunctionBeginUser;
  PetscCall(MatCreateAIJ(PETSC_COMM_WORLD, PETSC_DECIDE, PETSC_DECIDE, N, N, N, NULL, N, NULL, A));
  PetscCall(MatCreateAIJ(PETSC_COMM_WORLD, PETSC_DECIDE, PETSC_DECIDE, N, N, 1, NULL, 1, NULL, B));
  for (PetscInt i = 0; i < N; i++) {
    for (PetscInt j = 0; j < N; j++)
      if (a[i * N + j] != 0.0 || i == j) PetscCall(MatSetValue(*A, i, j, a[i * N + j], INSERT_VALUES));
    PetscCall(MatSetValue(*B, i, i, b[i], INSERT_VALUES));
  }
  PetscCall(MatAssemblyBegin(*A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyBegin(*B, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*B, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* the eigenvalues of (a, diag b), ascending, by LAPACK's dsygv */
static PetscErrorCode lapack_eigenvalues(PetscInt N, const double *a, const double *b, double *w)
{
  PetscScalar  A[NM_MAXN * NM_MAXN], B[NM_MAXN * NM_MAXN], work[8 * NM_MAXN];
  PetscBLASInt n = (PetscBLASInt)N, one = 1, lwork = 8 * NM_MAXN, info;

  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < N * N; k++) A[k] = a[k], B[k] = 0.0;
  for (PetscInt i = 0; i < N; i++) B[i * N + i] = b[i];
  LAPACKsygv_(&one, "N", "U", &n, A, &n, B, &n, w, work, &lwork, &info);
  PetscCheck(info == 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "LAPACK dsygv failed with info %d", (int)info);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Count below each shift halfway between consecutive distinct eigenvalues (and below
   and above the whole spectrum): NMPencilCountBelow must equal LAPACK's count. */
static PetscErrorCode check_pencil(const char *what, PetscInt N, const double *a, const double *b)
{
  double w[NM_MAXN], shifts[NM_MAXN + 2];
  int    nshift = 0, ok = 1;
  Mat    A, B;
  char   line[256];

  PetscFunctionBeginUser;
  PetscCall(lapack_eigenvalues(N, a, b, w));
  shifts[nshift++] = w[0] - 1.0;
  for (PetscInt k = 0; k + 1 < N; k++)
    if (w[k + 1] - w[k] > 1e-6 * (1.0 + PetscAbsReal(w[k]))) shifts[nshift++] = 0.5 * (w[k] + w[k + 1]);
  shifts[nshift++] = w[N - 1] + 1.0;
  PetscCall(to_petsc(N, a, b, &A, &B));
  for (int s = 0; s < nshift; s++) {
    PetscInt count, want = 0;
    for (PetscInt k = 0; k < N; k++) want += w[k] < shifts[s];
    PetscCall(NMPencilCountBelow(A, B, shifts[s], &count));
    if (count != want) {
      PetscCall(PetscSNPrintf(line, sizeof(line), "%s: count below %.6g", what, shifts[s]));
      nm_check(0, line, (double)count, (double)want);
      ok = 0;
    }
  }
  PetscCall(PetscSNPrintf(line, sizeof(line), "%s (N = %d): the count equals LAPACK's at all %d shifts", what, (int)N, nshift));
  nm_check(ok, line, ok, 1);
  /* and the count of negative eigenvalues itself, the one the eigen-solver's check uses */
  {
    PetscInt count, want = 0;
    for (PetscInt k = 0; k < N; k++) want += w[k] < 0.0;
    PetscCall(NMPencilCountBelow(A, B, 0.0, &count));
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: negative eigenvalues (%d by LAPACK)", what, (int)want));
    nm_check(count == want, line, (double)count, (double)want);
  }
  PetscCall(MatDestroy(&A));
  PetscCall(MatDestroy(&B));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The positive band factorization of dense band a (N x N): L D L^T = a + E with E
   diagonal, non-negative; no change (E = 0) and Y = A^{-1} X where a is positive definite
   (spd); L D L^T positive definite always. */
static PetscErrorCode check_band_solver(const char *what, PetscInt N, const double *a, PetscBool spd)
{
  double   one[NM_MAXN], e[NM_MAXN * NM_MAXN], w[NM_MAXN], off = 0.0, diag_min = 0.0, resid = 0.0;
  PetscInt negative, changed, want_negative = 0;
  Mat      A, B;
  NMBand   band;
  Vec      X, Y, Z;
  char     line[256];

  PetscFunctionBeginUser;
  for (PetscInt i = 0; i < N; i++) one[i] = 1.0;
  PetscCall(lapack_eigenvalues(N, a, one, w));
  for (PetscInt k = 0; k < N; k++) want_negative += w[k] < 0.0;
  PetscCall(to_petsc(N, a, one, &A, &B));
  PetscCall(NMBandCreate(A, NULL, 0.0, &band));
  PetscCall(NMBandFactor(band, PETSC_TRUE, NULL, &negative, &changed));
  if (spd) {
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: positive definite, no negative pivot", what));
    nm_check(negative == 0 && want_negative == 0, line, (double)negative, 0);
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: positive definite, no pivot changed", what));
    nm_check(changed == 0, line, (double)changed, 0);
  } else {
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: indefinite (LAPACK: %d negative eigenvalues), pivots changed", what, (int)want_negative));
    nm_check(want_negative > 0 && changed > 0, line, (double)changed, 1);
  }
  /* Gill and Murray's bound: |L_ij| sqrt(d_j) <= beta, beta^2 = max(max |a_ii|,
     max |a_ij| / sqrt(N^2 - 1), eps) */
  {
    const PetscInt w     = band->b + 1;
    double         gamma = 0.0, xi = 0.0, worst = 0.0;
    for (PetscInt i = 0; i < N; i++)
      for (PetscInt j = 0; j < N; j++) {
        if (i == j) gamma = PetscMax(gamma, PetscAbsReal(a[i * N + i]));
        else xi = PetscMax(xi, PetscAbsReal(a[i * N + j]));
      }
    const double beta = PetscSqrtReal(PetscMax(PetscMax(gamma, xi / PetscSqrtReal((double)N * N - 1.0)), PETSC_MACHINE_EPSILON));
    for (PetscInt i = 0; i < N; i++)
      for (PetscInt k = 1; k <= band->b && k <= i; k++) worst = PetscMax(worst, PetscAbsReal(band->v[i * w + k]) * PetscSqrtReal(band->v[(i - k) * w]) / beta);
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: |L_ij| sqrt(d_j) <= beta (Gill-Murray), largest ratio", what));
    nm_check(worst <= 1.0 + 1e-12, line, worst, 1.0);
  }
  PetscCall(MatCreateVecs(A, &X, &Y));
  PetscCall(VecDuplicate(X, &Z));
  /* E = L D L^T - A column by column */
  for (PetscInt j = 0; j < N; j++) {
    const PetscScalar *z;
    PetscCall(VecSet(X, 0.0));
    PetscCall(VecSetValue(X, j, 1.0, INSERT_VALUES));
    PetscCall(VecAssemblyBegin(X));
    PetscCall(VecAssemblyEnd(X));
    PetscCall(NMBandMult(band, X, Y));
    PetscCall(MatMult(A, X, Z));
    PetscCall(VecAXPY(Y, -1.0, Z));
    PetscCall(VecGetArrayRead(Y, &z));
    for (PetscInt i = 0; i < N; i++) e[i * N + j] = PetscRealPart(z[i]);
    PetscCall(VecRestoreArrayRead(Y, &z));
  }
  for (PetscInt i = 0; i < N; i++)
    for (PetscInt j = 0; j < N; j++) {
      if (i != j) off = PetscMax(off, PetscAbsReal(e[i * N + j]));
      else diag_min = PetscMin(diag_min, e[i * N + i]);
    }
  PetscCall(PetscSNPrintf(line, sizeof(line), "%s: L D L^T - A has no off-diagonal entry", what));
  nm_check(off < 1e-12, line, off, 0);
  PetscCall(PetscSNPrintf(line, sizeof(line), "%s: L D L^T - A has a non-negative diagonal", what));
  nm_check(diag_min > -1e-12, line, diag_min, 0);
  if (spd) {
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: L D L^T = A", what));
    double emax = 0.0;
    for (PetscInt k = 0; k < N * N; k++) emax = PetscMax(emax, PetscAbsReal(e[k]));
    nm_check(emax < 1e-12, line, emax, 0);
  }
  /* L D L^T positive definite: its eigenvalues (A + E) by LAPACK */
  for (PetscInt k = 0; k < N * N; k++) e[k] += a[k];
  PetscCall(lapack_eigenvalues(N, e, one, w));
  PetscCall(PetscSNPrintf(line, sizeof(line), "%s: L D L^T positive definite (lowest eigenvalue)", what));
  nm_check(w[0] > 0.0, line, w[0], 0);
  /* the solve inverts the mult: A y = x for a random x where nothing changed */
  {
    unsigned long long state = 99;
    PetscReal          xnorm;
    for (PetscInt i = 0; i < N; i++) PetscCall(VecSetValue(X, i, uniform(&state), INSERT_VALUES));
    PetscCall(VecAssemblyBegin(X));
    PetscCall(VecAssemblyEnd(X));
    PetscCall(NMBandSolve(band, X, Y));
    PetscCall(NMBandMult(band, Y, Z));
    PetscCall(VecAXPY(Z, -1.0, X));
    PetscCall(VecNorm(Z, NORM_2, &resid));
    PetscCall(VecNorm(X, NORM_2, &xnorm));
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: (L D L^T) (L D L^T)^{-1} x = x", what));
    nm_check(resid <= 1e-10 * xnorm, line, resid, 0);
    if (spd) {
      PetscCall(MatMult(A, Y, Z));
      PetscCall(VecAXPY(Z, -1.0, X));
      PetscCall(VecNorm(Z, NORM_2, &resid));
      PetscCall(PetscSNPrintf(line, sizeof(line), "%s: A y = x", what));
      nm_check(resid <= 1e-10 * xnorm, line, resid, 0);
    }
  }
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&Y));
  PetscCall(VecDestroy(&Z));
  PetscCall(NMBandDestroy(&band));
  PetscCall(MatDestroy(&A));
  PetscCall(MatDestroy(&B));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static void tridiagonal(PetscInt N, double *a, const double *diag, double off)
{
  for (PetscInt k = 0; k < N * N; k++) a[k] = 0.0;
  for (PetscInt i = 0; i < N; i++) {
    a[i * N + i] = diag[i];
    if (i + 1 < N) a[i * N + i + 1] = a[(i + 1) * N + i] = off;
  }
}

int main(int argc, char **argv)
{
  double   a[NM_MAXN * NM_MAXN], b[NM_MAXN], d[NM_MAXN];
  PetscInt N = 8;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  for (PetscInt i = 0; i < NM_MAXN; i++) b[i] = 1.0;

  /* one negative eigenvalue, carried by the first row (first pivot negative) */
  for (PetscInt i = 0; i < N; i++) d[i] = 3.0;
  d[0] = -1.0;
  tridiagonal(N, a, d, 0.5);
  PetscCall(check_pencil("negative eigenvalue at the first row", N, a, b));
  /* ... and as a 1 x 1 matrix */
  PetscCall(check_pencil("1 x 1 negative", 1, a, b));

  /* one negative eigenvalue at the last row (last pivot negative) */
  for (PetscInt i = 0; i < N; i++) d[i] = 3.0;
  d[N - 1] = -1.0;
  tridiagonal(N, a, d, 0.5);
  PetscCall(check_pencil("negative eigenvalue at the last row", N, a, b));

  /* a negative eigenvalue of multiplicity 4: four copies of [[0, 1], [1, 0]] (eigenvalues
     -1 and 1, each fourfold; every first pivot of a block is zero) */
  for (PetscInt k = 0; k < N * N; k++) a[k] = 0.0;
  for (PetscInt i = 0; i < N; i += 2) a[i * N + i + 1] = a[(i + 1) * N + i] = 1.0;
  PetscCall(check_pencil("negative eigenvalue -1 of multiplicity 4 (zero pivots)", N, a, b));

  /* a double eigenvalue: two equal tridiagonal blocks, the negative one included */
  for (PetscInt i = 0; i < N; i++) d[i] = 2.0 + 0.25 * (i % 4);
  d[0] = d[4] = -0.5;
  tridiagonal(N, a, d, 0.7);
  a[3 * N + 4] = a[4 * N + 3] = 0.0; /* decouple rows 0-3 from 4-7 */
  PetscCall(check_pencil("every eigenvalue double (two equal blocks)", N, a, b));

  /* random symmetric band matrices, bandwidth 1 and 3 (nemamorph's 2 x 2 block
     tridiagonal Hessians), with positive diagonal B of spread 1e-2..1 */
  {
    unsigned long long state     = 12345;
    const PetscInt     widths[2] = {1, 3}, sizes[3] = {5, 12, 24};
    for (int w = 0; w < 2; w++)
      for (int s = 0; s < 3; s++) {
        char what[64];
        N = sizes[s];
        for (PetscInt k = 0; k < N * N; k++) a[k] = 0.0;
        for (PetscInt i = 0; i < N; i++)
          for (PetscInt j = i; j < N && j <= i + widths[w]; j++) a[i * N + j] = a[j * N + i] = uniform(&state);
        for (PetscInt i = 0; i < N; i++) b[i] = PetscPowReal(10.0, -1.0 + 0.5 * (uniform(&state) + 1.0));
        PetscCall(PetscSNPrintf(what, sizeof(what), "random band, half-width %d", (int)widths[w]));
        PetscCall(check_pencil(what, N, a, b));
      }
  }
  /* the band solver: random band matrices made positive definite by a diagonal shift, and
     indefinite ones (the Hessian at a saddle), half-widths 1 and 3 */
  {
    unsigned long long state     = 777;
    const PetscInt     widths[2] = {1, 3};
    for (int w = 0; w < 2; w++)
      for (int spd = 0; spd < 2; spd++) {
        char what[64];
        N = 24;
        for (PetscInt k = 0; k < N * N; k++) a[k] = 0.0;
        for (PetscInt i = 0; i < N; i++)
          for (PetscInt j = i; j < N && j <= i + widths[w]; j++) a[i * N + j] = a[j * N + i] = uniform(&state);
        for (PetscInt i = 0; i < N; i++) a[i * N + i] += spd ? 2.0 * widths[w] + 1.0 : 0.0;
        PetscCall(PetscSNPrintf(what, sizeof(what), "band solver, half-width %d, %s", (int)widths[w], spd ? "SPD" : "indefinite"));
        PetscCall(check_band_solver(what, N, a, (PetscBool)spd));
      }
  }
  PetscCall(PetscFinalize());
  return nm_test_finish();
}
