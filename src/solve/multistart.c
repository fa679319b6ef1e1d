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
  /* a zero pivot of this LU without pivoting is a KSP failure, which TAO's Newton types
     answer with a gradient step */
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* BLMVM's default diagonal J0 scaling of PETSc 3.18 stalls early on this problem; the
   scalar scaling reaches a gradient about 100 times smaller in a quarter of the
   iterations (docs/benchmarks.md). The LMVM matrix of BLMVM is not reachable through
   the API, so the default goes in as an option for the duration of TaoSetFromOptions,
   unless the user gave one. */
static PetscErrorCode set_from_options_with_defaults(Tao tao, const char *prefix)
{
  char      option[256];
  PetscBool user_scale;

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(option, sizeof(option), "-%stao_blmvm_mat_lmvm_scale_type", prefix ? prefix : ""));
  PetscCall(PetscOptionsHasName(NULL, NULL, option, &user_scale));
  if (!user_scale) PetscCall(PetscOptionsSetValue(NULL, option, "scalar"));
  PetscCall(TaoSetFromOptions(tao));
  if (!user_scale) PetscCall(PetscOptionsClearValue(NULL, option));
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
  PetscCall(set_from_options_with_defaults(*tao, prefix));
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
/* The 2-norm of the gradient projected on the bounds: components of fixed unknowns,
   and of unknowns on a bound with the gradient pointing outward, are dropped. */
static PetscErrorCode projected_gradient_norm(NMProblem prob, Vec X, PetscReal *norm)
{
  const PetscScalar *x, *lo, *hi;
  PetscScalar       *g;
  PetscInt           n;
  PetscReal          F;
  Vec                G;

  PetscFunctionBeginUser;
  PetscCall(VecDuplicate(X, &G));
  PetscCall(NMProblemEnergy(prob, X, &F, G));
  PetscCall(VecGetLocalSize(X, &n));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayRead(prob->lower, &lo));
  PetscCall(VecGetArrayRead(prob->upper, &hi));
  PetscCall(VecGetArray(G, &g));
  for (PetscInt k = 0; k < n; k++) {
    const PetscReal xk = PetscRealPart(x[k]), gk = PetscRealPart(g[k]);
    if (PetscRealPart(lo[k]) >= PetscRealPart(hi[k]) || (xk <= PetscRealPart(lo[k]) && gk > 0) || (xk >= PetscRealPart(hi[k]) && gk < 0)) g[k] = 0.0;
  }
  PetscCall(VecRestoreArray(G, &g));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(VecRestoreArrayRead(prob->lower, &lo));
  PetscCall(VecRestoreArrayRead(prob->upper, &hi));
  PetscCall(VecNorm(G, NORM_2, norm));
  PetscCall(VecDestroy(&G));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Minimize from m->X with the TAO of the given prefix; add its iterations and time to m.
   The state counts as converged when TAO says so and its projected gradient, computed
   here (a gradient-free type such as nmanneal has none of its own), is within ten
   times the absolute tolerance: TAO's other stopping tests (relative tolerances, a
   temperature rule) do not make a stationary point. */
static PetscErrorCode run_tao(NMProblem prob, const char *prefix, TaoType type, NMMinimum *m)
{
  Tao       tao;
  NMStall   stall = {PETSC_MAX_REAL, 0};
  PetscInt  its;
  PetscReal t0, t1, gatol;

  PetscFunctionBeginUser;
  PetscCall(create_tao(prob, m->X, prefix, type, &stall, &tao));
  PetscCall(PetscTime(&t0));
  PetscCall(TaoSolve(tao));
  PetscCall(PetscTime(&t1));
  PetscCall(TaoGetSolutionStatus(tao, &its, &m->energy, NULL, NULL, NULL, &m->reason));
  PetscCall(TaoGetTolerances(tao, &gatol, NULL, NULL));
  PetscCall(TaoDestroy(&tao));
  PetscCall(projected_gradient_norm(prob, m->X, &m->gnorm));
  m->converged = (PetscBool)(m->reason > 0 && m->gnorm <= 10 * gatol);
  m->iterations += its;
  m->solve_time += t1 - t0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode solve_options(NMProblem, PetscBool *, PetscBool *, PetscBool *);
static PetscErrorCode classify(NMProblem, NMMinimum *, Vec *);
static PetscErrorCode reflect_into_bounds(NMProblem, Vec);

/* Minimize from m->X (TAO, then the Newton polish when it stops unconverged) and
   derive the summary numbers of the state. */
static PetscErrorCode minimize(NMProblem prob, PetscBool polish, NMMinimum *m)
{
  NMProfile prof;

  PetscFunctionBeginUser;
  m->lambda_min = NAN;
  m->stable     = PETSC_TRUE;
  PetscCall(run_tao(prob, NULL, TAOBLMVM, m));
  m->primary_reason = m->reason;
  if (!m->converged && polish) {
    /* a first-order method stalls where F's rounding hides further decrease: finish with Newton */
    PetscCall(run_tao(prob, "polish_", TAOBNLS, m));
    m->polished = PETSC_TRUE;
  }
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

/*
  NMSolveFromState - minimize from the state X0 (copied; e.g. a neighbour's solution in
  a continuation), with the TAO options of the run and the Newton polish, and classify
  the result (lambda_min, stable) as `solve` does. `name` becomes the start's name.

  Collective. Destroy m->X when done.
*/
PetscErrorCode NMSolveFromState(NMProblem prob, Vec X0, const char *name, NMMinimum *m)
{
  PetscBool polish, check, escape;
  Vec       mode;

  PetscFunctionBeginUser;
  PetscCall(solve_options(prob, &polish, &check, &escape));
  PetscCall(PetscMemzero(m, sizeof(*m)));
  PetscCall(PetscStrncpy(m->start, name, sizeof(m->start)));
  PetscCall(VecDuplicate(X0, &m->X));
  PetscCall(VecCopy(X0, m->X));
  PetscCall(reflect_into_bounds(prob, m->X));
  PetscCall(minimize(prob, polish, m));
  if (m->converged && check) {
    PetscCall(classify(prob, m, &mode));
    PetscCall(VecDestroy(&mode));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode solve_one(NMProblem prob, const NMStart *start, PetscBool polish, NMMinimum *m)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(m, sizeof(*m)));
  PetscCall(NMStartName(start, m->start, sizeof(m->start)));
  PetscCall(DMCreateGlobalVector(prob->da, &m->X));
  PetscCall(NMStartFill(prob, start, m->X));
  PetscCall(minimize(prob, polish, m));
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

/* Append m to list[*count] if it is new there; otherwise free it. */
static PetscErrorCode keep_distinct(NMMinimum *list, PetscInt *count, NMMinimum *m, PetscBool *kept)
{
  PetscFunctionBeginUser;
  *kept = PETSC_FALSE;
  for (PetscInt k = 0; k < *count; k++) {
    PetscBool same;
    PetscCall(same_minimum(&list[k], m, &same));
    if (same) {
      PetscCall(VecDestroy(&m->X));
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  }
  list[(*count)++] = *m;
  *kept            = PETSC_TRUE;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode solve_options(NMProblem prob, PetscBool *polish, PetscBool *check, PetscBool *escape)
{
  PetscFunctionBeginUser;
  *polish = PETSC_TRUE;
  *check  = PETSC_TRUE;
  *escape = PETSC_TRUE;
  PetscOptionsBegin(prob->comm, NULL, "nemamorph solve", "");
  PetscCall(PetscOptionsBool("-solve_polish", "When a start's TAO stops unconverged, finish it with Newton (bnls, options prefix -polish_)", "", *polish, polish, NULL));
  PetscCall(PetscOptionsBool("-solve_stability", "Check each converged state's lowest Hessian eigenvalue and list saddles apart from the minima", "", *check, check, NULL));
  PetscCall(PetscOptionsBool("-solve_escape_saddles", "Leave each saddle along its unstable mode (both ways) and minimize again", "", *escape, escape, NULL));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The lowest Hessian eigenvalue of a converged state and its mode (caller destroys it). */
static PetscErrorCode classify(NMProblem prob, NMMinimum *m, Vec *mode)
{
  NMStabilityOptions opt;
  NMSpectrum         spec;

  PetscFunctionBeginUser;
  PetscCall(NMStabilityOptionsFromOptions(prob->comm, &opt));
  opt.nev = 1;
  PetscCall(NMSpectrumCompute(prob, m->X, &opt, &spec));
  m->lambda_min = spec.lambda_min;
  m->stable     = (PetscBool)(spec.verdict != NM_UNSTABLE);
  *mode         = NULL;
  if (spec.nconv > 0) {
    PetscCall(VecDuplicate(spec.modes[0], mode));
    PetscCall(VecCopy(spec.modes[0], *mode));
  }
  PetscCall(NMSpectrumDestroy(&spec));
  if (!m->stable) PetscCall(PetscStrlcat(m->state, " (saddle)", sizeof(m->state)));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Reflect psi into [0, pi/2] (the energy is even about 0 and pi/2) and clip phi into the gauge. */
static PetscErrorCode reflect_into_bounds(NMProblem prob, Vec X)
{
  NMNode  *x;
  PetscInt xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    if (x[i].psi < 0) x[i].psi = -x[i].psi;
    if (x[i].psi > PETSC_PI / 2) x[i].psi = PETSC_PI - x[i].psi;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
  PetscCall(NMProblemProject(prob, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Step from a saddle along its unstable mode (scaled to NM_ESCAPE_STEP rad in max norm),
   both ways, and minimize again; new stable states join the minima, new saddles the saddles. */
#define NM_ESCAPE_STEP 0.05

static PetscErrorCode escape_saddle(NMProblem prob, PetscBool polish, const NMMinimum *saddle, Vec mode, NMSolveResult *res)
{
  PetscReal vmax;

  PetscFunctionBeginUser;
  PetscCall(VecNorm(mode, NORM_INFINITY, &vmax));
  if (vmax == 0.0) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt sign = 1; sign >= -1; sign -= 2) {
    NMMinimum m;
    Vec       next_mode;
    PetscBool kept;

    PetscCall(PetscMemzero(&m, sizeof(m)));
    PetscCall(PetscSNPrintf(m.start, sizeof(m.start), "escape%c from %s", sign > 0 ? '+' : '-', saddle->start));
    PetscCall(VecDuplicate(saddle->X, &m.X));
    PetscCall(VecWAXPY(m.X, sign * NM_ESCAPE_STEP / vmax, mode, saddle->X));
    PetscCall(reflect_into_bounds(prob, m.X));
    PetscCall(minimize(prob, polish, &m));
    if (!m.converged) {
      res->failed[res->nfailed++] = m;
      continue;
    }
    PetscCall(classify(prob, &m, &next_mode));
    PetscCall(VecDestroy(&next_mode));
    if (m.stable) PetscCall(keep_distinct(res->minima, &res->nminima, &m, &kept));
    else PetscCall(keep_distinct(res->saddles, &res->nsaddles, &m, &kept));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Classify every distinct converged state; saddles leave the minima, and (with
   escape) each of the first saddles is left along its unstable mode once. */
static PetscErrorCode separate_saddles(NMProblem prob, PetscBool polish, PetscBool escape, NMSolveResult *res)
{
  PetscInt kept = 0, nfirst;
  Vec     *modes;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(res->nminima, &modes));
  for (PetscInt k = 0; k < res->nminima; k++) {
    NMMinimum *m = &res->minima[k];
    Vec        mode;
    PetscCall(classify(prob, m, &mode));
    if (m->stable) {
      res->minima[kept++] = *m;
      PetscCall(VecDestroy(&mode));
    } else {
      modes[res->nsaddles]          = mode;
      res->saddles[res->nsaddles++] = *m;
    }
  }
  res->nminima = kept;
  nfirst       = res->nsaddles;
  for (PetscInt k = 0; k < nfirst; k++) {
    if (escape && modes[k]) PetscCall(escape_saddle(prob, polish, &res->saddles[k], modes[k], res));
    PetscCall(VecDestroy(&modes[k]));
  }
  PetscCall(PetscFree(modes));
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
  PetscBool          polish, check, escape;
  NMStabilityOptions sopt;

  PetscCall(NMStartListFromOptions(prob, &starts, &nstarts));
  PetscCall(PetscFree(starts));
  PetscCall(solve_options(prob, &polish, &check, &escape));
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
  PetscBool check, escape;

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(res, sizeof(*res)));
  PetscCall(NMStartListFromOptions(prob, &starts, &res->nstarts));
  /* every start, and two escapes from each saddle, can add one entry */
  PetscCall(PetscMalloc3(3 * res->nstarts, &res->minima, 3 * res->nstarts, &res->failed, 3 * res->nstarts, &res->saddles));
  /* the TAO type the options select, for the summary */
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  PetscCall(create_tao(prob, X, NULL, TAOBLMVM, NULL, &probe));
  PetscCall(TaoGetType(probe, &type));
  PetscCall(PetscStrncpy(res->tao_type, type, sizeof(res->tao_type)));
  PetscCall(TaoDestroy(&probe));
  PetscCall(solve_options(prob, &res->polish, &check, &escape));
  PetscCall(VecDestroy(&X));
  PetscCall(PetscTime(&t0));
  for (PetscInt s = 0; s < res->nstarts; s++) {
    NMMinimum m;
    PetscCall(solve_one(prob, &starts[s], res->polish, &m));
    PetscBool kept;
    if (m.converged) PetscCall(keep_distinct(res->minima, &res->nminima, &m, &kept));
    else res->failed[res->nfailed++] = m;
  }
  PetscCall(PetscTime(&t1));
  res->solve_time = t1 - t0;
  qsort(res->minima, (size_t)res->nminima, sizeof(NMMinimum), compare_energy);
  if (check) PetscCall(separate_saddles(prob, res->polish, escape, res));
  qsort(res->minima, (size_t)res->nminima, sizeof(NMMinimum), compare_energy);
  qsort(res->saddles, (size_t)res->nsaddles, sizeof(NMMinimum), compare_energy);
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
