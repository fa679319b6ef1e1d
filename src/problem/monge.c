/* The discretization NMPROBLEMMONGE: the surface in the Monge gauge (tangent angle
   phi(r), director phase psi(r)), Lagrange elements of order k = -fe_order (1 to 4) on
   a radial grid uniform in t = ln r or in r: the n grid cells are grouped into n / k
   elements of equal width, each with k + 1 nodes at its Gauss-Lobatto-Legendre points
   (for k = 1 the P1 scheme: the nodes are the cell ends). The element integrals use the
   type's quadrature (element.c): (k + 1)-point Gauss-Legendre (default) or, for k = 1,
   the one-point midpoint rule. The rule and the order are options of this type, not
   types of their own: they change no unknown and no bound, only where the one density
   is evaluated and which nodes an element couples. A second gauge is a new file like
   this one that registers its type (NMProblemRegister) and fills NMProblemOps. */
#include "nemamorph/private/problemimpl.h"

/* The grid coordinate of the end e of the elements (e = 0 .. n / k). */
static PetscReal element_end(const NMParams *p, PetscInt e, PetscInt elements)
{
  const PetscReal frac = (PetscReal)e / (PetscReal)elements;

  return p->grid == NM_GRID_LOG ? PetscLogReal(p->core_radius) * (1.0 - frac) : p->core_radius + (1.0 - p->core_radius) * frac;
}

/* Node i = k e + j sits at the GLL point j of element e. */
static PetscErrorCode build_grid(NMProblem prob)
{
  const NMParams  *p    = &prob->params;
  const NMElement *elem = &((NMProblem_Monge *)prob->data)->elem;
  const PetscInt   n = p->n, k = elem->order, elements = n / k;

  PetscFunctionBeginUser;
  PetscCall(PetscMalloc2(n + 1, &prob->x, n + 1, &prob->r));
  for (PetscInt i = 0; i <= n; i++) {
    const PetscInt  e = i / k, j = i % k;
    const PetscReal left = element_end(p, e, elements);

    prob->x[i] = j == 0 ? left : left + elem->node[j] * (element_end(p, e + 1, elements) - left);
    prob->r[i] = p->grid == NM_GRID_LOG ? PetscExpReal(prob->x[i]) : prob->x[i];
  }
  /* the ends exactly */
  prob->r[0] = p->core_radius;
  prob->r[n] = 1.0;
  prob->x[n] = p->grid == NM_GRID_LOG ? 0.0 : 1.0;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The radius and dr/dx at the grid coordinate x. */
static NMMetric metric_at(NMProblem prob, PetscReal x)
{
  NMMetric met;

  met.r    = prob->params.grid == NM_GRID_LOG ? PetscExpReal(x) : x;
  met.drdx = prob->params.grid == NM_GRID_LOG ? met.r : 1.0;
  return met;
}

/*
  NMProblemElementMetric_Monge - the radius and dr/dx at the point xi in [0, 1] of
  element e (nodes k e .. k e + k). x is formed as (1 - xi) x_left + xi x_right, which
  at xi = 1/2 is 0.5 (x_left + x_right) to the last bit.
*/
NMMetric NMProblemElementMetric_Monge(NMProblem prob, PetscInt e, PetscReal xi)
{
  const PetscInt k = prob->fe_order;

  return metric_at(prob, (1.0 - xi) * prob->x[k * e] + xi * prob->x[k * e + k]);
}

/*
  NMProblemCellMetric - width (in the grid coordinate x) of cell i (nodes i, i + 1), and
  the radius and dr/dx at its midpoint (where the midpoint rule evaluates the energy,
  and the profile its cell fields with every rule and order).
*/
NMMetric NMProblemCellMetric(NMProblem prob, PetscInt i, PetscReal *width)
{
  *width = prob->x[i + 1] - prob->x[i];
  return metric_at(prob, 0.5 * prob->x[i] + 0.5 * prob->x[i + 1]);
}

/* The element of the problem's order with the rule `type` (element.c). */
static PetscErrorCode set_quadrature(NMProblem prob, NMQuadratureType type)
{
  NMProblem_Monge *mp = (NMProblem_Monge *)prob->data;

  PetscFunctionBeginUser;
  PetscCall(NMElementSetUp(prob->comm, prob->fe_order, type, &mp->elem));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  The lumped mass of the measure 2 pi dr/r = 2 pi dt (the norm of the stability
  eigenproblem, docs/stability.md), the same for both fields: node j of element e
  receives its GLL weight times the element width times dr/(r dx), taken for k = 1 at the
  cell's midpoint (half of each cell next to a node) and for k > 1 at the node. On the
  log grid (dr/dx = r) this is the exact integral of each P1 hat function, and for k > 1
  the spectral-element lumping, which keeps the eigenvalues at the order of the
  consistent mass (GLL quadrature exact to degree 2k - 1).
*/
static PetscErrorCode lumped_mass(NMProblem prob, Vec m)
{
  const NMElement *elem = &((NMProblem_Monge *)prob->data)->elem;
  const PetscInt   k = elem->order, elements = prob->params.n / k;
  NMNode          *w;
  PetscInt         xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, m, &w));
  for (PetscInt i = xs; i < xs + xm; i++) {
    PetscReal weight = 0.0;
    for (PetscInt e = (i - 1) / k; e <= i / k; e++) { /* the elements that hold node i (one or two) */
      const PetscInt j = i - k * e;
      if (e < 0 || e >= elements || j < 0 || j > k) continue;
      const PetscReal width = prob->x[k * e + k] - prob->x[k * e];
      const NMMetric  met   = NMProblemElementMetric_Monge(prob, e, k == 1 ? 0.5 : elem->node[j]);
      weight += elem->node_weight[j] * width * met.drdx / met.r;
    }
    w[i].phi = w[i].psi = 2.0 * PETSC_PI * weight;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, m, &w));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/*
  The interpolation from a coarse problem of the same order to the finer one of twice its
  cells (grid sequencing, Richardson): at every fine node, the coarse element's
  polynomial (exact for the coarse fields). Fine element e lies in the coarse element
  e/2, its half e % 2, so fine node j of it sits at xi = (node_j + e % 2)/2 of the coarse
  element, exactly (for k = 1: 0, 1/2 or 1, the weights of linear interpolation).
*/
PetscErrorCode NMElementInterpolation(const NMElement *elem, NMProblem coarse, NMProblem fine, Mat *P)
{
  const PetscInt k = elem->order, fine_elements = fine->params.n / k;
  PetscInt       xs, xm, cxs, cxm;

  PetscFunctionBeginUser;
  PetscCheck(fine->fe_order == k && fine->params.n == 2 * coarse->params.n, coarse->comm, PETSC_ERR_ARG_INCOMP,
             "Interpolation needs the same element order and twice the cells (got orders %" PetscInt_FMT ", %" PetscInt_FMT " and n %" PetscInt_FMT ", %" PetscInt_FMT ")", k, fine->fe_order, coarse->params.n, fine->params.n);
  PetscCall(DMDAGetCorners(fine->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAGetCorners(coarse->da, &cxs, NULL, NULL, &cxm, NULL, NULL));
  PetscCall(MatCreateAIJ(coarse->comm, 2 * xm, 2 * cxm, PETSC_DETERMINE, PETSC_DETERMINE, k + 1, NULL, k + 1, NULL, P));
  for (PetscInt i = xs; i < xs + xm; i++) {
    const PetscInt e = PetscMin(i / k, fine_elements - 1), j = i - k * e, ec = e / 2;
    PetscReal      L[NM_ELEM_NODES_MAX];

    NMElementShape(elem, 0.5 * (elem->node[j] + (PetscReal)(e % 2)), L, NULL);
    for (PetscInt c = 0; c < 2; c++) {
      const PetscInt row = 2 * i + c;
      for (PetscInt m = 0; m <= k; m++) PetscCall(MatSetValue(*P, row, 2 * (k * ec + m) + c, L[m], INSERT_VALUES));
    }
  }
  PetscCall(MatAssemblyBegin(*P, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*P, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode interpolation(NMProblem coarse, NMProblem fine, Mat *P)
{
  PetscFunctionBeginUser;
  PetscCall(NMElementInterpolation(&((NMProblem_Monge *)coarse->data)->elem, coarse, fine, P));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode destroy(NMProblem prob)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree(prob->data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The grid and the bounds, which carry the boundary conditions. */
static PetscErrorCode setup(NMProblem prob)
{
  PetscFunctionBeginUser;
  prob->phi_bound = NMParamsPhiBound(&prob->params);
  PetscCall(build_grid(prob));
  PetscCall(NMProblemBuildBounds(prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemCreate_Monge - fill the operations of the Monge-gauge type; its element has
   the problem's order and quadrature. */
PetscErrorCode NMProblemCreate_Monge(NMProblem prob)
{
  NMProblem_Monge *mp;

  PetscFunctionBeginUser;
  PetscCall(PetscNew(&mp));
  prob->data               = mp;
  prob->ops.destroy        = destroy;
  prob->ops.set_quadrature = set_quadrature;
  PetscCall(set_quadrature(prob, prob->quadrature));
  prob->ops.setup         = setup;
  prob->ops.energy        = NMProblemEnergy_Monge;
  prob->ops.hessian       = NMProblemHessian_Monge;
  prob->ops.profile       = NMProfileCompute_Monge;
  prob->ops.lumped_mass   = lumped_mass;
  prob->ops.interpolation = interpolation;
  PetscFunctionReturn(PETSC_SUCCESS);
}
