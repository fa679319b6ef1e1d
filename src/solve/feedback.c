/* What a multi-start tells the user while it runs: a header before each start's TAO
   monitor output, and one progress line per start on stderr once the solve has run
   longer than NM_PROGRESS_AFTER seconds (docs/output.md, "Progress and -info"). */
#include <petsc/private/taoimpl.h>

#include "nemamorph/private/solveimpl.h"

/* A solve shorter than this prints no progress: short runs keep stderr empty. */
#define NM_PROGRESS_AFTER 1.0

/* The TAO monitors that print text on the PetscViewer of their context (NULL: TAO's
   stdout); a draw or a user's monitor has no text stream to head. */
static PetscBool is_text_monitor(PetscErrorCode (*monitor)(Tao, void *))
{
  PetscErrorCode (*const text[])(Tao, void *) = {TaoMonitorDefault, TaoDefaultSMonitor, TaoDefaultCMonitor, TaoDefaultGMonitor, TaoSolutionMonitor, TaoGradientMonitor, TaoStepDirectionMonitor, TaoResidualMonitor};

  for (size_t k = 0; k < sizeof(text) / sizeof(text[0]); k++)
    if (monitor == text[k]) return PETSC_TRUE;
  return PETSC_FALSE;
}

/* The stream of the first text monitor of a TAO, NULL when it has none. */
static PetscViewer monitor_viewer(Tao tao)
{
  for (PetscInt k = 0; k < tao->numbermonitors; k++) {
    if (!is_text_monitor(tao->monitor[k])) continue;
    if (tao->monitorcontext[k]) return (PetscViewer)tao->monitorcontext[k];
    return PETSC_VIEWER_STDOUT_(PetscObjectComm((PetscObject)tao));
  }
  return NULL;
}

/* The stream a start's header goes to: that of the primary TAO's text monitor on prob,
   else of any other TAO the solver holds (the polish, coarser grids); NULL when no TAO
   monitors in text, so that stdout stays the summary's alone. */
static PetscErrorCode header_viewer(NMSolver solver, NMProblem prob, PetscViewer *viewer)
{
  NMTaoSolver *primary;

  PetscFunctionBeginUser;
  PetscCall(NMTaoSolverGet(solver, prob, NM_ROLE_PRIMARY, &primary));
  *viewer = monitor_viewer(primary->tao);
  for (PetscInt k = 0; k < solver->ntao && !*viewer; k++)
    if (solver->tao[k]) *viewer = monitor_viewer(solver->tao[k]->tao);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMFeedbackBegin - prepare the feedback of a multi-start of nstarts starts (the
  clock starts now). Collective.
*/
PetscErrorCode NMFeedbackBegin(NMSolver solver, PetscInt nstarts, NMFeedback *fb)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(fb, sizeof(*fb)));
  fb->nstarts = nstarts;
  fb->enabled = solver->progress;
  if (fb->enabled) PetscCall(PetscCalloc1(nstarts, &fb->held));
  PetscCall(PetscTime(&fb->t0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMFeedbackStartBegin - before start s (0-based) named `name`: its header, "Start
  s+1/N: name", on the stream of the TAO monitor when one prints text. Collective.
*/
PetscErrorCode NMFeedbackStartBegin(NMSolver solver, NMProblem prob, NMFeedback *fb, PetscInt s, const char *name)
{
  PetscViewer viewer = NULL;

  PetscFunctionBeginUser;
  PetscCall(header_viewer(solver, prob, &viewer));
  if (viewer) PetscCall(PetscViewerASCIIPrintf(viewer, "Start %" PetscInt_FMT "/%" PetscInt_FMT ": %s\n", s + 1, fb->nstarts, name));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Print the held lines, then every later one at once. */
static PetscErrorCode flush_held(MPI_Comm comm, NMFeedback *fb)
{
  PetscFunctionBeginUser;
  for (; fb->nprinted < fb->nheld; fb->nprinted++) PetscCall(PetscFPrintf(comm, PETSC_STDERR, "%s\n", fb->held[fb->nprinted]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMFeedbackStartEnd - after start s: its progress line (energy, outcome, iterations,
  time). The lines are held until the solve has run NM_PROGRESS_AFTER seconds, then
  printed, so a solve that takes longer shows every start and a short one none.
  Rank 0 prints. Not collective.
*/
PetscErrorCode NMFeedbackStartEnd(NMSolver solver, NMFeedback *fb, PetscInt s, const NMMinimum *m)
{
  char      outcome[128];
  PetscReal now;

  PetscFunctionBeginUser;
  if (!fb->enabled) PetscFunctionReturn(PETSC_SUCCESS);
  if (m->converged) PetscCall(PetscSNPrintf(outcome, sizeof(outcome), "converged in %" PetscInt_FMT " iterations%s", m->iterations, m->polished ? " (Newton polish)" : ""));
  else PetscCall(PetscSNPrintf(outcome, sizeof(outcome), "not converged (%s) after %" PetscInt_FMT " iterations%s", TaoConvergedReasons[m->reason], m->iterations, m->polished ? " (Newton polish)" : ""));
  PetscCall(PetscSNPrintf(fb->held[fb->nheld++], sizeof(fb->held[0]), "nemamorph: start %" PetscInt_FMT "/%" PetscInt_FMT " (%s): F = %.10g, %s, %.2f s", s + 1, fb->nstarts, m->start, (double)m->energy, outcome, (double)m->solve_time));
  PetscCall(PetscTime(&now));
  if (fb->nprinted > 0 || now - fb->t0 > NM_PROGRESS_AFTER) PetscCall(flush_held(solver->comm, fb));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMFeedbackEnd - free what NMFeedbackBegin() allocated. Not collective. */
PetscErrorCode NMFeedbackEnd(NMFeedback *fb)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(fb->held));
  PetscFunctionReturn(PETSC_SUCCESS);
}
