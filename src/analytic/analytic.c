/*
  Closed forms of the paper; see include/nemamorph/analytic.h and
  docs/analytic.md. Notation: c = cos psi, s = sin psi, u = sqrt(1 + m^2),
    a = k1 c^2 + k3 s^2                 (Frank cost of the flat director, per L)
    b = k2 s^2 c^2 + k3 s^4 + kB/4      (cost of tilting the cone, per L m^2/u)
  so that eq:FSI reads F(u) = L (a - b)/u + (L b + M sigma) u, using m^2 = u^2 - 1.

  eq:m2SI: dF/du = -L (a - b)/u^2 + (L b + M sigma) = 0 gives
    u^2 = L (a - b)/(L b + M sigma),
    m^2 = u^2 - 1 = (L (a - 2 b) - M sigma)/(L b + M sigma),
  with a - 2 b = k1 c^2 + k3 s^2 - 2 k2 s^2 c^2 - 2 k3 s^4 - kB/2 as printed, and
  the minimum F* = 2 sqrt(L (a - b) (L b + M sigma)).

  Eq. 3 = eq:m2SI at k1 = k2 = k3 = k/3: a = k/3, b = (k/3) s^2 + kB/4 (since
  s^2 c^2 + s^4 = s^2), a - 2 b = (k/3)(1 - 2 s^2) - kB/2. Multiplying top and
  bottom by 4/(L kB):
    m^2 = (A (1 - 2 s^2) - 2 - B)/(A s^2 + 1 + B), A = 4k/(3 kB), B = 4 M sigma/(L kB),
  and B = 4 pi (1 - Delta^2) sigma/(2 pi log(1/Delta) kB)
        = (2 sigma/kB)(1 - Delta^2)/log(1/Delta): half the printed B.

  Eq. 4 = F* in the one-constant case: a - b = (k/3) c^2 - kB/4 = (kB/4)(A c^2 - 1),
  L b + M sigma = (L kB/4)(1 + A s^2 + B), so
    F* = 2 (L kB/4) sqrt((A c^2 - 1)(1 + A s^2 + B)) = pi kB log(1/Delta) sqrt(...).

  Eq. 5: flat aster x + d against the aster cone 2 sqrt((x - c4)(c4 + d)), with
  x = L k1, c4 = L kB/4, d = M sigma. The difference of squares is
    (x + d)^2 - 4 (x - c4)(c4 + d) = (x - 2 c4 - d)^2 >= 0,
  a double root: the two energies touch (never cross) at x = 2 c4 + d, i.e.
    k1 = kB/2 + M sigma/L = kB/2 + sigma (1 - Delta^2)/(2 log(1/Delta)),
  which is exactly eq:SMend = 0. The printed Eq. 5 doubles the sigma term.

  Eq. 6: flat vortex y + d, y = L k3, against the same cone:
    (y + d)^2 = 4 (x - c4)(c4 + d)  =>  x = c4 + (y + d)^2/(4 (c4 + d)).
  With c4 + d = (L kB/4)(1 + B) and y + d = L kB (k3/kB + B/4):
    k1/kB = 1/4 + (k3/kB + B/4)^2/(1 + B),
  the printed Eq. 6, so Eq. 6 is consistent with the SI's B (not the printed one).
  The cone exists there (x >= 2 c4 + d) iff y >= 2 c4 + d, i.e. k3 >= Eq. 5's k1.
*/
#include "nemamorph/analytic.h"

#include <math.h>

#define NM_AN_PI 3.14159265358979323846

static double sq(double x)
{
  return x * x;
}

/* a: Frank coefficient of the flat director, k1 c^2 + k3 s^2 */
static double planar_frank(const NMAnModuli *m, double psi)
{
  return m->k1 * sq(cos(psi)) + m->k3 * sq(sin(psi));
}

/* b: coefficient of L m^2/u in eq:FSI, k2 s^2 c^2 + k3 s^4 + kB/4 */
static double tilt_coef(const NMAnModuli *m, double psi)
{
  double s2 = sq(sin(psi)), c2 = sq(cos(psi));
  return m->k2 * s2 * c2 + m->k3 * s2 * s2 + 0.25 * m->kB;
}

double nm_an_L(double Delta)
{
  return 2.0 * NM_AN_PI * log(1.0 / Delta);
}

double nm_an_M(double Delta)
{
  return NM_AN_PI * (1.0 - Delta * Delta);
}

/* 1 - cos = 2 sin^2(phi0/2) and 1 + cos = 2 cos^2(phi0/2), no cancellation */
double nm_an_core_energy(double kB, double sigma, double Delta, double phi0)
{
  double bending = 4.0 * NM_AN_PI * kB * sq(sin(0.5 * phi0));
  double tension = NM_AN_PI * sigma * Delta * Delta / sq(cos(0.5 * phi0));
  return bending + tension;
}

double nm_an_flat_energy(double k1, double k3, double sigma, double Delta, double psi)
{
  double frank = k1 * sq(cos(psi)) + k3 * sq(sin(psi));
  return nm_an_L(Delta) * frank + NM_AN_PI * sigma;
}

double nm_an_cone_energy(const NMAnModuli *m, double Delta, double psi, double slope)
{
  double L = nm_an_L(Delta), M = nm_an_M(Delta);
  double m2 = slope * slope, u = sqrt(1.0 + m2);
  return L * planar_frank(m, psi) / u + L * tilt_coef(m, psi) * m2 / u + M * m->sigma * u;
}

double nm_an_cone_total_energy(const NMAnModuli *m, double Delta, double psi, double slope)
{
  return nm_an_cone_energy(m, Delta, psi, slope) + nm_an_core_energy(m->kB, m->sigma, Delta, atan(slope));
}

double nm_an_cone_slope2(const NMAnModuli *m, double Delta, double psi)
{
  double L = nm_an_L(Delta), tension = nm_an_M(Delta) * m->sigma;
  double a = planar_frank(m, psi), b = tilt_coef(m, psi);
  return (L * (a - 2.0 * b) - tension) / (L * b + tension);
}

double nm_an_cone_min_energy(const NMAnModuli *m, double Delta, double psi)
{
  double L = nm_an_L(Delta), tension = nm_an_M(Delta) * m->sigma;
  double a = planar_frank(m, psi), b = tilt_coef(m, psi);
  if (nm_an_cone_slope2(m, Delta, psi) < 0.0) return L * a + tension;
  return 2.0 * sqrt(L * (a - b) * (L * b + tension));
}

double nm_an_aster_cone_slope2(const NMAnModuli *m, double Delta)
{
  double L = nm_an_L(Delta), tension = nm_an_M(Delta) * m->sigma;
  return (L * (m->k1 - 0.5 * m->kB) - tension) / (0.25 * L * m->kB + tension);
}

double nm_an_cone_slope2_sigma0(const NMAnModuli *m, double psi)
{
  double a = planar_frank(m, psi), b = tilt_coef(m, psi);
  return (a - 2.0 * b) / b;
}

double nm_an_cone_energy_sigma0(const NMAnModuli *m, double Delta, double psi, double phi0)
{
  double zs = sin(phi0), rs = cos(phi0);
  double braces = zs * zs * tilt_coef(m, psi) + rs * rs * planar_frank(m, psi);
  return 2.0 * NM_AN_PI * braces * log(1.0 / Delta) / rs;
}

double nm_an_cone_slope2_k1k3(const NMAnModuli *m, double psi)
{
  double s2 = sq(sin(psi)), c2 = sq(cos(psi));
  return (m->k1 - m->k3) / (2.0 * m->k3 * s2 + m->k2 * (c2 - s2));
}

double nm_an_aster_cone_slope2_sigma0(double k1, double kB)
{
  return (k1 - 0.5 * kB) / (0.25 * kB);
}

double nm_an_aster_cone_energy_sigma0(double k1, double kB, double Delta)
{
  return 2.0 * NM_AN_PI * 2.0 * sqrt((k1 - 0.25 * kB) * 0.25 * kB) * log(1.0 / Delta);
}

double nm_an_aster_flat_energy_sigma0(double k1, double Delta)
{
  return 2.0 * NM_AN_PI * k1 * log(1.0 / Delta);
}

double nm_an_vortex_flat_energy_sigma0(double k3, double Delta)
{
  return 2.0 * NM_AN_PI * k3 * log(1.0 / Delta);
}

double nm_an_stability_margin(const NMAnModuli *m, double psi)
{
  double s2 = sq(sin(psi)), c2 = sq(cos(psi));
  double lhs = m->k1 * c2 + m->k3 * (s2 - 2.0 * s2 * s2);
  double rhs = 2.0 * m->k2 * s2 * c2 + 0.5 * m->kB;
  return lhs - rhs;
}

double nm_an_stability_threshold_k1(const NMAnModuli *m, double psi)
{
  double c = cos(psi), s2 = sq(sin(psi)), c2 = c * c;
  if (fabs(c) < 1e-12) return (double)NAN;
  return (0.5 * m->kB + 2.0 * m->k2 * s2 * c2 - m->k3 * (s2 - 2.0 * s2 * s2)) / c2;
}

double nm_an_A(double k, double kB)
{
  return 4.0 * k / (3.0 * kB);
}

double nm_an_B(double sigma, double kB, double Delta)
{
  return 4.0 * nm_an_M(Delta) * sigma / (nm_an_L(Delta) * kB);
}

double nm_an_eq3_slope2(double A, double B, double psi)
{
  double s2 = sq(sin(psi));
  return (A * (1.0 - 2.0 * s2) - 2.0 - B) / (1.0 + A * s2 + B);
}

double nm_an_eq4_energy(double kB, double A, double B, double psi, double Delta)
{
  double s2 = sq(sin(psi)), c2 = sq(cos(psi));
  return NM_AN_PI * kB * sqrt((1.0 + A * s2 + B) * (A * c2 - 1.0)) * log(1.0 / Delta);
}

double nm_an_eq5_k1(double kB, double sigma, double Delta)
{
  return 0.5 * kB + sigma * (1.0 - Delta * Delta) / (2.0 * log(1.0 / Delta));
}

double nm_an_eq6_k1(double kB, double k3, double B)
{
  return kB * (sq(k3 / kB + 0.25 * B) / (1.0 + B) + 0.25);
}

NMAnBioRatios nm_an_bio_ratios(const NMAnBioSystem *s)
{
  NMAnBioRatios r;
  double        sigma_R2 = s->sigma * s->R * s->R, sigma_h2 = s->sigma * s->h * s->h;
  r.k_over_kB        = s->k / s->kB;
  r.k_over_sigma_R2  = s->k / sigma_R2;
  r.k_over_sigma_h2  = s->k / sigma_h2;
  r.kB_over_sigma_R2 = s->kB / sigma_R2;
  r.kB_over_sigma_h2 = s->kB / sigma_h2;
  r.length           = sqrt(s->kB / s->sigma);
  if (s->h > 0.0 && s->h < s->R) {
    r.k1_threshold    = nm_an_eq5_k1(s->kB, sigma_R2, s->h / s->R);
    r.threshold_ratio = s->k / r.k1_threshold;
  } else {
    r.k1_threshold    = (double)NAN;
    r.threshold_ratio = (double)NAN;
  }
  return r;
}

/* Table S1 (SI tab:table1), cell by cell; units as in the table's header */
static const char refs_lipid[]        = "evans1987physical,rawicz2000effect,roux2010membrane,phillips2009emerging";
static const char refs_epi_membrane[] = "harris2012characterizing,latorre2018active,trushko2020buckling,"
                                        "fouchard2020curling,duque2023fracture";
static const char refs_actin[]        = "zhang2018interplay,yadav2019filament";
static const char refs_mt[]           = "guillamat2016probing,velez2023probing";
static const char refs_xenopus[]      = "oriola2020active";
static const char refs_epi_frank[]    = "lee2011crawling,perez2019active";
static const char refs_fibro[]        = "duclos2017topological,duclos2018spontaneous";

static const NMAnTableS1Row table_s1[] = {
    {"Lipid vesicles", "sigma", "N/m", 1e-6, 1e-3, 0, refs_lipid},
    {"Lipid vesicles", "kB", "uN um", 1e-8, 1e-7, 0, refs_lipid},
    {"Lipid vesicles", "sqrt(kB/sigma)", "um", 1e-2, 1e-1, 1, refs_lipid},
    {"Epithelial cell monolayer", "sigma", "N/m", 1e-3, 1e-1, 0, refs_epi_membrane},
    {"Epithelial cell monolayer", "kB", "uN um", 1e-1, 1.0, 0, refs_epi_membrane},
    {"Epithelial cell monolayer", "sqrt(kB/sigma)", "um", 1.0, 10.0, 1, refs_epi_membrane},
    {"F-actin film at the oil-water interface", "K", "pN", 1e-1, 1.0, 0, refs_actin},
    {"F-actin film at the oil-water interface", "h", "um", 1e-1, 1e-1, 0, refs_actin},
    {"F-actin film at the oil-water interface", "k", "uN um", 1e-8, 1e-7, 1, refs_actin},
    {"Microtubule film at the oil-water interface", "K", "pN", 1e2, 1e2, 1, refs_mt},
    {"Microtubule film at the oil-water interface", "h", "um", 10.0, 10.0, 0, refs_mt},
    {"Microtubule film at the oil-water interface", "k", "uN um", 1e-3, 1e-3, 0, refs_mt},
    {"Xenopus egg extract spindles", "K", "pN", 1e2, 1e2, 0, refs_xenopus},
    {"Epithelial cell monolayer", "K", "pN", 1e3, 1e4, 1, refs_epi_frank},
    {"Epithelial cell monolayer", "h", "um", 10.0, 10.0, 0, refs_epi_frank},
    {"Epithelial cell monolayer", "k", "uN um", 1e-2, 1e-1, 1, refs_epi_frank},
    {"Fibroblast cell monolayer", "K", "pN", 1e5, 1e5, 1, refs_fibro},
    {"Fibroblast cell monolayer", "h", "um", 10.0, 10.0, 0, refs_fibro},
    {"Fibroblast cell monolayer", "k", "uN um", 1.0, 1.0, 1, refs_fibro},
};

int nm_an_table_s1(const NMAnTableS1Row **rows)
{
  *rows = table_s1;
  return (int)(sizeof table_s1 / sizeof table_s1[0]);
}
