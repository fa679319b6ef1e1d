/* The discretization NMPROBLEMMONGEP1: the surface in the Monge gauge (tangent angle
   phi(r), director phase psi(r)), P1 elements on a radial grid uniform in t = ln r or
   in r, the density evaluated once per cell at its midpoint (energy.c, profile.c).
   A second gauge, element order or quadrature is a new file like this one that
   registers its type (NMProblemRegister) and fills NMProblemOps. */
#include "nemamorph/private/problemimpl.h"

static PetscErrorCode build_grid(NMProblem prob)
{
  const NMParams *p = &prob->params;
  const PetscInt  n = p->n;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc2(n + 1, &prob->x, n + 1, &prob->r));
  for (PetscInt i = 0; i <= n; i++) {
    const PetscReal frac = (PetscReal)i / (PetscReal)n;
    if (p->grid == NM_GRID_LOG) {
      prob->x[i] = PetscLogReal(p->core_radius) * (1.0 - frac);
      prob->r[i] = PetscExpReal(prob->x[i]);
    } else {
      prob->x[i] = p->core_radius + (1.0 - p->core_radius) * frac;
      prob->r[i] = prob->x[i];
    }
  }
  /* the ends exactly */
  prob->r[0] = p->core_radius;
  prob->r[n] = 1.0;
  prob->x[n] = p->grid == NM_GRID_LOG ? 0.0 : 1.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Bounds: |phi| <= pi/2 - gauge_margin, psi in [0, pi/2]; fixed values as equal bounds. */
static PetscErrorCode build_bounds(NMProblem prob)
{
  const NMParams *p       = &prob->params;
  const PetscReal phi_max = NMParamsPhiBound(p);
  NMNode         *lo, *hi;
  PetscInt        xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMCreateGlobalVector(prob->da, &prob->lower));
  PetscCall(VecDuplicate(prob->lower, &prob->upper));
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, prob->lower, &lo));
  PetscCall(DMDAVecGetArray(prob->da, prob->upper, &hi));
  for (PetscInt i = xs; i < xs + xm; i++) {
    lo[i].phi = -phi_max;
    hi[i].phi = phi_max;
    lo[i].psi = 0.0;
    hi[i].psi = PETSC_PI / 2;
    if (p->phase_mode == NM_PHASE_PRESCRIBED) lo[i].psi = hi[i].psi = p->phase;
    if (i == p->n && p->bc_slope == NM_SLOPE_CLAMPED) lo[i].phi = hi[i].phi = PetscAtanReal(p->slope);
    if (i == p->n && p->bc_phase == NM_EDGE_PHASE_FIXED) lo[i].psi = hi[i].psi = p->phase_edge;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, prob->lower, &lo));
  PetscCall(DMDAVecRestoreArray(prob->da, prob->upper, &hi));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemCellMetric - width (in the grid coordinate x) of cell i, and the radius and
  dr/dx at its midpoint, where the energy is evaluated.
*/
NMMetric NMProblemCellMetric(NMProblem prob, PetscInt i, PetscReal *width)
{
  const PetscReal x_mid = 0.5 * (prob->x[i] + prob->x[i + 1]);
  NMMetric        met;

  *width   = prob->x[i + 1] - prob->x[i];
  met.r    = prob->params.grid == NM_GRID_LOG ? PetscExpReal(x_mid) : x_mid;
  met.drdx = prob->params.grid == NM_GRID_LOG ? met.r : 1.0;
  return met;
}

/* The flat state phi = 0 with the uniform phase psi, projected into the bounds. */
static PetscErrorCode flat_state(NMProblem prob, PetscReal psi, Vec X)
{
  NMNode  *x;
  PetscInt xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    x[i].phi = 0.0;
    x[i].psi = psi;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
  PetscCall(NMProblemProject(prob, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The grid and the bounds, which carry the boundary conditions. */
static PetscErrorCode setup(NMProblem prob)
{
  PetscFunctionBeginUser;
  PetscCall(build_grid(prob));
  PetscCall(build_bounds(prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemCreate_MongeP1 - fill the operations of the Monge-gauge P1 midpoint type. */
PetscErrorCode NMProblemCreate_MongeP1(NMProblem prob)
{
  PetscFunctionBeginUser;
  prob->ops.setup      = setup;
  prob->ops.energy     = NMProblemEnergy_MongeP1;
  prob->ops.hessian    = NMProblemHessian_MongeP1;
  prob->ops.profile    = NMProfileCompute_MongeP1;
  prob->ops.flat_state = flat_state;
  PetscFunctionReturn(PETSC_SUCCESS);
}
