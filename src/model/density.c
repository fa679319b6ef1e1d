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
  NMJet p, cos_phi, sin_phi;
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

  t.p       = p;
  t.cos_phi = c;
  t.sin_phi = s;
  t.rH      = nm_jet_scale(0.5, nm_jet_add(cp, s, order), order);
  t.rS      = nm_jet_mul(c, nm_jet_axpby(1.0, C, -1.0, nm_jet_mul(S, q, order), order), order);
  t.rT      = nm_jet_mul(nm_jet_mul(S, C, order), nm_jet_axpby(1.0, cp, -1.0, s, order), order);
  t.rB1     = nm_jet_mul(c, nm_jet_add(nm_jet_mul(C, q, order), S, order), order);
  t.rB2     = nm_jet_add(nm_jet_mul(cp, nm_jet_sqr(C, order), order), nm_jet_mul(s, nm_jet_sqr(S, order), order), order);
  return t;
}

static void fill_terms(const NMModuli *mod, NMMetric met, const NMScaledTerms *t, NMDensityTerms *terms)
{
  const double r2 = met.r * met.r;

  terms->bending            = mod->kB * t->rH.v * t->rH.v / r2;
  terms->tension            = mod->sigma;
  terms->splay              = mod->k1 * t->rS.v * t->rS.v / r2;
  terms->twist              = mod->k2 * t->rT.v * t->rT.v / r2;
  terms->bend               = mod->k3 * (t->rB1.v * t->rB1.v + t->rB2.v * t->rB2.v) / r2;
  terms->total              = terms->bending + terms->tension + terms->splay + terms->twist + terms->bend;
  terms->mean_curvature     = t->rH.v / met.r;
  terms->gaussian_curvature = t->cos_phi.v * t->p.v * t->sin_phi.v / r2;
}

/* The density with `order` a constant after inlining (nm_density below): the compiler
   then drops the jet work an order does not need (docs/benchmarks.md, "The density
   specialized per order"); the arithmetic, and so every bit, is that of the general
   code. */
static inline __attribute__((always_inline)) double density(const NMModuli *mod, NMMetric met, const double u[NM_NARG], int order, double grad[NM_NARG], double hess[NM_NARG * NM_NARG], NMDensityTerms *terms)
{
  const NMScaledTerms t = scaled_terms(met, u, order);
  /* r^2 f = kB (rH)^2 + k1 (rS)^2 + k2 (rT)^2 + k3 ((rB1)^2 + (rB2)^2) + sigma r^2 */
  NMJet r2f = nm_jet_const(mod->sigma * met.r * met.r);
  r2f       = nm_jet_axpby(1.0, r2f, mod->kB, nm_jet_sqr(t.rH, order), order);
  r2f       = nm_jet_axpby(1.0, r2f, mod->k1, nm_jet_sqr(t.rS, order), order);
  r2f       = nm_jet_axpby(1.0, r2f, mod->k2, nm_jet_sqr(t.rT, order), order);
  r2f       = nm_jet_axpby(1.0, r2f, mod->k3, nm_jet_add(nm_jet_sqr(t.rB1, order), nm_jet_sqr(t.rB2, order), order), order);
  /* g = f r J dr/dx = r^2 f (dr/dx / r) / cos(phi) */
  const NMJet g = nm_jet_scale(met.drdx / met.r, nm_jet_mul(r2f, nm_jet_recip(t.cos_phi, order), order), order);

  if (order >= 1 && grad)
    for (int i = 0; i < NM_NARG; i++) grad[i] = g.g[i];
  if (order >= 2 && hess)
    for (int i = 0; i < NM_NARG; i++)
      for (int j = 0; j < NM_NARG; j++) hess[i * NM_NARG + j] = g.h[nm_jet_hidx(i, j)];
  if (terms) fill_terms(mod, met, &t, terms);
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
