/* NMProfile: a state gathered on every rank with its derived fields: the height by
   quadrature of tan(phi), the apex with the core cap, curvatures and energy terms. */
#include "nemamorph/private/problemimpl.h"

static PetscErrorCode gather_fields(NMProblem prob, Vec X, NMProfile *prof)
{
  VecScatter         scatter;
  Vec                all;
  const PetscScalar *a;

  PetscFunctionBeginUser;
  PetscCall(VecScatterCreateToAll(X, &scatter, &all));
  PetscCall(VecScatterBegin(scatter, X, all, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(scatter, X, all, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecGetArrayRead(all, &a));
  for (PetscInt i = 0; i <= prof->n; i++) {
    prof->phi[i] = PetscRealPart(a[2 * i]);
    prof->psi[i] = PetscRealPart(a[2 * i + 1]);
  }
  PetscCall(VecRestoreArrayRead(all, &a));
  PetscCall(VecScatterDestroy(&scatter));
  PetscCall(VecDestroy(&all));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The derived fields of cell i (nodes i, i + 1; j = i - k e of element e): the density's
   terms at the cell's midpoint and the height difference zeta(x_i+1) - zeta(x_i) =
   integral of tan(phi) dr over the cell by the element's rule mapped onto the cell,
   with the element's polynomial. For k = 1 the cell is the element. */
static PetscReal cell_fields(NMProblem prob, const NMNode *node, PetscInt e, PetscInt j, NMDensityTerms *terms, PetscReal *r_mid)
{
  const NMElement *elem  = &((NMProblem_Monge *)prob->data)->elem;
  const NMModuli  *mod   = &prob->params.moduli;
  const PetscInt   k     = elem->order;
  const PetscReal  width = prob->x[k * e + k] - prob->x[k * e];
  const PetscReal  a = elem->node[j], b = elem->node[j + 1];
  PetscReal        L[NM_ELEM_NODES_MAX], dL[NM_ELEM_NODES_MAX], u[NM_NARG], dzeta = 0.0;
  NMMetric         met;

  NMElementShape(elem, 0.5 * a + 0.5 * b, L, dL);
  NMElementArguments(elem, L, dL, width, node, u);
  met = NMProblemElementMetric_Monge(prob, e, 0.5 * a + 0.5 * b);
  (void)nm_density(mod, met, u, 0, NULL, NULL, terms);
  *r_mid = met.r;
  for (PetscInt q = 0; q < elem->rule.npoints; q++) {
    const PetscReal xi = a + elem->rule.xi[q] * (b - a);
    NMElementShape(elem, xi, L, dL);
    NMElementArguments(elem, L, dL, width, node, u);
    met = NMProblemElementMetric_Monge(prob, e, xi);
    dzeta += elem->rule.w[q] * (b - a) * width * met.drdx * PetscTanReal(u[NM_ARG_PHI]);
  }
  return dzeta;
}

/* The profile of X (NMProfileCompute): the cell fields at the cell midpoints (with every
   rule and order: they are the density's terms at one point of each cell, what a plot
   shows), and the height by the problem's quadrature rule, as the energy. */
PetscErrorCode NMProfileCompute_Monge(NMProblem prob, Vec X, NMProfile *prof)
{
  const PetscInt  n   = prob->params.n;
  const PetscInt  k   = prob->fe_order;
  const NMModuli *mod = &prob->params.moduli;

  PetscFunctionBeginUser;
  prof->n = n;
  PetscCall(PetscMalloc4(n + 1, &prof->r, n + 1, &prof->phi, n + 1, &prof->psi, n + 1, &prof->zeta));
  PetscCall(PetscMalloc2(n, &prof->r_mid, n, &prof->terms));
  PetscCall(PetscArraycpy(prof->r, prob->r, n + 1));
  PetscCall(gather_fields(prob, X, prof));
  prof->zeta[n]     = 0.0;
  prof->max_abs_phi = PetscAbsReal(prof->phi[n]);
  for (PetscInt i = n - 1; i >= 0; i--) {
    const PetscInt e = i / k;
    NMNode         node[NM_ELEM_NODES_MAX];

    for (PetscInt j = 0; j <= k; j++) node[j] = (NMNode){prof->phi[k * e + j], prof->psi[k * e + j]};
    /* zeta(r) = -integral_r^1 tan(phi) dr, by the rule in the grid coordinate */
    prof->zeta[i]     = prof->zeta[i + 1] - cell_fields(prob, node, e, i - k * e, &prof->terms[i], &prof->r_mid[i]);
    prof->max_abs_phi = PetscMax(prof->max_abs_phi, PetscAbsReal(prof->phi[i]));
  }
  prof->phi_core    = prof->phi[0];
  prof->psi_center  = prof->psi[0];
  prof->psi_edge    = prof->psi[n];
  prof->apex_height = prof->zeta[0] - nm_cap_height(prob->params.core_radius, prof->phi[0]);
  prof->core_energy = nm_core_energy(mod, prob->params.core_radius, prof->phi[0], NULL, NULL);
  /* a graph over the fixed radii: never turns back, no neck, no self-contact */
  prof->overhang     = PETSC_FALSE;
  prof->self_contact = PETSC_FALSE;
  prof->min_radius   = NMProfileMinRadius(prof, prob->params.core_radius);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProfileMinRadius - the narrowest neck of the meridian: the smallest interior local
   minimum of r over the nodes, or the core radius when r has none. */
PetscReal NMProfileMinRadius(const NMProfile *prof, PetscReal core_radius)
{
  PetscReal neck = PETSC_MAX_REAL;

  for (PetscInt i = 1; i < prof->n; i++)
    if (prof->r[i] < prof->r[i - 1] && prof->r[i] <= prof->r[i + 1]) neck = PetscMin(neck, prof->r[i]);
  return neck == PETSC_MAX_REAL ? core_radius : neck;
}

PetscErrorCode NMProfileDestroy(NMProfile *prof)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree4(prof->r, prof->phi, prof->psi, prof->zeta));
  PetscCall(PetscFree2(prof->r_mid, prof->terms));
  PetscFunctionReturn(PETSC_SUCCESS);
}
