/* Multi-start minimization: one TAO solve per documented start, then the distinct
   converged minima sorted by energy. */
#include "nemamorph/private/solve.h"
#include "nemamorph/stability.h"

/* Two converged states are the same minimum when their energies agree to this
   relative tolerance and their nodal fields to this absolute one (radians). */
#define NM_SAME_ENERGY_RTOL 1e-7
#define NM_SAME_FIELD_ATOL 1e-3

/* Stagnation: a first-order method whose energy has not decreased by more than a few
   rounding errors for this many iterations has reached the floor that double
   precision sets for a line search on F (docs/model.md, "Solvers"). */
#define NM_STALL_ITS 50

/* A TAO solver of the problem and the state of nemamorph's stopping tests. */
struct _n_NMTaoSolver {
  NMProblem prob;
  Tao       tao;
  PetscReal best_energy; /* stagnation: lowest energy so far, and its iteration */
  PetscInt  best_it;
  PetscReal floor, floor_gnorm;               /* rounding floor of the gradient, and TAO's gnorm when it was computed */
  PetscInt  run_assemblies, floor_assemblies; /* prob->hessian_assemblies at the run's start, after the last floor */
  PetscBool reuse;                            /* kept for the next start (-solve_reuse_tao) */
};
typedef struct _n_NMTaoSolver NMTaoSolver;

/* The floor is recomputed (one Hessian assembly) at the first iteration and whenever
   the gradient has fallen tenfold since, once it is within this factor of the floor. */
#define NM_FLOOR_REFRESH 100.0

/* The rounding floor at TAO's iterate Xt, from the Hessian a Newton type assembled
   since the last floor if there is one (no extra assembly), else assembled here. */
static PetscErrorCode update_floor(NMTaoSolver *s, Vec Xt)
{
  NMProblem prob = s->prob;
  Vec       X    = Xt;

  PetscFunctionBeginUser;
  if (prob->tao_space.reduced) {
    PetscCall(NMProblemFromTao(prob, Xt, prob->tao_space.full_x));
    X = prob->tao_space.full_x;
  }
  const PetscBool stale = (PetscBool)(prob->hessian_assemblies == s->run_assemblies || prob->hessian_assemblies == s->floor_assemblies);
  PetscCall(NMProblemGradientFloor(prob, X, stale, &s->floor));
  s->floor_assemblies = prob->hessian_assemblies;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* TAO's tests, then two of nemamorph's: a gradient at its rounding floor
   (NMProblemGradientFloor) is converged (reason CONVERGED_USER), and a stagnating
   energy stops the run (DIVERGED_USER). */
static PetscErrorCode convergence_test(Tao tao, void *ctx)
{
  NMTaoSolver       *s = (NMTaoSolver *)ctx;
  TaoConvergedReason reason;
  PetscInt           its;
  PetscReal          f, gnorm;

  PetscFunctionBeginUser;
  PetscCall(TaoDefaultConvergenceTest(tao, NULL));
  PetscCall(TaoGetConvergedReason(tao, &reason));
  if (reason != TAO_CONTINUE_ITERATING) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(TaoGetSolutionStatus(tao, &its, &f, &gnorm, NULL, NULL, NULL));
  if (its == 0 || (gnorm < NM_FLOOR_REFRESH * s->floor && gnorm < 0.1 * s->floor_gnorm)) {
    Vec Xt;
    PetscCall(TaoGetSolution(tao, &Xt));
    PetscCall(update_floor(s, Xt));
    s->floor_gnorm = gnorm;
  }
  if (gnorm > 0 && gnorm <= s->floor) {
    PetscCall(TaoSetConvergedReason(tao, TAO_CONVERGED_USER));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (its == 0 || f < s->best_energy - 100 * PETSC_MACHINE_EPSILON * PetscAbsReal(f)) {
    s->best_energy = f;
    s->best_it     = its;
  } else if (its - s->best_it >= NM_STALL_ITS) PetscCall(TaoSetConvergedReason(tao, TAO_DIVERGED_USER));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Newton types solve with the exact, block-tridiagonal Hessian: a direct factorization
   is O(n) there, where TAO's default LMVM preconditioner needs a growing number of
   Krylov iterations (docs/benchmarks.md). The DMDA's node order makes the Hessian a
   band of half-width 3, which LU without reordering fills only inside the band (7
   entries a row for 6): natural ordering and a fill estimate to match (nested
   dissection, PETSc's default, doubles the factor's memory at n = 1e6). On several
   ranks: block Jacobi with its default ILU(0) on each rank's block, which is that same
   exact LU (every row's nonzeros are contiguous, from node i-1 to node i+1, so
   elimination fills nothing outside the pattern); in 1-D the preconditioned operator
   is the identity plus a rank-6 term per interface, so the Krylov method converges in
   a few iterations (4 at n = 1e5 on 2 ranks), without the symbolic analysis that made
   MUMPS 3 times slower there. Kept unless the user chose a preconditioner
   (-tao_bnk_pc_type, -tao_nls_pc_type, ...); the user's factor and sub-solver
   options apply. */
static PetscErrorCode default_newton_solver(Tao tao)
{
  static const char *const newton[]  = {TAOBNLS, TAOBNTR, TAOBNTL, TAONLS, TAONTR, TAONTL};
  PetscBool                is_newton = PETSC_FALSE, user_pc;
  const char              *kspprefix;
  char                     option[256];
  TaoType                  type;
  KSP                      ksp;
  PC                       pc;
  PetscMPIInt              size;

  PetscFunctionBeginUser;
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
  PetscCallMPI(MPI_Comm_size(PetscObjectComm((PetscObject)tao), &size));
  if (size > 1) PetscCall(PCSetType(pc, PCBJACOBI));
  else {
    PetscCall(PCSetType(pc, PCLU));
    PetscCall(PCFactorSetMatOrderingType(pc, MATORDERINGNATURAL));
    PetscCall(PCFactorSetFill(pc, 1.25));
  }
  PetscCall(PCSetFromOptions(pc)); /* the user's -..._pc_factor_* options now apply */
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

/* The two roles of a TAO solver in a solve, with their options prefix and default type. */
typedef enum { NM_ROLE_PRIMARY, NM_ROLE_POLISH } NMTaoRole;
static const char *const role_prefix[] = {NULL, "polish_"};
static const TaoType     role_type[]   = {TAOBLMVM, TAOBNLS};

/* The options of `solve` read from the database (read_solve_options). */
typedef struct {
  PetscBool polish, check, escape; /* Newton polish, saddle check, saddle escapes */
  PetscBool reduce, reuse;         /* phi-only TAO space, one TAO per role for every start */
  PetscInt  levels;                /* -grid_sequence */
} NMSolveOptions;

static PetscErrorCode read_solve_options(NMProblem, NMSolveOptions *);

/* The problem's TAO solver of a role: created, and its options read, on first use;
   every later start reuses it with its work vectors, matrix and factorization
   storage (docs/benchmarks.md, "Skipping what a scene does not need"). */
static PetscErrorCode get_solver(NMProblem prob, NMTaoRole role, NMTaoSolver **solver)
{
  const char    *prefix = role_prefix[role];
  NMTaoSolver   *s;
  NMSolveOptions opt;

  PetscFunctionBeginUser;
  if (prob->solver[role]) {
    *solver = prob->solver[role];
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(read_solve_options(prob, &opt));
  PetscCall(NMProblemTaoSpaceSetUp(prob, opt.reduce));
  PetscCall(PetscNew(&s));
  s->prob  = prob;
  s->reuse = opt.reuse;
  PetscCall(TaoCreate(prob->comm, &s->tao));
  PetscCall(TaoSetOptionsPrefix(s->tao, prefix));
  PetscCall(TaoSetType(s->tao, role_type[role]));
  PetscCall(TaoSetConvergenceTest(s->tao, convergence_test, s));
  PetscCall(NMProblemSetTaoSpaceCallbacks(prob, s->tao));
  {
    /* the polish finishes the primary solve: its gatol defaults to the primary's */
    PetscReal gatol = 1e-9;
    if (role == NM_ROLE_POLISH) PetscCall(PetscOptionsGetReal(NULL, NULL, "-tao_gatol", &gatol, NULL));
    PetscCall(TaoSetTolerances(s->tao, gatol, 0.0, 0.0));
  }
  PetscCall(TaoSetMaximumIterations(s->tao, 10000));
  PetscCall(TaoSetMaximumFunctionEvaluations(s->tao, 100000));
  PetscCall(set_from_options_with_defaults(s->tao, prefix));
  PetscCall(default_newton_solver(s->tao));
  prob->solver[role] = s;
  *solver            = s;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMTaoSolverDestroy - free a problem's TAO solver (NMProblemDestroy calls it). */
PetscErrorCode NMTaoSolverDestroy(NMTaoSolver **solver)
{
  PetscFunctionBeginUser;
  if (!*solver) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(TaoDestroy(&(*solver)->tao));
  PetscCall(PetscFree(*solver));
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
static PetscErrorCode run_tao(NMProblem prob, NMTaoRole role, NMMinimum *m)
{
  NMTaoSolver *s;
  PetscInt     its;
  PetscReal    t0, t1, gatol;

  PetscFunctionBeginUser;
  PetscCall(get_solver(prob, role, &s));
  s->best_energy      = PETSC_MAX_REAL;
  s->best_it          = 0;
  s->floor            = 0.0;
  s->floor_gnorm      = PETSC_MAX_REAL;
  s->run_assemblies   = prob->hessian_assemblies;
  s->floor_assemblies = s->run_assemblies;
  PetscCall(NMProblemToTao(prob, m->X, prob->tao_space.x));
  PetscCall(PetscTime(&t0));
  PetscCall(TaoSolve(s->tao));
  PetscCall(PetscTime(&t1));
  PetscCall(TaoGetSolutionStatus(s->tao, &its, &m->energy, NULL, NULL, NULL, &m->reason));
  PetscCall(TaoGetTolerances(s->tao, &gatol, NULL, NULL));
  PetscCall(NMProblemFromTao(prob, prob->tao_space.x, m->X));
  PetscCall(VecGetSize(prob->tao_space.x, &m->unknowns));
  PetscCall(projected_gradient_norm(prob, m->X, &m->gnorm));
  PetscCall(update_floor(s, prob->tao_space.x));
  m->gradient_floor = s->floor;
  m->converged      = (PetscBool)(m->reason > 0 && m->gnorm <= 10 * PetscMax(gatol, m->gradient_floor));
  m->iterations += its;
  m->solve_time += t1 - t0;
  if (!s->reuse) PetscCall(NMTaoSolverDestroy(&prob->solver[role]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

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
  PetscCall(run_tao(prob, NM_ROLE_PRIMARY, m));
  m->primary_reason = m->reason;
  if (!m->converged && polish) {
    /* a first-order method stalls where F's rounding hides further decrease: finish with Newton */
    PetscCall(run_tao(prob, NM_ROLE_POLISH, m));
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
  NMSolveOptions opt;
  Vec            mode;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(read_solve_options(prob, &opt));
  PetscCall(PetscMemzero(m, sizeof(*m)));
  PetscCall(PetscStrncpy(m->start, name, sizeof(m->start)));
  PetscCall(VecDuplicate(X0, &m->X));
  PetscCall(VecCopy(X0, m->X));
  PetscCall(reflect_into_bounds(prob, m->X));
  PetscCall(minimize(prob, opt.polish, m));
  if (m->converged && opt.check) {
    PetscCall(classify(prob, m, &mode));
    PetscCall(VecDestroy(&mode));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Minimize the start on the grid 2^levels times coarser (NMProblemGetCoarse), then
   interpolate each level's answer to the next finer grid and minimize again there;
   levels = 0 is a direct solve. The iterations reported are the finest level's; the
   time is that of all levels. */
static PetscErrorCode solve_one(NMProblem prob, const NMStart *start, PetscBool polish, PetscInt levels, NMMinimum *m)
{
  NMProblem *chain;
  PetscReal  coarse_time = 0.0;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc1(levels + 1, &chain));
  chain[0] = prob;
  for (PetscInt l = 1; l <= levels; l++) PetscCall(NMProblemGetCoarse(chain[l - 1], &chain[l]));
  PetscCall(PetscMemzero(m, sizeof(*m)));
  PetscCall(NMStartName(start, m->start, sizeof(m->start)));
  PetscCall(DMCreateGlobalVector(chain[levels]->da, &m->X));
  PetscCall(NMStartFill(chain[levels], start, m->X));
  for (PetscInt l = levels; l >= 0; l--) {
    if (l < levels) {
      Vec fine;
      PetscCall(DMCreateGlobalVector(chain[l]->da, &fine));
      PetscCall(MatInterpolate(chain[l + 1]->interpolation, m->X, fine));
      PetscCall(VecDestroy(&m->X));
      m->X = fine;
      PetscCall(NMProblemProject(chain[l], m->X));
      coarse_time += m->solve_time;
      m->solve_time = 0.0;
      m->iterations = 0;
      m->polished   = PETSC_FALSE;
    }
    PetscCall(minimize(chain[l], polish, m));
  }
  m->solve_time += coarse_time;
  PetscCall(PetscFree(chain));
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

static PetscErrorCode read_solve_options(NMProblem prob, NMSolveOptions *opt)
{
  PetscFunctionBeginUser;
  opt->polish = opt->check = opt->escape = opt->reduce = opt->reuse = PETSC_TRUE;
  opt->levels                                                       = 0;
  PetscOptionsBegin(prob->comm, NULL, "nemamorph solve", "");
  PetscCall(PetscOptionsBool("-solve_polish", "When a start's TAO stops unconverged, finish it with Newton (bnls, options prefix -polish_)", "", opt->polish, &opt->polish, NULL));
  PetscCall(PetscOptionsBool("-solve_stability", "Check each converged state's lowest Hessian eigenvalue and list saddles apart from the minima", "", opt->check, &opt->check, NULL));
  PetscCall(PetscOptionsBool("-solve_escape_saddles", "Leave each saddle along its unstable mode (both ways) and minimize again", "", opt->escape, &opt->escape, NULL));
  PetscCall(PetscOptionsBool("-solve_reduce_phase", "With a prescribed phase, let TAO iterate on the phi unknowns only (false: also on the fixed psi, as equal bounds)", "", opt->reduce, &opt->reduce, NULL));
  PetscCall(PetscOptionsInt("-grid_sequence", "Solve each start on the grid 2^k times coarser first, then interpolate and solve on each finer grid (n must be divisible by 2^k, n/2^k >= 4)", "", opt->levels, &opt->levels, NULL));
  PetscCall(PetscOptionsBool("-solve_reuse_tao", "Keep each TAO object (and its vectors, factorization storage) for the next start; false: create a new one per start", "", opt->reuse, &opt->reuse, NULL));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The levels of -grid_sequence must fit the finest grid of the solve. */
static PetscErrorCode check_grid_sequence(NMProblem prob, PetscInt levels)
{
  PetscFunctionBeginUser;
  PetscCheck(levels >= 0, prob->comm, PETSC_ERR_USER_INPUT, "Option -grid_sequence: the number of coarser levels must be >= 0 (got %" PetscInt_FMT ")", levels);
  PetscCheck(levels < 30 && prob->params.n % ((PetscInt)1 << levels) == 0 && prob->params.n >> levels >= 4, prob->comm, PETSC_ERR_USER_INPUT,
             "Option -grid_sequence %" PetscInt_FMT ": n = %" PetscInt_FMT " must be divisible by 2^%" PetscInt_FMT " with at least 4 cells on the coarsest grid", levels, prob->params.n, levels);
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
  /* a spectrum that did not converge proves nothing: the state stays a minimum
     candidate, but its label says so (lambda_min is NaN, null in JSON) */
  if (spec.verdict == NM_UNKNOWN) PetscCall(PetscStrlcat(m->state, " (stability unknown)", sizeof(m->state)));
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

static PetscErrorCode escape_saddle(NMProblem prob, PetscBool polish, const NMMinimum *saddle, Vec mode, NMSolveResult *res)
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
      PetscCall(VecDestroy(&m.X));
      break;
    }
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
  NMStart           *starts;
  PetscInt           nstarts;
  NMTaoSolver       *solver;
  NMSolveOptions     opt;
  NMStabilityOptions sopt;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(NMStartListFromOptions(prob, &starts, &nstarts));
  PetscCall(PetscFree(starts));
  PetscCall(read_solve_options(prob, &opt));
  PetscCall(check_grid_sequence(prob, opt.levels));
  PetscCall(NMStabilityOptionsFromOptions(prob->comm, &sopt));
  PetscCall(get_solver(prob, NM_ROLE_PRIMARY, &solver));
  PetscCall(get_solver(prob, NM_ROLE_POLISH, &solver));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolveMultiStart - minimize from every start of -starts/-start_phases and collect
  the distinct converged minima, lowest energy first, and the failed starts.

  Collective. Free with NMSolveResultDestroy().
*/
PetscErrorCode NMSolveMultiStart(NMProblem prob, NMSolveResult *res)
{
  NMStart       *starts;
  PetscReal      t0, t1;
  NMTaoSolver   *primary;
  TaoType        type;
  NMSolveOptions opt;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(PetscMemzero(res, sizeof(*res)));
  PetscCall(NMStartListFromOptions(prob, &starts, &res->nstarts));
  /* every start, and two escapes from each saddle, can add one entry */
  PetscCall(PetscMalloc3(3 * res->nstarts, &res->minima, 3 * res->nstarts, &res->failed, 3 * res->nstarts, &res->saddles));
  /* the TAO type the options select, for the summary */
  PetscCall(get_solver(prob, NM_ROLE_PRIMARY, &primary));
  PetscCall(TaoGetType(primary->tao, &type));
  PetscCall(PetscStrncpy(res->tao_type, type, sizeof(res->tao_type)));
  PetscCall(read_solve_options(prob, &opt));
  PetscCall(check_grid_sequence(prob, opt.levels));
  res->polish = opt.polish;
  PetscCall(PetscTime(&t0));
  for (PetscInt s = 0; s < res->nstarts; s++) {
    NMMinimum m;
    PetscCall(solve_one(prob, &starts[s], opt.polish, opt.levels, &m));
    PetscBool kept;
    if (m.converged) PetscCall(keep_distinct(res->minima, &res->nminima, &m, &kept));
    else res->failed[res->nfailed++] = m;
  }
  PetscCall(PetscTime(&t1));
  res->solve_time = t1 - t0;
  qsort(res->minima, (size_t)res->nminima, sizeof(NMMinimum), compare_energy);
  if (opt.check) PetscCall(separate_saddles(prob, opt.polish, opt.escape, res));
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
