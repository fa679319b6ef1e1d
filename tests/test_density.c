/* The pointwise density: its gradient and Hessian against Taylor remainders at random
   points, its terms against the cone formulas of SI Section 2.1, and the core cap
   against its closed form (pure C, no PETSc). */
#include <stdlib.h>

#include "nemamorph/analytic.h"
#include "nemamorph/model.h"
#include "nm_test.h"

static double uniform(double lo, double hi)
{
  return lo + (hi - lo) * (double)rand() / RAND_MAX;
}

/* observed order of a Taylor remainder between steps eps and eps/2 */
static double remainder_order(const NMModuli *mod, NMMetric met, const double u[4], const double d[4], double eps, int kind)
{
  double rem[2];
  for (int k = 0; k < 2; k++) {
    const double e = eps / (1 << k);
    double       grad[4], hess[16], up[4], dg = 0.0, dHd = 0.0;
    const double g0 = nm_density(mod, met, u, 2, grad, hess, NULL);
    for (int i = 0; i < 4; i++) up[i] = u[i] + e * d[i];
    const double g1 = nm_density(mod, met, up, 0, NULL, NULL, NULL);
    for (int i = 0; i < 4; i++) {
      dg += grad[i] * d[i];
      for (int j = 0; j < 4; j++) dHd += d[i] * hess[i * 4 + j] * d[j];
    }
    rem[k] = kind == 1 ? fabs(g1 - g0 - e * dg) : fabs(g1 - g0 - e * dg - 0.5 * e * e * dHd);
  }
  return log2(rem[0] / rem[1]);
}

static void taylor_tests(void)
{
  const NMModuli mod = {0.13, 0.07, 0.41, 0.23, 0.37};
  srand(12345);
  for (int trial = 0; trial < 6; trial++) {
    const NMMetric met = {uniform(0.01, 1.0), trial % 2 ? 1.0 : 0.0};
    NMMetric       m   = met;
    double         u[4], d[4];
    char           what[96];
    if (m.drdx == 0.0) m.drdx = m.r; /* log grid */
    u[0] = uniform(-1.2, 1.2);
    u[1] = uniform(-3, 3);
    u[2] = uniform(0.05, 1.5);
    u[3] = uniform(-3, 3);
    for (int i = 0; i < 4; i++) d[i] = uniform(-1, 1);
    snprintf(what, sizeof(what), "density gradient Taylor order (trial %d)", trial);
    nm_check_range(what, remainder_order(&mod, m, u, d, 1e-3, 1), 1.9, 2.1);
    snprintf(what, sizeof(what), "density Hessian Taylor order (trial %d)", trial);
    nm_check_range(what, remainder_order(&mod, m, u, d, 1e-2, 2), 2.9, 3.1);
  }
}

/* Hessian symmetry comes from the packed jet; check the returned matrix anyway. */
static void symmetry_test(void)
{
  const NMModuli mod  = {0.1, 0.1, 0.5, 0.1, 0.4};
  const NMMetric met  = {0.3, 0.3};
  const double   u[4] = {0.4, -0.7, 0.9, 1.3};
  double         grad[4], hess[16], asym = 0.0;
  nm_density(&mod, met, u, 2, grad, hess, NULL);
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) asym = fmax(asym, fabs(hess[i * 4 + j] - hess[j * 4 + i]));
  nm_check(asym == 0.0, "Hessian exactly symmetric", asym, 0.0);
}

/* On a cone (phi constant, psi constant) the terms per unit area are those of SI 2.1:
   kB m^2/(4 r^2 (1+m^2)), k1 cos^2 psi/(r^2 (1+m^2)), k2 m^2 sin^2 cos^2/(r^2 (1+m^2)),
   k3 sin^2 psi (1 + m^2 sin^2 psi)/(r^2 (1+m^2)) and sigma. */
static void cone_terms_test(void)
{
  const NMModuli mod = {0.1, 0.2, 0.5, 0.3, 0.4};
  const double   m = 1.7, psi = 0.6, r = 0.37, phi = atan(m);
  const double   u[4] = {phi, 0.0, psi, 0.0};
  const double   c2 = cos(psi) * cos(psi), s2 = sin(psi) * sin(psi), q = r * r * (1 + m * m);
  NMDensityTerms t;
  const double   g = nm_density(&mod, (NMMetric){r, r}, u, 0, NULL, NULL, &t);
  nm_check_rel("cone bending term", t.bending, mod.kB * m * m / (4 * q), 1e-13);
  nm_check_rel("cone splay term", t.splay, mod.k1 * c2 / q, 1e-13);
  nm_check_rel("cone twist term", t.twist, mod.k2 * m * m * s2 * c2 / q, 1e-13);
  nm_check_rel("cone bend term", t.bend, mod.k3 * s2 * (1 + m * m * s2) / q, 1e-13);
  nm_check_rel("cone tension term", t.tension, mod.sigma, 1e-15);
  nm_check_rel("cone Gaussian curvature 0", 1.0 + t.gaussian_curvature, 1.0, 1e-15);
  nm_check_rel("cone mean curvature m/(2 r sqrt(1+m^2))", t.mean_curvature, m / (2 * r * sqrt(1 + m * m)), 1e-13);
  /* per unit t: f r^2 sqrt(1 + m^2) */
  nm_check_rel("density per unit t", g, t.total * r * r * sqrt(1 + m * m), 1e-13);
}

static void core_test(void)
{
  const NMModuli mod   = {0.1, 0.3, 0, 0, 0};
  const double   delta = 0.05;
  for (int k = 0; k < 3; k++) {
    const double phi0 = -1.1 + 1.0 * k, h = 1e-4;
    double       d1, d2, p1, m1;
    const double f = nm_core_energy(&mod, delta, phi0, &d1, &d2);
    char         what[64];
    snprintf(what, sizeof(what), "core energy closed form at phi0 = %g", phi0);
    nm_check_rel(what, f, nm_an_core_energy(mod.kB, mod.sigma, delta, phi0), 1e-13);
    nm_core_energy(&mod, delta, phi0 + h, &p1, NULL);
    nm_core_energy(&mod, delta, phi0 - h, &m1, NULL);
    snprintf(what, sizeof(what), "core second derivative at phi0 = %g", phi0);
    nm_check_rel(what, d2, (p1 - m1) / (2 * h), 1e-6);
  }
}

int main(void)
{
  taylor_tests();
  symmetry_test();
  cone_terms_test();
  core_test();
  return nm_test_finish();
}
