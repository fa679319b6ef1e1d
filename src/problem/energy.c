/* The discrete energy of the Monge-gauge Lagrange elements, its gradient and its
   Hessian, all from the pointwise density nm_density(). On element e (nodes k e .. k e
   + k) the density is evaluated at each point of the element's quadrature rule (the
   midpoint for k = 1, or k + 1 Gauss-Legendre points), with the fields of the element's
   polynomial there and their derivatives in the grid coordinate, and summed with the
   rule's weights; the core cap is added at node 0. For k = 1 this is the P1 scheme,
   to the last bit. */
#include "nemamorph/private/problemimpl.h"
#include "nemamorph/private/sysimpl.h"

/* The most element unknowns: (phi_j, psi_j) for the k + 1 nodes j. */
#define NM_ELEM_MAX (2 * NM_ELEM_NODES_MAX)

typedef struct {
  const NMElement *elem;
  PetscInt         nodes;               /* k + 1 */
  PetscReal        width;               /* element width in the grid coordinate */
  PetscReal        weight[NM_QUAD_MAX]; /* 2 pi width w_q */
  NMMetric         metric[NM_QUAD_MAX]; /* radius and dr/dx at the rule's points */
} NMCell;

static NMCell element_geometry(NMProblem prob, PetscInt e)
{
  const NMElement *elem = &((NMProblem_Monge *)prob->data)->elem;
  const PetscInt   k    = elem->order;
  NMCell           cell;

  cell.elem  = elem;
  cell.nodes = k + 1;
  cell.width = prob->x[k * e + k] - prob->x[k * e];
  for (PetscInt q = 0; q < elem->rule.npoints; q++) {
    cell.weight[q] = 2.0 * PETSC_PI * cell.width * elem->rule.w[q];
    cell.metric[q] = NMProblemElementMetric_Monge(prob, e, elem->rule.xi[q]);
  }
  return cell;
}

/*
  NMElementArguments - the density's arguments at a point of an element of the given
  width from its k + 1 nodes: the fields of the element's polynomial (shape values L)
  and their derivatives in the grid coordinate (dL/dxi / width).
*/
void NMElementArguments(const NMElement *elem, const PetscReal L[NM_ELEM_NODES_MAX], const PetscReal dL[NM_ELEM_NODES_MAX], PetscReal width, const NMNode *node, PetscReal u[NM_NARG])
{
  PetscReal phi = 0.0, dphi = 0.0, psi = 0.0, dpsi = 0.0;

  for (PetscInt j = 0; j <= elem->order; j++) {
    phi += L[j] * node[j].phi;
    dphi += dL[j] * node[j].phi;
    psi += L[j] * node[j].psi;
    dpsi += dL[j] * node[j].psi;
  }
  u[NM_ARG_PHI]  = phi;
  u[NM_ARG_DPHI] = dphi / width;
  u[NM_ARG_PSI]  = psi;
  u[NM_ARG_DPSI] = dpsi / width;
}

/* Energy of one element, sum_q 2 pi width w_q g(x_q); with order >= 1 its gradient and
   with order >= 2 its Hessian in the element unknowns (node-major: phi_0, psi_0, ...).
   The map from the unknowns to the density's arguments at a point is sparse: the unknown
   (node j, field c) enters only the field's value (shape L_j) and derivative (D_j =
   L_j'/width), arguments 2c and 2c + 1. The sums below run over those two terms only, in
   the order of the full sum over the four arguments, whose other terms are exact zeros:
   the same bits, a quarter of the multiplications of the element product.
   *in_domain is false when the tangent angle reaches pi/2 at a point of the rule. */
static PetscReal cell_energy(const NMModuli *mod, const NMCell *cell, const NMNode *node, int order, PetscReal elem_grad[NM_ELEM_MAX], PetscReal elem_hess[NM_ELEM_MAX * NM_ELEM_MAX], PetscBool *in_domain)
{
  const NMElement *elem   = cell->elem;
  const PetscInt   nelem  = 2 * cell->nodes;
  const PetscReal  inv    = 1.0 / cell->width;
  PetscReal        energy = 0.0;

  if (in_domain) *in_domain = PETSC_TRUE;
  if (order >= 1)
    for (int a = 0; a < nelem; a++) elem_grad[a] = 0.0;
  if (order >= 2)
    for (int a = 0; a < nelem * nelem; a++) elem_hess[a] = 0.0;
  for (PetscInt q = 0; q < elem->rule.npoints; q++) {
    const PetscReal  weight = cell->weight[q];
    const PetscReal *L      = elem->shape[q];
    PetscReal        D[NM_ELEM_NODES_MAX], u[NM_NARG], grad[NM_NARG], hess[NM_NARG * NM_NARG];

    NMElementArguments(elem, elem->shape[q], elem->dshape[q], cell->width, node, u);
    if (in_domain && PetscAbsReal(u[NM_ARG_PHI]) >= PETSC_PI / 2) {
      *in_domain = PETSC_FALSE;
      return PETSC_INFINITY;
    }
    energy += weight * nm_density(mod, cell->metric[q], u, order, grad, hess, NULL);
    if (order < 1) continue;
    for (PetscInt j = 0; j < cell->nodes; j++) D[j] = elem->dshape[q][j] * inv;
    for (PetscInt a = 0; a < nelem; a++) { /* unknown a = (node a/2, field a%2): arguments 2(a%2), 2(a%2) + 1 */
      const PetscInt ka = 2 * (a % 2);
      elem_grad[a] += weight * L[a / 2] * grad[ka];
      elem_grad[a] += weight * D[a / 2] * grad[ka + 1];
    }
    if (order < 2) continue;
    for (PetscInt a = 0; a < nelem; a++) {
      const PetscInt  ka    = 2 * (a % 2);
      const PetscReal Aa[2] = {L[a / 2], D[a / 2]};
      for (PetscInt b = 0; b < nelem; b++) {
        const PetscInt  kb    = 2 * (b % 2);
        const PetscReal Ab[2] = {L[b / 2], D[b / 2]};
        PetscReal       s     = 0.0;
        for (int k = 0; k < 2; k++)
          for (int l = 0; l < 2; l++) s += Aa[k] * hess[(ka + k) * NM_NARG + kb + l] * Ab[l];
        elem_hess[a * nelem + b] += weight * s;
      }
    }
  }
  return energy;
}

/* Flops for -log_view, counted by hand from the code as written (not measured):
   one nm_density() call (src/model/density.c) is 17 jet products (nm_jet_mul and
   nm_jet_sqr), 10 nm_jet_axpby (with nm_jet_scale, which is one), 4 nm_jet_add and 5
   nm_jet_compose (the four sines and cosines and the reciprocal), plus 17 scalar
   operations (3 divisions, 6 products, 8 calls of sin and cos, each counted as one
   flop). A jet holds a value, 4 first and 10 second derivatives, and src/model/jet.h
   spends on them, at order 0 / 1 / 2: a product 1 / 1 + 4*3 / 1 + 12 + 10*7 flops, an
   axpby 3 / 15 / 45, an add 1 / 5 / 15, a compose 0 / 4 / 44. The density's flops per
   point are then 68 at order 0 (the energy), 428 at order 1 (and the gradient), 2158
   at order 2 (and the Hessian). Per point the element adds: its arguments, 4 sums over
   the k + 1 nodes and 2 divisions; the weighted sum, 2; with the gradient 13 (k + 1)
   (the derivatives D_j and two products and a sum per unknown and argument); with the
   Hessian 14 per pair of the 2 (k + 1) unknowns (the 2 x 2 product and the weighted
   sum). Per element: its width and 1/width (2), the weights (2 per point), and adding
   the element's gradient into the global one (2 (k + 1)); the additions of the
   element's Hessian into the matrix are MatSetValues' own, which PETSc logs itself. The
   metric of the grid's map at a point and the core cap of node 0 are not counted. */
typedef enum { NM_JET_MUL, NM_JET_AXPBY, NM_JET_ADD, NM_JET_COMPOSE, NM_JET_NOPS } NMJetOp;
static const PetscLogDouble density_jet_ops[NM_JET_NOPS] = {17, 10, 4, 5};
static const PetscLogDouble jet_op_flops[3][NM_JET_NOPS] = {{1, 3, 1, 0}, {13, 15, 5, 4}, {83, 45, 15, 44}};
static const PetscLogDouble density_scalar_flops         = 17;

/* The flops of one element of k + 1 nodes and npoints quadrature points, with the
   derivatives of `order` (0 energy, 1 and gradient, 2 Hessian). */
static PetscLogDouble element_flops(int order, PetscInt nodes, PetscInt npoints)
{
  const PetscLogDouble unknowns = 2.0 * nodes;
  PetscLogDouble       point = density_scalar_flops + 8.0 * nodes + 2.0 + 2.0, element = 2.0 + 2.0 * npoints;

  for (int op = 0; op < NM_JET_NOPS; op++) point += density_jet_ops[op] * jet_op_flops[order][op];
  if (order >= 1) point += 13.0 * nodes;
  if (order == 1) element += unknowns;
  if (order >= 2) point += 14.0 * unknowns * unknowns; /* (MatSetValues logs its own additions) */
  return element + npoints * point;
}

/* Elements this rank evaluates: those whose first node it owns (the DMDA's stencil
   width k brings the element's other nodes as ghosts). */
static PetscErrorCode local_elements(NMProblem prob, PetscInt *first, PetscInt *end)
{
  const PetscInt k = prob->fe_order;
  PetscInt       xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  *first = (xs + k - 1) / k;
  *end   = PetscMin((xs + xm + k - 1) / k, prob->params.n / k);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscBool owns_core_node(NMProblem prob)
{
  PetscInt xs;

  DMDAGetCorners(prob->da, &xs, NULL, NULL, NULL, NULL, NULL);
  return (PetscBool)(xs == 0);
}

/* The nodes of element e (k + 1 of them, from the local array x). */
static const NMNode *element_nodes(const NMNode *x, PetscInt k, PetscInt e)
{
  return &x[k * e];
}

/* Whether the element's nodes are inside the Monge gauge (|phi| < pi/2). */
static PetscBool nodes_in_gauge(const NMNode *node, PetscInt nodes)
{
  for (PetscInt j = 0; j < nodes; j++)
    if (PetscAbsReal(node[j].phi) >= PETSC_PI / 2) return PETSC_FALSE;
  return PETSC_TRUE;
}

/* The energy and its gradient (NMProblemEnergy); PETSC_INFINITY outside the Monge gauge
   (at a node or at a point of the rule). */
PetscErrorCode NMProblemEnergy_Monge(NMProblem prob, Vec X, PetscReal *energy, Vec G)
{
  const NMModuli *mod   = &prob->params.moduli;
  const int       order = G ? 1 : 0;
  const PetscInt  k     = prob->fe_order;
  const NMNode   *x;
  NMNode         *g     = NULL;
  PetscInt        first = 0, end = 0, evaluated = 0;
  PetscReal       local = 0.0, elem_grad[NM_ELEM_MAX] = {0};
  PetscBool       in_domain = PETSC_TRUE;

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(NM_EVENT_ENERGY, X, G, 0, 0));
  PetscCall(DMGlobalToLocal(prob->da, X, INSERT_VALUES, prob->local_x));
  PetscCall(DMDAVecGetArrayRead(prob->da, prob->local_x, &x));
  if (G) {
    PetscCall(VecSet(prob->local_g, 0.0));
    PetscCall(DMDAVecGetArray(prob->da, prob->local_g, &g));
  }
  PetscCall(local_elements(prob, &first, &end));
  for (PetscInt e = first; e < end && in_domain; e++) {
    const NMCell  cell = element_geometry(prob, e);
    const NMNode *node = element_nodes(x, k, e);

    if (!nodes_in_gauge(node, cell.nodes)) {
      in_domain = PETSC_FALSE;
      break;
    }
    evaluated++;
    local += cell_energy(mod, &cell, node, order, elem_grad, NULL, &in_domain);
    if (G && in_domain)
      for (PetscInt j = 0; j < cell.nodes; j++) {
        g[k * e + j].phi += elem_grad[2 * j];
        g[k * e + j].psi += elem_grad[2 * j + 1];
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
  PetscCall(PetscLogFlops(evaluated * element_flops(order, k + 1, ((NMProblem_Monge *)prob->data)->elem.rule.npoints)));
  PetscCall(MPIU_Allreduce(&local, energy, 1, MPIU_REAL, MPIU_SUM, prob->comm));
  PetscCall(PetscLogEventEnd(NM_EVENT_ENERGY, X, G, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMProblemHessian - assemble the exact Hessian of the discrete energy at X into H
  (block banded, 2x2 blocks, an element coupling its k + 1 nodes; from DMCreateMatrix
  with the DMDA's stencil width k).
*/
PetscErrorCode NMProblemHessian_Monge(NMProblem prob, Vec X, Mat H)
{
  const NMModuli *mod = &prob->params.moduli;
  const PetscInt  k   = prob->fe_order;
  const NMNode   *x;
  PetscInt        first = 0, end = 0;
  PetscReal       elem_grad[NM_ELEM_MAX], elem_hess[NM_ELEM_MAX * NM_ELEM_MAX];

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(NM_EVENT_HESSIAN, X, H, 0, 0));
  PetscCall(MatZeroEntries(H));
  PetscCall(DMGlobalToLocal(prob->da, X, INSERT_VALUES, prob->local_x));
  PetscCall(DMDAVecGetArrayRead(prob->da, prob->local_x, &x));
  PetscCall(local_elements(prob, &first, &end));
  for (PetscInt e = first; e < end; e++) {
    const NMCell cell = element_geometry(prob, e);
    MatStencil   nodes[NM_ELEM_NODES_MAX];

    cell_energy(mod, &cell, element_nodes(x, k, e), 2, elem_grad, elem_hess, NULL);
    for (PetscInt j = 0; j < cell.nodes; j++) nodes[j].i = k * e + j;
    PetscCall(MatSetValuesBlockedStencil(H, cell.nodes, nodes, cell.nodes, nodes, elem_hess, ADD_VALUES));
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
  PetscCall(PetscLogFlops((end - first) * element_flops(2, k + 1, ((NMProblem_Monge *)prob->data)->elem.rule.npoints)));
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
  NMProblem prob = (NMProblem)ctx;

  PetscFunctionBeginUser;
  (void)tao;
  PetscCall(NMProblemHessian(prob, X, prob->hessian_pre ? H : P)); /* a MATSHELL Hessian assembles its preconditioner P itself */
  if (H != P && !prob->hessian_pre) {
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
  PetscCall(TaoSetHessian(tao, prob->hessian, prob->hessian_pre ? prob->hessian_pre : prob->hessian, tao_hessian, prob));
  PetscCall(TaoSetVariableBounds(tao, prob->lower, prob->upper));
  PetscFunctionReturn(PETSC_SUCCESS);
}
