/* The angular modes of solved minima (-stability_modes in solve and sweep): each
   converged minimum inside the Monge gauge gets the lowest eigenvalue over every block
   of every requested m, its m and the verdict (docs/stability.md, "Angular modes in
   solve and sweep"). */
#include <stdlib.h>

#include "nemamorph/private/solveimpl.h"

/*
  NMSolverSetModes - compute the mode spectrum (NMModeSpectrumCompute) of every distinct
  minimum of NMSolverSolve() at the angular modes given (nmodes 0: none, the default),
  with the core model `core`. The modes are copied.

  Not collective.
*/
PetscErrorCode NMSolverSetModes(NMSolver solver, PetscInt nmodes, const PetscInt modes[], NMCoreModel core)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(solver->modes));
  solver->nmodes = nmodes;
  solver->core   = core;
  if (nmodes > 0) {
    PetscCall(PetscMalloc1(nmodes, &solver->modes));
    PetscCall(PetscArraycpy(solver->modes, modes, nmodes));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMModesCheckProblem - what the mode spectrum of a solved state needs of the
  discretization, refused with one line before any solve: -fe_order 1, and -grid log
  when some m >= 1 is asked for.

  Collective.
*/
PetscErrorCode NMModesCheckProblem(NMProblem prob, PetscInt nmodes, const PetscInt modes[])
{
  const NMParams *params;
  PetscInt        order, highest = 0;
  MPI_Comm        comm;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCall(NMProblemGetParams(prob, &params));
  PetscCall(NMProblemGetFEOrder(prob, &order));
  for (PetscInt k = 0; k < nmodes; k++) highest = PetscMax(highest, modes[k]);
  PetscCheck(order == 1, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes is implemented for -fe_order 1 only (got -fe_order %" PetscInt_FMT ")", order);
  PetscCheck(highest == 0 || params->grid == NM_GRID_LOG, comm, PETSC_ERR_USER_INPUT, "Option -stability_modes: the modes m >= 1 need -grid log (got -grid %s)", NMGridTypes[params->grid]);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The lowest eigenvalue over every block of a mode spectrum and its m (NaN, -1: none). */
static void lowest_mode(const NMModeSpectrum *ms, PetscReal *lambda, PetscInt *m)
{
  *lambda = NAN;
  *m      = -1;
  for (PetscInt b = 0; b < ms->nblocks; b++) {
    const NMModeBlock *blk = &ms->blocks[b];
    if (blk->nconv < 1) continue;
    if (*m < 0 || blk->eigenvalues[0] < *lambda) {
      *lambda = blk->eigenvalues[0];
      *m      = blk->m;
    }
  }
}

/*
  NMMinimumCheckModes - the angular modes of the state m->X: modes_verdict,
  modes_lambda_min, modes_m_min; stable becomes false when a requested m is unstable.
  A state that did not converge or is gauge-limited is no stationary point of the
  energy, so its verdict is unknown with the reason in modes_remark (docs/stability.md,
  phase 2).

  Collective on the problem's communicator.
*/
PetscErrorCode NMMinimumCheckModes(NMProblem prob, const NMStabilityOptions *opt, PetscInt nmodes, const PetscInt modes[], NMCoreModel core, NMMinimum *m)
{
  NMModeSpectrum ms;

  PetscFunctionBeginUser;
  m->modes_checked    = PETSC_TRUE;
  m->modes_verdict    = NM_UNKNOWN;
  m->modes_lambda_min = NAN;
  m->modes_m_min      = -1;
  m->modes_remark[0]  = '\0';
  if (!m->converged || m->gauge_limited) {
    PetscCall(PetscStrncpy(m->modes_remark, m->converged ? "gauge-limited: not a stationary state" : "not converged: not a stationary state", sizeof(m->modes_remark)));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(NMModeSpectrumCompute(prob, m->X, opt, nmodes, modes, core, &ms));
  lowest_mode(&ms, &m->modes_lambda_min, &m->modes_m_min);
  m->modes_verdict = ms.verdict;
  if (!ms.converged) PetscCall(PetscStrncpy(m->modes_remark, "an eigen-solve of a mode did not converge", sizeof(m->modes_remark)));
  if (ms.verdict == NM_UNSTABLE) m->stable = PETSC_FALSE;
  PetscCall(NMModeSpectrumDestroy(&ms));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Modes-stable minima first, each group by energy: the answer (minima[0]) is the
   lowest minimum that no requested m destabilizes, if there is one. */
static int compare_modes_then_energy(const void *a, const void *b)
{
  const NMMinimum *ma = (const NMMinimum *)a, *mb = (const NMMinimum *)b;
  const int        ua = ma->modes_verdict == NM_UNSTABLE, ub = mb->modes_verdict == NM_UNSTABLE;
  if (ua != ub) return ua - ub;
  return (ma->energy > mb->energy) - (ma->energy < mb->energy);
}

/* NMSolverSetModes: the mode spectrum of every distinct minimum (they stay minima of
   the axisymmetric problem, so they stay listed), then the order above. */
PetscErrorCode NMCheckMinimaModes(NMSolver solver, NMProblem prob, NMSolveResult *res)
{
  PetscFunctionBeginUser;
  if (solver->nmodes == 0) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt k = 0; k < res->nminima; k++) {
    NMMinimum *m = &res->minima[k];
    PetscCall(NMMinimumCheckModes(prob, &solver->stability, solver->nmodes, solver->modes, solver->core, m));
    PetscCall(PetscInfo(NULL, "nemamorph: minimum of start %s: angular modes %s, lowest eigenvalue %g at m = %" PetscInt_FMT "\n", m->start, NMVerdicts[m->modes_verdict], (double)m->modes_lambda_min, m->modes_m_min));
  }
  qsort(res->minima, (size_t)res->nminima, sizeof(NMMinimum), compare_modes_then_energy);
  PetscFunctionReturn(PETSC_SUCCESS);
}
