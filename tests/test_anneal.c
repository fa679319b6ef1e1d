/* The TAO type nmanneal (the paper's simulated annealing, src/tao/anneal.c) on the
   Fig. 1d scene (kB = sigma = 0.1, k1 = k3 = 0.5, k2 = 0, prescribed phase 0) at
   n = 50, from a cone start: it ends within 1e-3 (relative) of the energy blmvm and
   bnls (exact Hessian) find (they agree to 1e-9), without a single gradient evaluation and without moving
   the fixed values; the same seed gives a bit-identical energy and state, another
   seed a different state. The annealing runs with its default settings; extra
   options (e.g. -tao_nmanneal_steps 20, to see the accuracy check fail) are honoured,
   as are -tao_* options by the bnls reference solve. */
#include "nemamorph.h"
#include "nemamorph/private/problemimpl.h" /* the test reads the problem's DMDA, radii and Hessian matrix */
#include "nm_test.h"

typedef struct {
  NMProblem prob;
  PetscInt  nobj, ngrad;
} Counter;

static PetscErrorCode count_objective(Tao tao, Vec X, PetscReal *f, void *ctx)
{
  Counter *c = (Counter *)ctx;

  PetscFunctionBeginUser;
  c->nobj++;
  PetscCall(NMProblemEnergy(c->prob, X, f, NULL));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode count_objective_gradient(Tao tao, Vec X, PetscReal *f, Vec G, void *ctx)
{
  Counter *c = (Counter *)ctx;

  PetscFunctionBeginUser;
  c->ngrad++;
  PetscCall(NMProblemEnergy(c->prob, X, f, G));
  PetscFunctionReturn(PETSC_SUCCESS);
}

typedef struct {
  PetscReal          energy, time;
  TaoConvergedReason reason;
  PetscInt           stages, nobj, ngrad;
  Vec                X;
} Run;

/* minimize from the cone start (phi = -1, psi = 0, projected) with a TAO of this type */
static PetscErrorCode run(NMProblem prob, TaoType type, PetscInt seed, Run *out)
{
  Tao       tao;
  Counter   c = {prob, 0, 0};
  NMNode   *x;
  PetscInt  xs, xm;
  PetscReal t0, t1;

  PetscFunctionBeginUser;
  PetscCall(DMCreateGlobalVector(prob->da, &out->X));
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, out->X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    x[i].phi = -1.0;
    x[i].psi = 0.0;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, out->X, &x));
  PetscCall(NMProblemProject(prob, out->X));

  PetscCall(TaoCreate(prob->comm, &tao));
  PetscCall(TaoSetType(tao, type));
  PetscCall(TaoSetSolution(tao, out->X));
  PetscCall(NMProblemSetTaoCallbacks(prob, tao));
  /* the same callbacks, counted */
  PetscCall(TaoSetObjective(tao, count_objective, &c));
  PetscCall(TaoSetObjectiveAndGradient(tao, NULL, count_objective_gradient, &c));
  PetscCall(TaoSetTolerances(tao, 1e-10, 0.0, 0.0));
  if (seed >= 0) {
    char value[32];
    PetscCall(PetscSNPrintf(value, sizeof(value), "%" PetscInt_FMT, seed));
    PetscCall(PetscOptionsSetValue(NULL, "-tao_nmanneal_seed", value));
  }
  PetscCall(TaoSetFromOptions(tao));
  PetscCall(PetscTime(&t0));
  PetscCall(TaoSolve(tao));
  PetscCall(PetscTime(&t1));
  PetscCall(TaoGetSolutionStatus(tao, &out->stages, NULL, NULL, NULL, NULL, &out->reason));
  PetscCall(TaoDestroy(&tao));
  PetscCall(NMProblemEnergy(prob, out->X, &out->energy, NULL));
  out->time  = t1 - t0;
  out->nobj  = c.nobj;
  out->ngrad = c.ngrad;
  PetscCall(PetscPrintf(prob->comm, "# %-8s energy %.12f  reason %s  iterations %" PetscInt_FMT "  objective-only evaluations %" PetscInt_FMT "  objective+gradient evaluations %" PetscInt_FMT "  time %.4f s\n", type, (double)out->energy,
                        TaoConvergedReasons[out->reason], out->stages, out->nobj, out->ngrad, out->time));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscReal max_diff(Vec a, Vec b)
{
  Vec       d;
  PetscReal m = PETSC_MAX_REAL;

  if (VecDuplicate(a, &d)) return m;
  if (!VecWAXPY(d, -1.0, a, b)) VecNorm(d, NORM_INFINITY, &m);
  VecDestroy(&d);
  return m;
}

/* largest |psi_i - phase| over the nodes */
static PetscReal psi_drift(NMProblem prob, Vec X)
{
  const NMNode *x;
  PetscInt      xs, xm;
  PetscReal     m = 0.0, g = 0.0;

  DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL);
  DMDAVecGetArrayRead(prob->da, X, &x);
  for (PetscInt i = xs; i < xs + xm; i++) m = PetscMax(m, PetscAbsReal(x[i].psi - prob->params.phase));
  DMDAVecRestoreArrayRead(prob->da, X, &x);
  MPIU_Allreduce(&m, &g, 1, MPIU_REAL, MPIU_MAX, prob->comm);
  return g;
}

int main(int argc, char **argv)
{
  NMParams  p;
  NMProblem prob;
  Run       ref, lmvm, sa, again, other;
  PetscInt  seed = 0; /* the default seed; -test_seed to try another */
  char      what[160];

  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-test_seed", &seed, NULL));

  /* Fig. 1d: an aster on a conical surface */
  PetscCall(NMParamsSetDefaults(&p));
  p.moduli.kB    = 0.1;
  p.moduli.sigma = 0.1;
  p.moduli.k1    = 0.5;
  p.moduli.k2    = 0.0;
  p.moduli.k3    = 0.5;
  p.phase_mode   = NM_PHASE_PRESCRIBED;
  p.phase        = 0.0;
  p.n            = 50;
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &p, &prob));

  PetscCall(run(prob, TAOBNLS, -1, &ref));
  nm_check(ref.reason > 0, "bnls (exact Hessian) converges from the cone start", (double)ref.reason, 1);

  PetscCall(run(prob, TAOBLMVM, -1, &lmvm));
  nm_check_rel("blmvm reaches the minimum bnls finds (1e-9 relative)", lmvm.energy, ref.energy, 1e-9);

  PetscCall(run(prob, "nmanneal", seed, &sa));
  PetscCall(PetscSNPrintf(what, sizeof(what), "nmanneal (seed %" PetscInt_FMT ") energy within 1e-3 relative of blmvm", seed));
  nm_check_rel(what, sa.energy, lmvm.energy, 1e-3);
  nm_check(sa.reason == TAO_CONVERGED_USER, "nmanneal stops on its temperature rule (TAO_CONVERGED_USER)", (double)sa.reason, (double)TAO_CONVERGED_USER);
  PetscCall(PetscSNPrintf(what, sizeof(what), "nmanneal (seed %" PetscInt_FMT ") energy within 1e-3 relative of bnls", seed));
  nm_check_rel(what, sa.energy, ref.energy, 1e-3);
  nm_check(sa.energy >= ref.energy - 1e-10 * PetscAbsReal(ref.energy), "nmanneal energy not below the bnls minimum", sa.energy, ref.energy);
  nm_check(sa.ngrad == 0, "nmanneal evaluates no gradient", (double)sa.ngrad, 0);
  nm_check(psi_drift(prob, sa.X) == 0.0, "nmanneal keeps the prescribed phase exactly fixed: max |psi - 0|", psi_drift(prob, sa.X), 0);

  PetscCall(run(prob, "nmanneal", seed, &again));
  nm_check(again.energy == sa.energy, "same seed twice: bit-identical energy (difference)", again.energy - sa.energy, 0);
  nm_check(max_diff(again.X, sa.X) == 0.0, "same seed twice: bit-identical state (max |difference|)", max_diff(again.X, sa.X), 0);

  PetscCall(run(prob, "nmanneal", seed + 1, &other));
  nm_check(max_diff(other.X, sa.X) > 0.0, "another seed: a different state (max |difference|)", max_diff(other.X, sa.X), 0);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "# time: bnls %.4f s, nmanneal %.3f s (ratio %.0f)\n", ref.time, sa.time, sa.time / ref.time));

  PetscCall(VecDestroy(&ref.X));
  PetscCall(VecDestroy(&lmvm.X));
  PetscCall(VecDestroy(&sa.X));
  PetscCall(VecDestroy(&again.X));
  PetscCall(VecDestroy(&other.X));
  PetscCall(NMProblemDestroy(&prob));
  PetscCall(SlepcFinalize());
  return nm_test_finish();
}
