/* NMSolver: the options of a solve, of its starts and of its saddle check, read once
   (NMSolverSetFromOptions), and the TAO solvers it owns (tao_setup.c). */
#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/solveimpl.h"

/*
  NMSolverCreate - a solver with the default options (NMSolverSetFromOptions() reads
  the options database).

  Collective.

  Input:
. comm - the communicator of its options and messages (the problems it solves carry their own)

  Output:
. solver - the solver
*/
PetscErrorCode NMSolverCreate(MPI_Comm comm, NMSolver *solver)
{
  NMSolver s;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(PetscNew(&s));
  s->comm       = comm;
  s->bound_id   = -1;
  s->opt.polish = s->opt.check = s->opt.escape = s->opt.reduce = s->opt.reuse = PETSC_TRUE;
  s->opt.levels                                                               = 0;
  s->opt.lmvm_h0                                                              = NM_LMVM_H0_HESSIAN;
  PetscCall(NMStartOptionsSetDefaults(&s->starts));
  PetscCall(NMStabilityOptionsSetDefaults(&s->stability));
  s->stability.eps_prefix = "solve_saddle_";
  *solver                 = s;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The -solve_* options and -grid_sequence; the defaults are opt's values (NMSolverCreate). */
static PetscErrorCode read_solve_options(MPI_Comm comm, NMSolveOptions *opt)
{
  const char *text;

  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, NULL, "nemamorph solve", "");
  PetscCall(NMOptionHelp("-solve_polish", &text));
  PetscCall(PetscOptionsBool("-solve_polish", text, "", opt->polish, &opt->polish, NULL));
  PetscCall(NMOptionHelp("-solve_stability", &text));
  PetscCall(PetscOptionsBool("-solve_stability", text, "", opt->check, &opt->check, NULL));
  PetscCall(NMOptionHelp("-solve_escape_saddles", &text));
  PetscCall(PetscOptionsBool("-solve_escape_saddles", text, "", opt->escape, &opt->escape, NULL));
  PetscCall(NMOptionHelp("-solve_reduce_phase", &text));
  PetscCall(PetscOptionsBool("-solve_reduce_phase", text, "", opt->reduce, &opt->reduce, NULL));
  PetscCall(NMOptionHelp("-grid_sequence", &text));
  PetscCall(NMOptionsInt("-grid_sequence", text, "", opt->levels, &opt->levels, NULL));
  PetscCall(NMOptionHelp("-solve_reuse_tao", &text));
  PetscCall(PetscOptionsBool("-solve_reuse_tao", text, "", opt->reuse, &opt->reuse, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-tao_converged_reason", &opt->print_reason, NULL));
  PetscCall(NMOptionHelp("-solve_lmvm_h0", &text));
  PetscCall(PetscOptionsEnum("-solve_lmvm_h0", text, "", NMLMVMH0Types, (PetscEnum)opt->lmvm_h0, (PetscEnum *)&opt->lmvm_h0, NULL));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverSetFromOptions - read, once, the options of the starts (-starts,
  -start_phases, -start_amplitude), of the solve (-solve_*, -grid_sequence) and of
  the saddle check (-stability_*); with -help they are listed.

  Collective.
*/
PetscErrorCode NMSolverSetFromOptions(NMSolver solver)
{
  PetscFunctionBeginUser;
  PetscCall(NMStartOptionsFromOptions(solver->comm, &solver->starts));
  PetscCall(read_solve_options(solver->comm, &solver->opt));
  PetscCall(NMStabilityOptionsFromOptionsWithPrefix(solver->comm, "solve_saddle_", &solver->stability)); /* -solve_saddle_eps_type */
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The levels of -grid_sequence must fit the finest grid of the solve. */
PetscErrorCode NMSolverCheckGridSequence(NMSolver solver, NMProblem prob)
{
  const PetscInt  levels = solver->opt.levels;
  const NMParams *params;
  MPI_Comm        comm;
  PetscInt        k;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCall(NMProblemGetParams(prob, &params));
  PetscCall(NMProblemGetFEOrder(prob, &k));
  PetscCheck(levels >= 0, comm, PETSC_ERR_USER_INPUT, "Option -grid_sequence: the number of coarser levels must be >= 0 (got %" PetscInt_FMT ")", levels);
  PetscCheck(levels < 30 && params->n % (k << levels) == 0 && params->n >> levels >= 4, comm, PETSC_ERR_USER_INPUT,
             "Option -grid_sequence %" PetscInt_FMT ": n = %" PetscInt_FMT " must be divisible by 2^%" PetscInt_FMT " fe_order = %" PetscInt_FMT " (whole elements) with at least 4 cells on the coarsest grid", levels, params->n, levels, k << levels);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverSetUp - prepare the solver for prob: check -grid_sequence against its grid
  and create the TAO objects of both roles (reading their options, so that with -help
  they are listed and a bad one stops the run before any work).

  Collective.
*/
PetscErrorCode NMSolverSetUp(NMSolver solver, NMProblem prob)
{
  NMTaoSolver *s;

  PetscFunctionBeginUser;
  PetscCall(NMSolverBind(solver, prob));
  PetscCall(NMSolverCheckGridSequence(solver, prob));
  PetscCall(NMTaoSolverGet(solver, prob, NM_ROLE_PRIMARY, &s));
  PetscCall(NMTaoSolverGet(solver, prob, NM_ROLE_POLISH, &s));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverView - print the solver's options: solve, starts, saddle check.

  Collective on the viewer.
*/
PetscErrorCode NMSolverView(NMSolver solver, PetscViewer viewer)
{
  const NMSolveOptions *o = &solver->opt;

  PetscFunctionBeginUser;
  if (!viewer) viewer = PETSC_VIEWER_STDOUT_(solver->comm);
  PetscCall(PetscViewerASCIIPrintf(viewer, "NMSolver: polish %s, saddle check %s, escapes %s, reduced phase %s, reuse TAO %s, grid sequence %" PetscInt_FMT ", LMVM H0 %s\n", PetscBools[o->polish], PetscBools[o->check], PetscBools[o->escape],
                                   PetscBools[o->reduce], PetscBools[o->reuse], o->levels, NMLMVMH0Types[o->lmvm_h0]));
  PetscCall(PetscViewerASCIIPrintf(viewer, "  starts: %" PetscInt_FMT " profiles x %" PetscInt_FMT " phases, amplitude %g; saddle check marginal tolerance %g\n", solver->starts.nshapes, solver->starts.nphases, (double)solver->starts.amplitude,
                                   (double)solver->stability.marginal_tol));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverSetStabilityCheck - how the saddle check decides whether a converged state is
  a minimum: NM_CHECK_SPECTRUM (the default), by its lowest eigenvalue, lambda_min
  recorded for every state; NM_CHECK_INERTIA, by Sylvester's count of the eigenvalues
  below -marginal_tol (NMSpectrumCountBelow), the spectrum computed only for the states
  the count finds unstable (their lambda_min and unstable mode): a state it finds
  stable has lambda_min NaN (not computed). The sweep sets it from -sweep_check.

  Not collective.
*/
PetscErrorCode NMSolverSetStabilityCheck(NMSolver solver, NMStabilityCheck check)
{
  PetscFunctionBeginUser;
  solver->check = check;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverSetProgress - whether NMSolverSolve() prints one progress line per start on
  stderr (rank 0) once the solve has run longer than a second (docs/output.md,
  "Progress and -info"); off by default: `solve` turns it on unless -quiet, the
  sweep, which has its own progress, never does.

  Not collective.
*/
PetscErrorCode NMSolverSetProgress(NMSolver solver, PetscBool progress)
{
  PetscFunctionBeginUser;
  solver->progress = progress;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverSetInitialState - solve from the stored state st (copied; NULL or no nodes:
  none): the first start of NMSolverSolve(), and the only one unless -starts is given
  (then the starts of -starts follow it). Its name is the start's name.

  Not collective.
*/
PetscErrorCode NMSolverSetInitialState(NMSolver solver, const NMStoredState *st)
{
  PetscFunctionBeginUser;
  PetscCall(NMStoredStateDestroy(&solver->starts.stored));
  if (st) PetscCall(NMStoredStateCopy(st, &solver->starts.stored));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMSolverGetStabilityOptions - the -stability_* options the solver read. Not collective. */
PetscErrorCode NMSolverGetStabilityOptions(NMSolver solver, NMStabilityOptions *opt)
{
  PetscFunctionBeginUser;
  *opt = solver->stability;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMSolverDestroy - free the solver and its TAO objects. Collective. */
PetscErrorCode NMSolverDestroy(NMSolver *solver)
{
  PetscFunctionBeginUser;
  if (!*solver) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMSolverResetTao(*solver));
  PetscCall(NMStoredStateDestroy(&(*solver)->starts.stored));
  PetscCall(PetscFree((*solver)->modes));
  PetscCall(PetscFree(*solver));
  PetscFunctionReturn(PETSC_SUCCESS);
}
