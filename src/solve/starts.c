/* The documented set of starting states of a multi-start solve: tangent-angle
   profiles (flat, cone, dome, pointy, inverted) crossed with uniform phases. */
#include "nemamorph/private/optionstable.h"
#include "nemamorph/private/solveimpl.h"

/* Tangent angle (radians) at the core of the perturbed flat start. */
#define NM_FLAT_START_PERTURBATION 1e-3

const char *const NMStartShapes[] = {"flat", "cone", "dome", "pointy", "inverted", "NMStartShape", "NM_START_", NULL};

/* Tangent angle of a start at s = (r - Delta)/(1 - Delta) in [0, 1], for an amplitude a > 0
   and a sign: negative phi makes the apex point up (zeta(0) > 0). */
static PetscReal start_phi(NMStartShape shape, PetscReal s, PetscReal a)
{
  switch (shape) {
  case NM_START_FLAT:
    /* a small pointy perturbation, so that an unstable flat state is left */
    return NM_FLAT_START_PERTURBATION * (1.0 - s);
  case NM_START_CONE: return a;
  case NM_START_DOME: return a * s;
  case NM_START_POINTY: return a * (1.0 - s);
  case NM_START_INVERTED: return a * PetscCosReal(PETSC_PI * s);
  }
  return 0.0;
}

/*
  NMStartFill - the start (shape, sign, phase) as a state in X, projected into the bounds.
*/
PetscErrorCode NMStartFill(NMProblem prob, const NMStart *start, Vec X)
{
  const NMParams  *p;
  const PetscReal *r;
  NMNode          *x;
  PetscInt         xs, xm;
  DM               da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetParams(prob, &p));
  PetscCall(NMProblemGetRadii(prob, &r));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(DMDAGetCorners(da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    const PetscReal s = (r[i] - p->core_radius) / (1.0 - p->core_radius);
    x[i].phi          = -start->sign * start_phi(start->shape, s, start->amplitude);
    x[i].psi          = start->phase;
  }
  PetscCall(DMDAVecRestoreArray(da, X, &x));
  PetscCall(NMProblemProject(prob, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* "cone+/0.8" and the like. */
PetscErrorCode NMStartName(const NMStart *start, char *name, size_t len)
{
  PetscFunctionBeginUser;
  PetscCall(PetscSNPrintf(name, len, "%s%s/psi=%.3g", NMStartShapes[start->shape], start->shape == NM_START_FLAT ? "" : (start->sign > 0 ? "+" : "-"), (double)start->phase));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMStartOptionsSetDefaults - every profile, the phases 0, 0.8, 1.5, amplitude 1. */
PetscErrorCode NMStartOptionsSetDefaults(NMStartOptions *opt)
{
  static const NMStartShape shapes[] = {NM_START_FLAT, NM_START_CONE, NM_START_DOME, NM_START_POINTY, NM_START_INVERTED};
  static const PetscReal    phases[] = {0.0, 0.8, 1.5};

  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(opt, sizeof(*opt)));
  opt->nshapes   = (PetscInt)(sizeof(shapes) / sizeof(shapes[0]));
  opt->nphases   = (PetscInt)(sizeof(phases) / sizeof(phases[0]));
  opt->amplitude = 1.0;
  PetscCall(PetscArraycpy(opt->shapes, shapes, opt->nshapes));
  PetscCall(PetscArraycpy(opt->phases, phases, opt->nphases));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMStartOptionsFromOptions - the start options of a multi-start solve: -starts,
  -start_phases and -start_amplitude (defaults: NMStartOptionsSetDefaults()).
*/
PetscErrorCode NMStartOptionsFromOptions(MPI_Comm comm, NMStartOptions *opt)
{
  const char    *text;
  NMStartOptions def;
  NMStartShape   shapes[NM_MAX_START_LIST];
  PetscReal      phases[NM_MAX_START_LIST], amplitude;
  PetscInt       nshapes = NM_MAX_START_LIST, nphases = NM_MAX_START_LIST;
  PetscBool      set_shapes, set_phases;

  static const char *const numbers[] = {"-start_amplitude", NULL};

  PetscFunctionBeginUser;
  PetscCall(NMStartOptionsSetDefaults(&def));
  PetscCall(PetscArraycpy(shapes, def.shapes, NM_MAX_START_LIST));
  PetscCall(PetscArraycpy(phases, def.phases, NM_MAX_START_LIST));
  amplitude = def.amplitude;
  PetscCall(NMOptionsCheckNumbers(comm, numbers, PETSC_FALSE));
  PetscCall(NMOptionsCheckListLength(comm, "-starts", NM_MAX_START_LIST));
  PetscCall(NMOptionsCheckListLength(comm, "-start_phases", NM_MAX_START_LIST));
  PetscOptionsBegin(comm, NULL, "nemamorph multi-start", "");
  PetscCall(NMOptionHelp("-starts", &text));
  PetscCall(PetscOptionsEnumArray("-starts", text, "", NMStartShapes, (PetscEnum *)shapes, &nshapes, &set_shapes));
  PetscCall(NMOptionHelp("-start_phases", &text));
  PetscCall(PetscOptionsRealArray("-start_phases", text, "", phases, &nphases, &set_phases));
  PetscCall(NMOptionHelp("-start_amplitude", &text));
  PetscCall(PetscOptionsReal("-start_amplitude", text, "", amplitude, &amplitude, NULL));
  PetscOptionsEnd();
  if (!set_shapes) nshapes = def.nshapes;
  if (!set_phases) nphases = def.nphases;
  PetscCheck(nshapes > 0, comm, PETSC_ERR_USER_INPUT, "Option -starts needs at least one profile");
  PetscCheck(nphases > 0, comm, PETSC_ERR_USER_INPUT, "Option -start_phases needs at least one phase");
  PetscCheck(!PetscIsInfOrNanReal(amplitude) && amplitude > 0.0 && amplitude < PETSC_PI / 2, comm, PETSC_ERR_USER_INPUT, "Option -start_amplitude must lie in (0, pi/2) radians (got %.17g; pi/2 = %.17g)", (double)amplitude, (double)(PETSC_PI / 2));
  for (PetscInt k = 0; k < nphases; k++)
    PetscCheck(!PetscIsInfOrNanReal(phases[k]) && phases[k] >= 0.0 && phases[k] <= PETSC_PI / 2, comm, PETSC_ERR_USER_INPUT, "Option -start_phases: each phase must lie in [0, pi/2] (got %.17g; pi/2 = %.17g)", (double)phases[k],
               (double)(PETSC_PI / 2));
  PetscCall(PetscArraycpy(opt->shapes, shapes, nshapes));
  PetscCall(PetscArraycpy(opt->phases, phases, nphases));
  opt->nshapes   = nshapes;
  opt->nphases   = nphases;
  opt->amplitude = amplitude;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMStartListCreate - the starts of a multi-start solve of the scene p from the start
  options. With the reflection symmetry only apex-up starts are made. Free with PetscFree().
*/
PetscErrorCode NMStartListCreate(const NMStartOptions *opt, const NMParams *p, NMStart **starts, PetscInt *nstarts)
{
  const NMStartShape *shapes    = opt->shapes;
  const PetscReal     amplitude = opt->amplitude;
  const PetscInt      nshapes   = opt->nshapes;
  PetscReal           phases[NM_MAX_START_LIST];
  PetscInt            nphases = opt->nphases, count = 0;

  PetscFunctionBeginUser;
  PetscCall(PetscArraycpy(phases, opt->phases, nphases));
  /* a prescribed phase makes every phase of a start the same */
  if (p->phase_mode == NM_PHASE_PRESCRIBED) {
    nphases   = 1;
    phases[0] = p->phase;
  }
  PetscCall(PetscMalloc1(2 * nshapes * nphases, starts));
  for (PetscInt a = 0; a < nshapes; a++)
    for (PetscInt b = 0; b < nphases; b++)
      for (PetscInt sign = 1; sign >= -1; sign -= 2) {
        if (sign < 0 && (shapes[a] == NM_START_FLAT || NMParamsReflectionSymmetric(p))) continue;
        (*starts)[count].shape     = shapes[a];
        (*starts)[count].sign      = (PetscReal)sign;
        (*starts)[count].phase     = phases[b];
        (*starts)[count].amplitude = amplitude;
        count++;
      }
  *nstarts = count;
  PetscFunctionReturn(PETSC_SUCCESS);
}
