/* Multi-start minimization: one TAO solve per documented start, then the distinct
   converged minima sorted by energy. */
#include "nemamorph/private/solve.h"
#include "nemamorph/stability.h"

/* Two converged states are the same minimum when their energies agree to this
   relative tolerance and their nodal fields to this absolute one (radians). */
#define NM_SAME_ENERGY_RTOL 1e-7
#define NM_SAME_FIELD_ATOL  1e-3

/* Stagnation: a first-order method whose energy has not decreased by more than a few
   rounding errors for this many iterations has reached the floor that double
   precision sets for a line search on F (docs/model.md, "Solvers"). */
#define NM_STALL_ITS 50

typedef struct {
  PetscReal best_energy;
  PetscInt  best_it;
} NMStall;

static PetscErrorCode convergence_test(Tao tao, void *ctx)
{
  NMStall           *stall = (NMStall *)ctx;
  TaoConvergedReason reason;
  PetscInt           its;
  PetscReal          f;

  PetscFunctionBeginUser;
  PetscCall(TaoDefaultConvergenceTest(tao, NULL));
  PetscCall(TaoGetConvergedReason(tao, &reason));
  if (reason != TAO_CONTINUE_ITERATING) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(TaoGetSolutionStatus(tao, &its, &f, NULL, NULL, NULL, NULL));
  if (its == 0 || f < stall->best_energy - 100 * PETSC_MACHINE_EPSILON * PetscAbsReal(f)) {
    stall->best_energy = f;
    stall->best_it     = its;
  } else if (its - stall->best_it >= NM_STALL_ITS) PetscCall(TaoSetConvergedReason(tao, TAO_DIVERGED_USER));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Newton types solve with the exact, block-tridiagonal Hessian: a direct factorization
   (LU; MUMPS on several ranks) is O(n) there, where TAO's default LMVM preconditioner
   needs a growing number of Krylov iterations (docs/benchmarks.md). Kept unless the
   user chose a preconditioner (-tao_bnk_pc_type, -tao_nls_pc_type, ...). */
static PetscErrorCode default_newton_solver(Tao tao, const char *prefix)
{
  static const char *const newton[] = {TAOBNLS, TAOBNTR, TAOBNTL, TAONLS, TAONTR, TAONTL};
  PetscBool                is_newton = PETSC_FALSE, user_pc;
  const char              *kspprefix;
  char                     option[256];
  TaoType                  type;
  KSP                      ksp;
  PC                       pc;
  PetscMPIInt              size;

  PetscFunctionBeginUser;
  (void)prefix;
  PetscCall(TaoGetType(tao, &type));
  for (size_t k = 0; k < sizeof(newton) / sizeof(newton[0]) && !is_newton; k++) PetscCall(PetscStrcmp(type, newton[k], &is_newton));
  if (!is_newton) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(TaoGetKSP(tao, &ksp));
  if (!ksp) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(KSPGetOptionsPrefix(ksp, &kspprefix));
  PetscCall(PetscSNPrintf(option, sizeof(option), "-%spc_type", kspprefix ? kspprefix : ""));
  PetscCall(PetscOptionsHasName(NULL, NULL, option, &user_pc));
  if (user_pc) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCLU));
  PetscCallMPI(MPI_Comm_size(PetscObjectComm((PetscObject)tao), &size));
  if (size > 1) PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode create_tao(NMProblem prob, Vec X, const char *prefix, TaoType type, NMStall *stall, Tao *tao)
{
  PetscFunctionBeginUser;
  PetscCall(TaoCreate(prob->comm, tao));
  PetscCall(TaoSetOptionsPrefix(*tao, prefix));
  PetscCall(TaoSetType(*tao, type));
  if (stall) PetscCall(TaoSetConvergenceTest(*tao, convergence_test, stall));
  PetscCall(TaoSetSolution(*tao, X));
  PetscCall(NMProblemSetTaoCallbacks(prob, *tao));
  PetscCall(TaoSetTolerances(*tao, 1e-9, 0.0, 0.0));
  PetscCall(TaoSetMaximumIterations(*tao, 10000));
  PetscCall(TaoSetMaximumFunctionEvaluations(*tao, 100000));
  PetscCall(TaoSetFromOptions(*tao));
  PetscCall(default_newton_solver(*tao, prefix));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* With the reflection symmetry, report the branch with zeta(0) >= 0. */
static PetscErrorCode choose_branch(NMProblem prob, Vec X, NMProfile *prof)
{
  PetscInt xs, xm;
  NMNode  *x;

  PetscFunctionBeginUser;
  if (!NMParamsReflectionSymmetric(&prob->params) || prof->apex_height >= 0.0) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) x[i].phi = -x[i].phi;
  PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
  PetscCall(NMProfileDestroy(prof));
  PetscCall(NMProfileCompute(prob, X, prof));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Minimize from X with the TAO of the given prefix; add its iterations and time to m. */
static PetscErrorCode run_tao(NMProblem prob, const char *prefix, TaoType type, NMMinimum *m)
{
  Tao       tao;
  NMStall   stall = {PETSC_MAX_REAL, 0};
  PetscInt  its;
  PetscReal t0, t1;

  PetscFunctionBeginUser;
  PetscCall(create_tao(prob, m->X, prefix, type, &stall, &tao));
  PetscCall(PetscTime(&t0));
  PetscCall(TaoSolve(tao));
  PetscCall(PetscTime(&t1));
  PetscCall(TaoGetSolutionStatus(tao, &its, &m->energy, &m->gnorm, NULL, NULL, &m->reason));
  PetscCall(TaoDestroy(&tao));
  m->iterations += its;
  m->solve_time += t1 - t0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode solve_one(NMProblem prob, const NMStart *start, PetscBool polish, NMMinimum *m)
{
  NMProfile prof;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(m, sizeof(*m)));
  m->lambda_min = NAN;
  m->stable     = PETSC_TRUE;
  PetscCall(NMStartName(start, m->start, sizeof(m->start)));
  PetscCall(DMCreateGlobalVector(prob->da, &m->X));
  PetscCall(NMStartFill(prob, start, m->X));
  PetscCall(run_tao(prob, NULL, TAOBLMVM, m));
  m->primary_reason = m->reason;
  if (m->reason <= 0 && polish) {
    /* a first-order method stalls where F's rounding hides further decrease: finish with Newton */
    PetscCall(run_tao(prob, "polish_", TAOBNLS, m));
    m->polished = PETSC_TRUE;
  }
  m->converged = (PetscBool)(m->reason > 0);
  PetscCall(NMProfileCompute(prob, m->X, &prof));
  PetscCall(choose_branch(prob, m->X, &prof));
  PetscCall(NMProblemEnergy(prob, m->X, &m->energy, NULL));
  m->apex_height   = prof.apex_height;
  m->psi_center    = prof.psi_center;
  m->psi_edge      = prof.psi_edge;
  m->phi_core      = prof.phi_core;
  m->max_abs_phi   = prof.max_abs_phi;
  m->gauge_limited = (PetscBool)(prof.max_abs_phi >= NMParamsPhiBound(&prob->params) - 1e-8);
  PetscCall(NMLabelState(&prof, m->state, sizeof(m->state)));
  PetscCall(NMProfileDestroy(&prof));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode same_minimum(const NMMinimum *a, const NMMinimum *b, PetscBool *same)
{
  Vec       diff;
  PetscReal dist;

  PetscFunctionBeginUser;
  *same = PETSC_FALSE;
  if (PetscAbsReal(a->energy - b->energy) > NM_SAME_ENERGY_RTOL * PetscMax(1.0, PetscAbsReal(a->energy))) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(VecDuplicate(a->X, &diff));
  PetscCall(VecWAXPY(diff, -1.0, a->X, b->X));
  PetscCall(VecNorm(diff, NORM_INFINITY, &dist));
  PetscCall(VecDestroy(&diff));
  *same = (PetscBool)(dist <= NM_SAME_FIELD_ATOL);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static int compare_energy(const void *a, const void *b)
{
  const PetscReal ea = ((const NMMinimum *)a)->energy, eb = ((const NMMinimum *)b)->energy;
  return (ea > eb) - (ea < eb);
}

/* Keep m if it is new; otherwise free it. */
static PetscErrorCode keep_distinct(NMSolveResult *res, NMMinimum *m)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < res->nminima; k++) {
    PetscBool same;
    PetscCall(same_minimum(&res->minima[k], m, &same));
    if (same) {
      PetscCall(VecDestroy(&m->X));
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  }
  res->minima[res->nminima++] = *m;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode solve_options(NMProblem prob, PetscBool *polish, PetscBool *check)
{
  PetscFunctionBeginUser;
  *polish = PETSC_TRUE;
  *check  = PETSC_TRUE;
  PetscOptionsBegin(prob->comm, NULL, "nemamorph solve", "");
  PetscCall(PetscOptionsBool("-solve_polish", "When a start's TAO stops unconverged, finish it with Newton (bnls, options prefix -polish_)", "", *polish, polish, NULL));
  PetscCall(PetscOptionsBool("-solve_stability", "Check each converged state's lowest Hessian eigenvalue and list saddles apart from the minima", "", *check, check, NULL));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The lowest Hessian eigenvalue of every distinct converged state; those with a
   negative one are saddles and leave the list of minima. */
static PetscErrorCode separate_saddles(NMProblem prob, NMSolveResult *res)
{
  NMStabilityOptions opt;
  PetscInt           kept = 0;

  PetscFunctionBeginUser;
  PetscCall(NMStabilityOptionsFromOptions(prob->comm, &opt));
  opt.nev = 1;
  for (PetscInt k = 0; k < res->nminima; k++) {
    NMMinimum *m = &res->minima[k];
    NMSpectrum spec;
    PetscCall(NMSpectrumCompute(prob, m->X, &opt, &spec));
    m->lambda_min = spec.lambda_min;
    m->stable     = (PetscBool)(spec.verdict != NM_UNSTABLE);
    PetscCall(NMSpectrumDestroy(&spec));
    if (m->stable) res->minima[kept++] = *m;
    else {
      PetscCall(PetscStrlcat(m->state, " (saddle)", sizeof(m->state)));
      res->saddles[res->nsaddles++] = *m;
    }
  }
  res->nminima = kept;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolveOptionsView - read (and so, with -help, list) the multi-start and TAO options
  without solving.
*/
PetscErrorCode NMSolveOptionsView(NMProblem prob)
{
  NMStart *starts;
  PetscInt nstarts;
  Tao      tao;
  Vec      X;

  PetscFunctionBeginUser;
  PetscBool polish, check;
  NMStabilityOptions sopt;

  PetscCall(NMStartListFromOptions(prob, &starts, &nstarts));
  PetscCall(PetscFree(starts));
  PetscCall(solve_options(prob, &polish, &check));
  PetscCall(NMStabilityOptionsFromOptions(prob->comm, &sopt));
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  PetscCall(create_tao(prob, X, NULL, TAOBLMVM, NULL, &tao));
  PetscCall(TaoDestroy(&tao));
  PetscCall(create_tao(prob, X, "polish_", TAOBNLS, NULL, &tao));
  PetscCall(TaoDestroy(&tao));
  PetscCall(VecDestroy(&X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolveMultiStart - minimize from every start of -starts/-start_phases and collect
  the distinct converged minima, lowest energy first, and the failed starts.

  Collective. Free with NMSolveResultDestroy().
*/
PetscErrorCode NMSolveMultiStart(NMProblem prob, NMSolveResult *res)
{
  NMStart  *starts;
  PetscReal t0, t1;
  Tao       probe;
  Vec       X;
  TaoType   type;
  PetscBool check;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(res, sizeof(*res)));
  PetscCall(NMStartListFromOptions(prob, &starts, &res->nstarts));
  PetscCall(PetscMalloc3(res->nstarts, &res->minima, res->nstarts, &res->failed, res->nstarts, &res->saddles));
  /* the TAO type the options select, for the summary */
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  PetscCall(create_tao(prob, X, NULL, TAOBLMVM, NULL, &probe));
  PetscCall(TaoGetType(probe, &type));
  PetscCall(PetscStrncpy(res->tao_type, type, sizeof(res->tao_type)));
  PetscCall(TaoDestroy(&probe));
  PetscCall(solve_options(prob, &res->polish, &check));
  PetscCall(VecDestroy(&X));
  PetscCall(PetscTime(&t0));
  for (PetscInt s = 0; s < res->nstarts; s++) {
    NMMinimum m;
    PetscCall(solve_one(prob, &starts[s], res->polish, &m));
    if (m.converged) PetscCall(keep_distinct(res, &m));
    else res->failed[res->nfailed++] = m;
  }
  PetscCall(PetscTime(&t1));
  res->solve_time = t1 - t0;
  qsort(res->minima, (size_t)res->nminima, sizeof(NMMinimum), compare_energy);
  if (check) PetscCall(separate_saddles(prob, res));
  qsort(res->failed, (size_t)res->nfailed, sizeof(NMMinimum), compare_energy);
  PetscCall(PetscFree(starts));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode NMSolveResultDestroy(NMSolveResult *res)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < res->nminima; k++) PetscCall(VecDestroy(&res->minima[k].X));
  for (PetscInt k = 0; k < res->nfailed; k++) PetscCall(VecDestroy(&res->failed[k].X));
  for (PetscInt k = 0; k < res->nsaddles; k++) PetscCall(VecDestroy(&res->saddles[k].X));
  PetscCall(PetscFree3(res->minima, res->failed, res->saddles));
  PetscFunctionReturn(PETSC_SUCCESS);
}
