#ifndef NEMAMORPH_ANALYTIC_H
#define NEMAMORPH_ANALYTIC_H

/*
  The paper's closed forms (main text Eq. 3-6, SI eq:32-eq:43, eq:FSI, eq:m2SI,
  eq:SMend, SI Section 6), in plain double: the second, independent source of the
  physics, for tests and for `nemamorph analytic`. Pure C11, no PETSc.

  Conventions (docs/model.md, docs/analytic.md): outer radius R = 1, core radius
  Delta with 0 < Delta < 1, L = 2 pi log(1/Delta), M = pi (1 - Delta^2).
  psi is the angle of the director to the meridian (0 aster, pi/2 vortex).
  "slope" is the cone slope m = tan(phi0), zeta = -m (r - 1); m enters squared.
  Nothing is validated here: callers pass finite moduli >= 0 and 0 < Delta < 1.

  Main-text B: this module uses the SI's B = 4 M sigma / (L kB)
  = (2 sigma/kB)(1 - Delta^2)/log(1/Delta); the B printed under Eq. 3 is twice
  that. Eq. 3, Eq. 4 and Eq. 6 hold with the SI's B; Eq. 5 as printed carries the
  same factor 2 and is implemented corrected. The algebra is in analytic.c and
  docs/analytic.md.
*/

#include "nemamorph/model.h"

/* The moduli of the closed forms are the model's (kB, sigma, k1, k2, k3). */
typedef NMModuli NMAnModuli;

/*
  nm_an_L - the defect-core logarithm L = 2 pi log(1/Delta) (SI Section 2.1).
  Input: Delta - core radius, 0 < Delta < 1.
*/
double nm_an_L(double Delta);

/*
  nm_an_M - the annulus area factor M = pi (1 - Delta^2) (SI Section 2.1).
  Input: Delta - core radius.
*/
double nm_an_M(double Delta);

/*
  nm_an_core_energy - energy of the spherical-cap core over r < Delta.
  Input: kB, sigma - bending rigidity, tension; Delta - core radius;
         phi0 - tangent angle of the surface at r = Delta.
  Equation: F_core = 2 pi kB (1 - cos phi0) + 2 pi sigma Delta^2/(1 + cos phi0),
  the closed form of model.md for the paper's F_tip (SI Section 3.1.1), which is
  0/0 at phi0 = 0; at phi0 = 0 it is the flat cap's pi sigma Delta^2.
*/
double nm_an_core_energy(double kB, double sigma, double Delta, double phi0);

/*
  nm_an_flat_energy - total energy of the flat disc with a uniform phase psi.
  Input: k1, k3 - splay, bend; sigma - tension; Delta - core radius; psi - phase.
  Equation: F = L (k1 cos^2 psi + k3 sin^2 psi) + pi sigma, which includes the
  flat cap's pi sigma Delta^2 (model.md). Aster psi = 0, vortex psi = pi/2.
*/
double nm_an_flat_energy(double k1, double k3, double sigma, double Delta, double psi);

/*
  nm_an_cone_energy - energy of the annulus [Delta, 1] of an exact cone.
  Input: m - moduli; Delta - core radius; psi - uniform phase; slope - m = tan phi0.
  Equation: SI eq:FSI exactly (no core cap):
    F = L (k1 c^2 + k3 s^2)/u + L (k2 s^2 c^2 + k3 s^4 + kB/4) m^2/u + M sigma u,
  c = cos psi, s = sin psi, u = sqrt(1 + m^2).
*/
double nm_an_cone_energy(const NMAnModuli *m, double Delta, double psi, double slope);

/*
  nm_an_cone_total_energy - energy of an exact cone with its core cap.
  Input: as nm_an_cone_energy.
  Equation: SI eq:FSI + F_core(phi0 = atan(slope)). This is the energy of
  model.md for phi = atan(slope), psi uniform; at slope 0 it equals
  nm_an_flat_energy.
*/
double nm_an_cone_total_energy(const NMAnModuli *m, double Delta, double psi, double slope);

/*
  nm_an_cone_slope2 - squared slope m^2 of the eq:FSI-minimizing cone.
  Input: m - moduli; Delta - core radius; psi - uniform phase.
  Equation: SI eq:m2SI. Returned as is: a negative value means no cone (the
  minimum over m of eq:FSI is then the flat state m = 0).
*/
double nm_an_cone_slope2(const NMAnModuli *m, double Delta, double psi);

/*
  nm_an_cone_min_energy - minimum over the slope of SI eq:FSI (annulus only).
  Input: m - moduli; Delta - core radius; psi - uniform phase.
  Equation: with a = k1 c^2 + k3 s^2 and b = k2 s^2 c^2 + k3 s^4 + kB/4,
  2 sqrt(L (a - b) (L b + M sigma)) when eq:m2SI >= 0 (SI Section 2.3: eq:m2SI
  substituted into eq:FSI), else L a + M sigma (the flat state m = 0).
*/
double nm_an_cone_min_energy(const NMAnModuli *m, double Delta, double psi);

/*
  nm_an_aster_cone_slope2 - m^2 of the minimizing cone for an aster.
  Input: m - moduli (k2, k3 unused); Delta - core radius.
  Equation: SI eq:SMend, i.e. eq:m2SI at psi = 0. Negative means no cone.
*/
double nm_an_aster_cone_slope2(const NMAnModuli *m, double Delta);

/*
  nm_an_cone_slope2_sigma0 - tan^2 phi0 of the exact cone at sigma = 0.
  Input: m - moduli (sigma unused); psi - uniform phase.
  Equation: SI eq:32 (eq:m2SI at sigma = 0, independent of Delta). Negative
  means no cone; its numerator > 0 is the existence condition SI eq:25.
*/
double nm_an_cone_slope2_sigma0(const NMAnModuli *m, double psi);

/*
  nm_an_cone_energy_sigma0 - energy of a cone at sigma = 0 in the SI 1.3 form.
  Input: m - moduli (sigma unused); Delta - a/R; psi - phase; phi0 - inclination.
  Equation: SI eq:33, 2 pi [sin^2 phi0 b + cos^2 phi0 a] log(1/Delta)/cos phi0;
  equals eq:FSI at sigma = 0 with slope tan phi0.
*/
double nm_an_cone_energy_sigma0(const NMAnModuli *m, double Delta, double psi, double phi0);

/*
  nm_an_cone_slope2_k1k3 - the squared slope at which phase psi is stationary.
  Input: m - moduli (kB, sigma unused); psi - uniform phase.
  Equation: SI eq:34, tan^2 phi0 = (k1 - k3)/(2 k3 s^2 + k2 (c^2 - s^2)):
  the cone slope at which d/dpsi of eq:33 vanishes for 0 < psi < pi/2 (psi = 0,
  pi/2 are always stationary). The tension term of eq:FSI does not depend on psi,
  so it is also where d/dpsi of eq:FSI vanishes at any sigma and Delta. A spiral
  cone needs it to agree with SI eq:32 (sigma = 0) at the same psi.
*/
double nm_an_cone_slope2_k1k3(const NMAnModuli *m, double psi);

/*
  nm_an_aster_cone_slope2_sigma0 - tan^2 phi0 of the aster cone at sigma = 0.
  Input: k1 - splay; kB - bending rigidity.
  Equation: SI eq:36, (k1 - kB/2)/(kB/4). Negative means no cone.
*/
double nm_an_aster_cone_slope2_sigma0(double k1, double kB);

/*
  nm_an_aster_cone_energy_sigma0 - energy of the minimal aster cone, sigma = 0.
  Input: k1 - splay; kB - bending rigidity; Delta - a/R.
  Equation: SI eq:37 with log(R/a) = log(1/Delta):
  F = 2 pi * 2 sqrt((k1 - kB/4) kB/4) * log(1/Delta). Meaningful for
  k1 >= kB/2 (eq:36 >= 0); NaN for k1 < kB/4.
*/
double nm_an_aster_cone_energy_sigma0(double k1, double kB, double Delta);

/*
  nm_an_aster_flat_energy_sigma0 - energy of the flat aster, sigma = 0.
  Input: k1 - splay; Delta - a/R.
  Equation: SI eq:35, F = 2 pi k1 log(1/Delta) (no core cap).
*/
double nm_an_aster_flat_energy_sigma0(double k1, double Delta);

/*
  nm_an_vortex_flat_energy_sigma0 - energy of the flat vortex, sigma = 0.
  Input: k3 - bend; Delta - a/R.
  Equation: SI eq:38, F = 2 pi k3 log(1/Delta) (no core cap).
*/
double nm_an_vortex_flat_energy_sigma0(double k3, double Delta);

/*
  nm_an_stability_margin - how far the flat disc is past linear instability.
  Input: m - moduli (sigma unused); psi - uniform phase.
  Equation: LHS - RHS of SI eq:43,
    k1 c^2 + k3 (s^2 - 2 s^4) - 2 k2 s^2 c^2 - kB/2.
  Positive: the flat disc is linearly unstable (Delta -> 0, sigma = 0). It is
  the numerator of SI eq:32 (existence condition SI eq:25).
*/
double nm_an_stability_margin(const NMAnModuli *m, double psi);

/*
  nm_an_stability_threshold_k1 - the k1 at which SI eq:43 holds with equality.
  Input: m - moduli (k1, sigma unused); psi - uniform phase.
  Output: (kB/2 + 2 k2 s^2 c^2 - k3 (s^2 - 2 s^4))/c^2; NaN when
  |cos psi| < 1e-12 (the vortex, where the threshold diverges).
*/
double nm_an_stability_threshold_k1(const NMAnModuli *m, double psi);

/*
  nm_an_A - main-text A = 4 k/(3 kB) (under Eq. 3), k = k1 + k2 + k3.
*/
double nm_an_A(double k, double kB);

/*
  nm_an_B - main-text B in the SI-consistent form.
  Input: sigma, kB; Delta - core radius.
  Equation: B = 4 M sigma/(L kB) = (2 sigma/kB)(1 - Delta^2)/log(1/Delta)
  (SI Section 2.3). NOT the value printed under Eq. 3, which is twice this.
*/
double nm_an_B(double sigma, double kB, double Delta);

/*
  nm_an_eq3_slope2 - main-text Eq. 3, m^2 of the one-constant cone.
  Input: A, B - from nm_an_A, nm_an_B; psi - uniform phase.
  Equation: m^2 = (A (1 - 2 s^2) - 2 - B)/(1 + A s^2 + B); equals eq:m2SI at
  k1 = k2 = k3 = k/3. Negative means no cone.
*/
double nm_an_eq3_slope2(double A, double B, double psi);

/*
  nm_an_eq4_energy - main-text Eq. 4, F_c of the minimal one-constant cone.
  Input: kB; A, B - from nm_an_A, nm_an_B; psi - phase; Delta - core radius.
  Equation: F_c = pi kB sqrt((1 + A s^2 + B)(A c^2 - 1)) log(1/Delta), the
  annulus energy eq:FSI at the Eq. 3 slope (valid where Eq. 3 >= 0).
*/
double nm_an_eq4_energy(double kB, double A, double B, double psi, double Delta);

/*
  nm_an_eq5_k1 - main-text Eq. 5 (SI-consistent): the flat/cone aster threshold.
  Input: kB, sigma; Delta - core radius.
  Output: k1 = kB/2 + sigma (1 - Delta^2)/(2 log(1/Delta)), with k1 = k/3 in
  the one-constant case. There eq:SMend = 0 and the minimal cone energy touches
  the flat-aster energy L k1 + M sigma. The printed Eq. 5 has sigma (1 -
  Delta^2)/log(1/Delta), twice the tension term.
*/
double nm_an_eq5_k1(double kB, double sigma, double Delta);

/*
  nm_an_eq6_k1 - main-text Eq. 6: the conical-aster/flat-vortex crossing.
  Input: kB, k3; B - from nm_an_B (the SI-consistent B).
  Output: k1 = kB [(k3/kB + B/4)^2/(1 + B) + 1/4], where the minimal aster
  cone energy equals the flat-vortex energy L k3 + M sigma. Consistent with the
  SI's B as printed; meaningful when k3 >= nm_an_eq5_k1 (the cone then exists).
  At sigma = 0 it is SI eq:310.
*/
double nm_an_eq6_k1(double kB, double k3, double B);

/*
  SI Section 6: biological estimate. Units are those of Table S1, which are
  mutually consistent: kB and k in uN um (1e-12 J), sigma in N/m (= uN/um),
  lengths in um, so sigma R^2 is in uN um too.
*/
typedef struct {
  const char *name;
  double      kB;    /* bending rigidity [uN um] */
  double      sigma; /* surface tension [N/m] */
  double      k;     /* reduced Frank constant k = K h [uN um], k1 ~ k2 ~ k3 ~ k */
  double      h;     /* layer thickness [um] */
  double      R;     /* disc radius [um], R > h */
} NMAnBioSystem;

typedef struct {
  double k_over_kB;        /* bending-dominated control, critical ~ 1 */
  double k_over_sigma_R2;  /* tension-dominated control, critical ~ 1 */
  double k_over_sigma_h2;  /* upper bound of k/(sigma R^2), since R > h */
  double kB_over_sigma_R2; /* regime: >> 1 bending-, << 1 tension-dominated */
  double kB_over_sigma_h2; /* upper bound of kB/(sigma R^2) */
  double length;           /* sqrt(kB/sigma) [um], Table S1's length scale */
  double k1_threshold;     /* Eq. 5 (SI-consistent) with sigma R^2, Delta = h/R */
  double threshold_ratio;  /* k/k1_threshold: > 1 past the threshold */
} NMAnBioRatios;

/*
  nm_an_bio_ratios - the dimensionless ratios of SI Section 6 for one system.
  Input: s - the system. Output: the ratios (see NMAnBioRatios).
  Notes: the threshold is this module's sharpening of Section 6's order-of-
  magnitude criteria: Eq. 5 (SI-consistent) in dimensional form
  k1_c = kB/2 + sigma R^2 (1 - Delta^2)/(2 log(1/Delta)), with k1 = k as in
  Section 6 and the core cut-off a = h (the smallest length), Delta = h/R.
  k1_threshold and threshold_ratio are NaN unless 0 < h < R.
*/
NMAnBioRatios nm_an_bio_ratios(const NMAnBioSystem *s);

/* One cell of Table S1 (SI tab:table1), one quantity of one system. */
typedef struct {
  const char *system;    /* row label of the table */
  const char *quantity;  /* "sigma", "kB", "sqrt(kB/sigma)", "K", "h", "k" */
  const char *unit;      /* "N/m", "uN um", "um", "pN" */
  double      lo, hi;    /* the range; lo == hi for a single value */
  int         estimated; /* 1 where the table marks the value (*) estimated */
  const char *refs;      /* the table's citation keys */
} NMAnTableS1Row;

/*
  nm_an_table_s1 - the paper's Table S1, transcribed from the LaTeX tab:table1.
  Output: *rows - a static array (entries "-" of the table are left out).
  Returns the number of rows.
*/
int nm_an_table_s1(const NMAnTableS1Row **rows);

#endif
