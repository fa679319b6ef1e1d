/* Richardson extrapolation in the grid (-solve_richardson): the answer of a solve at n
   cells solved again on 2n cells from its interpolation (grid sequencing, so the same
   state), and E_inf ~ E_2n + (E_2n - E_n) / (2^p - 1) with p the scheme's order
   (NMProblemGetConvergenceOrder); the same formula serves the threshold's critical
   values (src/cli/threshold.c). docs/output.md and docs/validation.md define the
   outputs. */
#include <string.h>

#include "nemamorph/private/paramsimpl.h"
#include "nemamorph/private/solveimpl.h"

/*
  NMRichardsonExtrapolate - Richardson's extrapolation of a quantity computed on n and
  2n cells with an error C n^-order: extrapolated = fine + (fine - coarse) / (2^order - 1),
  and the estimate of the fine value's error, estimate = fine - extrapolated
  = (coarse - fine) / (2^order - 1) (signed: fine - exact ~ estimate). Not collective.
*/
PetscErrorCode NMRichardsonExtrapolate(PetscReal coarse, PetscReal fine, PetscInt order, PetscReal *extrapolated, PetscReal *estimate)
{
  PetscReal factor;

  PetscFunctionBeginUser;
  PetscCheck(order >= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Richardson extrapolation needs an order >= 1 (got %" PetscInt_FMT ")", order);
  factor        = PetscPowRealInt(2.0, order) - 1.0;
  *extrapolated = fine + (fine - coarse) / factor;
  *estimate     = fine - *extrapolated;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMRichardsonCheckParams - the scene on the finest grid of the extrapolation (2n cells,
  4n with -solve_richardson_observed_order: levels 2 or 3) must be admissible too (-n
  small enough, and that grid within this machine's memory): a one-line error naming
  the option otherwise, before any work. Collective.
*/
PetscErrorCode NMRichardsonCheckParams(MPI_Comm comm, const NMParams *params, PetscInt levels)
{
  NMParams       fine = *params;
  PetscErrorCode ierr;
  char          *specific = NULL;

  PetscFunctionBeginUser;
  PetscCheck(levels == 2 || levels == 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "Richardson extrapolation uses 2 or 3 grids (got %" PetscInt_FMT ")", levels);
  fine.n = (levels == 3 ? 4 : 2) * params->n;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  ierr = NMParamsValidate(comm, &fine);
  if (!ierr) ierr = NMParamsCheckMemory(comm, &fine);
  PetscCall(PetscPopErrorHandler());
  if (ierr) PetscCall(PetscErrorMessage(ierr, NULL, &specific));
  PetscCheck(!ierr, comm, PETSC_ERR_USER_INPUT, "Option %s solves on %s = %" PetscInt_FMT " cells too, which is not possible here (%s): use a smaller -n", levels == 3 ? "-solve_richardson_observed_order" : "-solve_richardson",
             levels == 3 ? "4n" : "2n", fine.n, specific ? specific : "the grid is not admissible");
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Whether a field presses on a bound over part of the membrane: among its free nodes
   (lower < upper), some but not all lie within NM_RICHARDSON_BOUND_ATOL of a bound. A
   field on its bound everywhere (psi = 0 of an aster) or nowhere has no contact edge. */
static PetscErrorCode partial_contact(NMProblem prob, Vec X, PetscBool partial[2])
{
  const NMNode *x, *lo, *up;
  Vec           lower, upper;
  PetscInt      xs, xm, count[4] = {0, 0, 0, 0}; /* free and on-bound nodes of phi, then psi */
  DM            da;
  MPI_Comm      comm;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(NMProblemGetBounds(prob, &lower, &upper));
  PetscCall(DMDAGetCorners(da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArrayRead(da, X, &x));
  PetscCall(DMDAVecGetArrayRead(da, lower, &lo));
  PetscCall(DMDAVecGetArrayRead(da, upper, &up));
  for (PetscInt i = xs; i < xs + xm; i++) {
    const PetscReal v[2] = {PetscRealPart(x[i].phi), PetscRealPart(x[i].psi)}, l[2] = {PetscRealPart(lo[i].phi), PetscRealPart(lo[i].psi)}, u[2] = {PetscRealPart(up[i].phi), PetscRealPart(up[i].psi)};
    for (PetscInt f = 0; f < 2; f++) {
      if (l[f] >= u[f]) continue; /* a fixed value */
      count[2 * f]++;
      if (v[f] - l[f] <= NM_RICHARDSON_BOUND_ATOL || u[f] - v[f] <= NM_RICHARDSON_BOUND_ATOL) count[2 * f + 1]++;
    }
  }
  PetscCall(DMDAVecRestoreArrayRead(da, X, &x));
  PetscCall(DMDAVecRestoreArrayRead(da, lower, &lo));
  PetscCall(DMDAVecRestoreArrayRead(da, upper, &up));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, count, 4, MPIU_INT, MPI_SUM, comm));
  for (PetscInt f = 0; f < 2; f++) partial[f] = (PetscBool)(count[2 * f + 1] > 0 && count[2 * f + 1] < count[2 * f]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The state Xc of prob interpolated to 2n cells (a new problem *fine) and minimized
   there from it (one start, the solver's options); *change is the max nodal change. */
static PetscErrorCode refine_and_solve(NMSolver solver, NMProblem prob, Vec Xc, NMProblem *fine, NMMinimum *m, PetscReal *change)
{
  Vec X0, D;
  DM  da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemCreateRefined(prob, fine));
  PetscCall(NMProblemGetDM(*fine, &da));
  PetscCall(DMCreateGlobalVector(da, &X0));
  PetscCall(NMProblemInterpolateToRefined(prob, *fine, Xc, X0));
  PetscCall(NMProblemProject(*fine, X0));
  PetscCall(NMSolverSolveFromState(solver, *fine, X0, "the coarser grid's state, interpolated", m));
  PetscCall(VecDuplicate(X0, &D));
  PetscCall(VecWAXPY(D, -1.0, X0, m->X));
  PetscCall(VecNorm(D, NORM_INFINITY, change));
  PetscCall(VecDestroy(&D));
  PetscCall(VecDestroy(&X0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Whether m (on the finer grid) is the same state as the coarse one it started from. */
static PetscBool same_state(const NMMinimum *coarse, const NMMinimum *m, PetscReal change)
{
  return (PetscBool)(m->converged && m->stable && change <= NM_RICHARDSON_FIELD_ATOL && !strcmp(coarse->state, m->state));
}

/* Why the extrapolation cannot be trusted, or "" (and the same_state, on_bound flags);
   f4: the contact flags of the 4n state (levels 3), merged with those of 2n. */
static PetscErrorCode assess(NMProblem prob, NMProblem fine, const NMMinimum *coarse, const PetscBool f4[2], NMRichardson *r)
{
  PetscBool c[2], f[2];

  PetscFunctionBeginUser;
  PetscCall(partial_contact(prob, coarse->X, c));
  PetscCall(partial_contact(fine, r->fine.X, f));
  f[0]          = (PetscBool)(f[0] || f4[0] || (r->levels == 3 && r->fine4.gauge_limited));
  f[1]          = (PetscBool)(f[1] || f4[1]);
  r->same_state = same_state(coarse, &r->fine, r->field_change);
  r->on_bound   = (PetscBool)(coarse->gauge_limited || r->fine.gauge_limited || c[0] || f[0] || c[1] || f[1]);
  r->trusted    = (PetscBool)(r->same_state && !r->on_bound);
  if (!r->fine.converged) PetscCall(PetscSNPrintf(r->remark, sizeof(r->remark), "the solve on 2n cells did not converge (TAO reason %s)", TaoConvergedReasons[r->fine.reason]));
  else if (!r->fine.stable) PetscCall(PetscSNPrintf(r->remark, sizeof(r->remark), "the solve on 2n cells ended on a saddle (lambda_min %.3e), not the answer's minimum", (double)r->fine.lambda_min));
  else if (!r->same_state)
    PetscCall(PetscSNPrintf(r->remark, sizeof(r->remark), "the solve on 2n cells found another state (%s on n cells, %s on 2n; the fields moved by %.3g rad from the interpolated answer, at most %g allowed)", coarse->state, r->fine.state,
                            (double)r->field_change, (double)NM_RICHARDSON_FIELD_ATOL));
  else if (coarse->gauge_limited || r->fine.gauge_limited || c[0] || f[0])
    PetscCall(PetscSNPrintf(r->remark, sizeof(r->remark), "the answer presses on the gauge bound |phi| <= pi/2 - gauge_margin: the error is not O(n^-%" PetscInt_FMT ")", r->order));
  else if (r->on_bound) PetscCall(PetscSNPrintf(r->remark, sizeof(r->remark), "psi lies on its bound 0 or pi/2 over part of the membrane (a contact edge the grid resolves to O(1/n)): the error is not O(n^-%" PetscInt_FMT ")", r->order));
  if (r->trusted && r->levels == 3) {
    if (!r->fine4.converged) PetscCall(PetscSNPrintf(r->remark, sizeof(r->remark), "the solve on 4n cells did not converge (TAO reason %s)", TaoConvergedReasons[r->fine4.reason]));
    else if (!same_state(&r->fine, &r->fine4, r->field_change_4n)) PetscCall(PetscSNPrintf(r->remark, sizeof(r->remark), "the solve on 4n cells found another state (%s; the fields moved by %.3g rad)", r->fine4.state, (double)r->field_change_4n));
    else if (!(PetscAbsReal(r->observed_order - r->order) <= NM_RICHARDSON_ORDER_TOL))
      PetscCall(
          PetscSNPrintf(r->remark, sizeof(r->remark), "the observed order %.3g (n, 2n, 4n) is not %" PetscInt_FMT " +- %g: the error is not yet C n^-%" PetscInt_FMT, (double)r->observed_order, r->order, (double)NM_RICHARDSON_ORDER_TOL, r->order));
    r->trusted = (PetscBool)!r->remark[0];
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverSolveRichardson - Richardson extrapolation of the answer of res (the lowest
  converged minimum, from NMSolverSolve() on prob): interpolate it to 2n cells
  (NMProblemCreateRefined), minimize there from it with the solver's options (one
  start), check that it is the same state, and fill res->richardson: E_n, E_2n, the
  extrapolated energy and the error estimate of E_2n (NMRichardsonExtrapolate with the
  order of NMProblemGetConvergenceOrder), and whether they can be trusted. With levels
  3 (-solve_richardson_observed_order) the 2n state is solved again on 4n cells and the
  observed order log2((E_n - E_2n)/(E_2n - E_4n)) must lie within
  NM_RICHARDSON_ORDER_TOL of the order; the extrapolation is still that of n and 2n.

  Collective. NMSolveResultDestroy() frees the state at 2n.
*/
PetscErrorCode NMSolverSolveRichardson(NMSolver solver, NMProblem prob, PetscInt levels, NMSolveResult *res)
{
  NMRichardson    *r      = &res->richardson;
  const NMMinimum *answer = res->nminima > 0 ? &res->minima[0] : NULL;
  const NMParams  *params;
  NMProblem        fine;
  PetscBool        f4[2] = {PETSC_FALSE, PETSC_FALSE};

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &params));
  PetscCall(PetscMemzero(r, sizeof(*r)));
  PetscCheck(levels == 2 || levels == 3, solver->comm, PETSC_ERR_ARG_OUTOFRANGE, "NMSolverSolveRichardson uses 2 or 3 grids (got %" PetscInt_FMT ")", levels);
  r->computed        = PETSC_TRUE;
  r->levels          = levels;
  r->n               = params->n;
  r->n_fine          = 2 * params->n;
  r->energy          = answer ? answer->energy : NAN;
  r->energy_fine     = NAN;
  r->extrapolated    = NAN;
  r->error_estimate  = NAN;
  r->field_change    = NAN;
  r->energy_4n       = NAN;
  r->observed_order  = NAN;
  r->field_change_4n = NAN;
  PetscCall(NMProblemGetConvergenceOrder(prob, &r->order));
  if (!answer) {
    PetscCall(PetscStrncpy(r->remark, "no converged minimum on n cells: nothing to extrapolate", sizeof(r->remark)));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(refine_and_solve(solver, prob, answer->X, &fine, &r->fine, &r->field_change));
  r->energy_fine = r->fine.energy;
  PetscCall(NMRichardsonExtrapolate(r->energy, r->energy_fine, r->order, &r->extrapolated, &r->error_estimate));
  if (levels == 3) {
    NMProblem fine4;
    PetscCall(refine_and_solve(solver, fine, r->fine.X, &fine4, &r->fine4, &r->field_change_4n));
    r->energy_4n = r->fine4.energy;
    if ((r->energy - r->energy_fine) / (r->energy_fine - r->energy_4n) > 0.0) r->observed_order = PetscLog2Real((r->energy - r->energy_fine) / (r->energy_fine - r->energy_4n));
    PetscCall(partial_contact(fine4, r->fine4.X, f4));
    PetscCall(NMSolverResetTao(solver));
    PetscCall(VecDestroy(&r->fine4.X));
    PetscCall(NMProblemDestroy(&fine4));
  }
  PetscCall(assess(prob, fine, answer, f4, r));
  /* the TAO objects serve the fine problem: free them before it */
  PetscCall(NMSolverResetTao(solver));
  PetscCall(NMProblemDestroy(&fine));
  PetscFunctionReturn(PETSC_SUCCESS);
}
