/* The TAO solvers of an NMSolver: their set-up (types, tolerances, nemamorph's
   defaults for BLMVM and the Newton types) and nemamorph's stopping tests (the
   gradient's rounding floor, stagnation), one run from a state. */
#include "nemamorph/private/solveimpl.h"

/* Stagnation: a first-order method whose energy has not decreased by more than a few
   rounding errors for this many iterations has reached the floor that double
   precision sets for a line search on F (docs/model.md, "Solvers"). */
#define NM_STALL_ITS 50

/* The floor is recomputed (one Hessian assembly) at the first iteration and whenever
   the gradient has fallen tenfold since, once it is within this factor of the floor. */
#define NM_FLOOR_REFRESH 100.0

/* BLMVM's initial Hessian (-solve_lmvm_h0 hessian) is the exact Hessian at the start
   and again every this many iterations: an old one slows the BFGS update down as the
   iterate moves (Fig. 2c, 15 starts: the listed minima took 34 iterations with a
   refresh every 3, 48 every 10, 62 every 30, 76 without; Fig. 3c without a refresh
   11166 and two polishes). Each refresh costs one Hessian assembly and one banded
   factorization. */
#define NM_H0_REFRESH_ITS 10

/* A gradient at its rounding floor converges only while the floor is below this: the
   floor grows like n^1.5 (5e-7 at n = 1e6 on Fig. 2c, docs/model.md "Stopping"; about
   5e-4 at the largest -n, 1e8); a larger floor means a scene whose gradient is rounding
   noise (cells too narrow for double precision), never a converged state. */
#define NM_MAX_GRADIENT_FLOOR 1e-3

/* The rounding floor at TAO's iterate Xt, from the Hessian a Newton type assembled
   since the last floor if there is one (no extra assembly), else assembled here. */
static PetscErrorCode update_floor(NMTaoSolver *s, Vec Xt)
{
  NMProblem prob = s->prob;
  PetscInt  assemblies;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetHessianAssemblies(prob, &assemblies));
  const PetscBool stale = (PetscBool)(assemblies == s->run_assemblies || assemblies == s->floor_assemblies);
  PetscCall(NMProblemTaoGradientFloor(prob, Xt, stale, &s->floor));
  PetscCall(NMProblemGetHessianAssemblies(prob, &s->floor_assemblies));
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
  if (s->h0 && its > 0 && its % NM_H0_REFRESH_ITS == 0) { /* BLMVM's initial Hessian, from the Hessian here */
    Vec Xt;
    PetscCall(TaoGetSolution(tao, &Xt));
    PetscCall(NMTaoSolverRefreshH0(s, Xt));
  }
  if (its == 0 || (gnorm < NM_FLOOR_REFRESH * s->floor && gnorm < 0.1 * s->floor_gnorm)) {
    Vec Xt;
    PetscCall(TaoGetSolution(tao, &Xt));
    PetscCall(update_floor(s, Xt));
    s->floor_gnorm = gnorm;
  }
  if (gnorm > 0 && gnorm <= s->floor) {
    PetscCall(PetscInfo(tao, "nemamorph: iteration %" PetscInt_FMT ": gradient norm %g at its rounding floor %g: converged (TAO_CONVERGED_USER)\n", its, (double)gnorm, (double)s->floor));
    PetscCall(TaoSetConvergedReason(tao, TAO_CONVERGED_USER));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  if (its == 0 || f < s->best_energy - 100 * PETSC_MACHINE_EPSILON * PetscAbsReal(f)) {
    s->best_energy = f;
    s->best_it     = its;
  } else if (its - s->best_it >= NM_STALL_ITS) {
    PetscCall(PetscInfo(tao, "nemamorph: iteration %" PetscInt_FMT ": the energy %.15g has not decreased by more than rounding for %d iterations: stagnation (TAO_DIVERGED_USER)\n", its, (double)f, NM_STALL_ITS));
    PetscCall(TaoSetConvergedReason(tao, TAO_DIVERGED_USER));
  }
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
   options apply. With a MATSHELL Hessian (the arclength gauge) the LU is of its banded
   preconditioner, shifted to positive definite (PETSc's Manteuffel shift, only where a
   pivot is not positive): STCG needs an SPD preconditioner to follow the exact Hessian's
   negative curvature out of a saddle, where an indefinite one stops it at the start
   (DIVERGED_INDEFINITE_PC; the flat aster of Fig. 2c then stalled for 2900 iterations). */
static PetscErrorCode default_newton_solver(Tao tao, PetscBool shell_hessian)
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
  if (shell_hessian) PetscCall(PCFactorSetShiftType(pc, MAT_SHIFT_POSITIVE_DEFINITE));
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
static PetscErrorCode set_from_options_with_defaults(Tao tao, const char *prefix, PetscBool own_reason)
{
  char      option[256], reason_option[256], reason_value[256] = "";
  PetscBool user_scale, user_reason = PETSC_FALSE;

  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(option, sizeof(option), "-%stao_blmvm_mat_lmvm_scale_type", prefix ? prefix : ""));
  PetscCall(PetscOptionsHasName(NULL, NULL, option, &user_scale));
  if (!user_scale) PetscCall(PetscOptionsSetValue(NULL, option, "scalar"));
  /* the primary's -tao_converged_reason is printed by NMMinimize once the start is
     finished, with the polish's final reason */
  PetscCall(PetscSNPrintf(reason_option, sizeof(reason_option), "-%stao_converged_reason", prefix ? prefix : ""));
  if (own_reason) PetscCall(PetscOptionsGetString(NULL, NULL, reason_option, reason_value, sizeof(reason_value), &user_reason));
  if (user_reason) PetscCall(PetscOptionsSetValue(NULL, reason_option, "false"));
  PetscCall(TaoSetFromOptions(tao));
  if (user_reason) PetscCall(PetscOptionsSetValue(NULL, reason_option, reason_value[0] ? reason_value : NULL));
  if (!user_scale) PetscCall(PetscOptionsClearValue(NULL, option));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The options prefix and default type of each role. */
static const char *const role_prefix[] = {NULL, "polish_"};
static const TaoType     role_type[]   = {TAOBLMVM, TAOBNLS};

/* The slot of the solver's TAO solver of (prob, role), or where a new one goes. */
static PetscErrorCode find_slot(NMSolver solver, PetscInt prob_id, NMTaoRole role, PetscInt *slot)
{
  PetscFunctionBeginUser;
  *slot = -1;
  for (PetscInt k = 0; k < solver->ntao; k++) {
    const NMTaoSolver *s = solver->tao[k];
    if (s && s->prob_id == prob_id && s->role == role) {
      *slot = k;
      PetscFunctionReturn(PETSC_SUCCESS);
    }
    if (!s && *slot < 0) *slot = k;
  }
  if (*slot < 0) {
    PetscCheck(solver->ntao < NM_MAX_TAO_SOLVERS, solver->comm, PETSC_ERR_SUP, "The solver keeps at most %d TAO solvers", NM_MAX_TAO_SOLVERS);
    *slot = solver->ntao++;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The object id of the problem's DM: a problem's identity that no later problem reuses. */
static PetscErrorCode problem_id(NMProblem prob, PetscInt *id)
{
  DM         da;
  PetscInt64 id64;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(PetscObjectGetId((PetscObject)da, &id64));
  *id = (PetscInt)id64;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMSolverBind - make prob (and its coarse problems) the problems the solver's TAO
  solvers serve: those of another problem are destroyed, as they died with their
  problem before the solver owned them.
*/
PetscErrorCode NMSolverBind(NMSolver solver, NMProblem prob)
{
  PetscInt id = -1;

  PetscFunctionBeginUser;
  PetscCall(problem_id(prob, &id));
  if (id == solver->bound_id) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(NMSolverResetTao(solver));
  solver->bound_id = id;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMSolverResetTao - destroy every TAO solver the solver keeps; it then serves no problem. */
PetscErrorCode NMSolverResetTao(NMSolver solver)
{
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < solver->ntao; k++) PetscCall(NMTaoSolverDestroy(&solver->tao[k]));
  solver->ntao     = 0;
  solver->bound_id = -1;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The solver's TAO solver of a role on prob: created, and its options read, on first
   use; every later start on prob reuses it with its work vectors, matrix and
   factorization storage (docs/benchmarks.md, "Skipping what a scene does not need"). */
PetscErrorCode NMTaoSolverGet(NMSolver solver, NMProblem prob, NMTaoRole role, NMTaoSolver **tao_solver)
{
  const char  *prefix = role_prefix[role];
  NMTaoSolver *s;
  PetscInt     id = -1, slot;
  MPI_Comm     comm;
  Mat          hessian;
  PetscBool    shell_hessian;

  PetscFunctionBeginUser;
  PetscCall(problem_id(prob, &id));
  PetscCall(find_slot(solver, id, role, &slot));
  if (solver->tao[slot]) {
    *tao_solver = solver->tao[slot];
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(NMProblemTaoSpaceSetUp(prob, solver->opt.reduce));
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCall(PetscNew(&s));
  s->prob    = prob;
  s->prob_id = id;
  s->role    = role;
  PetscCall(TaoCreate(comm, &s->tao));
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
  PetscCall(NMProblemGetHessianMatrix(prob, &hessian));
  PetscCall(PetscObjectTypeCompare((PetscObject)hessian, MATSHELL, &shell_hessian));
  /* The arclength gauge's energy is infinite where int cos(phi) <= 0, inside the box of
     its bounds: a first Newton step along negative curvature to TAO's trust radius 100
     lands there, and More-Thuente gives up after a few halvings; radius 1 (a radian)
     keeps the steps in the domain (Fig. 2c, 15 starts: 0 failed, against 1) */
  if (shell_hessian) PetscCall(TaoSetInitialTrustRegionRadius(s->tao, 1.0));
  PetscCall(set_from_options_with_defaults(s->tao, prefix, (PetscBool)(role == NM_ROLE_PRIMARY)));
  PetscCall(default_newton_solver(s->tao, shell_hessian));
  PetscCall(NMTaoSolverSetUpH0(solver, s));
  solver->tao[slot] = s;
  *tao_solver       = s;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMTaoSolverDestroy - free a TAO solver of the solver. */
PetscErrorCode NMTaoSolverDestroy(NMTaoSolver **solver)
{
  PetscFunctionBeginUser;
  if (!*solver) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(TaoDestroy(&(*solver)->tao));
  PetscCall(PetscFree(*solver));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The 2-norm of the gradient projected on the bounds: components of fixed unknowns,
   and of unknowns on a bound with the gradient pointing outward, are dropped. */
static PetscErrorCode projected_gradient_norm(NMProblem prob, Vec X, PetscReal *norm)
{
  const PetscScalar *x, *lo, *hi;
  PetscScalar       *g;
  PetscInt           n;
  PetscReal          F;
  Vec                G, lower, upper;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetBounds(prob, &lower, &upper));
  PetscCall(VecDuplicate(X, &G));
  PetscCall(NMProblemEnergy(prob, X, &F, G));
  PetscCall(VecGetLocalSize(X, &n));
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArrayRead(lower, &lo));
  PetscCall(VecGetArrayRead(upper, &hi));
  PetscCall(VecGetArray(G, &g));
  for (PetscInt k = 0; k < n; k++) {
    const PetscReal xk = PetscRealPart(x[k]), gk = PetscRealPart(g[k]);
    if (PetscRealPart(lo[k]) >= PetscRealPart(hi[k]) || (xk <= PetscRealPart(lo[k]) && gk > 0) || (xk >= PetscRealPart(hi[k]) && gk < 0)) g[k] = 0.0;
  }
  PetscCall(VecRestoreArray(G, &g));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(VecRestoreArrayRead(lower, &lo));
  PetscCall(VecRestoreArrayRead(upper, &hi));
  PetscCall(VecNorm(G, NORM_2, norm));
  PetscCall(VecDestroy(&G));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Minimize from m->X with the TAO of the given prefix; add its iterations and time to m.
   The state counts as converged when TAO says so and its projected gradient, computed
   here (a gradient-free type such as nmanneal has none of its own), is within ten
   times the absolute tolerance: TAO's other stopping tests (relative tolerances, a
   temperature rule) do not make a stationary point. */
PetscErrorCode NMTaoSolverRun(NMSolver solver, NMProblem prob, NMTaoRole role, NMMinimum *m)
{
  NMTaoSolver *s;
  PetscInt     its;
  PetscReal    t0, t1, gatol;
  Vec          Xt;

  PetscFunctionBeginUser;
  PetscCall(NMTaoSolverGet(solver, prob, role, &s));
  PetscCall(NMProblemGetTaoSolution(prob, &Xt));
  s->best_energy = PETSC_MAX_REAL;
  s->best_it     = 0;
  s->floor       = 0.0;
  s->floor_gnorm = PETSC_MAX_REAL;
  PetscCall(NMProblemGetHessianAssemblies(prob, &s->run_assemblies));
  s->floor_assemblies = s->run_assemblies;
  PetscCall(NMProblemToTao(prob, m->X, Xt));
  PetscCall(PetscTime(&t0));
  PetscCall(NMTaoSolverRefreshH0(s, Xt)); /* its Hessian assembly also serves the first rounding floor */
  PetscCall(TaoSolve(s->tao));
  PetscCall(PetscTime(&t1));
  PetscCall(TaoGetSolutionStatus(s->tao, &its, &m->energy, NULL, NULL, NULL, &m->reason));
  PetscCall(TaoGetTolerances(s->tao, &gatol, NULL, NULL));
  PetscCall(NMProblemFromTao(prob, Xt, m->X));
  PetscCall(VecGetSize(Xt, &m->unknowns));
  PetscCall(projected_gradient_norm(prob, m->X, &m->gnorm));
  PetscCall(update_floor(s, Xt));
  m->gradient_floor = s->floor;
  m->converged      = (PetscBool)(m->reason > 0 && m->gnorm <= 10 * PetscMax(gatol, PetscMin(m->gradient_floor, NM_MAX_GRADIENT_FLOOR)));
  if (m->reason > 0 && m->gradient_floor > NM_MAX_GRADIENT_FLOOR)
    PetscCall(PetscInfo(s->tao, "nemamorph: start %s: the gradient's rounding floor %g is above %g, rounding noise: it does not make the state converged\n", m->start, (double)m->gradient_floor, NM_MAX_GRADIENT_FLOOR));
  m->iterations += its;
  m->solve_time += t1 - t0;
  if (!solver->opt.reuse) { /* not kept for the next start */
    PetscInt slot;
    PetscCall(find_slot(solver, s->prob_id, role, &slot));
    PetscCall(NMTaoSolverDestroy(&solver->tao[slot]));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
