/* The stability module: (1) at the flat state the assembled Hessian (the one TAO uses
   and the eigen-solver reads) equals a central difference of the exact gradient, and
   its shape-director block vanishes; (2) the lowest eigenvalues converge like n^-2;
   (3) the Sylvester count agrees with the eigenvalues found. */
#include <slepcsys.h>

#include "nemamorph/private/problemimpl.h" /* the test reads the problem's DMDA and Hessian matrix */
#include "nemamorph/private/stabilityimpl.h"
#include "nm_test.h"
#include <petscblaslapack.h>

static PetscErrorCode make_problem(PetscInt n, NMPhaseMode mode, NMProblem *prob)
{
  NMParams p;

  PetscFunctionBeginUser;
  PetscCall(NMParamsSetDefaults(&p));
  p.moduli     = (NMModuli){0.1, 0.1, 0.5, 0.1, 0.4};
  p.n          = n;
  p.phase_mode = mode;
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &p, prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* max over entries of |H - Hfd| / max |H|, Hfd from central differences of the gradient */
static PetscErrorCode hessian_vs_gradient_differences(void)
{
  NMProblem       prob;
  Vec             X, Y, Gp, Gm, col;
  PetscReal       err = 0.0, scale = 0.0, coupling = 0.0;
  PetscInt        N;
  const PetscReal h = 1e-6;

  PetscFunctionBeginUser;
  PetscCall(make_problem(30, NM_PHASE_FIELD, &prob));
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  PetscCall(NMFlatState(prob, 0.0, X));
  PetscCall(NMProblemHessian(prob, X, prob->hessian));
  PetscCall(VecDuplicate(X, &Y));
  PetscCall(VecDuplicate(X, &Gp));
  PetscCall(VecDuplicate(X, &Gm));
  PetscCall(VecDuplicate(X, &col));
  PetscCall(VecGetSize(X, &N));
  for (PetscInt j = 0; j < N; j++) {
    PetscReal F;
    PetscCall(VecCopy(X, Y));
    PetscCall(VecSetValue(Y, j, h, ADD_VALUES));
    PetscCall(VecAssemblyBegin(Y));
    PetscCall(VecAssemblyEnd(Y));
    PetscCall(NMProblemEnergy(prob, Y, &F, Gp));
    PetscCall(VecSetValue(Y, j, -2 * h, ADD_VALUES));
    PetscCall(VecAssemblyBegin(Y));
    PetscCall(VecAssemblyEnd(Y));
    PetscCall(NMProblemEnergy(prob, Y, &F, Gm));
    PetscCall(VecWAXPY(col, -1.0, Gm, Gp));
    PetscCall(VecScale(col, 1.0 / (2 * h)));
    for (PetscInt i = PetscMax(0, j - 3); i <= PetscMin(N - 1, j + 3); i++) {
      PetscScalar hij, fd;
      PetscCall(MatGetValues(prob->hessian, 1, &i, 1, &j, &hij));
      PetscCall(VecGetValues(col, 1, &i, &fd));
      err   = PetscMax(err, PetscAbsScalar(hij - fd));
      scale = PetscMax(scale, PetscAbsScalar(hij));
      if (i % 2 != j % 2) coupling = PetscMax(coupling, PetscAbsScalar(hij));
    }
  }
  nm_check_range("flat state: assembled Hessian vs central differences of the gradient (max rel.)", err / scale, 0.0, 1e-6);
  nm_check_range("flat state: shape-director block of the Hessian (max abs.)", coupling, 0.0, 1e-14);
  PetscCall(VecDestroy(&X));
  PetscCall(VecDestroy(&Y));
  PetscCall(VecDestroy(&Gp));
  PetscCall(VecDestroy(&Gm));
  PetscCall(VecDestroy(&col));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode flat_spectrum(PetscInt n, PetscReal psi, NMPhaseMode mode, NMSpectrum *spec)
{
  NMStabilityOptions opt = {4, 1e-8, 1e-12, PETSC_FALSE, "stability_"};
  NMProblem          prob;
  Vec                X;

  PetscFunctionBeginUser;
  PetscCall(make_problem(n, mode, &prob));
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  PetscCall(NMFlatState(prob, psi, X));
  PetscCall(NMSpectrumCompute(prob, X, &opt, spec));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Richardson order of the lowest shape and director eigenvalues of the flat vortex */
static PetscErrorCode eigenvalue_convergence(void)
{
  PetscReal shape[3], director[3];

  PetscFunctionBeginUser;
  for (int k = 0; k < 3; k++) {
    NMSpectrum spec;
    PetscCall(flat_spectrum(100 << k, PETSC_PI / 2, NM_PHASE_FIELD, &spec));
    shape[k]    = spec.lambda_min_shape;
    director[k] = spec.lambda_min_director;
    if (k == 2) {
      nm_check(spec.verdict == NM_STABLE, "flat vortex (k1 > k3) is stable", spec.lambda_min, 1);
      nm_check(spec.below_count == 0, "Sylvester count: nothing below the lowest eigenvalue found", (double)spec.below_count, 0);
    }
    PetscCall(NMSpectrumDestroy(&spec));
  }
  nm_check_range("flat vortex: observed order of lambda_min_shape, n = 100, 200, 400", PetscLog2Real((shape[0] - shape[1]) / (shape[1] - shape[2])), 1.8, 2.2);
  nm_check_range("flat vortex: observed order of lambda_min_director, n = 100, 200, 400", PetscLog2Real((director[0] - director[1]) / (director[1] - director[2])), 1.8, 2.2);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The Sylvester count below a shift between eigenvalues found equals their number. */
static PetscErrorCode sylvester_count(void)
{
  NMSpectrum spec;
  NMProblem  prob;
  Vec        X;
  IS         isphi;
  Mat        A, B;
  PetscInt   count;

  PetscFunctionBeginUser;
  PetscCall(flat_spectrum(80, 0.0, NM_PHASE_PRESCRIBED, &spec));
  nm_check(spec.nconv == 4 && spec.blocks[3] == NM_BLOCK_SHAPE, "prescribed phase: only shape eigenvalues", (double)spec.nconv, 4);
  /* the same pencil, rebuilt here: count below the midpoint of eigenvalues 2 and 3 */
  PetscCall(make_problem(80, NM_PHASE_PRESCRIBED, &prob));
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  PetscCall(NMFlatState(prob, 0.0, X));
  PetscCall(NMProblemHessian(prob, X, prob->hessian));
  {
    PetscInt start, end, m = 0, *idx;
    PetscCall(VecGetOwnershipRange(X, &start, &end));
    PetscCall(PetscMalloc1(end - start, &idx));
    for (PetscInt k = start; k < end; k++)
      if (k % 2 == 0) idx[m++] = k;
    PetscCall(ISCreateGeneral(PETSC_COMM_WORLD, m, idx, PETSC_OWN_POINTER, &isphi));
  }
  PetscCall(MatCreateSubMatrix(prob->hessian, isphi, isphi, MAT_INITIAL_MATRIX, &A));
  PetscCall(MatDuplicate(A, MAT_DO_NOT_COPY_VALUES, &B));
  PetscCall(MatShift(B, 1.0)); /* unit mass: the count is then of the eigenvalues of A alone */
  PetscCall(NMPencilCountBelow(A, B, 0.0, &count));
  {
    /* the number of negative eigenvalues of A, independently: dense LAPACK on a copy */
    Mat          D;
    PetscInt     N, negative = 0;
    PetscScalar *a;
    PetscCall(MatConvert(A, MATSEQDENSE, MAT_INITIAL_MATRIX, &D));
    PetscCall(MatGetSize(D, &N, NULL));
    PetscCall(MatDenseGetArray(D, &a));
    {
      PetscBLASInt n = (PetscBLASInt)N, lwork = 4 * n, info;
      PetscReal   *w, *work;
      PetscCall(PetscMalloc2(N, &w, 4 * N, &work));
      LAPACKsyev_("N", "U", &n, a, &n, w, work, &lwork, &info);
      for (PetscInt k = 0; k < N; k++) negative += w[k] < 0.0;
      PetscCall(PetscFree2(w, work));
    }
    PetscCall(MatDenseRestoreArray(D, &a));
    PetscCall(MatDestroy(&D));
    nm_check(count == negative, "Sylvester count of negative eigenvalues equals LAPACK's", (double)count, (double)negative);
  }
  PetscCall(MatDestroy(&A));
  PetscCall(MatDestroy(&B));
  PetscCall(ISDestroy(&isphi));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscCall(NMSpectrumDestroy(&spec));
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(hessian_vs_gradient_differences());
  PetscCall(eigenvalue_convergence());
  PetscCall(sylvester_count());
  PetscCall(SlepcFinalize());
  return nm_test_finish();
}
