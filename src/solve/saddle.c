/* Saddles: the lowest Hessian eigenvalue of each converged state (the saddle check),
   and the escapes from a saddle along its unstable mode. */
#include "nemamorph/private/solveimpl.h"

/* The lowest Hessian eigenvalue of a converged state and its mode (caller destroys it;
   NULL when none). With the inertia check (NMSolverSetStabilityCheck) a state without
   an eigenvalue below -marginal_tol is stable with lambda_min NaN and no mode; the
   spectrum is computed for the others only, which the count has found unstable. */
PetscErrorCode NMClassify(NMSolver solver, NMProblem prob, NMMinimum *m, Vec *mode)
{
  NMStabilityOptions opt = solver->stability;
  NMSpectrum         spec;

  PetscFunctionBeginUser;
  opt.nev = 1;
  *mode   = NULL;
  if (solver->check == NM_CHECK_INERTIA) {
    PetscInt below;
    PetscCall(NMSpectrumCountBelow(prob, m->X, &opt, -opt.marginal_tol, &below));
    if (below == 0) {
      m->lambda_min = NAN;
      m->stable     = PETSC_TRUE;
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  }
  PetscCall(NMSpectrumCompute(prob, m->X, &opt, &spec));
  m->lambda_min = spec.lambda_min;
  /* with the inertia check the count has decided: unstable */
  m->stable = (PetscBool)(solver->check != NM_CHECK_INERTIA && spec.verdict != NM_UNSTABLE);
  if (spec.nconv > 0) {
    PetscCall(VecDuplicate(spec.modes[0], mode));
    PetscCall(VecCopy(spec.modes[0], *mode));
  }
  /* a spectrum that did not converge proves nothing: the state stays a minimum
     candidate, but its label says so (lambda_min is NaN, null in JSON) */
  if (spec.verdict == NM_UNKNOWN) PetscCall(PetscStrlcat(m->state, " (stability unknown)", sizeof(m->state)));
  PetscCall(NMSpectrumDestroy(&spec));
  if (!m->stable) PetscCall(PetscStrlcat(m->state, " (saddle)", sizeof(m->state)));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Step from a saddle along its unstable mode (scaled to NM_ESCAPE_STEP rad in max norm),
   both ways, and minimize again; new stable states join the minima, new saddles the saddles. */
#define NM_ESCAPE_STEP 0.05

/*
  NMSaddleEscapeStart - the start X0 one step of NM_ESCAPE_STEP rad (max norm) from the
  saddle X along its unstable mode, forward (sign 1) or backward (-1); *ok is false
  (X0 untouched) when the mode is zero. Used by solve's escapes and the sweep's track mode.
*/
PetscErrorCode NMSaddleEscapeStart(Vec X, Vec mode, PetscInt sign, Vec X0, PetscBool *ok)
{
  PetscReal vmax;

  PetscFunctionBeginUser;
  PetscCall(VecNorm(mode, NORM_INFINITY, &vmax));
  *ok = (PetscBool)(vmax > 0.0);
  if (*ok) PetscCall(VecWAXPY(X0, sign * NM_ESCAPE_STEP / vmax, mode, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode escape_saddle(NMSolver solver, NMProblem prob, const NMMinimum *saddle, Vec mode, NMSolveResult *res)
{
  PetscFunctionBeginUser;
  for (PetscInt sign = 1; sign >= -1; sign -= 2) {
    NMMinimum m;
    Vec       next_mode;
    PetscBool kept, ok;

    PetscCall(PetscMemzero(&m, sizeof(m)));
    PetscCall(PetscSNPrintf(m.start, sizeof(m.start), "escape%c from %s", sign > 0 ? '+' : '-', saddle->start));
    PetscCall(VecDuplicate(saddle->X, &m.X));
    PetscCall(NMSaddleEscapeStart(saddle->X, mode, sign, m.X, &ok));
    if (!ok) {
      PetscCall(PetscInfo(NULL, "nemamorph: saddle of start %s: its unstable mode is zero, no escape\n", saddle->start));
      PetscCall(VecDestroy(&m.X));
      break;
    }
    PetscCall(PetscInfo(NULL, "nemamorph: saddle of start %s (energy %.12g, lambda_min %g): escaping along its unstable mode, %s\n", saddle->start, (double)saddle->energy, (double)saddle->lambda_min, sign > 0 ? "forward" : "backward"));
    PetscCall(NMReflectIntoBounds(prob, m.X));
    PetscCall(NMMinimize(solver, prob, &m));
    if (m.self_contact) res->nself_contact++;
    if (!m.converged) {
      PetscCall(PetscInfo(NULL, "nemamorph: %s: not converged (%s), listed with the failed starts\n", m.start, TaoConvergedReasons[m.reason]));
      res->failed[res->nfailed++] = m;
      continue;
    }
    PetscCall(NMClassify(solver, prob, &m, &next_mode));
    PetscCall(VecDestroy(&next_mode));
    PetscCall(PetscInfo(NULL, "nemamorph: %s: converged to a %s (energy %.12g)\n", m.start, m.stable ? "minimum" : "saddle", (double)m.energy));
    if (m.stable) PetscCall(NMKeepDistinct(res->minima, &res->nminima, &m, &kept));
    else PetscCall(NMKeepDistinct(res->saddles, &res->nsaddles, &m, &kept));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Classify every distinct converged state; saddles leave the minima, and (with
   escape) each of the first saddles is left along its unstable mode once. */
PetscErrorCode NMSeparateSaddles(NMSolver solver, NMProblem prob, NMSolveResult *res)
{
  PetscInt kept = 0, nfirst;
  Vec     *modes;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(res->nminima, &modes));
  for (PetscInt k = 0; k < res->nminima; k++) {
    NMMinimum *m = &res->minima[k];
    Vec        mode;
    PetscCall(NMClassify(solver, prob, m, &mode));
    if (m->stable) {
      res->minima[kept++] = *m;
      PetscCall(VecDestroy(&mode));
    } else {
      PetscCall(PetscInfo(NULL, "nemamorph: state of start %s is a saddle (lambda_min %g): listed apart from the minima%s\n", m->start, (double)m->lambda_min, solver->opt.escape && mode ? ", to be escaped from" : ""));
      modes[res->nsaddles]          = mode;
      res->saddles[res->nsaddles++] = *m;
    }
  }
  res->nminima = kept;
  nfirst       = res->nsaddles;
  for (PetscInt k = 0; k < nfirst; k++) {
    if (solver->opt.escape && modes[k]) PetscCall(escape_saddle(solver, prob, &res->saddles[k], modes[k], res));
    PetscCall(VecDestroy(&modes[k]));
  }
  PetscCall(PetscFree(modes));
  PetscFunctionReturn(PETSC_SUCCESS);
}
