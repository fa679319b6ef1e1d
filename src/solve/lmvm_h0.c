/* BLMVM's (and LMVM's) initial Hessian H0 (-solve_lmvm_h0 hessian, the default): the
   exact Hessian at the start of each TAO run (and every NM_H0_REFRESH_ITS iterations,
   tao_setup.c), made positive definite, as the matrix the BFGS update starts from
   (TaoLMVMSetH0). The scalar scaling that PETSc starts from knows nothing of the stiff
   core and of the two fields' different scales: BLMVM then needs thousands of
   iterations where Newton needs tens (docs/benchmarks.md, "A fast BLMVM"). The Hessian
   is block tridiagonal, so its banded LDL^T (src/stability/band.c) costs O(n) to
   factor and O(n) per iteration to apply. Its pivots follow Gill and Murray's modified
   factorization, so H0 = H + E with E diagonal and non-negative: SPD even at a saddle
   (the flat start), and equal to H where H is safely positive definite; unknowns held
   on a bound are decoupled, and a shift keeps the steps short (h0_solve). */
#include "nemamorph/private/solveimpl.h"
#include "nemamorph/private/stabilityimpl.h"

const char *const NMLMVMH0Types[] = {"hessian", "scalar", "NMLMVMH0Type", "NM_LMVM_H0_", NULL};

/* The longest step (radians, in any angle) a solve with H0 may give; a longer one is
   shortened by a shift of H0 (Levenberg-Marquardt): near-singular directions of the
   Hessian (the two fields' nearly free modes) make the full quasi-Newton step
   arbitrarily long, and BLMVM's line search cannot shorten it enough. */
#define NM_H0_MAX_STEP 1.0

typedef struct {
  NMBand    band;            /* the Hessian at the last refresh, and its factors */
  Vec       x, lower, upper; /* TAO's iterate and bounds (borrowed) */
  Vec       held;            /* 1 where the iterate is on a bound, else 0 */
  PetscReal shift, scale;    /* the shift of H0 = H + shift I that keeps its steps short; the largest |H_ii| */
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
    if (refactored) PetscCall(PetscInfo(H0, "LMVM H0: factored with shift %g\n", (double)ctx->shift));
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
  NMTaoSolverRefreshH0 - assemble TAO's Hessian at TAO's iterate Xt as the initial
  Hessian, without a shift; the next solve factors it. Nothing without one. Collective.
*/
PetscErrorCode NMTaoSolverRefreshH0(NMTaoSolver *s, Vec Xt)
{
  H0Ctx *ctx;
  Mat    H, Hpre;

  PetscFunctionBeginUser;
  if (!s->h0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(MatShellGetContext(s->h0, &ctx));
  PetscCall(TaoGetHessian(s->tao, &H, &Hpre, NULL, NULL));
  PetscCall(TaoGetVariableBounds(s->tao, &ctx->lower, &ctx->upper));
  PetscCall(TaoComputeHessian(s->tao, Xt, H, Hpre));
  /* Hpre is the assembled matrix of every TaoSetHessian of the problem: the Hessian itself
     (Hpre = H), or the banded local part of the arclength gauge's MATSHELL Hessian */
  PetscCall(NMBandDestroy(&ctx->band));
  PetscCall(NMBandCreate(Hpre, NULL, 0.0, &ctx->band));
  PetscCall(MatGetDiagonal(Hpre, ctx->held)); /* work space until the next solve sets it */
  PetscCall(VecNorm(ctx->held, NORM_INFINITY, &ctx->scale));
  ctx->shift = 0.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}
