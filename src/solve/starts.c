/* The documented set of starting states of a multi-start solve: tangent-angle
   profiles (flat, cone, dome, pointy, inverted) crossed with uniform phases; and a
   stored state (-initial_state) put on the problem's nodes. */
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

/* Relative tolerance of "the same radius" between a stored node and a problem's node:
   a few roundings, so that a state stored by the same discretization is copied exactly. */
#define NM_STORED_RADIUS_RTOL (16 * PETSC_MACHINE_EPSILON)

static PetscBool same_radius(PetscReal a, PetscReal b)
{
  return (PetscBool)(PetscAbsReal(a - b) <= NM_STORED_RADIUS_RTOL * PetscMax(PetscAbsReal(a), PetscAbsReal(b)));
}

/* Whether the stored nodes are the problem's nodes (same n, grid, core radius and element order). */
static PetscBool same_nodes(const NMStoredState *st, const PetscReal *r, PetscInt nodes)
{
  if (st->count != nodes) return PETSC_FALSE;
  for (PetscInt i = 0; i < nodes; i++)
    if (!same_radius(st->r[i], r[i])) return PETSC_FALSE;
  return PETSC_TRUE;
}

/* The grid coordinate of a radius: ln r on the log grid, r on the uniform one. */
static PetscReal grid_coordinate(NMGridType grid, PetscReal r)
{
  return grid == NM_GRID_LOG ? PetscLogReal(r) : r;
}

/* The stored values f (phi or psi) at the radius r, linear in the grid coordinate between
   the two stored nodes around r, clamped to the end values outside the stored nodes. */
static PetscReal interpolate_stored(const NMStoredState *st, NMGridType grid, const PetscReal *f, PetscReal r)
{
  const PetscReal t  = grid_coordinate(grid, r);
  PetscInt        lo = 0, hi = st->count - 1;
  PetscReal       t0, t1;

  if (r <= st->r[0]) return f[0];
  if (r >= st->r[hi]) return f[hi];
  while (hi - lo > 1) { /* st->r[lo] < r < st->r[hi] */
    const PetscInt mid = (lo + hi) / 2;
    if (st->r[mid] <= r) lo = mid;
    else hi = mid;
  }
  t0 = grid_coordinate(grid, st->r[lo]);
  t1 = grid_coordinate(grid, st->r[hi]);
  return f[lo] + (f[hi] - f[lo]) * (t - t0) / (t1 - t0);
}

/*
  NMStoredStateFill - the stored state st on the nodes of prob in X: phi and psi copied
  when the stored node radii are the problem's (to rounding), else interpolated linearly
  in ln r (log grid) or r (uniform grid) of the problem's grid, clamped at the ends; then
  projected into the bounds, which sets the problem's boundary conditions (a clamped
  slope, a fixed edge phase, a prescribed phase) and the gauge. A stored state of another
  core radius (another domain) is refused.

  Collective on prob.
*/
PetscErrorCode NMStoredStateFill(NMProblem prob, const NMStoredState *st, Vec X)
{
  const NMParams  *p;
  const PetscReal *r;
  NMNode          *x;
  PetscInt         xs, xm;
  PetscBool        copy;
  MPI_Comm         comm;
  DM               da;

  PetscFunctionBeginUser;
  PetscCall(NMProblemGetComm(prob, &comm));
  PetscCall(NMProblemGetParams(prob, &p));
  PetscCall(NMProblemGetRadii(prob, &r));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCheck(st->count >= 2, comm, PETSC_ERR_USER_INPUT, "Option -initial_state: the stored state %s has %" PetscInt_FMT " nodes (at least 2 needed)", st->name, st->count);
  PetscCheck(same_radius(st->r[0], r[0]), comm, PETSC_ERR_USER_INPUT, "Option -initial_state: the stored state %s has the core radius %.17g, the scene %.17g (another domain: set -core_radius to the stored one)", st->name, (double)st->r[0],
             (double)r[0]);
  PetscCheck(same_radius(st->r[st->count - 1], r[p->n]), comm, PETSC_ERR_USER_INPUT, "Option -initial_state: the stored state %s ends at r = %.17g, not at the membrane's edge r = %.17g", st->name, (double)st->r[st->count - 1], (double)r[p->n]);
  copy = same_nodes(st, r, p->n + 1);
  PetscCall(PetscInfo(NULL, "nemamorph: -initial_state %s: %" PetscInt_FMT " stored nodes %s the %" PetscInt_FMT " nodes of the scene\n", st->name, st->count, copy ? "copied to" : "interpolated linearly to", p->n + 1));
  PetscCall(DMDAGetCorners(da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    x[i].phi = copy ? st->phi[i] : interpolate_stored(st, p->grid, st->phi, r[i]);
    x[i].psi = copy ? st->psi[i] : interpolate_stored(st, p->grid, st->psi, r[i]);
  }
  PetscCall(DMDAVecRestoreArray(da, X, &x));
  PetscCall(NMProblemProject(prob, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMStoredStateCopy - a copy of a stored state (free with NMStoredStateDestroy()). Not collective. */
PetscErrorCode NMStoredStateCopy(const NMStoredState *from, NMStoredState *to)
{
  PetscFunctionBeginUser;
  PetscCall(PetscMemzero(to, sizeof(*to)));
  PetscCall(PetscStrncpy(to->name, from->name, sizeof(to->name)));
  if (from->count <= 0) PetscFunctionReturn(PETSC_SUCCESS);
  to->count = from->count;
  PetscCall(PetscMalloc3(to->count, &to->r, to->count, &to->phi, to->count, &to->psi));
  PetscCall(PetscArraycpy(to->r, from->r, to->count));
  PetscCall(PetscArraycpy(to->phi, from->phi, to->count));
  PetscCall(PetscArraycpy(to->psi, from->psi, to->count));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMStoredStateDestroy - free the arrays of a stored state (count 0 after). Not collective. */
PetscErrorCode NMStoredStateDestroy(NMStoredState *st)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree3(st->r, st->phi, st->psi));
  st->count = 0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMStartFill - the start (shape, sign, phase; or a stored state) as a state in X,
  projected into the bounds.
*/
PetscErrorCode NMStartFill(NMProblem prob, const NMStart *start, Vec X)
{
  const NMParams  *p;
  const PetscReal *r;
  NMNode          *x;
  PetscInt         xs, xm;
  DM               da;

  PetscFunctionBeginUser;
  if (start->stored) {
    PetscCall(NMStoredStateFill(prob, start->stored, X));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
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

/* "cone+/0.8" and the like; a stored state's name ("file:/minima/0"). */
PetscErrorCode NMStartName(const NMStart *start, char *name, size_t len)
{
  PetscFunctionBeginUser;
  if (start->stored) {
    PetscCall(PetscStrncpy(name, start->stored->name, len));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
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
  opt->nshapes    = nshapes;
  opt->nphases    = nphases;
  opt->amplitude  = amplitude;
  opt->shapes_set = set_shapes;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMStartListCreate - the starts of a multi-start solve of the scene p from the start
  options. With the reflection symmetry only apex-up starts are made. With a stored
  initial state (NMSolverSetInitialState) it is the first start, and the only one
  unless -starts was given. Free with PetscFree().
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
  PetscCall(PetscMalloc1(2 * nshapes * nphases + 1, starts));
  if (opt->stored.count > 0) {
    PetscCall(PetscMemzero(&(*starts)[count], sizeof(NMStart)));
    (*starts)[count++].stored = &opt->stored;
    if (!opt->shapes_set) {
      *nstarts = count;
      PetscFunctionReturn(PETSC_SUCCESS);
    }
  }
  for (PetscInt a = 0; a < nshapes; a++)
    for (PetscInt b = 0; b < nphases; b++)
      for (PetscInt sign = 1; sign >= -1; sign -= 2) {
        if (sign < 0 && (shapes[a] == NM_START_FLAT || NMParamsReflectionSymmetric(p))) continue;
        (*starts)[count].shape     = shapes[a];
        (*starts)[count].sign      = (PetscReal)sign;
        (*starts)[count].phase     = phases[b];
        (*starts)[count].amplitude = amplitude;
        (*starts)[count].stored    = NULL;
        count++;
      }
  *nstarts = count;
  PetscFunctionReturn(PETSC_SUCCESS);
}
