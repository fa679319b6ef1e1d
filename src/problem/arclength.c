/* The discretization NMPROBLEMARCLENGTH (-gauge arclength, docs/model.md "The arclength
   gauge"): the meridian parametrized by x = tau / T in [0, 1], tau the conformal
   coordinate (dtau = ds / r), with the tangent angle phi and the phase psi as Lagrange
   fields of order k = -fe_order (the Monge gauge's elements, element.c: n / k elements of
   equal width in x, nodes at their Gauss-Lobatto points; k = 1 is P1 on the flat disc's
   log grid). ln r is not an unknown: it is the running integral rho(x) = ln(Delta) + T
   int_0^x cos(phi) at the nodes, taken with the energy's own quadrature per element (to
   an interior node: the same rule mapped onto the part of the element before it), and
   the element's polynomial between them; T = ln(1 / Delta) / int_0^1 cos(phi) makes
   r = 1 at the edge exactly. The unknowns are then TAO's (phi_i, psi_i)
   with no constraint and no reparametrization mode; the price is that the energy is
   non-local in phi (through T and rho), so its exact Hessian is dense: it is applied as a
   MATSHELL (an exact product in O(n), the linearization of the gradient's own code) and
   a banded matrix of its local part preconditions it. Every value, gradient and product
   comes from nm_density_arclength(). */
#include "nemamorph/private/problemimpl.h"
#include "nemamorph/private/sysimpl.h"

/* Per quadrature point of the cached state: the density's Hessian. */
typedef struct {
  PetscReal hess[NM_ARC_NARG * NM_ARC_NARG];
} NMArcPoint;

/* The meridian rule of an element: the points at which cos(phi) is integrated to each of
   its nodes j = 1 .. k, in the reference element: to its end the energy's rule (weights
   w_q), to an interior node j that rule mapped onto [0, node_j] (points node_j xi_q,
   weights node_j w_q), so that every partial integral has the rule's degree. For k = 1
   it is the energy's rule. */
#define NM_ARC_MPOINTS_MAX (NM_ORDER_MAX * NM_QUAD_MAX)
typedef struct {
  PetscInt  npoints;
  PetscInt  node[NM_ARC_MPOINTS_MAX]; /* the node j whose integral b_j the point adds to */
  PetscReal w[NM_ARC_MPOINTS_MAX];
  PetscReal shape[NM_ARC_MPOINTS_MAX][NM_ELEM_NODES_MAX];
} NMMeridianRule;

/* The trigonometry of phi at a point of the meridian rule (with the Hessian only). */
typedef struct {
  PetscReal sin_phi, cos_phi;
} NMArcTrig;

/* The state's non-local quantities (one pass over the meridian, every rank the whole
   meridian): B_i = int_0^{x_i} cos(phi) (B_n = S), T = ln(1/Delta) / S, rho_i = ln(Delta)
   + T B_i, and the adjoint sums of the gradient: lambda_i = dF/drho_i at fixed phi, psi,
   T (lambda_0 = lambda_n = 0: rho is fixed there), mu = dF/dT, nu = mu + sum lambda_i B_i,
   suffix_i = sum_{m >= i} lambda_m and coef = dF/db of each element's partial integrals
   b_j = B_{k e + j} - B_{k e} (j = 1 .. k). */
typedef struct {
  PetscInt    n;
  PetscReal   S, T, mu, nu, energy;
  PetscReal  *phi, *psi, *B, *rho, *lambda, *suffix; /* nodes */
  PetscReal  *coef;                                  /* (k + 1) per element, j = 1 .. k used */
  NMArcPoint *point;                                 /* n NM_QUAD_MAX: every rule NMProblemSetQuadrature may set (with the Hessian only) */
  NMArcTrig  *trig;                                  /* n NM_QUAD_MAX: the meridian rule's points (k nq per element of k cells) */
  PetscBool   in_domain;
} NMArcPass;

typedef struct {
  NMElement      elem; /* order -fe_order with the problem's quadrature */
  NMMeridianRule mrule;
  VecScatter     to_all;
  Vec            all;
  NMArcPass      pass, hessian_pass; /* scratch, and the state of the last Hessian (the shell's) */
  PetscReal     *dphi, *dpsi, *hphi, *hpsi, *dlambda, *dB, *drho;
} NMProblem_Arclength;

static NMProblem_Arclength *arc(NMProblem prob)
{
  return (NMProblem_Arclength *)prob->data;
}

/* ------------------------------------------------------------------ the one pass */

/* The element width in x (k cells of 1/n) and the number of elements. */
static PetscReal element_width(const NMElement *elem, PetscInt n, PetscInt *elements)
{
  if (elements) *elements = n / elem->order;
  return (PetscReal)elem->order / (PetscReal)n;
}

/* phi, its x-derivative, psi, its x-derivative and rho of element e (nodes k e .. k e + k)
   at the point of shape values L and derivatives dL, and T. */
static void point_arguments(const NMElement *elem, PetscReal width, const PetscReal L[], const PetscReal dL[], const PetscReal *phi, const PetscReal *psi, const PetscReal *rho, PetscInt e, PetscReal T, PetscReal u[NM_ARC_NARG])
{
  const PetscInt first = elem->order * e;
  PetscReal      f = 0.0, df = 0.0, p = 0.0, dp = 0.0, r = 0.0;

  for (PetscInt j = 0; j <= elem->order; j++) {
    f += L[j] * phi[first + j];
    df += dL[j] * phi[first + j];
    p += L[j] * psi[first + j];
    dp += dL[j] * psi[first + j];
    r += L[j] * rho[first + j];
  }
  u[NM_ARC_PHI]  = f;
  u[NM_ARC_DPHI] = df / width;
  u[NM_ARC_PSI]  = p;
  u[NM_ARC_DPSI] = dp / width;
  u[NM_ARC_RHO]  = r;
  u[NM_ARC_T]    = T;
}

/* the element's polynomial of the nodal values v at the point of shape values L */
static PetscReal point_value(const NMElement *elem, const PetscReal L[], const PetscReal *v, PetscInt e)
{
  PetscReal f = 0.0;

  for (PetscInt j = 0; j <= elem->order; j++) f += L[j] * v[elem->order * e + j];
  return f;
}

/* B, S, T and rho of the pass's phi; in_domain false when int cos(phi) <= 0 (no T > 0).
   Within element e, B at its node j is B at its first node plus the meridian rule's
   integral to node j. */
static void meridian_integrals(const NMProblem_Arclength *ac, PetscReal core_radius, NMArcPass *ps)
{
  const NMElement      *elem = &ac->elem;
  const NMMeridianRule *mr   = &ac->mrule;
  const PetscInt        n = ps->n, k = elem->order;
  PetscInt              elements;
  const PetscReal       width = element_width(elem, n, &elements), L0 = -PetscLogReal(core_radius);

  ps->B[0] = 0.0;
  for (PetscInt e = 0; e < elements; e++) {
    PetscReal b[NM_ELEM_NODES_MAX] = {0};
    for (PetscInt p = 0; p < mr->npoints; p++) b[mr->node[p]] += mr->w[p] * PetscCosReal(point_value(elem, mr->shape[p], ps->phi, e));
    for (PetscInt j = 1; j <= k; j++) ps->B[k * e + j] = ps->B[k * e] + width * b[j];
  }
  ps->S         = ps->B[n];
  ps->in_domain = (PetscBool)(ps->S > 0.0);
  ps->T         = ps->in_domain ? L0 / ps->S : PETSC_INFINITY;
  for (PetscInt i = 0; i <= n; i++) ps->rho[i] = -L0 + ps->T * ps->B[i];
  ps->rho[0] = -L0; /* the ends exactly: r = Delta and r = 1 */
  ps->rho[n] = 0.0;
}

/* Add the weighted density derivatives g (or their tangent) at a point of element e to
   the nodal sums: the fields' (f_phi, f_psi), lambda's (f_rho) and mu's. */
static void scatter_point(const NMElement *elem, PetscReal width, const PetscReal L[], const PetscReal dL[], PetscInt e, PetscReal weight, const PetscReal g[NM_ARC_NARG], PetscReal *f_phi, PetscReal *f_psi, PetscReal *f_rho, PetscReal *f_T)
{
  const PetscInt  first = elem->order * e;
  const PetscReal gdphi = g[NM_ARC_DPHI] / width, gdpsi = g[NM_ARC_DPSI] / width;

  for (PetscInt j = 0; j <= elem->order; j++) {
    f_phi[first + j] += weight * (L[j] * g[NM_ARC_PHI] + dL[j] * gdphi);
    f_psi[first + j] += weight * (L[j] * g[NM_ARC_PSI] + dL[j] * gdpsi);
    f_rho[first + j] += weight * L[j] * g[NM_ARC_RHO];
  }
  *f_T += weight * g[NM_ARC_T];
}

/* The energy of the pass's state, and with order >= 1 its gradient (gphi, gpsi, nodes)
   and the adjoint sums; with order 2 each point's density Hessian is kept. */
static void energy_pass(NMProblem prob, NMArcPass *ps, int order, PetscReal *gphi, PetscReal *gpsi)
{
  const NMProblem_Arclength *ac   = arc(prob);
  const NMElement           *elem = &ac->elem;
  const NMMeridianRule      *mr   = &ac->mrule;
  const NMModuli            *mod  = &prob->params.moduli;
  const PetscInt             n = ps->n, k = elem->order, nq = elem->rule.npoints;
  PetscInt                   elements;
  const PetscReal            width  = element_width(elem, n, &elements);
  PetscReal                  energy = 0.0, d1;

  meridian_integrals(ac, prob->params.core_radius, ps);
  ps->energy = PETSC_INFINITY;
  if (!ps->in_domain) return;
  if (order >= 1) {
    for (PetscInt i = 0; i <= n; i++) gphi[i] = gpsi[i] = ps->lambda[i] = 0.0;
    ps->mu = 0.0;
  }
  for (PetscInt e = 0; e < elements; e++)
    for (PetscInt q = 0; q < nq; q++) {
      const PetscReal weight = 2.0 * PETSC_PI * width * elem->rule.w[q];
      NMArcPoint     *pt     = order >= 2 ? &ps->point[e * nq + q] : NULL;
      PetscReal       u[NM_ARC_NARG], grad[NM_ARC_NARG];

      point_arguments(elem, width, elem->shape[q], elem->dshape[q], ps->phi, ps->psi, ps->rho, e, ps->T, u);
      energy += weight * nm_density_arclength(mod, u, order, grad, pt ? pt->hess : NULL, NULL);
      if (order < 1) continue;
      scatter_point(elem, width, elem->shape[q], elem->dshape[q], e, weight, grad, gphi, gpsi, ps->lambda, &ps->mu);
    }
  energy += nm_core_energy(mod, prob->params.core_radius, ps->phi[0], &d1, NULL);
  ps->energy = energy;
  if (order < 1) return;
  gphi[0] += d1;
  /* the chain through rho_i = ln(Delta) + T B_i and T = ln(1/Delta) / S (rho_0, rho_n
     fixed): dF = sum_e sum_j coef_j db_j with coef_j = T lambda_{k e + j} inside the
     element and, for its end (which moves every later B and S), T suffix_{k e + k} - nu T / S */
  ps->lambda[0] = ps->lambda[n] = 0.0;
  ps->nu                        = ps->mu;
  for (PetscInt i = 0; i <= n; i++) ps->nu += ps->lambda[i] * ps->B[i];
  ps->suffix[n] = ps->lambda[n];
  for (PetscInt i = n - 1; i >= 0; i--) ps->suffix[i] = ps->suffix[i + 1] + ps->lambda[i];
  for (PetscInt e = 0; e < elements; e++) {
    PetscReal *coef = &ps->coef[(k + 1) * e];
    for (PetscInt j = 1; j < k; j++) coef[j] = ps->T * ps->lambda[k * e + j];
    coef[k] = ps->T * ps->suffix[k * e + k] - ps->nu * ps->T / ps->S;
    for (PetscInt p = 0; p < mr->npoints; p++) {
      const PetscReal phi = point_value(elem, mr->shape[p], ps->phi, e), s = -width * coef[mr->node[p]] * mr->w[p] * PetscSinReal(phi); /* dF/dphi at the point, through cos(phi) */
      for (PetscInt j = 0; j <= k; j++) gphi[k * e + j] += s * mr->shape[p][j];
      if (order >= 2) ps->trig[e * mr->npoints + p] = (NMArcTrig){PetscSinReal(phi), PetscCosReal(phi)};
    }
  }
}

/* The exact Hessian of the pass's state (energy_pass at order 2) times (vphi, vpsi): the
   linearization of every step of energy_pass along the direction. */
static void hessian_product(NMProblem prob, const NMArcPass *ps, const PetscReal *vphi, const PetscReal *vpsi, PetscReal *hphi, PetscReal *hpsi)
{
  NMProblem_Arclength  *ac   = arc(prob);
  const NMElement      *elem = &ac->elem;
  const NMMeridianRule *mr   = &ac->mrule;
  const PetscInt        n = ps->n, k = elem->order, nq = elem->rule.npoints, nm = mr->npoints;
  PetscInt              elements;
  const PetscReal       width = element_width(elem, n, &elements);
  PetscReal            *dB = ac->dB, *drho = ac->drho, *dlambda = ac->dlambda;
  PetscReal             dS, dT, dmu, dnu, dsuffix, d2;

  /* tangents of B, S, T, rho */
  dB[0] = 0.0;
  for (PetscInt e = 0; e < elements; e++) {
    PetscReal db[NM_ELEM_NODES_MAX] = {0};
    for (PetscInt p = 0; p < nm; p++) db[mr->node[p]] -= mr->w[p] * ps->trig[e * nm + p].sin_phi * point_value(elem, mr->shape[p], vphi, e);
    for (PetscInt j = 1; j <= k; j++) dB[k * e + j] = dB[k * e] + width * db[j];
  }
  dS = dB[n];
  dT = -ps->T / ps->S * dS;
  for (PetscInt i = 0; i <= n; i++) drho[i] = dT * ps->B[i] + ps->T * dB[i];
  drho[0] = drho[n] = 0.0;
  for (PetscInt i = 0; i <= n; i++) hphi[i] = hpsi[i] = dlambda[i] = 0.0;
  dmu = 0.0;
  /* the local part: the density's Hessian times the tangent of its arguments */
  for (PetscInt e = 0; e < elements; e++)
    for (PetscInt q = 0; q < nq; q++) {
      const PetscReal   weight = 2.0 * PETSC_PI * width * elem->rule.w[q];
      const NMArcPoint *pt     = &ps->point[e * nq + q];
      PetscReal         du[NM_ARC_NARG], dg[NM_ARC_NARG];

      point_arguments(elem, width, elem->shape[q], elem->dshape[q], vphi, vpsi, drho, e, dT, du);
      for (PetscInt a = 0; a < NM_ARC_NARG; a++) {
        dg[a] = 0.0;
        for (PetscInt b = 0; b < NM_ARC_NARG; b++) dg[a] += pt->hess[a * NM_ARC_NARG + b] * du[b];
      }
      scatter_point(elem, width, elem->shape[q], elem->dshape[q], e, weight, dg, hphi, hpsi, dlambda, &dmu);
    }
  nm_core_energy(&prob->params.moduli, prob->params.core_radius, ps->phi[0], NULL, &d2);
  hphi[0] += d2 * vphi[0];
  /* the tangent of the chain: d(coef_j) db_j/dphi and coef_j d(db_j/dphi) */
  dlambda[0] = dlambda[n] = 0.0;
  dnu                     = dmu;
  for (PetscInt i = 0; i <= n; i++) dnu += dlambda[i] * ps->B[i] + ps->lambda[i] * dB[i];
  dsuffix = dlambda[n];
  for (PetscInt e = elements - 1; e >= 0; e--) {
    PetscReal dcoef[NM_ELEM_NODES_MAX] = {0};
    for (PetscInt j = 1; j < k; j++) dcoef[j] = dT * ps->lambda[k * e + j] + ps->T * dlambda[k * e + j];
    dcoef[k] = dT * ps->suffix[k * e + k] + ps->T * dsuffix - (dnu * ps->T / ps->S + ps->nu * dT / ps->S - ps->nu * ps->T * dS / (ps->S * ps->S));
    for (PetscInt p = 0; p < nm; p++) {
      const NMArcTrig *tr = &ps->trig[e * nm + p];
      const PetscInt   j  = mr->node[p];
      const PetscReal  s  = -width * mr->w[p] * (dcoef[j] * tr->sin_phi + ps->coef[(k + 1) * e + j] * tr->cos_phi * point_value(elem, mr->shape[p], vphi, e));
      for (PetscInt m = 0; m <= k; m++) hphi[k * e + m] += s * mr->shape[p][m];
    }
    for (PetscInt j = k - 1; j >= 0; j--) dsuffix += dlambda[k * e + j];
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
   psi, dpsi) at fixed rho and T, the core, and the chain's second derivative of cos(phi)
   at each point; what it leaves out goes through T and rho (dense, low-rank in T). */
static PetscErrorCode assemble_local_part(NMProblem prob, const NMArcPass *ps, Mat P)
{
  const NMElement      *elem = &arc(prob)->elem;
  const NMMeridianRule *mr   = &arc(prob)->mrule;
  const PetscInt        n = ps->n, k = elem->order, nq = elem->rule.npoints, nu = 2 * (k + 1);
  PetscInt              elements, xs, xm;
  const PetscReal       width = element_width(elem, n, &elements);

  PetscFunctionBeginUser;
  PetscCall(MatZeroEntries(P));
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  for (PetscInt e = (xs + k - 1) / k; e < elements && k * e < xs + xm; e++) { /* the elements whose first node is this rank's */
    PetscReal  block[4 * NM_ELEM_NODES_MAX * NM_ELEM_NODES_MAX] = {0};
    MatStencil nodes[NM_ELEM_NODES_MAX];

    for (PetscInt q = 0; q < nq; q++) {
      const PetscReal   weight = 2.0 * PETSC_PI * width * elem->rule.w[q], *L = elem->shape[q], *dL = elem->dshape[q];
      const NMArcPoint *pt = &ps->point[e * nq + q];
      for (PetscInt a = 0; a < nu; a++) /* element unknown a = (node a/2, field a%2) */
        for (PetscInt b = 0; b < nu; b++) {
          const PetscInt  fa = 2 * (a % 2), fb = 2 * (b % 2);
          const PetscReal Aa[2] = {L[a / 2], dL[a / 2] / width}, Ab[2] = {L[b / 2], dL[b / 2] / width};
          PetscReal       s = 0.0;
          for (int c = 0; c < 2; c++)
            for (int d = 0; d < 2; d++) s += Aa[c] * pt->hess[(fa + c) * NM_ARC_NARG + fb + d] * Ab[d];
          block[a * nu + b] += weight * s;
        }
    }
    for (PetscInt p = 0; p < mr->npoints; p++) { /* the chain's second derivative of cos(phi) */
      const PetscReal c = ps->coef[(k + 1) * e + mr->node[p]] * mr->w[p] * width * ps->trig[e * mr->npoints + p].cos_phi, *L = mr->shape[p];
      for (PetscInt a = 0; a <= k; a++)
        for (PetscInt b = 0; b <= k; b++) block[(2 * a) * nu + 2 * b] -= c * L[a] * L[b];
    }
    for (PetscInt j = 0; j <= k; j++) nodes[j].i = k * e + j;
    PetscCall(MatSetValuesBlockedStencil(P, k + 1, nodes, k + 1, nodes, block, ADD_VALUES));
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
  NMProblem_Arclength  *ac   = arc(prob);
  NMArcPass            *ps   = &ac->pass;
  const NMElement      *elem = &ac->elem;
  const NMMeridianRule *mr   = &ac->mrule;
  const PetscInt        n = prob->params.n, k = elem->order;
  PetscInt              elements;
  const PetscReal       width = element_width(elem, n, &elements);

  PetscFunctionBeginUser;
  prof->n = n;
  PetscCall(PetscMalloc4(n + 1, &prof->r, n + 1, &prof->phi, n + 1, &prof->psi, n + 1, &prof->zeta));
  PetscCall(PetscMalloc2(n, &prof->r_mid, n, &prof->terms));
  PetscCall(gather(prob, X, ps->phi, ps->psi));
  meridian_integrals(ac, prob->params.core_radius, ps);
  PetscCheck(ps->in_domain, prob->comm, PETSC_ERR_ARG_OUTOFRANGE, "The state's meridian does not reach r = 1 (int cos(phi) <= 0): no profile");
  prof->zeta[n]     = 0.0;
  prof->max_abs_phi = 0.0;
  for (PetscInt i = 0; i <= n; i++) {
    prof->phi[i]      = ps->phi[i];
    prof->psi[i]      = ps->psi[i];
    prof->r[i]        = PetscExpReal(ps->rho[i]);
    prof->max_abs_phi = PetscMax(prof->max_abs_phi, PetscAbsReal(ps->phi[i]));
  }
  prof->r[0] = prob->params.core_radius;
  prof->r[n] = 1.0;
  for (PetscInt e = elements - 1; e >= 0; e--) {
    PetscReal dz[NM_ELEM_NODES_MAX] = {0}, u[NM_ARC_NARG];
    /* dz/dx = T r sin(phi) by the meridian rule (r from the element's polynomial of rho) */
    for (PetscInt p = 0; p < mr->npoints; p++) dz[mr->node[p]] += mr->w[p] * ps->T * PetscExpReal(point_value(elem, mr->shape[p], ps->rho, e)) * PetscSinReal(point_value(elem, mr->shape[p], ps->phi, e));
    prof->zeta[k * e] = prof->zeta[k * e + k] - width * dz[k];
    for (PetscInt j = 1; j < k; j++) prof->zeta[k * e + j] = prof->zeta[k * e] + width * dz[j];
    for (PetscInt j = 0; j < k; j++) { /* cell k e + j's fields at its midpoint */
      PetscReal L[NM_ELEM_NODES_MAX], dL[NM_ELEM_NODES_MAX];
      NMElementShape(elem, 0.5 * elem->node[j] + 0.5 * elem->node[j + 1], L, dL);
      point_arguments(elem, width, L, dL, ps->phi, ps->psi, ps->rho, e, ps->T, u);
      (void)nm_density_arclength(&prob->params.moduli, u, 0, NULL, NULL, &prof->terms[k * e + j]);
      prof->r_mid[k * e + j] = PetscExpReal(u[NM_ARC_RHO]);
    }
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

/* Nodes at x_i of elements of k cells (NMElementNodeCoordinate: the GLL points of each
   element of width k / n; k = 1: x_i = i / n); the radii of the flat disc (the log grid)
   for the starts. Bounds: |phi| <= pi - gauge_margin (the core cap diverges at pi), psi
   as in the Monge gauge. */
static PetscErrorCode setup(NMProblem prob)
{
  NMProblem_Arclength *ac = arc(prob);
  const NMParams      *p  = &prob->params;
  const PetscInt       n  = p->n;
  PetscInt             xm;
  Vec                  global;

  PetscFunctionBeginUser;
  prob->phi_bound = PETSC_PI - p->gauge_margin;
  PetscCheck(p->grid == NM_GRID_LOG, prob->comm, PETSC_ERR_USER_INPUT, "Option -grid uniform: the arclength gauge's grid is uniform in the conformal coordinate (the log grid of the flat disc); drop -grid");
  PetscCall(PetscMalloc2(n + 1, &prob->x, n + 1, &prob->r));
  for (PetscInt i = 0; i <= n; i++) {
    prob->x[i] = NMElementNodeCoordinate(prob->fe_order, i, n);
    prob->r[i] = NMArclengthNodeRadius(p->core_radius, prob->fe_order, i, n);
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
    PetscCall(PetscMalloc7(n + 1, &ps->phi, n + 1, &ps->psi, n + 1, &ps->B, n + 1, &ps->rho, n + 1, &ps->lambda, 2 * n, &ps->coef, n + 1, &ps->suffix)); /* coef: k + 1 per element of k cells */
    PetscCall(PetscMalloc2(n * NM_QUAD_MAX, &ps->point, n * NM_QUAD_MAX, &ps->trig));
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
    PetscCall(PetscFree2(ps->point, ps->trig));
  }
  PetscCall(PetscFree7(ac->dphi, ac->dpsi, ac->hphi, ac->hpsi, ac->dlambda, ac->dB, ac->drho));
  PetscCall(PetscFree(prob->data));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The element of the problem's order with the rule `type`, and its meridian rule. */
static PetscErrorCode set_quadrature(NMProblem prob, NMQuadratureType type)
{
  NMProblem_Arclength *ac   = arc(prob);
  const NMElement     *elem = &ac->elem;
  NMMeridianRule      *mr   = &ac->mrule;

  PetscFunctionBeginUser;
  PetscCall(NMElementSetUp(prob->comm, prob->fe_order, type, &ac->elem));
  mr->npoints = 0;
  for (PetscInt j = 1; j <= elem->order; j++)
    for (PetscInt q = 0; q < elem->rule.npoints; q++) {
      const PetscInt p = mr->npoints++;
      mr->node[p]      = j;
      if (j == elem->order) { /* the whole element: the energy's rule itself */
        mr->w[p] = elem->rule.w[q];
        PetscCall(PetscArraycpy(mr->shape[p], elem->shape[q], NM_ELEM_NODES_MAX));
      } else {
        mr->w[p] = elem->node[j] * elem->rule.w[q];
        NMElementShape(elem, elem->node[j] * elem->rule.xi[q], mr->shape[p], NULL);
      }
    }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The lumped mass of 2 pi dtau on the flat disc (tau = ln(1/Delta) x): node j of an
   element its GLL weight times the element's width in tau (k = 1: half a cell on each
   side), the Monge gauge's on its log grid, so that the flat spectra of the two gauges
   compare. */
static PetscErrorCode lumped_mass(NMProblem prob, Vec m)
{
  const NMElement *elem = &arc(prob)->elem;
  const PetscInt   n = prob->params.n, k = elem->order;
  const PetscReal  width = -PetscLogReal(prob->params.core_radius) * element_width(elem, n, NULL);
  NMNode          *w;
  PetscInt         xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, m, &w));
  for (PetscInt i = xs; i < xs + xm; i++) {
    const PetscInt  j      = i % k;
    const PetscReal weight = j ? elem->node_weight[j] : (i > 0 ? elem->node_weight[k] : 0.0) + (i < n ? elem->node_weight[0] : 0.0);
    w[i].phi = w[i].psi = 2.0 * PETSC_PI * width * weight;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, m, &w));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode interpolation(NMProblem coarse, NMProblem fine, Mat *P)
{
  PetscFunctionBeginUser;
  PetscCall(NMElementInterpolation(&arc(coarse)->elem, coarse, fine, P));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscReal NMArclengthNodeRadius(PetscReal core_radius, PetscInt order, PetscInt i, PetscInt n)
{
  return PetscPowReal(core_radius, 1.0 - NMElementNodeCoordinate(order, i, n));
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
