/* The discrete energy of the P1 scheme, its gradient and its Hessian, all from the
   pointwise density nm_density(). On cell i (nodes i, i+1) the density is evaluated at
   each point of the type's quadrature rule (one: the midpoint; two: Gauss-Legendre),
   with the interpolated nodal values there and their difference quotients, and summed
   with the rule's weights; the core cap is added at node 0. */
#include "nemamorph/private/problemimpl.h"
#include "nemamorph/private/sysimpl.h"

/* Number of element unknowns: (phi_i, psi_i, phi_{i+1}, psi_{i+1}). */
#define NM_ELEM 4

typedef struct {
  PetscReal width;               /* cell width in the grid coordinate */
  PetscInt  npoints;             /* quadrature points */
  PetscReal xi[NM_QUAD_MAX];     /* their place in the cell, in [0, 1] */
  PetscReal weight[NM_QUAD_MAX]; /* 2 pi width w_q */
  NMMetric  metric[NM_QUAD_MAX]; /* radius and dr/dx there */
} NMCell;

static NMCell cell_geometry(NMProblem prob, PetscInt i)
{
  const NMQuadRule *rule = &((NMProblem_MongeP1 *)prob->data)->rule;
  NMCell            cell;

  cell.width   = prob->x[i + 1] - prob->x[i];
  cell.npoints = rule->npoints;
  for (PetscInt q = 0; q < rule->npoints; q++) {
    cell.xi[q]     = rule->xi[q];
    cell.weight[q] = 2.0 * PETSC_PI * cell.width * rule->w[q];
    cell.metric[q] = NMProblemPointMetric_MongeP1(prob, i, rule->xi[q]);
  }
  return cell;
}

/* The linear map from the element unknowns to the density arguments at the point xi
   of the cell: args = A elem, with rows (phi, dphi/dx, psi, dpsi/dx). */
static void point_map(PetscReal xi, PetscReal width, PetscReal A[NM_NARG][NM_ELEM])
{
  const PetscReal inv = 1.0 / width;

  PetscMemzero(A, sizeof(PetscReal) * NM_NARG * NM_ELEM);
  A[NM_ARG_PHI][0]  = 1.0 - xi;
  A[NM_ARG_PHI][2]  = xi;
  A[NM_ARG_DPHI][0] = -inv;
  A[NM_ARG_DPHI][2] = inv;
  A[NM_ARG_PSI][1]  = 1.0 - xi;
  A[NM_ARG_PSI][3]  = xi;
  A[NM_ARG_DPSI][1] = -inv;
  A[NM_ARG_DPSI][3] = inv;
}

/*
  NMCellArguments - the density's arguments at the point xi of a cell of the given
  width from its two nodes: the interpolated fields and their difference quotients.
*/
void NMCellArguments(PetscReal xi, PetscReal width, const NMNode *left, const NMNode *right, PetscReal u[NM_NARG])
{
  u[NM_ARG_PHI]  = (1.0 - xi) * left->phi + xi * right->phi;
  u[NM_ARG_DPHI] = (right->phi - left->phi) / width;
  u[NM_ARG_PSI]  = (1.0 - xi) * left->psi + xi * right->psi;
  u[NM_ARG_DPSI] = (right->psi - left->psi) / width;
}

/* Energy of one cell, sum_q 2 pi width w_q g(x_q); with order >= 1 its gradient and
   with order >= 2 its Hessian in the element unknowns. */
static PetscReal cell_energy(const NMModuli *mod, const NMCell *cell, const NMNode *left, const NMNode *right, int order, PetscReal elem_grad[NM_ELEM], PetscReal elem_hess[NM_ELEM * NM_ELEM])
{
  PetscReal energy = 0.0;

  if (order >= 1)
    for (int a = 0; a < NM_ELEM; a++) elem_grad[a] = 0.0;
  if (order >= 2)
    for (int a = 0; a < NM_ELEM * NM_ELEM; a++) elem_hess[a] = 0.0;
  for (PetscInt q = 0; q < cell->npoints; q++) {
    const PetscReal weight = cell->weight[q];
    PetscReal       A[NM_NARG][NM_ELEM], u[NM_NARG], grad[NM_NARG], hess[NM_NARG * NM_NARG];

    NMCellArguments(cell->xi[q], cell->width, left, right, u);
    energy += weight * nm_density(mod, cell->metric[q], u, order, grad, hess, NULL);
    if (order < 1) continue;
    point_map(cell->xi[q], cell->width, A);
    for (int a = 0; a < NM_ELEM; a++)
      for (int k = 0; k < NM_NARG; k++) elem_grad[a] += weight * A[k][a] * grad[k];
    if (order < 2) continue;
    for (int a = 0; a < NM_ELEM; a++)
      for (int b = 0; b < NM_ELEM; b++) {
        PetscReal s = 0.0;
        for (int k = 0; k < NM_NARG; k++)
          for (int l = 0; l < NM_NARG; l++) s += A[k][a] * hess[k * NM_NARG + l] * A[l][b];
        elem_hess[a * NM_ELEM + b] += weight * s;
      }
  }
  return energy;
}

/* Cells this rank evaluates: those whose left node it owns. */
static PetscErrorCode local_cells(NMProblem prob, PetscInt *first, PetscInt *end)
{
  PetscInt xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  *first = xs;
  *end   = PetscMin(xs + xm, prob->params.n);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscBool owns_core_node(NMProblem prob)
{
  PetscInt xs;

  DMDAGetCorners(prob->da, &xs, NULL, NULL, NULL, NULL, NULL);
  return (PetscBool)(xs == 0);
}

/* The energy and its gradient (NMProblemEnergy); PETSC_INFINITY outside the Monge gauge. */
PetscErrorCode NMProblemEnergy_MongeP1(NMProblem prob, Vec X, PetscReal *energy, Vec G)
{
  const NMModuli *mod   = &prob->params.moduli;
  const int       order = G ? 1 : 0;
  const NMNode   *x;
  NMNode         *g     = NULL;
  PetscInt        first = 0, end = 0;
  PetscReal       local = 0.0, elem_grad[NM_ELEM] = {0};
  PetscBool       in_domain = PETSC_TRUE;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(NM_EVENT_ENERGY, X, G, 0, 0));
  PetscCall(DMGlobalToLocal(prob->da, X, INSERT_VALUES, prob->local_x));
  PetscCall(DMDAVecGetArrayRead(prob->da, prob->local_x, &x));
  if (G) {
    PetscCall(VecSet(prob->local_g, 0.0));
    PetscCall(DMDAVecGetArray(prob->da, prob->local_g, &g));
  }
  PetscCall(local_cells(prob, &first, &end));
  for (PetscInt i = first; i < end && in_domain; i++) {
    const NMCell cell = cell_geometry(prob, i);
    if (PetscAbsReal(x[i].phi) >= PETSC_PI / 2 || PetscAbsReal(x[i + 1].phi) >= PETSC_PI / 2) {
      in_domain = PETSC_FALSE;
      break;
    }
    local += cell_energy(mod, &cell, &x[i], &x[i + 1], order, elem_grad, NULL);
    if (G) {
      g[i].phi += elem_grad[0];
      g[i].psi += elem_grad[1];
      g[i + 1].phi += elem_grad[2];
      g[i + 1].psi += elem_grad[3];
    }
  }
  if (in_domain && owns_core_node(prob)) {
    PetscReal d1;
    local += nm_core_energy(mod, prob->params.core_radius, x[0].phi, &d1, NULL);
    if (G) g[0].phi += d1;
  }
  if (!in_domain) local = PETSC_INFINITY;
  PetscCall(DMDAVecRestoreArrayRead(prob->da, prob->local_x, &x));
  if (G) {
    PetscCall(DMDAVecRestoreArray(prob->da, prob->local_g, &g));
    PetscCall(VecSet(G, 0.0));
    PetscCall(DMLocalToGlobal(prob->da, prob->local_g, ADD_VALUES, G));
  }
  PetscCall(MPIU_Allreduce(&local, energy, 1, MPIU_REAL, MPIU_SUM, prob->comm));
  PetscCall(PetscLogEventEnd(NM_EVENT_ENERGY, X, G, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemHessian - assemble the exact Hessian of the discrete energy at X into H
  (block tridiagonal, 2x2 blocks, from DMCreateMatrix).
*/
PetscErrorCode NMProblemHessian_MongeP1(NMProblem prob, Vec X, Mat H)
{
  const NMModuli *mod = &prob->params.moduli;
  const NMNode   *x;
  PetscInt        first = 0, end = 0;
  PetscReal       elem_grad[NM_ELEM], elem_hess[NM_ELEM * NM_ELEM];

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(NM_EVENT_HESSIAN, X, H, 0, 0));
  PetscCall(MatZeroEntries(H));
  PetscCall(DMGlobalToLocal(prob->da, X, INSERT_VALUES, prob->local_x));
  PetscCall(DMDAVecGetArrayRead(prob->da, prob->local_x, &x));
  PetscCall(local_cells(prob, &first, &end));
  for (PetscInt i = first; i < end; i++) {
    const NMCell cell = cell_geometry(prob, i);
    MatStencil   nodes[2];

    cell_energy(mod, &cell, &x[i], &x[i + 1], 2, elem_grad, elem_hess);
    nodes[0].i = i;
    nodes[1].i = i + 1;
    PetscCall(MatSetValuesBlockedStencil(H, 2, nodes, 2, nodes, elem_hess, ADD_VALUES));
  }
  if (owns_core_node(prob)) {
    PetscReal  d2;
    MatStencil core = {0};

    nm_core_energy(mod, prob->params.core_radius, x[0].phi, NULL, &d2);
    core.i = 0;
    core.c = 0;
    PetscCall(MatSetValuesStencil(H, 1, &core, 1, &core, &d2, ADD_VALUES));
  }
  PetscCall(DMDAVecRestoreArrayRead(prob->da, prob->local_x, &x));
  PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
  if (H == prob->hessian) prob->hessian_assemblies++;
  PetscCall(PetscLogEventEnd(NM_EVENT_HESSIAN, X, H, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode tao_objective_gradient(Tao tao, Vec X, PetscReal *f, Vec G, void *ctx)
{
  PetscFunctionBeginUser;
  (void)tao;
  PetscCall(NMProblemEnergy((NMProblem)ctx, X, f, G));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode tao_objective(Tao tao, Vec X, PetscReal *f, void *ctx)
{
  PetscFunctionBeginUser;
  (void)tao;
  PetscCall(NMProblemEnergy((NMProblem)ctx, X, f, NULL));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode tao_hessian(Tao tao, Vec X, Mat H, Mat P, void *ctx)
{
  PetscFunctionBeginUser;
  (void)tao;
  PetscCall(NMProblemHessian((NMProblem)ctx, X, P));
  if (H != P) {
    PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemSetTaoCallbacks - objective, gradient, Hessian and bounds of the problem on a Tao.
*/
PetscErrorCode NMProblemSetTaoCallbacks(NMProblem prob, Tao tao)
{
  PetscFunctionBeginUser;
  PetscCall(TaoSetObjective(tao, tao_objective, prob));
  PetscCall(TaoSetObjectiveAndGradient(tao, NULL, tao_objective_gradient, prob));
  PetscCall(TaoSetHessian(tao, prob->hessian, prob->hessian, tao_hessian, prob));
  PetscCall(TaoSetVariableBounds(tao, prob->lower, prob->upper));
  PetscFunctionReturn(PETSC_SUCCESS);
}
