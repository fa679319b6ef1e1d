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

/* The profile of X (NMProfileCompute): the cell fields at the midpoints (with either
   quadrature: they are the density's terms at one point of each cell, what a plot
   shows), and the height by the problem's quadrature rule, as the energy. */
PetscErrorCode NMProfileCompute_MongeP1(NMProblem prob, Vec X, NMProfile *prof)
{
  const PetscInt    n    = prob->params.n;
  const NMModuli   *mod  = &prob->params.moduli;
  const NMQuadRule *rule = &((NMProblem_MongeP1 *)prob->data)->rule;

  PetscFunctionBeginUser;
  prof->n = n;
  PetscCall(PetscMalloc4(n + 1, &prof->r, n + 1, &prof->phi, n + 1, &prof->psi, n + 1, &prof->zeta));
  PetscCall(PetscMalloc2(n, &prof->r_mid, n, &prof->terms));
  PetscCall(PetscArraycpy(prof->r, prob->r, n + 1));
  PetscCall(gather_fields(prob, X, prof));
  prof->zeta[n]     = 0.0;
  prof->max_abs_phi = PetscAbsReal(prof->phi[n]);
  for (PetscInt i = n - 1; i >= 0; i--) {
    const NMNode   left = {prof->phi[i], prof->psi[i]}, right = {prof->phi[i + 1], prof->psi[i + 1]};
    PetscReal      width, dzeta                               = 0.0;
    const NMMetric met = NMProblemCellMetric(prob, i, &width);
    PetscReal      u[NM_NARG];

    NMCellArguments(0.5, width, &left, &right, u);
    (void)nm_density(mod, met, u, 0, NULL, NULL, &prof->terms[i]);
    prof->r_mid[i] = met.r;
    /* zeta(r) = -integral_r^1 tan(phi) dr, by the rule in the grid coordinate */
    for (PetscInt q = 0; q < rule->npoints; q++) {
      const NMMetric mq = NMProblemPointMetric_MongeP1(prob, i, rule->xi[q]);
      NMCellArguments(rule->xi[q], width, &left, &right, u);
      dzeta += rule->w[q] * width * mq.drdx * PetscTanReal(u[NM_ARG_PHI]);
    }
    prof->zeta[i]     = prof->zeta[i + 1] - dzeta;
    prof->max_abs_phi = PetscMax(prof->max_abs_phi, PetscAbsReal(prof->phi[i]));
  }
  prof->phi_core    = prof->phi[0];
  prof->psi_center  = prof->psi[0];
  prof->psi_edge    = prof->psi[n];
  prof->apex_height = prof->zeta[0] - nm_cap_height(prob->params.core_radius, prof->phi[0]);
  prof->core_energy = nm_core_energy(mod, prob->params.core_radius, prof->phi[0], NULL, NULL);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode NMProfileDestroy(NMProfile *prof)
{
  PetscFunctionBeginUser;
  PetscCall(PetscFree4(prof->r, prof->phi, prof->psi, prof->zeta));
  PetscCall(PetscFree2(prof->r_mid, prof->terms));
  PetscFunctionReturn(PETSC_SUCCESS);
}
