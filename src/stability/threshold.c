/* Where the flat state's lowest shape eigenvalue crosses zero as one parameter
   varies: a bracketing root finder (Brent) on lambda_shape(p), for the axisymmetric
   spectrum or for one angular mode m (-stability_modes), and the SI eq:43 prediction
   beside it. */
#include "nemamorph/analytic.h"
#include "nemamorph/private/stabilityimpl.h"

/*
  NMFlatShapeEigenvalue - the lowest eigenvalue of the shape block of the Hessian at the
  flat state phi = 0, psi = p->phase; NaN when the eigen-solve did not converge (no
  eigenpair, or eigenvalues missed below the lowest found). Collective.
*/
PetscErrorCode NMFlatShapeEigenvalue(MPI_Comm comm, const NMParams *p, PetscReal *lambda)
{
  NMStabilityOptions opt = {1, 0.0, 1e-12, PETSC_TRUE, "threshold_"}; /* -threshold_eps_type, -threshold_st_type */
  NMProblem          prob;
  NMSpectrum         spec;
  Vec                X;
  DM                 da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemCreate(comm, p, &prob));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMCreateGlobalVector(da, &X));
  PetscCall(NMFlatState(prob, p->phase, X));
  PetscCall(NMSpectrumCompute(prob, X, &opt, &spec));
  PetscCheck(spec.decoupled, comm, PETSC_ERR_PLIB, "The flat state's Hessian couples shape and director (norm %g): the reflection symmetry is broken", (double)spec.coupling_norm);
  *lambda = spec.converged ? spec.lambda_min_shape : NAN;
  PetscCall(NMSpectrumDestroy(&spec));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMFlatModeShapeEigenvalue - the lowest eigenvalue of the shape block of angular mode m
  of the flat state phi = 0, psi = p->phase (NMModeSpectrumCompute: at m = 0 the spectrum
  of NMFlatShapeEigenvalue from the 2-D density); NaN when that block's eigen-solve did
  not converge. Collective.
*/
PetscErrorCode NMFlatModeShapeEigenvalue(MPI_Comm comm, const NMParams *p, PetscInt m, NMCoreModel core, PetscReal *lambda)
{
  /* nev 6, -stability_nev's default: with 1 or 2 the pencil solve of a block can miss its
     lowest eigenvalue and report the block unconverged (m = 1 at -kB 0.1 -sigma 0.1 -k1 1
     -k2 0.1 -k3 0.4 -n 200: nothing found, one eigenvalue missed below) */
  NMStabilityOptions opt = {6, 0.0, 1e-12, PETSC_TRUE, "threshold_"}; /* -threshold_eps_type, -threshold_st_type */
  NMProblem          prob;
  NMModeSpectrum     ms;

  PetscFunctionBeginUser;
  PetscCall(NMProblemCreate(comm, p, &prob));
  PetscCall(NMModeSpectrumCompute(prob, NULL, &opt, 1, &m, core, &ms));
  *lambda = NAN;
  for (PetscInt b = 0; b < ms.nblocks; b++) {
    const NMModeBlock *blk = &ms.blocks[b];
    if (blk->block == NM_BLOCK_SHAPE && blk->converged && blk->nconv > 0) *lambda = blk->eigenvalues[0];
  }
  PetscCall(NMModeSpectrumDestroy(&ms));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* What the search finds the zero of: the axisymmetric shape block (mode < 0) or the
   shape block of angular mode `mode`. */
typedef struct {
  PetscInt    mode;
  NMCoreModel core;
} NMThresholdTarget;

static PetscErrorCode shape_eigenvalue_at(MPI_Comm comm, const NMParams *base, NMParamName which, const NMThresholdTarget *target, PetscReal value, PetscReal *lambda)
{
  NMParams p = *base;

  PetscFunctionBeginUser;
  PetscCall(NMParamsSetValue(&p, which, value));
  PetscCall(NMParamsValidate(comm, &p));
  if (target->mode < 0) PetscCall(NMFlatShapeEigenvalue(comm, &p, lambda));
  else PetscCall(NMFlatModeShapeEigenvalue(comm, &p, target->mode, target->core, lambda));
  PetscFunctionReturn(PETSC_SUCCESS);
}

const char *const NMThresholdStatuses[] = {"converged", "no_crossing", "eigen_not_converged", "max_iterations", "NMThresholdStatus", "NM_THRESHOLD_", NULL};

/* Brent iterations before the search is reported as not converged. */
#define NM_THRESHOLD_MAX_IT 200

/* Brent's method on the target's eigenvalue over [range[0], range[1]] (NMThresholdFind). */
static PetscErrorCode threshold_brent(MPI_Comm comm, const NMParams *base, NMParamName which, const NMThresholdTarget *target, const PetscReal range[2], PetscReal tol, PetscReal *critical, NMThresholdStatus *status)
{
  PetscReal a = range[0], b = range[1], fa, fb, c, fc, d, e;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  *critical = NAN;
  *status   = NM_THRESHOLD_EIGEN_NOT_CONVERGED;
  PetscCall(shape_eigenvalue_at(comm, base, which, target, a, &fa));
  if (PetscIsNanReal(fa)) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(shape_eigenvalue_at(comm, base, which, target, b, &fb));
  if (PetscIsNanReal(fb)) PetscFunctionReturn(PETSC_SUCCESS);
  *status = NM_THRESHOLD_NO_CROSSING;
  if (fa * fb > 0.0) PetscFunctionReturn(PETSC_SUCCESS);
  *status = NM_THRESHOLD_MAX_ITERATIONS;
  c = a, fc = fa, d = e = b - a;
  for (PetscInt it = 0; it < NM_THRESHOLD_MAX_IT; it++) {
    if (fb * fc > 0.0) c = a, fc = fa, d = e = b - a;
    if (PetscAbsReal(fc) < PetscAbsReal(fb)) a = b, b = c, c = a, fa = fb, fb = fc, fc = fa;
    const PetscReal m = 0.5 * (c - b), t = 2.0 * PETSC_MACHINE_EPSILON * PetscAbsReal(b) + 0.5 * tol;
    if (PetscAbsReal(m) <= t || fb == 0.0) {
      *status   = NM_THRESHOLD_CONVERGED;
      *critical = b;
      break;
    }
    if (PetscAbsReal(e) >= t && PetscAbsReal(fa) > PetscAbsReal(fb)) {
      PetscReal p, q, r, s = fb / fa;
      if (a == c) p = 2.0 * m * s, q = 1.0 - s;
      else q = fa / fc, r = fb / fc, p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0)), q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      if (p > 0.0) q = -q;
      else p = -p;
      if (2.0 * p < PetscMin(3.0 * m * q - PetscAbsReal(t * q), PetscAbsReal(e * q))) e = d, d = p / q; /* interpolation */
      else d = m, e = m;                                                                                /* bisection */
    } else d = m, e = m;
    a = b, fa = fb;
    b += PetscAbsReal(d) > t ? d : (m > 0 ? t : -t);
    PetscCall(shape_eigenvalue_at(comm, base, which, target, b, &fb));
    if (PetscIsNanReal(fb)) {
      *status = NM_THRESHOLD_EIGEN_NOT_CONVERGED;
      break;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMThresholdFind - the value of parameter `which` in [range[0], range[1]] where the
  flat state's lowest shape eigenvalue is zero, to `tol` (Brent's method). *status says
  whether it was found: no_crossing when the eigenvalue has the same sign at both ends,
  eigen_not_converged when an eigen-solve failed (the search stops there),
  max_iterations when Brent did not meet tol; *critical is NaN unless converged.
  Collective.
*/
PetscErrorCode NMThresholdFind(MPI_Comm comm, const NMParams *base, NMParamName which, const PetscReal range[2], PetscReal tol, PetscReal *critical, NMThresholdStatus *status)
{
  const NMThresholdTarget target = {-1, NM_CORE_PROJECTED};

  PetscFunctionBeginUser;
  PetscCall(threshold_brent(comm, base, which, &target, range, tol, critical, status));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMThresholdFindMode - NMThresholdFind() for the shape block of angular mode m of the
  flat state (NMFlatModeShapeEigenvalue, core model `core`): where mode m loses (or
  gains) stability. m >= 1 needs the flat state's conditions of NMModeSpectrumCompute
  (log grid, a zero edge slope, the edge phase equal to -phase). Collective.
*/
PetscErrorCode NMThresholdFindMode(MPI_Comm comm, const NMParams *base, NMParamName which, const PetscReal range[2], PetscReal tol, PetscInt m, NMCoreModel core, PetscReal *critical, NMThresholdStatus *status)
{
  const NMThresholdTarget target = {m, core};

  PetscFunctionBeginUser;
  PetscCheck(m >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "NMThresholdFindMode: m = %" PetscInt_FMT " < 0", m);
  PetscCall(threshold_brent(comm, base, which, &target, range, tol, critical, status));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static double analytic_margin(const NMParams *base, NMParamName which, double value)
{
  NMParams p = *base;

  if (NMParamsSetValue(&p, which, value)) return NAN;
  return nm_an_stability_margin(&p.moduli, p.phase);
}

/*
  NMThresholdAnalytic - the Delta -> 0 prediction of SI eq:43 for the same search: the
  root of its margin in the range (bisection), NaN when it does not change sign there
  (as for sigma and core_radius, which eq:43 does not contain).
*/
PetscReal NMThresholdAnalytic(const NMParams *base, NMParamName which, const PetscReal range[2])
{
  double a = range[0], b = range[1], fa = analytic_margin(base, which, a), fb = analytic_margin(base, which, b);

  if (fa * fb > 0.0 || (fa == 0.0 && fb == 0.0)) return NAN;
  for (int it = 0; it < 200 && b - a > 1e-15 * PetscMax(1.0, PetscAbsReal(a)); it++) {
    const double mid = 0.5 * (a + b), fm = analytic_margin(base, which, mid);
    if ((fm > 0.0) == (fa > 0.0)) a = mid, fa = fm;
    else b = mid;
  }
  return 0.5 * (a + b);
}
