/* The discretization NMPROBLEMARCLENGTH (-gauge arclength, docs/model.md "The arclength
   gauge"): the meridian parametrized by x = tau / T in [0, 1], tau the conformal
   coordinate (dtau = ds / r), with the tangent angle phi and the phase psi as P1 fields
   on a uniform grid in x (the flat disc's log grid). ln r is not an unknown: it is the
   running integral rho(x) = ln(Delta) + T int_0^x cos(phi), taken with the energy's own
   quadrature per cell and linear in each cell, and T = ln(1 / Delta) / int_0^1 cos(phi)
   makes r = 1 at the edge exactly. The unknowns are then TAO's (phi_i, psi_i) with no
   constraint and no reparametrization mode; the price is that the energy is non-local in
   phi (through T and rho), so its exact Hessian is dense: it is applied as a MATSHELL
   (an exact product in O(n), the linearization of the gradient's own code) and a
   banded matrix of its local part preconditions it. Every value, gradient and product
   comes from nm_density_arclength(). */
#include "nemamorph/private/problemimpl.h"
#include "nemamorph/private/sysimpl.h"

/* Per quadrature point of the cached state: the density's Hessian and the trigonometry
   of phi there. */
typedef struct {
  PetscReal hess[NM_ARC_NARG * NM_ARC_NARG];
  PetscReal sin_phi, cos_phi;
} NMArcPoint;

/* The state's non-local quantities (one pass over the meridian, every rank the whole
   meridian): B_i = int_0^{x_i} cos(phi) (B_n = S), T = ln(1/Delta) / S, rho_i = ln(Delta)
   + T B_i, and the adjoint sums of the gradient: lambda_i = dF/drho_i at fixed phi, psi,
   T (lambda_0 = lambda_n = 0: rho is fixed there), mu = dF/dT, nu = mu + sum lambda_i B_i
   and coef_e = dF/db_e, b_e the cell integral of cos(phi). */
typedef struct {
  PetscInt    n;
  PetscReal   S, T, mu, nu, energy;
  PetscReal  *phi, *psi, *B, *rho, *lambda, *coef, *suffix; /* nodes (suffix: sum_{i > e} lambda_i) */
  NMArcPoint *point;                                        /* n NM_QUAD_MAX: every rule NMProblemSetQuadrature may set (with the Hessian only) */
  PetscBool   in_domain;
} NMArcPass;

typedef struct {
  NMElement  elem; /* P1 with the problem's quadrature */
  VecScatter to_all;
  Vec        all;
  NMArcPass  pass, hessian_pass; /* scratch, and the state of the last Hessian (the shell's) */
  PetscReal *dphi, *dpsi, *hphi, *hpsi, *dlambda, *dB, *drho;
} NMProblem_Arclength;

static NMProblem_Arclength *arc(NMProblem prob)
{
  return (NMProblem_Arclength *)prob->data;
}

/* ------------------------------------------------------------------ the one pass */

/* phi, its x-derivative, psi, its x-derivative, rho at point q of cell e */
static void point_arguments(const NMElement *elem, PetscReal h, const PetscReal *phi, const PetscReal *psi, const PetscReal *rho, PetscInt e, PetscInt q, PetscReal T, PetscReal u[NM_ARC_NARG])
{
  const PetscReal L0 = elem->shape[q][0], L1 = elem->shape[q][1];

  u[NM_ARC_PHI]  = L0 * phi[e] + L1 * phi[e + 1];
  u[NM_ARC_DPHI] = (phi[e + 1] - phi[e]) / h;
  u[NM_ARC_PSI]  = L0 * psi[e] + L1 * psi[e + 1];
  u[NM_ARC_DPSI] = (psi[e + 1] - psi[e]) / h;
  u[NM_ARC_RHO]  = L0 * rho[e] + L1 * rho[e + 1];
  u[NM_ARC_T]    = T;
}

/* B, S, T and rho of the pass's phi; in_domain false when int cos(phi) <= 0 (no T > 0). */
static void meridian_integrals(const NMElement *elem, PetscReal core_radius, NMArcPass *ps)
{
  const PetscInt  n = ps->n;
  const PetscReal h = 1.0 / n, L0 = -PetscLogReal(core_radius);

  ps->B[0] = 0.0;
  for (PetscInt e = 0; e < n; e++) {
    PetscReal b = 0.0;
    for (PetscInt q = 0; q < elem->rule.npoints; q++) b += elem->rule.w[q] * PetscCosReal(elem->shape[q][0] * ps->phi[e] + elem->shape[q][1] * ps->phi[e + 1]);
    ps->B[e + 1] = ps->B[e] + h * b;
  }
  ps->S         = ps->B[n];
  ps->in_domain = (PetscBool)(ps->S > 0.0);
  ps->T         = ps->in_domain ? L0 / ps->S : PETSC_INFINITY;
  for (PetscInt i = 0; i <= n; i++) ps->rho[i] = -L0 + ps->T * ps->B[i];
  ps->rho[0] = -L0; /* the ends exactly: r = Delta and r = 1 */
  ps->rho[n] = 0.0;
}

/* The energy of the pass's state, and with order >= 1 its gradient (gphi, gpsi, nodes)
   and the adjoint sums; with order 2 each point's density Hessian is kept. */
static void energy_pass(NMProblem prob, NMArcPass *ps, int order, PetscReal *gphi, PetscReal *gpsi)
{
  const NMElement *elem   = &arc(prob)->elem;
  const NMModuli  *mod    = &prob->params.moduli;
  const PetscInt   n      = ps->n;
  const PetscReal  h      = 1.0 / n;
  PetscReal        energy = 0.0, d1;

  meridian_integrals(elem, prob->params.core_radius, ps);
  ps->energy = PETSC_INFINITY;
  if (!ps->in_domain) return;
  if (order >= 1) {
    for (PetscInt i = 0; i <= n; i++) gphi[i] = gpsi[i] = ps->lambda[i] = 0.0;
    ps->mu = 0.0;
  }
  for (PetscInt e = 0; e < n; e++)
    for (PetscInt q = 0; q < elem->rule.npoints; q++) {
      const PetscReal L0 = elem->shape[q][0], L1 = elem->shape[q][1], weight = 2.0 * PETSC_PI * h * elem->rule.w[q];
      NMArcPoint     *pt = order >= 2 ? &ps->point[e * elem->rule.npoints + q] : NULL;
      PetscReal       u[NM_ARC_NARG], grad[NM_ARC_NARG];

      point_arguments(elem, h, ps->phi, ps->psi, ps->rho, e, q, ps->T, u);
      energy += weight * nm_density_arclength(mod, u, order, grad, pt ? pt->hess : NULL, NULL);
      if (order < 1) continue;
      gphi[e] += weight * (L0 * grad[NM_ARC_PHI] - grad[NM_ARC_DPHI] / h);
      gphi[e + 1] += weight * (L1 * grad[NM_ARC_PHI] + grad[NM_ARC_DPHI] / h);
      gpsi[e] += weight * (L0 * grad[NM_ARC_PSI] - grad[NM_ARC_DPSI] / h);
      gpsi[e + 1] += weight * (L1 * grad[NM_ARC_PSI] + grad[NM_ARC_DPSI] / h);
      ps->lambda[e] += weight * L0 * grad[NM_ARC_RHO];
      ps->lambda[e + 1] += weight * L1 * grad[NM_ARC_RHO];
      ps->mu += weight * grad[NM_ARC_T];
      if (pt) {
        pt->sin_phi = PetscSinReal(u[NM_ARC_PHI]);
        pt->cos_phi = PetscCosReal(u[NM_ARC_PHI]);
      }
    }
  energy += nm_core_energy(mod, prob->params.core_radius, ps->phi[0], &d1, NULL);
  ps->energy = energy;
  if (order < 1) return;
  gphi[0] += d1;
  /* the chain through rho_i = ln(Delta) + T B_i and T = ln(1/Delta) / S (rho_0, rho_n fixed):
     dF = sum_e coef_e db_e, coef_e = T sum_{i > e} lambda_i - nu T / S */
  ps->lambda[0] = ps->lambda[n] = 0.0;
  ps->nu                        = ps->mu;
  for (PetscInt i = 0; i <= n; i++) ps->nu += ps->lambda[i] * ps->B[i];
  ps->suffix[n] = 0.0;
  for (PetscInt e = n - 1; e >= 0; e--) ps->suffix[e] = ps->suffix[e + 1] + ps->lambda[e + 1];
  for (PetscInt e = 0; e < n; e++) {
    ps->coef[e] = ps->T * ps->suffix[e] - ps->nu * ps->T / ps->S;
    for (PetscInt q = 0; q < elem->rule.npoints; q++) {
      const PetscReal L0 = elem->shape[q][0], L1 = elem->shape[q][1];
      const PetscReal dbdphi = -h * elem->rule.w[q] * PetscSinReal(L0 * ps->phi[e] + L1 * ps->phi[e + 1]);
      gphi[e] += ps->coef[e] * dbdphi * L0;
      gphi[e + 1] += ps->coef[e] * dbdphi * L1;
    }
  }
}

/* The exact Hessian of the pass's state (energy_pass at order 2) times (vphi, vpsi): the
   linearization of every step of energy_pass along the direction. */
static void hessian_product(NMProblem prob, const NMArcPass *ps, const PetscReal *vphi, const PetscReal *vpsi, PetscReal *hphi, PetscReal *hpsi)
{
  NMProblem_Arclength *ac   = arc(prob);
  const NMElement     *elem = &ac->elem;
  const PetscInt       n = ps->n, nq = elem->rule.npoints;
  const PetscReal      h  = 1.0 / n;
  PetscReal           *dB = ac->dB, *drho = ac->drho, *dlambda = ac->dlambda;
  PetscReal            dS, dT, dmu = 0.0, dnu, dsuffix = 0.0, d2;

  /* tangents of B, S, T, rho */
  dB[0] = 0.0;
  for (PetscInt e = 0; e < n; e++) {
    PetscReal db = 0.0;
    for (PetscInt q = 0; q < nq; q++) db -= elem->rule.w[q] * ps->point[e * nq + q].sin_phi * (elem->shape[q][0] * vphi[e] + elem->shape[q][1] * vphi[e + 1]);
    dB[e + 1] = dB[e] + h * db;
  }
  dS = dB[n];
  dT = -ps->T / ps->S * dS;
  for (PetscInt i = 0; i <= n; i++) drho[i] = dT * ps->B[i] + ps->T * dB[i];
  drho[0] = drho[n] = 0.0;
  for (PetscInt i = 0; i <= n; i++) hphi[i] = hpsi[i] = dlambda[i] = 0.0;
  /* the local part: the density's Hessian times the tangent of its arguments */
  for (PetscInt e = 0; e < n; e++)
    for (PetscInt q = 0; q < nq; q++) {
      const PetscReal   L0 = elem->shape[q][0], L1 = elem->shape[q][1], weight = 2.0 * PETSC_PI * h * elem->rule.w[q];
      const NMArcPoint *pt = &ps->point[e * nq + q];
      PetscReal         du[NM_ARC_NARG], dg[NM_ARC_NARG];

      point_arguments(elem, h, vphi, vpsi, drho, e, q, dT, du);
      for (PetscInt a = 0; a < NM_ARC_NARG; a++) {
        dg[a] = 0.0;
        for (PetscInt b = 0; b < NM_ARC_NARG; b++) dg[a] += pt->hess[a * NM_ARC_NARG + b] * du[b];
      }
      hphi[e] += weight * (L0 * dg[NM_ARC_PHI] - dg[NM_ARC_DPHI] / h);
      hphi[e + 1] += weight * (L1 * dg[NM_ARC_PHI] + dg[NM_ARC_DPHI] / h);
      hpsi[e] += weight * (L0 * dg[NM_ARC_PSI] - dg[NM_ARC_DPSI] / h);
      hpsi[e + 1] += weight * (L1 * dg[NM_ARC_PSI] + dg[NM_ARC_DPSI] / h);
      dlambda[e] += weight * L0 * dg[NM_ARC_RHO];
      dlambda[e + 1] += weight * L1 * dg[NM_ARC_RHO];
      dmu += weight * dg[NM_ARC_T];
    }
  nm_core_energy(&prob->params.moduli, prob->params.core_radius, ps->phi[0], NULL, &d2);
  hphi[0] += d2 * vphi[0];
  /* the tangent of the chain: coef_e db_e/dphi */
  dlambda[0] = dlambda[n] = 0.0;
  dnu                     = dmu;
  for (PetscInt i = 0; i <= n; i++) dnu += dlambda[i] * ps->B[i] + ps->lambda[i] * dB[i];
  for (PetscInt e = n - 1; e >= 0; e--) {
    dsuffix += dlambda[e + 1];
    const PetscReal dcoef = dT * ps->suffix[e] + ps->T * dsuffix - (dnu * ps->T / ps->S + ps->nu * dT / ps->S - ps->nu * ps->T * dS / (ps->S * ps->S));
    for (PetscInt q = 0; q < nq; q++) {
      const PetscReal   L0 = elem->shape[q][0], L1 = elem->shape[q][1], w = h * elem->rule.w[q];
      const NMArcPoint *pt     = &ps->point[e * nq + q];
      const PetscReal   dphi_q = L0 * vphi[e] + L1 * vphi[e + 1];
      const PetscReal   s      = -w * (dcoef * pt->sin_phi + ps->coef[e] * pt->cos_phi * dphi_q);
      hphi[e] += s * L0;
      hphi[e + 1] += s * L1;
    }
  }
}

/* ------------------------------------------------------------------ PETSc plumbing */

/* the whole state on every rank, into (phi, psi) */
static PetscErrorCode gather(NMProblem prob, Vec X, PetscReal *phi, PetscReal *psi)
{
  NMProblem_Arclength *ac = arc(prob);
  const PetscScalar   *a;

  PetscFunctionBeginUser;
  PetscCall(VecScatterBegin(ac->to_all, X, ac->all, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(ac->to_all, X, ac->all, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecGetArrayRead(ac->all, &a));
  for (PetscInt i = 0; i <= prob->params.n; i++) {
    phi[i] = PetscRealPart(a[2 * i]);
    psi[i] = PetscRealPart(a[2 * i + 1]);
  }
  PetscCall(VecRestoreArrayRead(ac->all, &a));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* this rank's nodes of (fphi, fpsi) into Y */
static PetscErrorCode scatter_owned(NMProblem prob, const PetscReal *fphi, const PetscReal *fpsi, Vec Y)
{
  NMNode  *y;
  PetscInt xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, Y, &y));
  for (PetscInt i = xs; i < xs + xm; i++) {
    y[i].phi = fphi[i];
    y[i].psi = fpsi[i];
  }
  PetscCall(DMDAVecRestoreArray(prob->da, Y, &y));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode energy(NMProblem prob, Vec X, PetscReal *value, Vec G)
{
  NMProblem_Arclength *ac = arc(prob);

  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(NM_EVENT_ENERGY, X, G, 0, 0));
  PetscCall(gather(prob, X, ac->pass.phi, ac->pass.psi));
  energy_pass(prob, &ac->pass, G ? 1 : 0, ac->hphi, ac->hpsi);
  *value = ac->pass.energy;
  if (G) {
    if (ac->pass.in_domain) PetscCall(scatter_owned(prob, ac->hphi, ac->hpsi, G));
    else PetscCall(VecSet(G, 0.0));
  }
  PetscCall(PetscLogEventEnd(NM_EVENT_ENERGY, X, G, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode shell_mult(Mat H, Vec V, Vec Y)
{
  NMProblem            prob;
  NMProblem_Arclength *ac;

  PetscFunctionBeginUser;
  PetscCall(MatShellGetContext(H, &prob));
  ac = arc(prob);
  PetscCheck(ac->hessian_pass.in_domain, prob->comm, PETSC_ERR_ARG_WRONGSTATE, "The arclength Hessian was not evaluated at a state with int cos(phi) > 0");
  PetscCall(gather(prob, V, ac->dphi, ac->dpsi));
  hessian_product(prob, &ac->hessian_pass, ac->dphi, ac->dpsi, ac->hphi, ac->hpsi);
  PetscCall(scatter_owned(prob, ac->hphi, ac->hpsi, Y));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The banded preconditioner: the density's Hessian in the local arguments (phi, dphi,
   psi, dpsi) at fixed rho and T, the core, and the diagonal of the chain's second
   derivative of b_e; what it leaves out goes through T and rho (dense, low-rank in T). */
static PetscErrorCode assemble_local_part(NMProblem prob, const NMArcPass *ps, Mat P)
{
  const NMElement *elem = &arc(prob)->elem;
  const PetscInt   n = ps->n, nq = elem->rule.npoints;
  const PetscReal  h = 1.0 / n;
  PetscInt         xs, xm;

  PetscFunctionBeginUser;
  PetscCall(MatZeroEntries(P));
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  for (PetscInt e = PetscMax(xs - 1, 0); e < PetscMin(xs + xm, n); e++) {
    PetscReal  block[16] = {0};
    MatStencil nodes[2];

    if (e < xs) continue; /* the element of a node's left neighbour is added by that neighbour's rank */
    for (PetscInt q = 0; q < nq; q++) {
      const PetscReal   weight = 2.0 * PETSC_PI * h * elem->rule.w[q], L[2] = {elem->shape[q][0], elem->shape[q][1]}, D[2] = {-1.0 / h, 1.0 / h};
      const NMArcPoint *pt = &ps->point[e * nq + q];
      for (PetscInt a = 0; a < 4; a++) /* element unknown a = (node a/2, field a%2) */
        for (PetscInt b = 0; b < 4; b++) {
          const PetscInt  fa = 2 * (a % 2), fb = 2 * (b % 2);
          const PetscReal Aa[2] = {L[a / 2], D[a / 2]}, Ab[2] = {L[b / 2], D[b / 2]};
          PetscReal       s = 0.0;
          for (int k = 0; k < 2; k++)
            for (int l = 0; l < 2; l++) s += Aa[k] * pt->hess[(fa + k) * NM_ARC_NARG + fb + l] * Ab[l];
          block[a * 4 + b] += weight * s;
        }
      for (PetscInt a = 0; a < 2; a++)
        for (PetscInt b = 0; b < 2; b++) block[(2 * a) * 4 + 2 * b] -= ps->coef[e] * h * elem->rule.w[q] * pt->cos_phi * L[a] * L[b];
    }
    nodes[0].i = e;
    nodes[1].i = e + 1;
    PetscCall(MatSetValuesBlockedStencil(P, 2, nodes, 2, nodes, block, ADD_VALUES));
  }
  if (xs == 0) {
    PetscReal  d2;
    MatStencil core = {0};
    nm_core_energy(&prob->params.moduli, prob->params.core_radius, ps->phi[0], NULL, &d2);
    PetscCall(MatSetValuesStencil(P, 1, &core, 1, &core, &d2, ADD_VALUES));
  }
  PetscCall(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* NMProblemHessian of this type: H is the problem's shell; the state is kept for its
   products and the banded preconditioner (prob->hessian_pre) is assembled at it. */
static PetscErrorCode hessian(NMProblem prob, Vec X, Mat H)
{
  NMProblem_Arclength *ac = arc(prob);

  PetscFunctionBeginUser;
  PetscCheck(H == prob->hessian, prob->comm, PETSC_ERR_ARG_WRONG, "The arclength gauge's Hessian is its MATSHELL (NMProblemGetHessianMatrix); it has no assembled form");
  PetscCall(PetscLogEventBegin(NM_EVENT_HESSIAN, X, H, 0, 0));
  PetscCall(gather(prob, X, ac->hessian_pass.phi, ac->hessian_pass.psi));
  energy_pass(prob, &ac->hessian_pass, 2, ac->hphi, ac->hpsi);
  PetscCheck(ac->hessian_pass.in_domain, prob->comm, PETSC_ERR_ARG_OUTOFRANGE, "The arclength Hessian is asked at a state whose meridian does not reach r = 1 (int cos(phi) <= 0)");
  PetscCall(assemble_local_part(prob, &ac->hessian_pass, prob->hessian_pre));
  PetscCall(MatAssemblyBegin(H, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(H, MAT_FINAL_ASSEMBLY));
  prob->hessian_assemblies++;
  PetscCall(PetscLogEventEnd(NM_EVENT_HESSIAN, X, H, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ------------------------------------------------------------------ the profile */

/* whether segments (a, b) and (c, d) of the (r, z) plane cross */
static PetscBool segments_cross(const PetscReal a[2], const PetscReal b[2], const PetscReal c[2], const PetscReal d[2])
{
  const PetscReal d1 = (d[0] - c[0]) * (a[1] - c[1]) - (d[1] - c[1]) * (a[0] - c[0]);
  const PetscReal d2 = (d[0] - c[0]) * (b[1] - c[1]) - (d[1] - c[1]) * (b[0] - c[0]);
  const PetscReal d3 = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  const PetscReal d4 = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);

  return (PetscBool)(d1 * d2 < 0.0 && d3 * d4 < 0.0);
}

/* The meridian polyline crosses itself (non-adjacent segments): not a valid membrane. */
static PetscBool meridian_self_contact(const NMProfile *prof)
{
  for (PetscInt i = 0; i < prof->n; i++)
    for (PetscInt j = i + 2; j < prof->n; j++) {
      const PetscReal a[2] = {prof->r[i], prof->zeta[i]}, b[2] = {prof->r[i + 1], prof->zeta[i + 1]};
      const PetscReal c[2] = {prof->r[j], prof->zeta[j]}, d[2] = {prof->r[j + 1], prof->zeta[j + 1]};
      if (segments_cross(a, b, c, d)) return PETSC_TRUE;
    }
  return PETSC_FALSE;
}

static PetscErrorCode profile(NMProblem prob, Vec X, NMProfile *prof)
{
  NMProblem_Arclength *ac   = arc(prob);
  NMArcPass           *ps   = &ac->pass;
  const NMElement     *elem = &ac->elem;
  const PetscInt       n    = prob->params.n;
  const PetscReal      h    = 1.0 / n;

  PetscFunctionBeginUser;
  prof->n = n;
  PetscCall(PetscMalloc4(n + 1, &prof->r, n + 1, &prof->phi, n + 1, &prof->psi, n + 1, &prof->zeta));
  PetscCall(PetscMalloc2(n, &prof->r_mid, n, &prof->terms));
  PetscCall(gather(prob, X, ps->phi, ps->psi));
  meridian_integrals(elem, prob->params.core_radius, ps);
  PetscCheck(ps->in_domain, prob->comm, PETSC_ERR_ARG_OUTOFRANGE, "The state's meridian does not reach r = 1 (int cos(phi) <= 0): no profile");
  prof->zeta[n]     = 0.0;
  prof->max_abs_phi = PetscAbsReal(ps->phi[n]);
  for (PetscInt i = 0; i <= n; i++) {
    prof->phi[i] = ps->phi[i];
    prof->psi[i] = ps->psi[i];
    prof->r[i]   = PetscExpReal(ps->rho[i]);
  }
  prof->r[0] = prob->params.core_radius;
  prof->r[n] = 1.0;
  for (PetscInt e = n - 1; e >= 0; e--) {
    PetscReal u[NM_ARC_NARG], dz = 0.0;
    for (PetscInt q = 0; q < elem->rule.npoints; q++) {
      point_arguments(elem, h, ps->phi, ps->psi, ps->rho, e, q, ps->T, u);
      dz += h * elem->rule.w[q] * ps->T * PetscExpReal(u[NM_ARC_RHO]) * PetscSinReal(u[NM_ARC_PHI]); /* dz/dx = T r sin(phi) */
    }
    prof->zeta[e] = prof->zeta[e + 1] - dz;
    /* the cell's fields at its midpoint */
    u[NM_ARC_PHI]  = 0.5 * (ps->phi[e] + ps->phi[e + 1]);
    u[NM_ARC_DPHI] = (ps->phi[e + 1] - ps->phi[e]) / h;
    u[NM_ARC_PSI]  = 0.5 * (ps->psi[e] + ps->psi[e + 1]);
    u[NM_ARC_DPSI] = (ps->psi[e + 1] - ps->psi[e]) / h;
    u[NM_ARC_RHO]  = 0.5 * (ps->rho[e] + ps->rho[e + 1]);
    u[NM_ARC_T]    = ps->T;
    (void)nm_density_arclength(&prob->params.moduli, u, 0, NULL, NULL, &prof->terms[e]);
    prof->r_mid[e]    = PetscExpReal(u[NM_ARC_RHO]);
    prof->max_abs_phi = PetscMax(prof->max_abs_phi, PetscAbsReal(ps->phi[e]));
  }
  prof->phi_core     = prof->phi[0];
  prof->psi_center   = prof->psi[0];
  prof->psi_edge     = prof->psi[n];
  prof->apex_height  = prof->zeta[0] - nm_cap_height(prob->params.core_radius, prof->phi[0]);
  prof->core_energy  = nm_core_energy(&prob->params.moduli, prob->params.core_radius, prof->phi[0], NULL, NULL);
  prof->overhang     = (PetscBool)(prof->max_abs_phi > PETSC_PI / 2);
  prof->min_radius   = NMProfileMinRadius(prof, prob->params.core_radius);
  prof->self_contact = meridian_self_contact(prof);
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* ------------------------------------------------------------------ set-up */

/* Grid x_i = i / n; the radii of the flat disc (the log grid) for the starts. Bounds:
   |phi| <= pi - gauge_margin (the core cap diverges at pi), psi as in the Monge gauge. */
static PetscErrorCode setup(NMProblem prob)
{
  NMProblem_Arclength *ac = arc(prob);
  const NMParams      *p  = &prob->params;
  const PetscInt       n  = p->n;
  PetscInt             xm;
  Vec                  global;

  PetscFunctionBeginUser;
  PetscCheck(prob->fe_order == 1, prob->comm, PETSC_ERR_USER_INPUT, "Option -fe_order %" PetscInt_FMT ": the arclength gauge has P1 elements only (-fe_order 1)", prob->fe_order);
  prob->phi_bound = PETSC_PI - p->gauge_margin;
  PetscCheck(p->grid == NM_GRID_LOG, prob->comm, PETSC_ERR_USER_INPUT, "Option -grid uniform: the arclength gauge's grid is uniform in the conformal coordinate (the log grid of the flat disc); drop -grid");
  PetscCall(PetscMalloc2(n + 1, &prob->x, n + 1, &prob->r));
  for (PetscInt i = 0; i <= n; i++) {
    prob->x[i] = (PetscReal)i / (PetscReal)n;
    prob->r[i] = NMArclengthNodeRadius(p->core_radius, i, n);
  }
  prob->r[0] = p->core_radius;
  prob->r[n] = 1.0;
  PetscCall(NMProblemBuildBounds(prob));
  PetscCall(DMDAGetCorners(prob->da, NULL, NULL, NULL, &xm, NULL, NULL));
  /* the gather, the passes' arrays, the shell and its preconditioner */
  PetscCall(DMGetGlobalVector(prob->da, &global));
  PetscCall(VecScatterCreateToAll(global, &ac->to_all, &ac->all));
  PetscCall(DMRestoreGlobalVector(prob->da, &global));
  for (int k = 0; k < 2; k++) {
    NMArcPass *ps = k ? &ac->hessian_pass : &ac->pass;
    ps->n         = n;
    PetscCall(PetscMalloc7(n + 1, &ps->phi, n + 1, &ps->psi, n + 1, &ps->B, n + 1, &ps->rho, n + 1, &ps->lambda, n, &ps->coef, n + 1, &ps->suffix));
    PetscCall(PetscMalloc1(n * NM_QUAD_MAX, &ps->point));
  }
  PetscCall(PetscMalloc7(n + 1, &ac->dphi, n + 1, &ac->dpsi, n + 1, &ac->hphi, n + 1, &ac->hpsi, n + 1, &ac->dlambda, n + 1, &ac->dB, n + 1, &ac->drho));
  prob->hessian_pre = prob->hessian; /* the DMDA's banded matrix */
  PetscCall(MatCreateShell(prob->comm, 2 * xm, 2 * xm, 2 * (n + 1), 2 * (n + 1), prob, &prob->hessian));
  PetscCall(MatShellSetOperation(prob->hessian, MATOP_MULT, (void (*)(void))shell_mult));
  PetscCall(MatShellSetOperation(prob->hessian, MATOP_MULT_TRANSPOSE, (void (*)(void))shell_mult));
  PetscCall(MatSetOption(prob->hessian, MAT_SYMMETRIC, PETSC_TRUE));
  PetscCall(MatSetOption(prob->hessian, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
  PetscCall(PetscObjectSetName((PetscObject)prob->hessian, "arclength Hessian"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The type's data; the DMDA's banded matrix becomes the problem's Hessian matrix again. */
static PetscErrorCode destroy(NMProblem prob)
{
  NMProblem_Arclength *ac = arc(prob);

  PetscFunctionBeginUser;
  PetscCall(MatDestroy(&prob->hessian_aij));
  if (prob->hessian_pre) {
    PetscCall(MatDestroy(&prob->hessian));
    prob->hessian     = prob->hessian_pre;
    prob->hessian_pre = NULL;
  }
  PetscCall(VecScatterDestroy(&ac->to_all));
  PetscCall(VecDestroy(&ac->all));
  for (int k = 0; k < 2; k++) {
    NMArcPass *ps = k ? &ac->hessian_pass : &ac->pass;
    PetscCall(PetscFree7(ps->phi, ps->psi, ps->B, ps->rho, ps->lambda, ps->coef, ps->suffix));
    PetscCall(PetscFree(ps->point));
  }
  PetscCall(PetscFree7(ac->dphi, ac->dpsi, ac->hphi, ac->hpsi, ac->dlambda, ac->dB, ac->drho));
  PetscCall(PetscFree(prob->data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode set_quadrature(NMProblem prob, NMQuadratureType type)
{
  PetscFunctionBeginUser;
  PetscCall(NMElementSetUp(prob->comm, 1, type, &arc(prob)->elem));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The lumped mass of 2 pi dtau on the flat disc (tau = ln(1/Delta) x): the Monge gauge's
   on its log grid, so that the flat spectra of the two gauges compare. */
static PetscErrorCode lumped_mass(NMProblem prob, Vec m)
{
  const PetscInt  n     = prob->params.n;
  const PetscReal width = -PetscLogReal(prob->params.core_radius) / n;
  NMNode         *w;
  PetscInt        xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, m, &w));
  for (PetscInt i = xs; i < xs + xm; i++) w[i].phi = w[i].psi = 2.0 * PETSC_PI * width * (i == 0 || i == n ? 0.5 : 1.0);
  PetscCall(DMDAVecRestoreArray(prob->da, m, &w));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode interpolation(NMProblem coarse, NMProblem fine, Mat *P)
{
  PetscFunctionBeginUser;
  PetscCall(NMElementInterpolation(&arc(coarse)->elem, coarse, fine, P));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscReal NMArclengthNodeRadius(PetscReal core_radius, PetscInt i, PetscInt n)
{
  return PetscPowReal(core_radius, 1.0 - (PetscReal)i / (PetscReal)n);
}

/* NMProblemCreate_Arclength - fill the operations of the arclength type. */
PetscErrorCode NMProblemCreate_Arclength(NMProblem prob)
{
  PetscFunctionBeginUser;
  PetscCall(PetscNew((NMProblem_Arclength **)&prob->data));
  prob->ops.destroy        = destroy;
  prob->ops.set_quadrature = set_quadrature;
  PetscCall(set_quadrature(prob, prob->quadrature));
  prob->ops.setup         = setup;
  prob->ops.energy        = energy;
  prob->ops.hessian       = hessian;
  prob->ops.profile       = profile;
  prob->ops.lumped_mass   = lumped_mass;
  prob->ops.interpolation = interpolation;
  PetscFunctionReturn(PETSC_SUCCESS);
}
