/* BLMVM's (and LMVM's) initial Hessian H0 (-solve_lmvm_h0 hessian, the default): the
   exact Hessian at the start of each TAO run, made positive definite, as the matrix
   the BFGS update starts from (TaoLMVMSetH0). The scalar scaling that PETSc starts
   from knows nothing of the stiff core and of the two fields' different scales: BLMVM
   then needs thousands of iterations where Newton needs tens (docs/benchmarks.md,
   "A fast BLMVM"). The Hessian is block tridiagonal, so its banded LDL^T costs O(n)
   once per start and O(n) per iteration to apply; a pivot that is negative or tiny
   (the start is often a saddle, e.g. the flat state) is replaced by its absolute
   value, at least eps^(1/2) of the largest (band.c), so H0 = H + E with E diagonal
   and non-negative: SPD, and equal to H where H is positive definite. */
#include "nemamorph/private/solveimpl.h"
#include "nemamorph/private/stabilityimpl.h"
#include <stdio.h>
#include <stdlib.h>

const char *const NMLMVMH0Types[] = {"hessian", "scalar", "NMLMVMH0Type", "NM_LMVM_H0_", NULL};

/* The longest step (radians, in any angle) a solve with H0 may give; a longer one is
   shortened by a shift of H0 (Levenberg-Marquardt): near-singular directions of the
   Hessian (the two fields' nearly free modes) make the full quasi-Newton step
   arbitrarily long, and BLMVM's line search cannot shorten it enough. */
#define NM_H0_MAX_STEP 1.0

typedef struct {
  NMBand    band;
  Vec       x, lower, upper;   /* TAO's iterate and bounds (borrowed) */
  Vec       held;              /* 1 where the iterate is on a bound, else 0 */
  PetscInt  negative, changed; /* of the last factorization at a new point: pivots below zero, pivots changed */
  PetscInt  refactors;         /* factorizations for a new set of unknowns on a bound or a new shift */
  PetscReal shift, scale;      /* the shift of H0 = H + shift I that keeps its steps short; the largest |H_ii| */
} H0Ctx;

/* The unknowns on a bound are decoupled from the rest (their rows and columns keep
   only the diagonal): BLMVM projects the step onto the bounds, and a step computed
   with the coupling to unknowns that cannot move is not a descent direction for
   those that can (Newton's types do the same: they solve on the inactive set). */
static PetscErrorCode h0_solve(Mat H0, Vec X, Vec Y)
{
  H0Ctx             *ctx;
  const PetscScalar *x, *lo, *hi;
  PetscScalar       *held;
  PetscInt           n;
  PetscBool          refactored;

  PetscFunctionBeginUser;
  PetscCall(MatShellGetContext(H0, &ctx));
  PetscCall(VecGetLocalSize(ctx->x, &n));
  PetscCall(VecGetArrayRead(ctx->x, &x));
  PetscCall(VecGetArrayRead(ctx->lower, &lo));
  PetscCall(VecGetArrayRead(ctx->upper, &hi));
  PetscCall(VecGetArray(ctx->held, &held));
  for (PetscInt k = 0; k < n; k++) held[k] = (PetscRealPart(x[k]) <= PetscRealPart(lo[k]) || PetscRealPart(x[k]) >= PetscRealPart(hi[k])) ? 1.0 : 0.0;
  PetscCall(VecRestoreArray(ctx->held, &held));
  PetscCall(VecRestoreArrayRead(ctx->upper, &hi));
  PetscCall(VecRestoreArrayRead(ctx->lower, &lo));
  PetscCall(VecRestoreArrayRead(ctx->x, &x));
  for (;;) {
    PetscReal ymax;
    PetscCall(NMBandRefactorDecoupled(ctx->band, ctx->held, ctx->shift, &refactored));
    if (refactored) ctx->refactors++;
    PetscCall(NMBandSolve(ctx->band, X, Y));
    PetscCall(VecNorm(Y, NORM_INFINITY, &ymax));
    if (ymax <= NM_H0_MAX_STEP || ctx->shift > 1e12 * ctx->scale) break;
    ctx->shift = ctx->shift == 0.0 ? 1e-3 * ctx->scale : 10.0 * ctx->shift;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode h0_mult(Mat H0, Vec X, Vec Y)
{
  H0Ctx *ctx;

  PetscFunctionBeginUser;
  PetscCall(MatShellGetContext(H0, &ctx));
  PetscCall(NMBandMult(ctx->band, X, Y));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode h0_destroy(Mat H0)
{
  H0Ctx *ctx;

  PetscFunctionBeginUser;
  PetscCall(MatShellGetContext(H0, &ctx));
  PetscCall(NMBandDestroy(&ctx->band));
  PetscCall(VecDestroy(&ctx->held));
  PetscCall(PetscFree(ctx));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMTaoSolverSetUpH0 - give a quasi-Newton TAO solver (blmvm, lmvm) the initial Hessian
  of -solve_lmvm_h0 hessian; nothing for other types, or with -solve_lmvm_h0 scalar.
  Call after TaoSetFromOptions and before the first TaoSolve. Collective.
*/
PetscErrorCode NMTaoSolverSetUpH0(NMSolver solver, NMTaoSolver *s)
{
  PetscBool quasi_newton = PETSC_FALSE, is_type;
  Vec       Xt;
  PetscInt  n, N;
  H0Ctx    *ctx;
  Mat       H0;

  PetscFunctionBeginUser;
  if (solver->opt.lmvm_h0 != NM_LMVM_H0_HESSIAN) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscObjectTypeCompare((PetscObject)s->tao, TAOBLMVM, &is_type));
  quasi_newton = is_type;
  PetscCall(PetscObjectTypeCompare((PetscObject)s->tao, TAOLMVM, &is_type));
  quasi_newton = (PetscBool)(quasi_newton || is_type);
  if (!quasi_newton) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMProblemGetTaoSolution(s->prob, &Xt));
  PetscCall(VecGetLocalSize(Xt, &n));
  PetscCall(VecGetSize(Xt, &N));
  PetscCall(PetscNew(&ctx));
  ctx->x = Xt;
  PetscCall(VecDuplicate(Xt, &ctx->held));
  PetscCall(MatCreateShell(PetscObjectComm((PetscObject)Xt), n, n, N, N, ctx, &H0));
  PetscCall(MatShellSetOperation(H0, MATOP_SOLVE, (void (*)(void))h0_solve));
  PetscCall(MatShellSetOperation(H0, MATOP_MULT, (void (*)(void))h0_mult));
  PetscCall(MatShellSetOperation(H0, MATOP_DESTROY, (void (*)(void))h0_destroy));
  PetscCall(TaoLMVMSetH0(s->tao, H0));
  s->h0 = H0; /* TAO holds the reference that keeps it */
  PetscCall(MatDestroy(&H0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMTaoSolverRefreshH0 - assemble TAO's Hessian at TAO's iterate Xt and factor it into
  the initial Hessian (positive definite). Nothing without one. Collective.
*/
PetscErrorCode NMTaoSolverRefreshH0(NMTaoSolver *s, Vec Xt)
{
  PetscMPIInt rank;
  H0Ctx      *ctx;
  Mat         H, Hpre;

  PetscFunctionBeginUser;
  if (!s->h0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(MatShellGetContext(s->h0, &ctx));
  PetscCall(TaoGetHessian(s->tao, &H, &Hpre, NULL, NULL));
  PetscCall(TaoGetVariableBounds(s->tao, &ctx->lower, &ctx->upper));
  PetscCall(TaoComputeHessian(s->tao, Xt, H, Hpre));
  PetscCall(NMBandDestroy(&ctx->band));
  PetscCall(NMBandCreate(H, NULL, 0.0, &ctx->band));
  PetscCallMPI(MPI_Comm_rank(PetscObjectComm((PetscObject)H), &rank));
  if (rank == 0) PetscCall(NMBandFactor(ctx->band, PETSC_TRUE, NULL, &ctx->negative, &ctx->changed));
  ctx->shift = 0.0;
  ctx->scale = 0.0;
  if (rank == 0)
    for (PetscInt i = 0; i < ctx->band->N; i++) ctx->scale = PetscMax(ctx->scale, PetscAbsReal(ctx->band->a[i * (ctx->band->b + 1)]));
  PetscCallMPI(MPI_Bcast(&ctx->scale, 1, MPIU_REAL, 0, PetscObjectComm((PetscObject)H)));
  ctx->band->factored = PETSC_TRUE; /* the first solve factors again with the unknowns on a bound decoupled */
  PetscCall(PetscInfo(s->tao, "LMVM H0: the Hessian at the start, %" PetscInt_FMT " negative pivots, %" PetscInt_FMT " pivots made positive\n", ctx->negative, ctx->changed));
  PetscFunctionReturn(PETSC_SUCCESS);
}
