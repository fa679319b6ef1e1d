/* The unknowns TAO iterates on. With a prescribed phase psi is fixed everywhere, so
   TAO sees only the n + 1 tangent angles phi: its vectors are the phi entries of the
   full (phi, psi) vector, its gradient their components of the full gradient, its
   Hessian the phi-phi block of the full Hessian. Every value still comes from the
   full-space energy of energy.c; this file only gathers and scatters. Otherwise TAO's
   space is the full vector (a copy, so that one TAO object serves every start). */
#include "nemamorph/private/problemimpl.h"

/*
  NMProblemTaoSpaceSetUp - choose TAO's space once: reduced (phi only) when the phase
  is prescribed and `reduce` is true, else the full vector. Later calls do nothing.
*/
PetscErrorCode NMProblemTaoSpaceSetUp(NMProblem prob, PetscBool reduce)
{
  PetscInt start, end;

  PetscFunctionBeginUser;
  if (prob->tao_space.setup) PetscFunctionReturn(PETSC_SUCCESS);
  prob->tao_space.setup = PETSC_TRUE;
  /* a MATSHELL Hessian (the arclength gauge) has no phi-phi block to extract: psi stays in TAO's space, fixed by equal bounds */
  prob->tao_space.reduced = (PetscBool)(reduce && prob->params.phase_mode == NM_PHASE_PRESCRIBED && !prob->hessian_pre);
  if (!prob->tao_space.reduced) {
    PetscCall(VecDuplicate(prob->lower, &prob->tao_space.x));
    PetscCall(PetscObjectReference((PetscObject)prob->lower));
    PetscCall(PetscObjectReference((PetscObject)prob->upper));
    PetscCall(PetscObjectReference((PetscObject)prob->hessian));
    prob->tao_space.lower   = prob->lower;
    prob->tao_space.upper   = prob->upper;
    prob->tao_space.hessian = prob->hessian;
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(VecGetOwnershipRange(prob->lower, &start, &end));
  PetscCall(ISCreateStride(prob->comm, (end - start) / 2, start, 2, &prob->tao_space.is));
  PetscCall(VecCreateMPI(prob->comm, (end - start) / 2, PETSC_DETERMINE, &prob->tao_space.x));
  PetscCall(VecDuplicate(prob->tao_space.x, &prob->tao_space.lower));
  PetscCall(VecDuplicate(prob->tao_space.x, &prob->tao_space.upper));
  PetscCall(VecStrideGather(prob->lower, 0, prob->tao_space.lower, INSERT_VALUES));
  PetscCall(VecStrideGather(prob->upper, 0, prob->tao_space.upper, INSERT_VALUES));
  PetscCall(VecDuplicate(prob->lower, &prob->tao_space.full_x));
  PetscCall(VecDuplicate(prob->lower, &prob->tao_space.full_g));
  /* psi of every full state TAO's callbacks see: the prescription (equal bounds) */
  PetscCall(VecCopy(prob->lower, prob->tao_space.full_x));
  PetscCall(MatCreateSubMatrix(prob->hessian, prob->tao_space.is, prob->tao_space.is, MAT_INITIAL_MATRIX, &prob->tao_space.hessian));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemToTao - TAO's unknowns Xt of the full state X. */
PetscErrorCode NMProblemToTao(NMProblem prob, Vec X, Vec Xt)
{
  PetscFunctionBeginUser;
  if (prob->tao_space.reduced) PetscCall(VecStrideGather(X, 0, Xt, INSERT_VALUES));
  else PetscCall(VecCopy(X, Xt));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemFromTao - the full state X of TAO's unknowns Xt (psi from the prescription). */
PetscErrorCode NMProblemFromTao(NMProblem prob, Vec Xt, Vec X)
{
  PetscFunctionBeginUser;
  if (prob->tao_space.reduced) {
    PetscCall(VecCopy(prob->lower, X));
    PetscCall(VecStrideScatter(Xt, 0, X, INSERT_VALUES));
  } else PetscCall(VecCopy(Xt, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode reduced_objective_gradient(Tao tao, Vec Xt, PetscReal *f, Vec Gt, void *ctx)
{
  NMProblem prob = (NMProblem)ctx;

  PetscFunctionBeginUser;
  (void)tao;
  PetscCall(VecStrideScatter(Xt, 0, prob->tao_space.full_x, INSERT_VALUES));
  PetscCall(NMProblemEnergy(prob, prob->tao_space.full_x, f, Gt ? prob->tao_space.full_g : NULL));
  if (Gt) PetscCall(VecStrideGather(prob->tao_space.full_g, 0, Gt, INSERT_VALUES));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode reduced_objective(Tao tao, Vec Xt, PetscReal *f, void *ctx)
{
  PetscFunctionBeginUser;
  PetscCall(reduced_objective_gradient(tao, Xt, f, NULL, ctx));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode reduced_hessian(Tao tao, Vec Xt, Mat H, Mat P, void *ctx)
{
  NMProblem prob = (NMProblem)ctx;

  PetscFunctionBeginUser;
  (void)tao;
  PetscCall(VecStrideScatter(Xt, 0, prob->tao_space.full_x, INSERT_VALUES));
  PetscCall(NMProblemHessian(prob, prob->tao_space.full_x, prob->hessian));
  PetscCall(MatCreateSubMatrix(prob->hessian, prob->tao_space.is, prob->tao_space.is, MAT_REUSE_MATRIX, &P));
  if (H != P) {
    PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemSetTaoSpaceCallbacks - objective, gradient, Hessian and bounds in TAO's space
  (NMProblemTaoSpaceSetUp first), and TAO's solution vector.
*/
PetscErrorCode NMProblemSetTaoSpaceCallbacks(NMProblem prob, Tao tao)
{
  PetscFunctionBeginUser;
  PetscCheck(prob->tao_space.setup, prob->comm, PETSC_ERR_ARG_WRONGSTATE, "NMProblemTaoSpaceSetUp() must be called before NMProblemSetTaoSpaceCallbacks()");
  PetscCall(TaoSetSolution(tao, prob->tao_space.x));
  if (!prob->tao_space.reduced) {
    PetscCall(NMProblemSetTaoCallbacks(prob, tao));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(TaoSetObjective(tao, reduced_objective, prob));
  PetscCall(TaoSetObjectiveAndGradient(tao, NULL, reduced_objective_gradient, prob));
  PetscCall(TaoSetHessian(tao, prob->tao_space.hessian, prob->tao_space.hessian, reduced_hessian, prob));
  PetscCall(TaoSetVariableBounds(tao, prob->tao_space.lower, prob->tao_space.upper));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemGradientFloor - the size below which the 2-norm of the discrete gradient at
  the full state X is rounding noise. Each unknown is stored to eps |x_j|, and that
  moves gradient component i by up to eps sum_j |H_ij| |x_j|; the floor is the 2-norm
  of these bounds with |x_j| <= max |x|: eps ||x||_inf (sum_i (sum_j |H_ij|)^2)^(1/2).
  With H ~ 1/h it grows like n^1.5: 1e-12 at n = 200, 1e-9 near n = 1e5 (docs/model.md,
  "Stopping"). With `assemble` the Hessian is assembled at X into prob->hessian (work
  space); without, the row sums are those of the Hessian it holds (assembled at a
  nearby state, e.g. by TAO's last Newton step: an estimate needs no more). With a
  MATSHELL Hessian (the arclength gauge) the rows are those of its banded
  preconditioner: the local part, which carries the 1/h growth the floor is about.
*/
PetscErrorCode NMProblemGradientFloor(NMProblem prob, Vec X, PetscBool assemble, PetscReal *gradient_floor)
{
  const Mat rows = prob->hessian_pre ? prob->hessian_pre : prob->hessian;
  PetscInt  start, end;
  PetscReal local = 0.0, sum, xmax;

  PetscFunctionBeginUser;
  if (assemble) PetscCall(NMProblemHessian(prob, X, prob->hessian));
  PetscCall(MatGetOwnershipRange(rows, &start, &end));
  for (PetscInt i = start; i < end; i++) {
    const PetscScalar *v;
    PetscInt           ncols;
    PetscReal          row = 0.0;
    PetscCall(MatGetRow(rows, i, &ncols, NULL, &v));
    for (PetscInt k = 0; k < ncols; k++) row += PetscAbsScalar(v[k]);
    PetscCall(MatRestoreRow(rows, i, &ncols, NULL, &v));
    local += row * row;
  }
  PetscCall(MPIU_Allreduce(&local, &sum, 1, MPIU_REAL, MPIU_SUM, prob->comm));
  PetscCall(VecNorm(X, NORM_INFINITY, &xmax));
  *gradient_floor = PETSC_MACHINE_EPSILON * PetscMax(xmax, 1.0) * PetscSqrtReal(sum);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemGetTaoSolution - TAO's solution vector in TAO's space (NMProblemTaoSpaceSetUp
  first; owned by the problem).

  Not collective.
*/
PetscErrorCode NMProblemGetTaoSolution(NMProblem prob, Vec *Xt)
{
  PetscFunctionBeginUser;
  PetscCheck(prob->tao_space.setup, prob->comm, PETSC_ERR_ARG_WRONGSTATE, "NMProblemTaoSpaceSetUp() must be called before NMProblemGetTaoSolution()");
  *Xt = prob->tao_space.x;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemTaoGradientFloor - NMProblemGradientFloor() at TAO's iterate Xt (in TAO's
  space): at the full state it stands for.

  Collective.
*/
PetscErrorCode NMProblemTaoGradientFloor(NMProblem prob, Vec Xt, PetscBool assemble, PetscReal *gradient_floor)
{
  Vec X = Xt;

  PetscFunctionBeginUser;
  if (prob->tao_space.reduced) {
    PetscCall(NMProblemFromTao(prob, Xt, prob->tao_space.full_x));
    X = prob->tao_space.full_x;
  }
  PetscCall(NMProblemGradientFloor(prob, X, assemble, gradient_floor));
  PetscFunctionReturn(PETSC_SUCCESS);
}
