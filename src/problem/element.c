/* The Lagrange element of order k = 1..4 on the reference interval [0, 1]: nodes at the
   Gauss-Lobatto-Legendre points, the quadrature rule of the element integrals (the
   one-point midpoint rule, order 1 only, or (k + 1)-point Gauss-Legendre, exact for
   polynomials of degree 2k + 1) and the shape functions at the rule's points.

   The nodes: the GLL points make the interpolation well conditioned and their weights
   a positive lumped mass that keeps the eigenvalues at the order of the consistent
   mass (the spectral-element pairing; docs/model.md "Element orders"). For k = 1 they
   are the cell's two ends and every table below reproduces the P1 scheme's arithmetic
   to the last bit. */
#include "nemamorph/private/problemimpl.h"

/* GLL points and weights on [0, 1], k + 1 of each. */
static void gll_nodes(PetscInt order, PetscReal node[], PetscReal weight[])
{
  switch (order) {
  case 1:
    node[0] = 0.0, node[1] = 1.0;
    weight[0] = weight[1] = 0.5;
    break;
  case 2:
    node[0] = 0.0, node[1] = 0.5, node[2] = 1.0;
    weight[0] = weight[2] = 1.0 / 6.0, weight[1] = 4.0 / 6.0;
    break;
  case 3: {
    const PetscReal d = 0.5 / PetscSqrtReal(5.0);
    node[0] = 0.0, node[1] = 0.5 - d, node[2] = 0.5 + d, node[3] = 1.0;
    weight[0] = weight[3] = 1.0 / 12.0, weight[1] = weight[2] = 5.0 / 12.0;
  } break;
  default: { /* 4 */
    const PetscReal d = 0.5 * PetscSqrtReal(3.0 / 7.0);
    node[0] = 0.0, node[1] = 0.5 - d, node[2] = 0.5, node[3] = 0.5 + d, node[4] = 1.0;
    weight[0] = weight[4] = 1.0 / 20.0, weight[1] = weight[3] = 49.0 / 180.0, weight[2] = 16.0 / 45.0;
  } break;
  }
}

/* Gauss-Legendre with p = 2..5 points on [0, 1], ascending: the points 1/2 -+ s/2 of the
   rule on [-1, 1] with weights w/2. */
static void gauss_rule(PetscInt p, NMQuadRule *rule)
{
  PetscReal s[3] = {0}, w[3] = {0}; /* the points s >= 0 of [-1, 1] and their weights */
  PetscInt  half = p / 2;

  switch (p) {
  case 2: s[0] = 1.0 / PetscSqrtReal(3.0), w[0] = 1.0; break;
  case 3: s[0] = PetscSqrtReal(0.6), w[0] = 5.0 / 9.0, s[1] = 0.0, w[1] = 8.0 / 9.0; break;
  case 4:
    s[0] = PetscSqrtReal(3.0 / 7.0 + 2.0 / 7.0 * PetscSqrtReal(1.2)), w[0] = (18.0 - PetscSqrtReal(30.0)) / 36.0;
    s[1] = PetscSqrtReal(3.0 / 7.0 - 2.0 / 7.0 * PetscSqrtReal(1.2)), w[1] = (18.0 + PetscSqrtReal(30.0)) / 36.0;
    break;
  default: /* 5 */
    s[0] = PetscSqrtReal(5.0 + 2.0 * PetscSqrtReal(10.0 / 7.0)) / 3.0, w[0] = (322.0 - 13.0 * PetscSqrtReal(70.0)) / 900.0;
    s[1] = PetscSqrtReal(5.0 - 2.0 * PetscSqrtReal(10.0 / 7.0)) / 3.0, w[1] = (322.0 + 13.0 * PetscSqrtReal(70.0)) / 900.0;
    s[2] = 0.0, w[2] = 128.0 / 225.0;
    break;
  }
  rule->npoints = p;
  for (PetscInt q = 0; q < half; q++) { /* outermost first: 1/2 - s/2 ascending, and its mirror */
    rule->xi[q]         = 0.5 - 0.5 * s[q];
    rule->xi[p - 1 - q] = 0.5 + 0.5 * s[q];
    rule->w[q] = rule->w[p - 1 - q] = 0.5 * w[q];
  }
  if (p % 2) rule->xi[half] = 0.5, rule->w[half] = 0.5 * w[half];
}

/*
  NMElementShape - the k + 1 shape functions L_j of the element and their derivatives
  dL_j/dxi at xi in [0, 1] (either may be NULL).
*/
void NMElementShape(const NMElement *elem, PetscReal xi, PetscReal L[NM_ELEM_NODES_MAX], PetscReal dL[NM_ELEM_NODES_MAX])
{
  const PetscInt nodes = elem->order + 1;

  for (PetscInt j = 0; j < nodes; j++) {
    PetscReal num = 1.0, den = 1.0, dnum = 0.0;
    for (PetscInt m = 0; m < nodes; m++) {
      if (m == j) continue;
      den *= elem->node[j] - elem->node[m];
      /* d/dxi of the running product: (num (xi - xi_m))' = dnum (xi - xi_m) + num */
      dnum = dnum * (xi - elem->node[m]) + num;
      num *= xi - elem->node[m];
    }
    if (L) L[j] = num / den;
    if (dL) dL[j] = dnum / den;
  }
}

/* NMElementNodeCoordinate - the coordinate in [0, 1] of node i of n cells grouped into
   elements of `order` cells (k = order), nodes at the GLL points of each element: node k e
   + j at (k e + k node_j) / n; for k = 1 i / n, the ends exactly 0 and 1. An order outside
   1 .. NM_ORDER_MAX is taken as 1. */
PetscReal NMElementNodeCoordinate(PetscInt order, PetscInt i, PetscInt n)
{
  PetscReal node[NM_ELEM_NODES_MAX], weight[NM_ELEM_NODES_MAX];

  if (i >= n) return 1.0;
  if (order < 1 || order > NM_ORDER_MAX) order = 1;
  gll_nodes(order, node, weight);
  return ((PetscReal)(order * (i / order)) + (PetscReal)order * node[i % order]) / (PetscReal)n;
}

/* NMElementCheckRule - the rule `quadrature` exists for elements of this order. */
PetscErrorCode NMElementCheckRule(MPI_Comm comm, PetscInt order, NMQuadratureType quadrature)
{
  PetscFunctionBeginUser;
  PetscCheck(quadrature == NM_QUADRATURE_GAUSS || order == 1, comm, PETSC_ERR_USER_INPUT,
             "Option -quadrature midpoint is the one-point rule of the P1 element; with -fe_order %" PetscInt_FMT " use -quadrature gauss (%" PetscInt_FMT " Gauss-Legendre points per element)", order, order + 1);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  NMElementSetUp - the element of order 1..4 with the rule of `quadrature`: gauss is
  (k + 1)-point Gauss-Legendre; midpoint (one point) exists for order 1 only.
*/
PetscErrorCode NMElementSetUp(MPI_Comm comm, PetscInt order, NMQuadratureType quadrature, NMElement *elem)
{
  PetscFunctionBeginUser;
  PetscCheck(order >= 1 && order <= NM_ORDER_MAX, comm, PETSC_ERR_ARG_OUTOFRANGE, "NMElementSetUp: no element of order %" PetscInt_FMT, order);
  PetscCall(NMElementCheckRule(comm, order, quadrature));
  PetscCall(PetscMemzero(elem, sizeof(*elem)));
  elem->order = order;
  gll_nodes(order, elem->node, elem->node_weight);
  switch (quadrature) {
  case NM_QUADRATURE_MIDPOINT:
    elem->rule.npoints = 1;
    elem->rule.xi[0]   = 0.5;
    elem->rule.w[0]    = 1.0;
    break;
  case NM_QUADRATURE_GAUSS: gauss_rule(order + 1, &elem->rule); break;
  default: SETERRQ(comm, PETSC_ERR_ARG_OUTOFRANGE, "Unknown quadrature %d: -quadrature takes midpoint or gauss", (int)quadrature);
  }
  for (PetscInt q = 0; q < elem->rule.npoints; q++) NMElementShape(elem, elem->rule.xi[q], elem->shape[q], elem->dshape[q]);
  PetscFunctionReturn(PETSC_SUCCESS);
}
