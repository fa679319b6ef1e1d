/* The pointwise energy density of model.md and the defect-core cap, written once
   with second-order jets so that the gradient and Hessian are exact. */
#include <math.h>
#include <stddef.h>

#include "jet.h"
#include "nemamorph/model.h"

/* The five squared quantities of the density times r (so that they do not depend on
   r when the derivatives are taken in t = ln r), see model.md:
     r H     = (cos(phi) p + sin(phi)) / 2
     r S     = cos(phi) (cos(psi) - sin(psi) q)
     r T     = sin(psi) cos(psi) (cos(phi) p - sin(phi))
     r B_1   = cos(phi) (cos(psi) q + sin(psi))
     r B_2   = cos(phi) p cos^2(psi) + sin(phi) sin^2(psi)
   with p = r phi_r and q = r psi_r. */
typedef struct {
  NMJet rH, rS, rT, rB1, rB2;
  NMJet cp, cos_phi, sin_phi; /* cp = cos(phi) p = phi_tau, with tau = ln r in the Monge gauge */
} NMScaledTerms;

static inline __attribute__((always_inline)) NMScaledTerms scaled_terms(NMMetric met, const double u[NM_NARG], int order)
{
  const double  r_per_drdx = met.r / met.drdx;
  const NMJet   phi        = nm_jet_var(u[NM_ARG_PHI], NM_ARG_PHI);
  const NMJet   psi        = nm_jet_var(u[NM_ARG_PSI], NM_ARG_PSI);
  const NMJet   p          = nm_jet_scale(r_per_drdx, nm_jet_var(u[NM_ARG_DPHI], NM_ARG_DPHI), order);
  const NMJet   q          = nm_jet_scale(r_per_drdx, nm_jet_var(u[NM_ARG_DPSI], NM_ARG_DPSI), order);
  const NMJet   c = nm_jet_cos(phi, order), s = nm_jet_sin(phi, order);
  const NMJet   C = nm_jet_cos(psi, order), S = nm_jet_sin(psi, order);
  const NMJet   cp = nm_jet_mul(c, p, order);
  NMScaledTerms t;

  t.cp      = cp;
  t.cos_phi = c;
  t.sin_phi = s;
  t.rH      = nm_jet_scale(0.5, nm_jet_add(cp, s, order), order);
  t.rS      = nm_jet_mul(c, nm_jet_axpby(1.0, C, -1.0, nm_jet_mul(S, q, order), order), order);
  t.rT      = nm_jet_mul(nm_jet_mul(S, C, order), nm_jet_axpby(1.0, cp, -1.0, s, order), order);
  t.rB1     = nm_jet_mul(c, nm_jet_add(nm_jet_mul(C, q, order), S, order), order);
  t.rB2     = nm_jet_add(nm_jet_mul(cp, nm_jet_sqr(C, order), order), nm_jet_mul(s, nm_jet_sqr(S, order), order), order);
  return t;
}

static void fill_terms(const NMModuli *mod, double r, const NMScaledTerms *t, NMDensityTerms *terms)
{
  const double r2 = r * r;

  terms->bending            = mod->kB * t->rH.v * t->rH.v / r2;
  terms->tension            = mod->sigma;
  terms->splay              = mod->k1 * t->rS.v * t->rS.v / r2;
  terms->twist              = mod->k2 * t->rT.v * t->rT.v / r2;
  terms->bend               = mod->k3 * (t->rB1.v * t->rB1.v + t->rB2.v * t->rB2.v) / r2;
  terms->total              = terms->bending + terms->tension + terms->splay + terms->twist + terms->bend;
  terms->mean_curvature     = t->rH.v / r;
  terms->gaussian_curvature = t->cp.v * t->sin_phi.v / r2;
}

/* base + kB (rH)^2 + k1 (rS)^2 + k2 (rT)^2 + k3 ((rB1)^2 + (rB2)^2): r^2 f of both gauges
   (base sigma r^2 in the Monge gauge, 0 in the arclength gauge, which adds its area term
   apart) */
static inline __attribute__((always_inline)) NMJet moduli_sum(const NMModuli *mod, NMJet base, const NMScaledTerms *t, int order)
{
  NMJet r2f = base;

  r2f = nm_jet_axpby(1.0, r2f, mod->kB, nm_jet_sqr(t->rH, order), order);
  r2f = nm_jet_axpby(1.0, r2f, mod->k1, nm_jet_sqr(t->rS, order), order);
  r2f = nm_jet_axpby(1.0, r2f, mod->k2, nm_jet_sqr(t->rT, order), order);
  r2f = nm_jet_axpby(1.0, r2f, mod->k3, nm_jet_add(nm_jet_sqr(t->rB1, order), nm_jet_sqr(t->rB2, order), order), order);
  return r2f;
}

/* The density with `order` a constant after inlining (nm_density below): the compiler
   then drops the jet work an order does not need (docs/benchmarks.md, "The density
   specialized per order"); the arithmetic, and so every bit, is that of the general
   code. */
static inline __attribute__((always_inline)) double density(const NMModuli *mod, NMMetric met, const double u[NM_NARG], int order, double grad[NM_NARG], double hess[NM_NARG * NM_NARG], NMDensityTerms *terms)
{
  const NMScaledTerms t = scaled_terms(met, u, order);
  /* r^2 f = kB (rH)^2 + k1 (rS)^2 + k2 (rT)^2 + k3 ((rB1)^2 + (rB2)^2) + sigma r^2 */
  const NMJet r2f = moduli_sum(mod, nm_jet_const(mod->sigma * met.r * met.r), &t, order);
  /* g = f r J dr/dx = r^2 f (dr/dx / r) / cos(phi) */
  const NMJet g = nm_jet_scale(met.drdx / met.r, nm_jet_mul(r2f, nm_jet_recip(t.cos_phi, order), order), order);

  if (order >= 1 && grad)
    for (int i = 0; i < NM_NARG; i++) grad[i] = g.g[i];
  if (order >= 2 && hess)
    for (int i = 0; i < NM_NARG; i++)
      for (int j = 0; j < NM_NARG; j++) hess[i * NM_NARG + j] = g.h[nm_jet_hidx(i, j)];
  if (terms) fill_terms(mod, met.r, &t, terms);
  return g.v;
}

double nm_density(const NMModuli *mod, NMMetric met, const double u[NM_NARG], int order, double grad[NM_NARG], double hess[NM_NARG * NM_NARG], NMDensityTerms *terms)
{
  switch (order) {
  case 0: return density(mod, met, u, 0, grad, hess, terms);
  case 1: return density(mod, met, u, 1, grad, hess, terms);
  default: return density(mod, met, u, 2, grad, hess, terms);
  }
}

/* The same five terms times r in the arclength gauge (docs/model.md, "The arclength
   gauge"), in a = (phi, p, psi, q) with p = phi_tau and q = psi_tau, tau the conformal
   coordinate (dtau = ds / r): the Monge gauge's with cos(phi) p and cos(phi) q replaced by
   p and q, so no 1/cos(phi) and no bound on phi. */
static NMScaledTerms arclength_terms(const double a[NM_NARG], int order)
{
  const NMJet   phi = nm_jet_var(a[0], 0), p = nm_jet_var(a[1], 1);
  const NMJet   psi = nm_jet_var(a[2], 2), q = nm_jet_var(a[3], 3);
  const NMJet   c = nm_jet_cos(phi, order), s = nm_jet_sin(phi, order);
  const NMJet   C = nm_jet_cos(psi, order), S = nm_jet_sin(psi, order);
  NMScaledTerms t;

  t.cp      = p;
  t.cos_phi = c;
  t.sin_phi = s;
  t.rH      = nm_jet_scale(0.5, nm_jet_add(p, s, order), order);
  t.rS      = nm_jet_axpby(1.0, nm_jet_mul(c, C, order), -1.0, nm_jet_mul(S, q, order), order);
  t.rT      = nm_jet_mul(nm_jet_mul(S, C, order), nm_jet_axpby(1.0, p, -1.0, s, order), order);
  t.rB1     = nm_jet_add(nm_jet_mul(C, q, order), nm_jet_mul(c, S, order), order);
  t.rB2     = nm_jet_add(nm_jet_mul(p, nm_jet_sqr(C, order), order), nm_jet_mul(s, nm_jet_sqr(S, order), order), order);
  return t;
}

/* g = T G(phi, dphi/T, psi, dpsi/T) + sigma T exp(2 rho), with G = r^2 f less the area
   term; the derivatives in u = (phi, dphi, psi, dpsi, rho, T) by the chain rule from G's
   jet in a = (phi, p, psi, q) (p = dphi/T, dp/dT = -p/T):
     g_phi = T G_phi, g_dphi = G_p, g_T = G - p G_p - q G_q + sigma e^{2 rho},
     g_{a_i a_j} scaled by T, 1 or 1/T as a_i, a_j are values or derivatives,
     g_{value,T} = G_i - p G_ip - q G_iq, g_{derivative,T} = -(p G_ip + q G_iq) / T,
     g_TT = (p^2 G_pp + 2 p q G_pq + q^2 G_qq) / T. */
static inline __attribute__((always_inline)) double arclength_density(const NMModuli *mod, const double u[NM_ARC_NARG], int order, double grad[NM_ARC_NARG], double hess[NM_ARC_NARG * NM_ARC_NARG], NMDensityTerms *terms)
{
  const double        T = u[NM_ARC_T], p = u[NM_ARC_DPHI] / T, q = u[NM_ARC_DPSI] / T;
  const double        a[NM_NARG] = {u[NM_ARC_PHI], p, u[NM_ARC_PSI], q};
  const double        area       = mod->sigma * exp(2.0 * u[NM_ARC_RHO]);
  const NMScaledTerms t          = arclength_terms(a, order);
  const NMJet         G          = moduli_sum(mod, nm_jet_const(0.0), &t, order);
  /* dg/du_i = scale_i dG/da_i: T for a value (phi, psi), 1 for a derivative (dphi, dpsi) */
  const int    is_value[NM_NARG] = {1, 0, 1, 0};
  const double scale[NM_NARG]    = {T, 1.0, T, 1.0};

  if (order >= 1 && grad) {
    for (int i = 0; i < NM_NARG; i++) grad[i] = scale[i] * G.g[i];
    grad[NM_ARC_RHO] = 2.0 * T * area;
    grad[NM_ARC_T]   = G.v - p * G.g[1] - q * G.g[3] + area;
  }
  if (order >= 2 && hess) {
    const int n = NM_ARC_NARG;
    double    gT[NM_NARG];

    for (int i = 0; i < n * n; i++) hess[i] = 0.0;
    for (int i = 0; i < NM_NARG; i++)
      for (int j = 0; j < NM_NARG; j++) hess[i * n + j] = scale[i] * scale[j] * G.h[nm_jet_hidx(i, j)] / T;
    for (int i = 0; i < NM_NARG; i++) {
      const double cross     = p * G.h[nm_jet_hidx(i, 1)] + q * G.h[nm_jet_hidx(i, 3)];
      gT[i]                  = is_value[i] ? G.g[i] - cross : -cross / T;
      hess[i * n + NM_ARC_T] = hess[NM_ARC_T * n + i] = gT[i];
    }
    hess[NM_ARC_T * n + NM_ARC_T]     = (p * p * G.h[nm_jet_hidx(1, 1)] + 2.0 * p * q * G.h[nm_jet_hidx(1, 3)] + q * q * G.h[nm_jet_hidx(3, 3)]) / T;
    hess[NM_ARC_RHO * n + NM_ARC_RHO] = 4.0 * T * area;
    hess[NM_ARC_RHO * n + NM_ARC_T] = hess[NM_ARC_T * n + NM_ARC_RHO] = 2.0 * area;
  }
  if (terms) {
    const double r = exp(u[NM_ARC_RHO]);
    fill_terms(mod, r, &t, terms);
  }
  return T * (G.v + area);
}

double nm_density_arclength(const NMModuli *mod, const double u[NM_ARC_NARG], int order, double grad[NM_ARC_NARG], double hess[NM_ARC_NARG * NM_ARC_NARG], NMDensityTerms *terms)
{
  switch (order) {
  case 0: return arclength_density(mod, u, 0, grad, hess, terms);
  case 1: return arclength_density(mod, u, 1, grad, hess, terms);
  default: return arclength_density(mod, u, 2, grad, hess, terms);
  }
}

double nm_core_energy(const NMModuli *mod, double core_radius, double phi0, double *d1, double *d2)
{
  const int   order = 2;
  const NMJet phi   = nm_jet_var(phi0, 0);
  const NMJet c     = nm_jet_cos(phi, order);
  const NMJet one   = nm_jet_const(1.0);
  /* 2 pi [kB (1 - cos phi0) + sigma Delta^2 / (1 + cos phi0)] */
  const NMJet bending = nm_jet_axpby(mod->kB, one, -mod->kB, c, order);
  const NMJet tension = nm_jet_scale(mod->sigma * core_radius * core_radius, nm_jet_recip(nm_jet_add(one, c, order), order), order);
  const NMJet energy  = nm_jet_scale(2.0 * M_PI, nm_jet_add(bending, tension, order), order);

  if (d1) *d1 = energy.g[0];
  if (d2) *d2 = energy.h[nm_jet_hidx(0, 0)];
  return energy.v;
}

double nm_cap_height(double core_radius, double phi0)
{
  return core_radius * tan(0.5 * phi0);
}
