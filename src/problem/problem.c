/* NMProblem: the radial grid, the DMDA of the nodal fields (phi, psi), the bounds
   that carry the boundary conditions, and the Hessian matrix. */
#include "nemamorph.h"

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

/* The problem of a validated scene on the DMDA `da` (n + 1 nodes, dof 2; taken over). */
static PetscErrorCode create_on_da(MPI_Comm comm, const NMParams *params, DM da, NMProblem *prob)
{
  NMProblem p;
  PetscInt  nodes;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetInfo(da, NULL, &nodes, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
  PetscCheck(nodes == params->n + 1, comm, PETSC_ERR_USER_INPUT, "Option -da_grid_x (or -da_refine) changed the number of nodes to %" PetscInt_FMT "; set the grid with -n instead", nodes);
  PetscCall(PetscNew(&p));
  p->comm   = comm;
  p->params = *params;
  p->da     = da;
  PetscCall(build_grid(p));
  PetscCall(DMDASetFieldName(p->da, 0, "phi"));
  PetscCall(DMDASetFieldName(p->da, 1, "psi"));
  PetscCall(DMCreateMatrix(p->da, &p->hessian));
  PetscCall(DMCreateLocalVector(p->da, &p->local_x));
  PetscCall(VecDuplicate(p->local_x, &p->local_g));
  PetscCall(build_bounds(p));
  *prob = p;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemCreate - build the discretized problem of a validated scene.

  Input:
+ comm   - communicator the fields are distributed over
- params - the scene

  Output:
. prob - the problem
*/
PetscErrorCode NMProblemCreate(MPI_Comm comm, const NMParams *params, NMProblem *prob)
{
  DM da;

  PetscFunctionBeginUser;
  PetscCall(NMInitializePackage());
  PetscCall(NMParamsValidate(params));
  PetscCall(DMDACreate1d(comm, DM_BOUNDARY_NONE, params->n + 1, 2, 1, NULL, &da));
  PetscCall(DMSetFromOptions(da));
  PetscCall(DMSetUp(da));
  PetscCall(create_on_da(comm, params, da, prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemGetCoarse - the same scene on a grid of n/2 cells (DMCoarsen of the DMDA),
  with the interpolation from it to this grid (DMCreateInterpolation), created on
  first use and kept with the problem. Both grids are uniform in their coordinate
  (t = ln r or r), so the DMDA's interpolation, linear in the node index, is linear in
  the coordinate: exact for the P1 fields.
*/
PetscErrorCode NMProblemGetCoarse(NMProblem prob, NMProblem *coarse)
{
  NMParams params = prob->params;
  DM       cda;

  PetscFunctionBeginUser;
  if (!prob->coarse) {
    PetscCheck(prob->params.n % 2 == 0 && prob->params.n >= 8, prob->comm, PETSC_ERR_USER_INPUT,
               "Grid sequencing halves the grid: n = %" PetscInt_FMT " must be even at every level and at least 8 (-grid_sequence k needs n divisible by 2^k, n / 2^k >= 4)", prob->params.n);
    params.n = prob->params.n / 2;
    PetscCall(DMCoarsen(prob->da, prob->comm, &cda));
    PetscCall(create_on_da(prob->comm, &params, cda, &prob->coarse));
    PetscCall(DMCreateInterpolation(cda, prob->da, &prob->coarse->interpolation, NULL));
  }
  *coarse = prob->coarse;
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

/* NMProblemProject - clip a state into the bounds, which also sets every fixed value. */
PetscErrorCode NMProblemProject(NMProblem prob, Vec X)
{
  PetscFunctionBeginUser;
  PetscCall(VecMedian(prob->lower, X, prob->upper, X));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode NMProblemDestroy(NMProblem *prob)
{
  PetscFunctionBeginUser;
  if (!*prob) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscFree2((*prob)->x, (*prob)->r));
  PetscCall(VecDestroy(&(*prob)->lower));
  PetscCall(VecDestroy(&(*prob)->upper));
  PetscCall(VecDestroy(&(*prob)->local_x));
  PetscCall(VecDestroy(&(*prob)->local_g));
  PetscCall(MatDestroy(&(*prob)->hessian));
  PetscCall(ISDestroy(&(*prob)->tao_space.is));
  PetscCall(VecDestroy(&(*prob)->tao_space.x));
  PetscCall(VecDestroy(&(*prob)->tao_space.lower));
  PetscCall(VecDestroy(&(*prob)->tao_space.upper));
  PetscCall(VecDestroy(&(*prob)->tao_space.full_x));
  PetscCall(VecDestroy(&(*prob)->tao_space.full_g));
  PetscCall(MatDestroy(&(*prob)->tao_space.hessian));
  for (int k = 0; k < 2; k++) PetscCall(NMTaoSolverDestroy(&(*prob)->solver[k]));
  PetscCall(MatDestroy(&(*prob)->interpolation));
  PetscCall(NMProblemDestroy(&(*prob)->coarse));
  PetscCall(DMDestroy(&(*prob)->da));
  PetscCall(PetscFree(*prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}
