/* TAO type "nmanneal": the simulated annealing of the paper (Pearce et al., SI
   Section 3.2, "Minimizing the energy through Monte Carlo approach"), run through
   the same objective callback as every other TAO type.

   What the SI specifies
   ---------------------
   - The fields are perturbed by single Gaussian bumps, applied sequentially to the
     height zeta and the director angle psi, and each perturbation is accepted or
     rejected by a Boltzmann factor "with a gradually reducing temperature in a
     standard simulated annealing process".
   - Height:  dzeta(r) = A exp[-(r - mu)^2 / 2 s^2] - A exp[-(1 - mu)^2 / 2 s^2]
     (the constant keeps zeta(1) = 0); with a clamped edge slope the mirrored form
     A [g(r; mu) + g(r; 2 - mu) - g(1; mu) - g(1; 2 - mu)], which also keeps zeta'(1).
   - Director: dpsi(r) = B exp[-(r - rho)^2 / 2 S^2]; with a fixed edge phase the
     same mirrored form, which keeps psi(1) and psi'(1).
   - The parameters are uniform in A, B in [-0.1, 0.1]; mu, rho in [-1, 1];
     s^2, S^2 in [0.1, 2] (the variance, not the width, is uniform), on r in [0, 1].

   What the SI leaves open, and the choices made here (docs/annealing.md)
   --------------------------------------------------
   - The unknown.  nemamorph's unknown is the tangent angle phi = atan(zeta_r), not
     zeta.  The bump is applied to phi directly, with the SI's numbers for zeta
     mapped onto phi unchanged: A in [-0.1, 0.1] rad, mu in [-1, 1], w^2 in [0.1, 2]
     (a sum of Gaussians represents phi as well as zeta: the SI's own argument).
     The SI subtracts A exp[-(1 - mu)^2 / 2 s^2] to keep zeta(1) = 0; here
     zeta(1) = 0 holds by construction (zeta is integrated inward from the edge), so
     with a free edge slope a phi bump is not shifted (the SI leaves zeta'(1), i.e.
     phi(1), free there too).  A field whose edge value is fixed (equal bounds at
     the last node: clamped slope for phi, fixed edge phase for psi) gets the SI's
     mirrored form A [g(s; mu) + g(s; 2 - mu) - 2 g(1; mu)], which vanishes with its
     derivative at the edge.  psi uses the SI's B, rho, S^2 ranges as they are.
   - The coordinate.  The bump lives on s_i = i / (N - 1), the node index scaled to
     [0, 1], with the edge at s = 1 (the last node).  On the uniform grid this is
     (r - Delta) / (1 - Delta), i.e. the SI's r up to the core; on the log grid it is
     1 - ln r / ln Delta, so the bumps are Gaussians in ln r there.
   - Fixed values.  Every trial state is projected into the variable bounds
     (tao->XL, tao->XU; the same clipping as VecMedian), so equal bounds (boundary
     values, a prescribed phase) never move and |phi| stays inside the gauge.  A
     field fixed at every node (psi with -phase_mode prescribed) is never proposed;
     a proposal that the projection turns into no change at all (a bump pushed
     entirely into an active bound, e.g. a negative psi bump on an aster) counts as
     a rejected proposal and costs no evaluation.
   - Order.  "Sequentially" is read as alternating between the free fields
     (phi, psi, phi, ...), one bump per proposal, one objective evaluation each.
   - Schedule.  Geometric: T_k = T0 c^k, -tao_nmanneal_steps proposals per stage
     (default 4000), c = -tao_nmanneal_cooling (default 0.9).  One stage is one TAO
     iteration, so -tao_max_it bounds the stages.
   - Initial temperature, -tao_nmanneal_t0, default 0.01.  The paper's scenes have
     F = O(1-10); at the Fig. 1d minimum (n = 50) the SI's bumps cost a median
     dF = 0.06 and a 10% quantile of 1.5e-3 (2000 bumps).  T0 = 0.01 accepts the
     small uphill bumps (dF = 0.01 with probability 1/e) and rejects the typical one
     (median: e^-6), so the run anneals inside the start's basin instead of melting
     the shape.  A value <= 0 estimates T0 from the start in the classical way
     (Kirkpatrick: NM_T0_SAMPLES trial bumps, T0 = mean uphill dF / ln 2, about 0.44
     for the Fig. 1d cone start); that melts the cone, and on Fig. 1d it ended up
     to 1.3e-3 above the minimum (1.6e-3 with 8000 steps per stage).
   - Stopping rule.  The run ends when T falls below -tao_nmanneal_tmin (default
     1e-6; reason TAO_CONVERGED_USER: this is the annealing's stopping rule, not a
     gradient test), or after -tao_max_it stages (TAO_DIVERGED_MAXITS) or
     -tao_max_funcs evaluations (TAO_DIVERGED_MAXFCN).  The TAO convergence test
     (gradient tolerances, or one set with TaoSetConvergenceTest) is not called: it
     would need a gradient.  Unless set, max_it and max_funcs are lifted so that the
     schedule decides (88 stages, 352 000 proposals with the defaults).  At
     T = 1e-6 fewer than 0.5% of the proposals are accepted: the state is frozen
     (on Fig. 1d, tmin = 1e-8 gained little: 4.7e-4 instead of 5.5e-4 at worst,
     for 45% more evaluations).
   - Amplitude.  The SI samples A from a fixed range and does not adapt it, so it
     is fixed: |A| <= -tao_nmanneal_amplitude (default 0.1, the SI's), for both
     fields.  This is what limits the accuracy: near the minimum only the rare small
     bumps are accepted, and the state freezes a little above it.
   - Result.  The lowest-energy state visited is returned (tao->solution, and its
     energy as the objective value); during the run tao->solution is the current
     Metropolis state.
   - Monitor.  Once per stage TaoLogConvergenceHistory and TaoMonitor are called
     with the current energy, the stage's acceptance rate as the "residual", and the
     stage's temperature as the "step length".  No gradient is ever computed, so the
     "residual" that TaoGetSolutionStatus returns is the last stage's acceptance.
   Measured (tests/test_anneal.c, Fig. 1d, n = 50, cone start): with the defaults,
   seeds 0-19 all end within 5.6e-4 (relative) of the bnls minimum, in about 5 s;
   2000 steps per stage gave up to 1.4e-3, 4000 with T0 = 0.03 up to 8.7e-4.

   Reproducibility and parallel runs
   ---------------------------------
   The random numbers come from a PetscRandom of type rander48 on PETSC_COMM_SELF,
   seeded with -tao_nmanneal_seed (default 0) at the start of every TaoSolve, so the
   same seed gives a bit-identical run.  Every rank creates it with the same seed and
   draws the same numbers (four per proposal, always), the bump values are computed
   from global indices, and rank 0's trial energy is broadcast before the Metropolis
   decision, so every rank takes the same decisions and the sequence of states does
   not depend on the distribution beyond the rounding of the objective's own sum. */
#include "nemamorph/tao.h"
#include <petsc/private/taoimpl.h>

/* The SI's sampling ranges (Section 3.2). */
#define NM_SI_AMPLITUDE 0.1 /* A, B in [-0.1, 0.1] */
#define NM_SI_MU_MIN -1.0   /* mu, rho in [-1, 1] */
#define NM_SI_MU_MAX 1.0
#define NM_SI_VAR_MIN 0.1 /* sigma^2, Sigma^2 in [0.1, 2] */
#define NM_SI_VAR_MAX 2.0

/* Trial bumps used to estimate T0 when it is not given. */
#define NM_T0_SAMPLES 100
#define NM_MAX_FIELDS 8

typedef struct {
  /* settings */
  PetscReal t0, cooling, tmin, amplitude;
  PetscInt  steps, seed;
  /* work */
  PetscRandom rand;
  Vec         trial, best;
  PetscInt    bs, nnodes;
  PetscBool   active[NM_MAX_FIELDS], edge_fixed[NM_MAX_FIELDS];
  PetscInt    nactive, field_list[NM_MAX_FIELDS];
  /* statistics of the last solve */
  PetscReal t0_used, t_final, f_best, acceptance;
  PetscInt  nproposals, naccepted;
} TAO_NMAnneal;

static PetscReal gauss(PetscReal s, PetscReal mu, PetscReal var)
{
  return PetscExpReal(-(s - mu) * (s - mu) / (2.0 * var));
}

/* Which fields can move (some node with lower < upper) and which have a fixed edge
   value (lower == upper at the last node). Collective. */
static PetscErrorCode classify_fields(Tao tao, TAO_NMAnneal *sa)
{
  const PetscScalar *lo = NULL, *hi = NULL;
  PetscInt           low, high, flags[2 * NM_MAX_FIELDS] = {0}, global[2 * NM_MAX_FIELDS];

  PetscFunctionBegin;
  if (!tao->XL || !tao->XU) {
    for (PetscInt f = 0; f < sa->bs; f++) flags[f] = 1;
  } else {
    PetscCall(VecGetOwnershipRange(tao->solution, &low, &high));
    PetscCall(VecGetArrayRead(tao->XL, &lo));
    PetscCall(VecGetArrayRead(tao->XU, &hi));
    for (PetscInt k = low; k < high; k++) {
      const PetscInt f = k % sa->bs, node = k / sa->bs;
      if (PetscRealPart(lo[k - low]) < PetscRealPart(hi[k - low])) flags[f] = 1;
      else if (node == sa->nnodes - 1) flags[NM_MAX_FIELDS + f] = 1;
    }
    PetscCall(VecRestoreArrayRead(tao->XL, &lo));
    PetscCall(VecRestoreArrayRead(tao->XU, &hi));
  }
  PetscCall(MPIU_Allreduce(flags, global, 2 * NM_MAX_FIELDS, MPIU_INT, MPI_MAX, PetscObjectComm((PetscObject)tao)));
  sa->nactive = 0;
  for (PetscInt f = 0; f < sa->bs; f++) {
    sa->active[f]     = (PetscBool)(global[f] != 0);
    sa->edge_fixed[f] = (PetscBool)(global[NM_MAX_FIELDS + f] != 0);
    if (sa->active[f]) sa->field_list[sa->nactive++] = f;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Draw one bump (always four numbers, so every rank stays in step) and write the
   trial state, X + bump projected into the bounds, into sa->trial; u is the
   Metropolis number, and changed says whether the trial differs from X anywhere
   (a bump pushed entirely into active bounds changes nothing). Collective. */
static PetscErrorCode propose(Tao tao, TAO_NMAnneal *sa, PetscInt field, PetscReal *u, PetscBool *changed)
{
  const PetscScalar *x, *lo = NULL, *hi = NULL;
  PetscScalar       *y;
  PetscReal          ra, rm, rv, A, mu, var, edge = 0.0;
  PetscInt           low, high;
  PetscMPIInt        moved = 0, any;

  PetscFunctionBegin;
  PetscCall(PetscRandomGetValueReal(sa->rand, &ra));
  PetscCall(PetscRandomGetValueReal(sa->rand, &rm));
  PetscCall(PetscRandomGetValueReal(sa->rand, &rv));
  PetscCall(PetscRandomGetValueReal(sa->rand, u));
  A   = sa->amplitude * (2.0 * ra - 1.0);
  mu  = NM_SI_MU_MIN + (NM_SI_MU_MAX - NM_SI_MU_MIN) * rm;
  var = NM_SI_VAR_MIN + (NM_SI_VAR_MAX - NM_SI_VAR_MIN) * rv;
  if (sa->edge_fixed[field]) edge = gauss(1.0, mu, var) + gauss(1.0, 2.0 - mu, var);
  PetscCall(VecGetOwnershipRange(tao->solution, &low, &high));
  PetscCall(VecGetArrayRead(tao->solution, &x));
  PetscCall(VecGetArray(sa->trial, &y));
  if (tao->XL && tao->XU) {
    PetscCall(VecGetArrayRead(tao->XL, &lo));
    PetscCall(VecGetArrayRead(tao->XU, &hi));
  }
  for (PetscInt k = low; k < high; k++) {
    PetscReal v = PetscRealPart(x[k - low]);
    if (k % sa->bs == field) {
      const PetscReal s = sa->nnodes > 1 ? (PetscReal)(k / sa->bs) / (PetscReal)(sa->nnodes - 1) : 0.0;
      PetscReal       d = gauss(s, mu, var);
      if (sa->edge_fixed[field]) d += gauss(s, 2.0 - mu, var) - edge;
      v += A * d;
      if (lo) v = PetscMin(PetscMax(v, PetscRealPart(lo[k - low])), PetscRealPart(hi[k - low])); /* VecMedian */
      if (v != PetscRealPart(x[k - low])) moved = 1;
    }
    y[k - low] = v;
  }
  if (lo) {
    PetscCall(VecRestoreArrayRead(tao->XL, &lo));
    PetscCall(VecRestoreArrayRead(tao->XU, &hi));
  }
  PetscCall(VecRestoreArray(sa->trial, &y));
  PetscCall(VecRestoreArrayRead(tao->solution, &x));
  PetscCall(MPIU_Allreduce(&moved, &any, 1, MPI_INT, MPI_MAX, PetscObjectComm((PetscObject)tao)));
  *changed = (PetscBool)(any != 0);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The trial energy, the same on every rank (rank 0's value). */
static PetscErrorCode trial_energy(Tao tao, TAO_NMAnneal *sa, PetscReal *f)
{
  MPI_Comm    comm = PetscObjectComm((PetscObject)tao);
  PetscMPIInt size;

  PetscFunctionBegin;
  PetscCall(TaoComputeObjective(tao, sa->trial, f));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  if (size > 1) PetscCallMPI(MPI_Bcast(f, 1, MPIU_REAL, 0, comm));
  if (PetscIsNanReal(*f)) *f = PETSC_INFINITY; /* rejected */
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscBool out_of_evaluations(Tao tao)
{
  return (PetscBool)(tao->max_funcs >= 0 && tao->nfuncs >= tao->max_funcs);
}

static PetscErrorCode TaoSetUp_NMAnneal(Tao tao)
{
  TAO_NMAnneal *sa = (TAO_NMAnneal *)tao->data;
  PetscInt      N;

  PetscFunctionBegin;
  if (!sa->trial) PetscCall(VecDuplicate(tao->solution, &sa->trial));
  if (!sa->best) PetscCall(VecDuplicate(tao->solution, &sa->best));
  PetscCall(VecGetBlockSize(tao->solution, &sa->bs));
  PetscCheck(sa->bs >= 1 && sa->bs <= NM_MAX_FIELDS, PetscObjectComm((PetscObject)tao), PETSC_ERR_SUP, "nmanneal supports block sizes 1 to %d, not %" PetscInt_FMT, NM_MAX_FIELDS, sa->bs);
  PetscCall(VecGetSize(tao->solution, &N));
  sa->nnodes = N / sa->bs;
  if (!sa->rand) {
    PetscCall(PetscRandomCreate(PETSC_COMM_SELF, &sa->rand));
    PetscCall(PetscRandomSetType(sa->rand, PETSCRANDER48));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TaoSolve_NMAnneal(Tao tao)
{
  TAO_NMAnneal *sa = (TAO_NMAnneal *)tao->data;
  PetscReal     f, T;
  PetscInt      next = 0;

  PetscFunctionBegin;
  PetscCheck(tao->ops->computeobjective || tao->ops->computeobjectiveandgradient, PetscObjectComm((PetscObject)tao), PETSC_ERR_ORDER, "nmanneal needs an objective: call TaoSetObjective()");
  PetscCall(PetscRandomSetSeed(sa->rand, (unsigned long)sa->seed));
  PetscCall(PetscRandomSeed(sa->rand));
  PetscCall(TaoComputeVariableBounds(tao));
  PetscCall(classify_fields(tao, sa));
  if (tao->XL && tao->XU) PetscCall(VecMedian(tao->XL, tao->solution, tao->XU, tao->solution));
  sa->nproposals = sa->naccepted = 0;
  sa->acceptance                 = 0.0;

  tao->reason = TAO_CONTINUE_ITERATING;
  PetscCall(TaoComputeObjective(tao, tao->solution, &f));
  {
    PetscMPIInt size;
    PetscCallMPI(MPI_Comm_size(PetscObjectComm((PetscObject)tao), &size));
    if (size > 1) PetscCallMPI(MPI_Bcast(&f, 1, MPIU_REAL, 0, PetscObjectComm((PetscObject)tao))); /* rank 0's value, as for the trials */
  }
  PetscCheck(!PetscIsInfOrNanReal(f), PetscObjectComm((PetscObject)tao), PETSC_ERR_USER, "nmanneal: the objective at the start is %g", (double)f);
  PetscCall(VecCopy(tao->solution, sa->best));
  sa->f_best = f;

  /* initial temperature */
  T = sa->t0;
  if (T <= 0.0 && sa->nactive > 0) {
    PetscReal sum = 0.0, ft, u;
    PetscInt  nup = 0;
    for (PetscInt k = 0; k < NM_T0_SAMPLES && !out_of_evaluations(tao); k++) {
      PetscBool changed;
      PetscCall(propose(tao, sa, sa->field_list[k % sa->nactive], &u, &changed));
      if (!changed) continue;
      PetscCall(trial_energy(tao, sa, &ft));
      if (ft > f && ft < PETSC_INFINITY) {
        sum += ft - f;
        nup++;
      }
    }
    T = nup ? sum / nup / PetscLogReal(2.0) : 1.0;
  }
  if (T <= 0.0) T = 1.0;
  sa->t0_used = T;

  tao->niter = 0;
  tao->step  = T;
  PetscCall(TaoLogConvergenceHistory(tao, f, 0.0, 0.0, tao->ksp_its));
  PetscCall(TaoMonitor(tao, tao->niter, f, 0.0, 0.0, T));
  if (sa->nactive == 0) tao->reason = TAO_CONVERGED_USER; /* nothing can move */
  if (T < sa->tmin) tao->reason = TAO_CONVERGED_USER;

  while (tao->reason == TAO_CONTINUE_ITERATING) {
    PetscInt nprop = 0, nacc = 0;

    PetscTryTypeMethod(tao, update, tao->niter, tao->user_update);
    for (PetscInt k = 0; k < sa->steps; k++) {
      PetscReal ft, u;
      PetscBool changed;
      if (out_of_evaluations(tao)) {
        tao->reason = TAO_DIVERGED_MAXFCN;
        break;
      }
      PetscCall(propose(tao, sa, sa->field_list[next], &u, &changed));
      next = (next + 1) % sa->nactive;
      nprop++;
      if (!changed) continue; /* rejected without an evaluation */
      PetscCall(trial_energy(tao, sa, &ft));
      if (ft <= f || (ft < PETSC_INFINITY && u < PetscExpReal(-(ft - f) / T))) {
        PetscCall(VecCopy(sa->trial, tao->solution));
        f = ft;
        nacc++;
        if (f < sa->f_best) {
          sa->f_best = f;
          PetscCall(VecCopy(tao->solution, sa->best));
        }
      }
    }
    sa->nproposals += nprop;
    sa->naccepted += nacc;
    sa->acceptance = nprop ? (PetscReal)nacc / (PetscReal)nprop : 0.0;
    sa->t_final    = T;
    tao->niter++;
    tao->step = T;
    PetscCall(TaoLogConvergenceHistory(tao, f, sa->acceptance, 0.0, tao->ksp_its));
    PetscCall(TaoMonitor(tao, tao->niter, f, sa->acceptance, 0.0, T));
    if (tao->reason != TAO_CONTINUE_ITERATING) break;
    T *= sa->cooling;
    if (T < sa->tmin) tao->reason = TAO_CONVERGED_USER;
    else if (tao->niter >= tao->max_it) tao->reason = TAO_DIVERGED_MAXITS;
  }
  /* the lowest state visited */
  PetscCall(VecCopy(sa->best, tao->solution));
  tao->fc       = sa->f_best;
  tao->residual = sa->acceptance;
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TaoSetFromOptions_NMAnneal(Tao tao, PetscOptionItems *PetscOptionsObject)
{
  TAO_NMAnneal *sa = (TAO_NMAnneal *)tao->data;

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Simulated annealing (nmanneal) options");
  /* The help strings stay here: the tao layer is below the table of options (src/sys);
     tests/cli/options_doc.py fails when they and the table's differ. */
  PetscCall(PetscOptionsInt("-tao_nmanneal_seed", "Seed of the random numbers (the same seed gives the same run)", "", sa->seed, &sa->seed, NULL));
  PetscCall(PetscOptionsReal("-tao_nmanneal_t0", "Initial temperature; <= 0: T0 = mean uphill dF of 100 trial bumps from the start / ln 2", "", sa->t0, &sa->t0, NULL));
  PetscCall(PetscOptionsReal("-tao_nmanneal_cooling", "Geometric cooling factor per temperature stage, in (0, 1)", "", sa->cooling, &sa->cooling, NULL));
  PetscCall(PetscOptionsInt("-tao_nmanneal_steps", "Proposals (objective evaluations) per temperature stage; one stage is one TAO iteration", "", sa->steps, &sa->steps, NULL));
  PetscCall(PetscOptionsReal("-tao_nmanneal_tmin", "Stop (TAO_CONVERGED_USER) when the temperature falls below this", "", sa->tmin, &sa->tmin, NULL));
  PetscCall(PetscOptionsReal("-tao_nmanneal_amplitude", "Largest bump amplitude |A| (rad), fixed; the SI's value is 0.1", "", sa->amplitude, &sa->amplitude, NULL));
  PetscOptionsHeadEnd();
  PetscCheck(sa->cooling > 0.0 && sa->cooling < 1.0, PetscObjectComm((PetscObject)tao), PETSC_ERR_ARG_OUTOFRANGE, "-tao_nmanneal_cooling must be in (0, 1), not %g", (double)sa->cooling);
  PetscCheck(sa->steps >= 1, PetscObjectComm((PetscObject)tao), PETSC_ERR_ARG_OUTOFRANGE, "-tao_nmanneal_steps must be positive, not %" PetscInt_FMT, sa->steps);
  PetscCheck(sa->tmin >= 0.0, PetscObjectComm((PetscObject)tao), PETSC_ERR_ARG_OUTOFRANGE, "-tao_nmanneal_tmin must be non-negative, not %g", (double)sa->tmin);
  PetscCheck(sa->amplitude > 0.0, PetscObjectComm((PetscObject)tao), PETSC_ERR_ARG_OUTOFRANGE, "-tao_nmanneal_amplitude must be positive, not %g", (double)sa->amplitude);
  PetscCheck(sa->seed >= 0, PetscObjectComm((PetscObject)tao), PETSC_ERR_ARG_OUTOFRANGE, "-tao_nmanneal_seed must be non-negative, not %" PetscInt_FMT, sa->seed);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TaoView_NMAnneal(Tao tao, PetscViewer viewer)
{
  TAO_NMAnneal *sa = (TAO_NMAnneal *)tao->data;
  PetscBool     isascii;

  PetscFunctionBegin;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &isascii));
  if (!isascii) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscViewerASCIIPushTab(viewer));
  PetscCall(PetscViewerASCIIPrintf(viewer, "Simulated annealing (SI Section 3.2): seed %" PetscInt_FMT "\n", sa->seed));
  if (sa->t0 > 0.0) PetscCall(PetscViewerASCIIPrintf(viewer, "initial temperature %g\n", (double)sa->t0));
  else PetscCall(PetscViewerASCIIPrintf(viewer, "initial temperature: estimated from %d trial bumps (mean uphill dF / ln 2)\n", NM_T0_SAMPLES));
  PetscCall(PetscViewerASCIIPrintf(viewer, "schedule: T <- %g T every %" PetscInt_FMT " proposals, stop below T = %g\n", (double)sa->cooling, sa->steps, (double)sa->tmin));
  PetscCall(PetscViewerASCIIPrintf(viewer, "bumps: |A| <= %g (fixed), centre in [%g, %g], variance in [%g, %g], on s = node index / (nodes - 1)\n", (double)sa->amplitude, NM_SI_MU_MIN, NM_SI_MU_MAX, NM_SI_VAR_MIN, NM_SI_VAR_MAX));
  if (sa->nproposals > 0) {
    PetscCall(PetscViewerASCIIPrintf(viewer, "free fields:"));
    PetscCall(PetscViewerASCIIUseTabs(viewer, PETSC_FALSE));
    for (PetscInt f = 0; f < sa->bs; f++)
      if (sa->active[f]) PetscCall(PetscViewerASCIIPrintf(viewer, " %" PetscInt_FMT "%s", f, sa->edge_fixed[f] ? " (fixed edge: mirrored bump)" : ""));
    PetscCall(PetscViewerASCIIPrintf(viewer, "\n"));
    PetscCall(PetscViewerASCIIUseTabs(viewer, PETSC_TRUE));
    PetscCall(PetscViewerASCIIPrintf(viewer, "last solve: T0 %g, final T %g, %" PetscInt_FMT " proposals, %" PetscInt_FMT " accepted (%.3g%%), last stage acceptance %.3g, lowest energy %.12g\n", (double)sa->t0_used, (double)sa->t_final,
                                     sa->nproposals, sa->naccepted, 100.0 * (double)sa->naccepted / (double)sa->nproposals, (double)sa->acceptance, (double)sa->f_best));
  }
  PetscCall(PetscViewerASCIIPopTab(viewer));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode TaoDestroy_NMAnneal(Tao tao)
{
  TAO_NMAnneal *sa = (TAO_NMAnneal *)tao->data;

  PetscFunctionBegin;
  PetscCall(VecDestroy(&sa->trial));
  PetscCall(VecDestroy(&sa->best));
  PetscCall(PetscRandomDestroy(&sa->rand));
  PetscCall(PetscFree(tao->data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*MC
  nmanneal - simulated annealing with Gaussian bumps (SI Section 3.2), derivative free,
  bound constrained through projection.

  Options Database Keys:
+ -tao_nmanneal_seed <0>        - seed of the random numbers
. -tao_nmanneal_t0 <0>          - initial temperature (<= 0: estimated from the start)
. -tao_nmanneal_cooling <0.9>   - geometric cooling factor per stage
. -tao_nmanneal_steps <2000>    - proposals per stage
. -tao_nmanneal_tmin <1e-6>     - final temperature
- -tao_nmanneal_amplitude <0.1> - largest bump amplitude
M*/
PETSC_EXTERN PetscErrorCode TaoCreate_NMAnneal(Tao tao)
{
  TAO_NMAnneal *sa;

  PetscFunctionBegin;
  PetscCall(PetscNew(&sa));
  tao->data                = (void *)sa;
  tao->ops->setup          = TaoSetUp_NMAnneal;
  tao->ops->solve          = TaoSolve_NMAnneal;
  tao->ops->view           = TaoView_NMAnneal;
  tao->ops->setfromoptions = TaoSetFromOptions_NMAnneal;
  tao->ops->destroy        = TaoDestroy_NMAnneal;

  sa->seed      = 0;
  sa->t0        = 0.01;
  sa->cooling   = 0.9;
  sa->steps     = 4000;
  sa->tmin      = 1e-6;
  sa->amplitude = NM_SI_AMPLITUDE;

  /* the schedule, not TAO's generic limits, ends a run unless they are set */
  if (!tao->max_it_changed) tao->max_it = 100000;
  if (!tao->max_funcs_changed) tao->max_funcs = -1;
  PetscFunctionReturn(PETSC_SUCCESS);
}
