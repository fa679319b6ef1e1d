/* The discretization NMPROBLEMMONGEP1: the surface in the Monge gauge (tangent angle
   phi(r), director phase psi(r)), P1 elements on a radial grid uniform in t = ln r or
   in r, the cell integrals by a quadrature rule of the type's data: two-point
   Gauss-Legendre (default) or the one-point midpoint rule (energy.c, profile.c).
   The rule is an option of this type (NMProblemSetQuadrature), not a type of its own:
   it changes no unknown, bound or matrix pattern, only the points where the one
   density is evaluated. A second gauge or element order is a new file like this one
   that registers its type (NMProblemRegister) and fills NMProblemOps. */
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
  NMProblemPointMetric_MongeP1 - the radius and dr/dx at the point x_i + xi h_i of cell
  i (xi in [0, 1]). x is formed as (1 - xi) x_i + xi x_i+1, which at xi = 1/2 is
  0.5 (x_i + x_i+1) to the last bit.
*/
NMMetric NMProblemPointMetric_MongeP1(NMProblem prob, PetscInt i, PetscReal xi)
{
  const PetscReal x = (1.0 - xi) * prob->x[i] + xi * prob->x[i + 1];
  NMMetric        met;

  met.r    = prob->params.grid == NM_GRID_LOG ? PetscExpReal(x) : x;
  met.drdx = prob->params.grid == NM_GRID_LOG ? met.r : 1.0;
  return met;
}

/*
  NMProblemCellMetric - width (in the grid coordinate x) of cell i, and the radius and
  dr/dx at its midpoint (where the midpoint rule evaluates the energy, and the profile
  its cell fields with either rule).
*/
NMMetric NMProblemCellMetric(NMProblem prob, PetscInt i, PetscReal *width)
{
  *width = prob->x[i + 1] - prob->x[i];
  return NMProblemPointMetric_MongeP1(prob, i, 0.5);
}

/* The rule on [0, 1]: midpoint (xi 1/2, w 1) or two-point Gauss-Legendre
   (xi = 1/2 -+ 1/(2 sqrt 3), w 1/2 each; exact for cubics). */
static PetscErrorCode set_quadrature(NMProblem prob, NMQuadratureType type)
{
  NMProblem_MongeP1 *mp = (NMProblem_MongeP1 *)prob->data;

  PetscFunctionBeginUser;
  switch (type) {
  case NM_QUADRATURE_MIDPOINT:
    mp->rule.npoints = 1;
    mp->rule.xi[0]   = 0.5;
    mp->rule.w[0]    = 1.0;
    break;
  case NM_QUADRATURE_GAUSS: {
    const PetscReal d = 0.5 / PetscSqrtReal(3.0);
    mp->rule.npoints  = 2;
    mp->rule.xi[0]    = 0.5 - d;
    mp->rule.xi[1]    = 0.5 + d;
    mp->rule.w[0] = mp->rule.w[1] = 0.5;
  } break;
  default: SETERRQ(prob->comm, PETSC_ERR_ARG_OUTOFRANGE, "Unknown quadrature %d: -quadrature takes midpoint or gauss", (int)type);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode destroy(NMProblem prob)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(prob->data));
  PetscFunctionReturn(PETSC_SUCCESS);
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

/* NMProblemCreate_MongeP1 - fill the operations of the Monge-gauge P1 type; its rule is
   the problem's quadrature. */
PetscErrorCode NMProblemCreate_MongeP1(NMProblem prob)
{
  NMProblem_MongeP1 *mp;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(&mp));
  prob->data               = mp;
  prob->ops.destroy        = destroy;
  prob->ops.set_quadrature = set_quadrature;
  PetscCall(set_quadrature(prob, prob->quadrature));
  prob->ops.setup      = setup;
  prob->ops.energy     = NMProblemEnergy_MongeP1;
  prob->ops.hessian    = NMProblemHessian_MongeP1;
  prob->ops.profile    = NMProfileCompute_MongeP1;
  prob->ops.flat_state = flat_state;
  PetscFunctionReturn(PETSC_SUCCESS);
}
