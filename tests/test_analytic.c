/*
  Tests of src/analytic: every closed form against values worked out
  independently (mpmath, 30 digits, from the paper's formulas; the digits are
  quoted in the comments) and against cross-identities between the equations.
  Prints one line per check and "N passed, M failed"; exits non-zero on failure.
*/
#include "nemamorph/analytic.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

static int n_passed, n_failed;

static void report(int ok, const char *name, double got, double want)
{
  if (ok) n_passed++;
  else n_failed++;
  printf("%s %s: got %.16g, want %.16g\n", ok ? "PASS" : "FAIL", name, got, want);
}

/* |got - want| <= rtol |want|, or <= rtol when want == 0 */
static void check_rel(const char *name, double got, double want, double rtol)
{
  double scale = want != 0.0 ? fabs(want) : 1.0;
  report(fabs(got - want) <= rtol * scale, name, got, want);
}

static void check_abs(const char *name, double got, double want, double atol)
{
  report(fabs(got - want) <= atol, name, got, want);
}

/* got > bound */
static void check_above(const char *name, double got, double bound)
{
  report(got > bound, name, got, bound);
}

static void check_true(const char *name, int ok)
{
  report(ok, name, ok, 1.0);
}

/* paper's F_tip (SI 3.1.1) in terms of zeta'(Delta), zeta' != 0 */
static double paper_tip(double kB, double sigma, double Delta, double zp)
{
  double z2 = zp * zp, one_minus = 1.0 - 1.0 / sqrt(z2 + 1.0);
  return 2.0 * PI * kB * one_minus + 2.0 * PI * sigma * Delta * Delta * one_minus * (1.0 + z2) / z2;
}

/* minimum of eq:FSI, written here from a and b: 2 sqrt(L (a - b)(L b + M sigma)) */
static double fsi_minimum(double L, double M, double sigma, double a, double b)
{
  return 2.0 * sqrt(L * (a - b) * (L * b + M * sigma));
}

static const NMAnModuli fig2c = {0.1, 0.1, 0.5, 0.1, 0.4};
static const NMAnModuli fig2d = {0.1, 0.1, 0.65, 0.1, 0.25};

static void test_basics(void)
{
  /* L = 2 pi ln 100 = 28.935137649661859..., M = pi (1 - 1e-4) = 3.14127849432443... */
  check_rel("L(0.01)", nm_an_L(0.01), 28.935137649661859, 1e-14);
  check_rel("L(1/e) = 2 pi", nm_an_L(exp(-1.0)), 2.0 * PI, 1e-14);
  check_rel("M(0.01)", nm_an_M(0.01), 3.1412784943244343, 1e-14);
}

static void test_core(void)
{
  /* flat cap: pi sigma Delta^2 = pi 1e-5 */
  check_rel("F_core(phi0 = 0)", nm_an_core_energy(0.1, 0.1, 0.01, 0.0), 3.1415926535897932e-5, 1e-14);
  /* zeta' = 1: 2 pi 0.1 (1 - 1/sqrt2) + 2 pi 0.1 1e-4 (1 - 1/sqrt2) 2 = 0.184067042949502447 */
  check_rel("F_core(phi0 = pi/4)", nm_an_core_energy(0.1, 0.1, 0.01, PI / 4), 0.18406704294950245, 1e-14);
  check_rel("F_core = paper F_tip at zeta' = 2.5", nm_an_core_energy(0.3, 0.7, 0.02, atan(2.5)), paper_tip(0.3, 0.7, 0.02, 2.5), 1e-12);
  /* zeta' = 1e-3, same formula at 40 digits: 3.17300934196153660e-5; in double
     the paper's form loses ~7e-11 to the cancellation in 1 - 1/sqrt(1 + 1e-6) */
  check_rel("F_core at zeta' = 1e-3 (no cancellation)", nm_an_core_energy(0.1, 0.1, 0.01, atan(1e-3)), 3.1730093419615366e-5, 1e-14);
}

static void test_flat(void)
{
  /* L 0.5 + 0.1 pi = 14.7817280901899089 */
  check_rel("flat aster, Fig. 2c", nm_an_flat_energy(0.5, 0.4, 0.1, 0.01, 0.0), 14.781728090189909, 1e-14);
  /* L 0.25 + 0.1 pi = 7.54794367777444414; model.md quotes 7.5479437 */
  check_rel("flat vortex, Fig. 2d", nm_an_flat_energy(0.65, 0.25, 0.1, 0.01, PI / 2), 7.5479436777744441, 1e-14);
  check_abs("flat vortex, Fig. 2d vs model.md", nm_an_flat_energy(0.65, 0.25, 0.1, 0.01, PI / 2), 7.5479437, 5e-8);
  /* L (0.65 cos^2 0.3 + 0.25 sin^2 0.3) + 0.1 pi = 18.1112111326227868 */
  check_rel("flat spiral psi = 0.3", nm_an_flat_energy(0.65, 0.25, 0.1, 0.01, 0.3), 18.111211132622787, 1e-14);
}

static void test_cone_energy(void)
{
  const double psis[] = {0.0, 0.3, 0.8, PI / 2};
  char         name[96];
  /* Fig. 2c, psi = 0, m = 1: L 0.5/sqrt2 + L 0.025/sqrt2 + M 0.1 sqrt2 = 11.1858656894735477 */
  check_rel("eq:FSI Fig. 2c, m = 1", nm_an_cone_energy(&fig2c, 0.01, 0.0, 1.0), 11.185865689473548, 1e-14);
  /* Fig. 2d moduli, psi = 0.3, m = 0.7: 15.3684628764326525 */
  check_rel("eq:FSI Fig. 2d, psi = 0.3, m = 0.7", nm_an_cone_energy(&fig2d, 0.01, 0.3, 0.7), 15.368462876432653, 1e-14);
  /* m = 0: L 0.5 + M 0.1 = 14.7816966742633731 (no cap) */
  check_rel("eq:FSI Fig. 2c, m = 0", nm_an_cone_energy(&fig2c, 0.01, 0.0, 0.0), 14.781696674263373, 1e-14);
  check_rel("eq:FSI even in the slope", nm_an_cone_energy(&fig2d, 0.01, 0.3, -0.7), nm_an_cone_energy(&fig2d, 0.01, 0.3, 0.7), 1e-15);
  for (int i = 0; i < 4; i++) {
    snprintf(name, sizeof name, "cone total at m = 0 = flat disc, psi = %.4f", psis[i]);
    check_rel(name, nm_an_cone_total_energy(&fig2d, 0.01, psis[i], 0.0), nm_an_flat_energy(fig2d.k1, fig2d.k3, fig2d.sigma, 0.01, psis[i]), 1e-13);
  }
  check_rel("cone total = eq:FSI + paper F_tip, m = 1.7", nm_an_cone_total_energy(&fig2d, 0.01, 0.3, 1.7), nm_an_cone_energy(&fig2d, 0.01, 0.3, 1.7) + paper_tip(0.1, 0.1, 0.01, 1.7), 1e-13);
}

/* central difference of eq:FSI in the slope, and the values either side */
static void check_minimum(const char *tag, const NMAnModuli *m, double Delta, double psi)
{
  char   name[128];
  double m2 = nm_an_cone_slope2(m, Delta, psi), s = sqrt(m2), h = 1e-4;
  double f0 = nm_an_cone_energy(m, Delta, psi, s);
  double fp = nm_an_cone_energy(m, Delta, psi, s + h);
  double fm = nm_an_cone_energy(m, Delta, psi, s - h);
  double a  = m->k1 * cos(psi) * cos(psi) + m->k3 * sin(psi) * sin(psi);
  double s2 = sin(psi) * sin(psi), c2 = cos(psi) * cos(psi);
  double b = m->k2 * s2 * c2 + m->k3 * s2 * s2 + m->kB / 4;
  snprintf(name, sizeof name, "%s: dF/dm = 0 at eq:m2SI", tag);
  check_abs(name, (fp - fm) / (2 * h), 0.0, 1e-7);
  snprintf(name, sizeof name, "%s: F(m* + 1e-4) > F(m*)", tag);
  check_above(name, fp, f0);
  snprintf(name, sizeof name, "%s: F(m* - 1e-4) > F(m*)", tag);
  check_above(name, fm, f0);
  snprintf(name, sizeof name, "%s: eq:FSI(m*) = 2 sqrt(L(a-b)(Lb+M sigma))", tag);
  check_rel(name, f0, fsi_minimum(nm_an_L(Delta), nm_an_M(Delta), m->sigma, a, b), 1e-12);
  snprintf(name, sizeof name, "%s: nm_an_cone_min_energy = eq:FSI(m*)", tag);
  check_rel(name, nm_an_cone_min_energy(m, Delta, psi), f0, 1e-12);
}

static void test_slope(void)
{
  const NMAnModuli one         = {0.1, 0.05, 0.7 / 3, 0.7 / 3, 0.7 / 3};
  NMAnModuli       vortex_case = fig2c;
  /* Fig. 2c, psi = 0: (L 0.45 - 0.1 M)/(L 0.025 + 0.1 M) = 12.2473320953657206 */
  check_rel("eq:m2SI Fig. 2c", nm_an_cone_slope2(&fig2c, 0.01, 0.0), 12.247332095365721, 1e-13);
  /* Fig. 2d moduli, psi = 0.3: 11.6863121480272340 */
  check_rel("eq:m2SI Fig. 2d, psi = 0.3", nm_an_cone_slope2(&fig2d, 0.01, 0.3), 11.686312148027234, 1e-13);
  /* vortex: a = k3, b = k3 + kB/4: (L(-0.45) - 0.1 M)/(L 0.425 + 0.1 M) = -1.05735835723549373 */
  check_rel("eq:m2SI vortex is negative, as is", nm_an_cone_slope2(&fig2c, 0.01, PI / 2), -1.0573583572354937, 1e-13);
  /* where m^2 < 0 the minimum over m is the flat m = 0: L 0.4 + 0.1 M = 11.8881829092971871 */
  check_rel("min energy with no cone = flat annulus", nm_an_cone_min_energy(&vortex_case, 0.01, PI / 2), 11.888182909297187, 1e-13);
  check_rel("eq:FSI minimum Fig. 2c", nm_an_cone_min_energy(&fig2c, 0.01, 0.0), 7.5523993493974995, 1e-13);
  check_minimum("Fig. 2c aster", &fig2c, 0.01, 0.0);
  check_minimum("Fig. 2d psi = 0.3", &fig2d, 0.01, 0.3);
  check_minimum("one-constant psi = 0.4, Delta = 1e-3", &one, 1e-3, 0.4);
  check_rel("eq:SMend = eq:m2SI at psi = 0", nm_an_aster_cone_slope2(&fig2d, 0.003), nm_an_cone_slope2(&fig2d, 0.003, 0.0), 1e-13);
  /* the exact cone is an admissible state of model.md, so its energy with the
     cap, 8.00813741378673447, cannot undercut the converged minimum 7.78099871 */
  check_rel("cone total at eq:m2SI, Fig. 2c", nm_an_cone_total_energy(&fig2c, 0.01, 0.0, sqrt(nm_an_cone_slope2(&fig2c, 0.01, 0.0))), 8.0081374137867345, 1e-13);
  check_above("cone total >= model.md Fig. 2c minimum", nm_an_cone_total_energy(&fig2c, 0.01, 0.0, sqrt(nm_an_cone_slope2(&fig2c, 0.01, 0.0))), 7.78099871);
}

static void test_sigma0(void)
{
  const double psis[] = {0.0, 0.2, 0.5, 0.7};
  char         name[96];
  NMAnModuli   m0    = {0.1, 0.0, 0.6, 0.05, 0.3};
  NMAnModuli   aster = {0.1, 0.0, 0.5, 0.0, 0.0};
  /* eq:32 = eq:36 for an aster: (0.5 - 0.05)/0.025 = 18 */
  check_rel("eq:32 aster k1 = 0.5, kB = 0.1", nm_an_cone_slope2_sigma0(&aster, 0.0), 18.0, 1e-14);
  check_rel("eq:36 k1 = 0.5, kB = 0.1", nm_an_aster_cone_slope2_sigma0(0.5, 0.1), 18.0, 1e-14);
  for (int i = 0; i < 4; i++) {
    snprintf(name, sizeof name, "eq:m2SI(sigma = 0) = eq:32, psi = %.1f", psis[i]);
    check_rel(name, nm_an_cone_slope2(&m0, 1e-5, psis[i]), nm_an_cone_slope2_sigma0(&m0, psis[i]), 1e-12);
  }
  check_rel("eq:33 = eq:FSI(sigma = 0), psi = 0.3, phi0 = 0.7", nm_an_cone_energy_sigma0(&m0, 0.01, 0.3, 0.7), nm_an_cone_energy(&m0, 0.01, 0.3, tan(0.7)), 1e-12);
  /* eq:37: 4 pi sqrt(0.475 * 0.025) ln 100 = 6.30626704661575231 */
  check_rel("eq:37 k1 = 0.5, kB = 0.1", nm_an_aster_cone_energy_sigma0(0.5, 0.1, 0.01), 6.3062670466157523, 1e-14);
  check_rel("eq:37 = eq:FSI(sigma = 0) at eq:36 slope", nm_an_aster_cone_energy_sigma0(0.5, 0.1, 0.01), nm_an_cone_energy(&aster, 0.01, 0.0, sqrt(18.0)), 1e-12);
  /* eq:35 = L/2 = 14.4675688248309296, eq:38 = L/4 = 7.23378441241546481 */
  check_rel("eq:35 k1 = 0.5", nm_an_aster_flat_energy_sigma0(0.5, 0.01), 14.46756882483093, 1e-14);
  check_rel("eq:38 k3 = 0.25", nm_an_vortex_flat_energy_sigma0(0.25, 0.01), 7.2337844124154648, 1e-14);
  check_rel("eq:38 = flat vortex at sigma = 0", nm_an_vortex_flat_energy_sigma0(0.3, 0.01), nm_an_flat_energy(0.6, 0.3, 0.0, 0.01, PI / 2), 1e-12);
}

/* d/dpsi of eq:FSI by central difference at fixed slope */
static double dfsi_dpsi(const NMAnModuli *m, double Delta, double psi, double slope)
{
  double h = 1e-5;
  return (nm_an_cone_energy(m, Delta, psi + h, slope) - nm_an_cone_energy(m, Delta, psi - h, slope)) / (2 * h);
}

static void test_eq34(void)
{
  double m2 = nm_an_cone_slope2_k1k3(&fig2d, 0.8);
  /* (0.65 - 0.25)/(0.5 sin^2 0.8 + 0.1 (cos^2 0.8 - sin^2 0.8)) = 1.57245110729491361 */
  check_rel("eq:34 Fig. 2d, psi = 0.8", m2, 1.5724511072949136, 1e-14);
  check_abs("eq:34: dF/dpsi = 0 at its slope (sigma = 0.1)", dfsi_dpsi(&fig2d, 0.01, 0.8, sqrt(m2)), 0.0, 1e-7);
  check_above("eq:34: dF/dpsi != 0 at twice its slope", fabs(dfsi_dpsi(&fig2d, 0.01, 0.8, 2 * sqrt(m2))), 1e-2);
}

static void test_stability(void)
{
  NMAnModuli spiral = {0.1, 0.1, 0.0, 0.0, 0.2};
  NMAnModuli aster  = {0.1, 0.1, 0.0, 0.0, 0.0};
  NMAnModuli fig1e  = {0.1, 0.1, 0.0, 0.0, 1.0};
  NMAnModuli m0     = {0.1, 0.0, 0.6, 0.05, 0.3};
  double     thr    = nm_an_stability_threshold_k1(&spiral, PI / 8);
  double     s2 = sin(0.5) * sin(0.5), c2 = cos(0.5) * cos(0.5);
  /* k1 = 0.2 (2 - sqrt2)/(2 + sqrt2) = 0.6 - 0.4 sqrt2 = 0.03431457505076198 */
  check_abs("eq:43 threshold psi = pi/8, k3 = 0.2 (1e-6)", thr, 0.0343146, 1e-6);
  check_rel("eq:43 threshold = 0.6 - 0.4 sqrt2", thr, 0.034314575050761980, 1e-13);
  spiral.k1 = thr;
  check_abs("eq:43 margin vanishes at the threshold", nm_an_stability_margin(&spiral, PI / 8), 0.0, 1e-15);
  spiral.k1 = thr + 0.01;
  check_above("eq:43 margin > 0 above the threshold", nm_an_stability_margin(&spiral, PI / 8), 0.0);
  check_rel("eq:43 threshold aster = kB/2", nm_an_stability_threshold_k1(&aster, 0.0), 0.05, 1e-15);
  check_true("eq:43 threshold vortex is NaN", isnan(nm_an_stability_threshold_k1(&aster, PI / 2)));
  /* Fig. 1e red star: k3 (sqrt2 - 1)/4 - kB/2 = 0.0535533905932737622 */
  check_rel("eq:43 margin Fig. 1e star", nm_an_stability_margin(&fig1e, PI / 8), 0.053553390593273762, 1e-14);
  check_rel("eq:43 margin = numerator of eq:32", nm_an_stability_margin(&m0, 0.5), nm_an_cone_slope2_sigma0(&m0, 0.5) * (m0.k2 * s2 * c2 + m0.k3 * s2 * s2 + m0.kB / 4), 1e-12);
}

static void test_main_text(void)
{
  const double ks[] = {0.4, 0.8, 0.95}, kBs[] = {0.3, 0.1, 0.02};
  const double sigmas[] = {0.3, 0.1, 0.03}, Deltas[] = {0.1, 0.01, 1e-6};
  const double psis[] = {0.0, 0.2, 0.6};
  char         name[128];
  double       B         = nm_an_B(0.1, 0.1, 0.01);
  double       printed_B = (4 * 0.1 / 0.1) * (1 - 1e-4) / log(100.0);
  check_rel("A = 4k/(3kB), k = 1, kB = 0.1", nm_an_A(1.0, 0.1), 40.0 / 3, 1e-15);
  /* B = 2 (0.9999)/ln 100 = 0.434251052455061502 */
  check_rel("B (SI) kB = sigma = 0.1", B, 0.4342510524550615, 1e-14);
  check_rel("printed Eq. 3 B = 2 x SI B", printed_B / B, 2.0, 1e-14);
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      double     k = ks[i], kB = kBs[i], sigma = sigmas[i], D = Deltas[j];
      NMAnModuli one = {kB, sigma, k / 3, k / 3, k / 3};
      double     A = nm_an_A(k, kB), b = nm_an_B(sigma, kB, D);
      snprintf(name, sizeof name, "Eq. 3 (SI B) = eq:m2SI one-constant, k=%g D=%g psi=%g", k, D, psis[j]);
      check_rel(name, nm_an_eq3_slope2(A, b, psis[j]), nm_an_cone_slope2(&one, D, psis[j]), 1e-12);
    }
  }
  {
    NMAnModuli one = {0.1, 0.1, 1.0 / 3, 1.0 / 3, 1.0 / 3};
    double     A   = nm_an_A(1.0, 0.1);
    /* (A - 2 - B)/(1 + B) = 7.59914539523739761 */
    check_rel("Eq. 3 k = 1, kB = sigma = 0.1", nm_an_eq3_slope2(A, B, 0.0), 7.5991453952373976, 1e-14);
    check_above("Eq. 3 with printed B misses eq:m2SI", fabs(nm_an_eq3_slope2(A, printed_B, 0.0) - nm_an_cone_slope2(&one, 0.01, 0.0)), 0.1);
    /* pi kB sqrt((1 + B)(A - 1)) ln 100 = 6.08482903436230076 */
    check_rel("Eq. 4 k = 1, psi = 0", nm_an_eq4_energy(0.1, A, B, 0.0, 0.01), 6.0848290343623008, 1e-14);
    check_rel("Eq. 4 = eq:FSI minimum, psi = 0", nm_an_eq4_energy(0.1, A, B, 0.0, 0.01), nm_an_cone_min_energy(&one, 0.01, 0.0), 1e-12);
    check_rel("Eq. 4 = eq:FSI minimum, psi = 0.3", nm_an_eq4_energy(0.1, A, B, 0.3, 0.01), nm_an_cone_energy(&one, 0.01, 0.3, sqrt(nm_an_cone_slope2(&one, 0.01, 0.3))), 1e-12);
  }
}

static void test_eq5_eq6(void)
{
  double     L = nm_an_L(0.01), M = nm_an_M(0.01);
  double     k1 = nm_an_eq5_k1(0.1, 0.1, 0.01);
  double     B = nm_an_B(0.1, 0.1, 0.01), k1v = nm_an_eq6_k1(0.1, 0.25, B);
  NMAnModuli at5 = {0.1, 0.1, k1, 0.1, 0.3};
  NMAnModuli at6 = {0.1, 0.1, k1v, 0.1, 0.25};
  /* 0.05 + 0.1 (0.9999)/(2 ln 100) = 0.0608562763113765376 */
  check_rel("Eq. 5 kB = sigma = 0.1", k1, 0.060856276311376538, 1e-14);
  check_abs("Eq. 5: eq:SMend = 0 there", nm_an_aster_cone_slope2(&at5, 0.01), 0.0, 1e-14);
  check_rel("Eq. 5: cone minimum 2 sqrt(L(k1-kB/4)(L kB/4+M sigma)) = L k1 + M sigma", fsi_minimum(L, M, 0.1, k1, 0.025), L * k1 + M * 0.1, 1e-12);
  check_rel("Eq. 5 printed sigma term = 2 x corrected", (0.1 * (1 - 1e-4) / log(100.0)) / (k1 - 0.05), 2.0, 1e-13);
  check_rel("Eq. 5 at sigma = 0 is eq:39, kB/2", nm_an_eq5_k1(0.1, 0.0, 0.01), 0.05, 1e-15);
  /* kB ((2.5 + B/4)^2/(1 + B) + 1/4) = 0.499435746618838665 */
  check_rel("Eq. 6 k3 = 0.25, kB = sigma = 0.1", k1v, 0.49943574661883866, 1e-14);
  check_above("Eq. 6: the aster cone exists there", nm_an_aster_cone_slope2(&at6, 0.01), 0.0);
  check_rel("Eq. 6: aster-cone minimum = flat vortex L k3 + M sigma", nm_an_cone_min_energy(&at6, 0.01, 0.0), L * 0.25 + M * 0.1, 1e-12);
  check_rel("Eq. 6: closed-form cone minimum = flat vortex", fsi_minimum(L, M, 0.1, k1v, 0.025), L * 0.25 + M * 0.1, 1e-12);
  check_rel("Eq. 6 at sigma = 0 is eq:310", nm_an_eq6_k1(0.1, 0.25, 0.0), 0.1 * (2.5 * 2.5 + 0.25), 1e-14);
}

static void test_bio(void)
{
  /* microtubule film on a lipid bilayer, R = 100 um */
  NMAnBioSystem mt    = {"microtubule film", 1e-8, 1e-6, 1e-3, 10.0, 100.0};
  NMAnBioSystem thick = {"h > R", 1e-8, 1e-6, 1e-3, 20.0, 10.0};
  NMAnBioRatios r = nm_an_bio_ratios(&mt), q = nm_an_bio_ratios(&thick);
  check_rel("bio k/kB", r.k_over_kB, 1e5, 1e-14);
  check_rel("bio k/(sigma R^2)", r.k_over_sigma_R2, 0.1, 1e-14);
  check_rel("bio k/(sigma h^2)", r.k_over_sigma_h2, 10.0, 1e-14);
  check_rel("bio kB/(sigma R^2)", r.kB_over_sigma_R2, 1e-6, 1e-14);
  check_rel("bio kB/(sigma h^2)", r.kB_over_sigma_h2, 1e-4, 1e-14);
  check_rel("bio sqrt(kB/sigma) [um]", r.length, 0.1, 1e-14);
  /* 5e-9 + 1e-2 (0.99)/(2 ln 10) = 0.00214976268542109655, ratio 0.465167623748255506 */
  check_rel("bio Eq. 5 threshold", r.k1_threshold, 0.0021497626854210965, 1e-13);
  check_rel("bio k/threshold", r.threshold_ratio, 0.46516762374825551, 1e-13);
  check_true("bio threshold NaN when h > R", isnan(q.threshold_ratio));
}

static const NMAnTableS1Row *find_row(const NMAnTableS1Row *rows, int n, const char *system, const char *quantity)
{
  for (int i = 0; i < n; i++)
    if (!strcmp(rows[i].system, system) && !strcmp(rows[i].quantity, quantity)) return &rows[i];
  return NULL;
}

static void test_table(void)
{
  const NMAnTableS1Row *rows;
  const char           *frank[]    = {"F-actin film at the oil-water interface", "Microtubule film at the oil-water interface", "Epithelial cell monolayer", "Fibroblast cell monolayer"};
  const char           *membrane[] = {"Lipid vesicles", "Epithelial cell monolayer"};
  char                  name[128];
  int                   n = nm_an_table_s1(&rows), estimated = 0;
  check_true("Table S1 has 19 cells", n == 19);
  for (int i = 0; i < n; i++) estimated += rows[i].estimated;
  check_true("Table S1 has 8 cells marked (*)", estimated == 8);
  /* k = K h: pN um = 1e-6 uN um */
  for (int i = 0; i < 4; i++) {
    const NMAnTableS1Row *K = find_row(rows, n, frank[i], "K");
    const NMAnTableS1Row *h = find_row(rows, n, frank[i], "h");
    const NMAnTableS1Row *k = find_row(rows, n, frank[i], "k");
    snprintf(name, sizeof name, "Table S1 k = K h, %s", frank[i]);
    check_true(name, K && h && k && fabs(k->lo - K->lo * h->lo * 1e-6) <= 1e-12 * k->lo && fabs(k->hi - K->hi * h->hi * 1e-6) <= 1e-12 * k->hi);
  }
  /* sqrt(kB/sigma) inside the range of all pairings of the table's ranges */
  for (int i = 0; i < 2; i++) {
    const NMAnTableS1Row *s   = find_row(rows, n, membrane[i], "sigma");
    const NMAnTableS1Row *kB  = find_row(rows, n, membrane[i], "kB");
    const NMAnTableS1Row *len = find_row(rows, n, membrane[i], "sqrt(kB/sigma)");
    snprintf(name, sizeof name, "Table S1 length within sqrt(kB/sigma), %s", membrane[i]);
    check_true(name, s && kB && len && len->lo >= sqrt(kB->lo / s->hi) && len->hi <= sqrt(kB->hi / s->lo));
  }
  {
    const NMAnTableS1Row *x = find_row(rows, n, "Xenopus egg extract spindles", "K");
    check_true("Table S1 Xenopus K = 1e2 pN, not estimated", x && x->lo == 1e2 && x->hi == 1e2 && !x->estimated && !strcmp(x->unit, "pN"));
  }
}

int main(void)
{
  test_basics();
  test_core();
  test_flat();
  test_cone_energy();
  test_slope();
  test_sigma0();
  test_eq34();
  test_stability();
  test_main_text();
  test_eq5_eq6();
  test_bio();
  test_table();
  printf("%d passed, %d failed\n", n_passed, n_failed);
  return n_failed != 0;
}
