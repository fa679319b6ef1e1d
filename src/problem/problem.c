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
  NMProblem p;

  PetscFunctionBeginUser;
  PetscCall(NMParamsValidate(params));
  PetscCall(PetscNew(&p));
  p->comm   = comm;
  p->params = *params;
  PetscCall(build_grid(p));
  PetscCall(DMDACreate1d(comm, DM_BOUNDARY_NONE, params->n + 1, 2, 1, NULL, &p->da));
  PetscCall(DMSetFromOptions(p->da));
  PetscCall(DMSetUp(p->da));
  {
    PetscInt nodes;
    PetscCall(DMDAGetInfo(p->da, NULL, &nodes, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
    PetscCheck(nodes == params->n + 1, comm, PETSC_ERR_USER_INPUT, "Option -da_grid_x (or -da_refine) changed the number of nodes to %" PetscInt_FMT "; set the grid with -n instead", nodes);
  }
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
  PetscCall(DMDestroy(&(*prob)->da));
  PetscCall(PetscFree(*prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}
