/* The stability check by Sylvester's count (NMSpectrumCountBelow: the sweep's
   -sweep_check inertia) against the spectrum (NMSpectrumCompute: -sweep_check spectrum)
   on the same states: the flat aster (psi = 0) of the Fig. 2c scene at n = 100 on either
   side of its shape threshold in k1 (found by NMThresholdFind, the zero of the flat
   state's lowest shape eigenvalue: one side must be stable, the other unstable, so
   that both verdicts are met), at the threshold itself (a marginal state: its lowest
   eigenvalue is inside +-marginal_tol, so the count below -marginal_tol is 0 and the
   count below +marginal_tol is not), the flat aster with its phase prescribed (every
   psi unknown fixed: the restriction to the free unknowns matters), and a curved state whose Hessian couples shape and
   director (the count of the whole pencil, not of the two blocks apart). On each: the
   verdict "unstable" exactly when the count below -marginal_tol is positive, and the
   count below every midpoint of consecutive eigenvalues the spectrum found equals the
   number found below it. Run on 1 rank (the sequential band of the sweep) and on 2
   (the gathered sub-matrices). */
#include <slepcsys.h>

#include "nemamorph/stability.h"
#include "nm_test.h"

static PetscErrorCode scene(PetscReal k1, NMParams *p)
{
  PetscFunctionBeginUser;
  PetscCall(NMParamsSetDefaults(p));
  PetscCall(NMParamsSetValue(p, NM_PARAM_KB, 0.1));
  PetscCall(NMParamsSetValue(p, NM_PARAM_SIGMA, 0.1));
  PetscCall(NMParamsSetValue(p, NM_PARAM_K1, k1));
  PetscCall(NMParamsSetValue(p, NM_PARAM_K2, 0.1));
  PetscCall(NMParamsSetValue(p, NM_PARAM_K3, 0.4));
  PetscCall(NMParamsSetValue(p, NM_PARAM_CORE_RADIUS, 0.01));
  p->n = 100;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The checks on one state; *verdict: the spectrum's. */
static PetscErrorCode check_state(const char *what, NMProblem prob, Vec X, NMVerdict *verdict)
{
  NMStabilityOptions opt;
  NMSpectrum         spec;
  PetscInt           below, above;
  char               line[256];

  PetscFunctionBeginUser;
  PetscCall(NMStabilityOptionsSetDefaults(&opt));
  opt.nev = 4;
  PetscCall(NMSpectrumCompute(prob, X, &opt, &spec));
  nm_check(spec.converged, "spectrum converged (a test state must have a verdict)", spec.converged, 1);
  PetscCall(NMSpectrumCountBelow(prob, X, &opt, -opt.marginal_tol, &below));
  PetscCall(NMSpectrumCountBelow(prob, X, &opt, opt.marginal_tol, &above));
  PetscCall(PetscSNPrintf(line, sizeof(line), "%s (lambda_min %.3e, %s): count below -marginal_tol > 0 exactly when unstable", what, (double)spec.lambda_min, NMVerdicts[spec.verdict]));
  nm_check((below > 0) == (spec.verdict == NM_UNSTABLE), line, (double)below, spec.verdict == NM_UNSTABLE);
  if (spec.verdict == NM_MARGINAL) {
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: the marginal eigenvalue is below +marginal_tol", what));
    nm_check(above > below, line, (double)above, (double)below + 1);
  }
  for (PetscInt k = 0; k < spec.nconv; k++) {
    const PetscReal next = k + 1 < spec.nconv ? spec.eigenvalues[k + 1] : spec.eigenvalues[k] + 1.0;
    PetscReal       shift;
    PetscInt        count, want = 0;
    if (k + 1 < spec.nconv && next - spec.eigenvalues[k] < 1e-6 * (1.0 + PetscAbsReal(next))) continue; /* no gap to count in */
    shift = k + 1 < spec.nconv ? 0.5 * (spec.eigenvalues[k] + next) : spec.eigenvalues[0] - 1.0;
    for (PetscInt j = 0; j < spec.nconv; j++) want += spec.eigenvalues[j] < shift;
    PetscCall(NMSpectrumCountBelow(prob, X, &opt, shift, &count));
    PetscCall(PetscSNPrintf(line, sizeof(line), "%s: count below %.6e equals the eigenvalues found below it", what, (double)shift));
    nm_check(count == want, line, (double)count, (double)want);
  }
  *verdict = spec.verdict;
  PetscCall(NMSpectrumDestroy(&spec));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The flat aster of the scene at k1; with `prescribed` its phase psi = 0 is prescribed
   (every psi unknown fixed: the pencils hold phi only). */
static PetscErrorCode flat_aster(PetscReal k1, PetscBool prescribed, const char *what, NMVerdict *verdict)
{
  NMParams  p;
  NMProblem prob;
  Vec       X;
  DM        da;

  PetscFunctionBeginUser;
  PetscCall(scene(k1, &p));
  if (prescribed) p.phase_mode = NM_PHASE_PRESCRIBED;
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &p, &prob));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMCreateGlobalVector(da, &X));
  PetscCall(NMFlatState(prob, 0.0, X));
  PetscCall(check_state(what, prob, X, verdict));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* A curved state (phi = 0.3 sin(pi x), psi = 0.4 + 0.3 x on the node index x in [0, 1]):
   not stationary, but its Hessian couples the blocks, which is what is tested. */
static PetscErrorCode curved_state(void)
{
  NMParams  p;
  NMProblem prob;
  Vec       X;
  DM        da;
  NMVerdict verdict;
  NMNode   *x;
  PetscInt  xs, xm;

  PetscFunctionBeginUser;
  PetscCall(scene(0.5, &p));
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &p, &prob));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMCreateGlobalVector(da, &X));
  PetscCall(DMDAGetCorners(da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    const PetscReal t = (PetscReal)i / p.n;
    x[i].phi          = 0.3 * PetscSinReal(PETSC_PI * t);
    x[i].psi          = 0.4 + 0.3 * t;
  }
  PetscCall(DMDAVecRestoreArray(da, X, &x));
  PetscCall(NMProblemProject(prob, X));
  PetscCall(check_state("curved state, coupled blocks", prob, X, &verdict));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  NMParams          p;
  PetscReal         critical, range[2] = {0.0, 1.0};
  NMThresholdStatus status;
  NMVerdict         below, above, at;

  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(scene(0.5, &p));
  PetscCall(NMThresholdFind(PETSC_COMM_WORLD, &p, NM_PARAM_K1, range, 1e-12, &critical, &status));
  nm_check(status == NM_THRESHOLD_CONVERGED, "the flat aster's shape threshold in k1 is found in [0, 1]", (double)status, NM_THRESHOLD_CONVERGED);
  if (status == NM_THRESHOLD_CONVERGED) {
    PetscCall(flat_aster(critical - 0.05, PETSC_FALSE, "flat aster, k1 = k1* - 0.05", &below));
    PetscCall(flat_aster(critical + 0.05, PETSC_FALSE, "flat aster, k1 = k1* + 0.05", &above));
    nm_check((below == NM_STABLE && above == NM_UNSTABLE) || (below == NM_UNSTABLE && above == NM_STABLE), "the two sides of the threshold: one stable, one unstable", (double)below, (double)above);
    PetscCall(flat_aster(critical, PETSC_FALSE, "flat aster at the threshold k1*", &at));
    nm_check(at == NM_MARGINAL, "at the threshold the flat aster is marginal", (double)at, NM_MARGINAL);
  }
  PetscCall(flat_aster(0.5, PETSC_TRUE, "flat aster, psi = 0 prescribed (psi unknowns fixed)", &at));
  PetscCall(curved_state());
  PetscCall(SlepcFinalize());
  return nm_test_finish();
}
