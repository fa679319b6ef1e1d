/* The two-dimensional density of src/model/density2d.c: on axisymmetric fields it is
   density.c's density (value, gradient, Hessian); its mode Hessian against the closed
   forms of the flat state (planar director with k1 = k3, bending and tension of the
   height); the flat state's shape-director and, at psi = 0 and pi/2, cos-sin blocks
   vanish; the projected core cap at m = 0 is the core cap's second derivative.
   Pure C, no PETSc. */
#include <stdlib.h>
#include <string.h>

#include "nemamorph/model.h"
#include "nm_test.h"

#ifndef M_PI
#  define M_PI 3.14159265358979323846
#endif

static double uniform(double lo, double hi)
{
  return lo + (hi - lo) * (double)rand() / RAND_MAX;
}

static void axisymmetric_tests(void)
{
  const NMModuli mod      = {0.13, 0.07, 0.41, 0.23, 0.37};
  double         worst[3] = {0, 0, 0};
  srand(4242);
  for (int trial = 0; trial < 40; trial++) {
    NMMetric met = {uniform(0.01, 1.0), 1.0};
    double   u[4], g1[4], g2[4], h1[16], h2[16], scale = 0.0;
    if (trial % 2) met.drdx = met.r; /* log grid */
    u[0]            = uniform(-1.2, 1.2);
    u[1]            = uniform(-3, 3) * met.r / met.drdx;
    u[2]            = uniform(0.0, 1.57);
    u[3]            = uniform(-3, 3) * met.r / met.drdx;
    const double v1 = nm_density(&mod, met, u, 2, g1, h1, NULL);
    const double v2 = nm_density2d_axisymmetric(&mod, met, u, g2, h2);
    for (int i = 0; i < 16; i++) scale = fmax(scale, fabs(h1[i]));
    worst[0] = fmax(worst[0], fabs(v1 - v2) / fabs(v1));
    for (int i = 0; i < 4; i++) worst[1] = fmax(worst[1], fabs(g1[i] - g2[i]) / scale);
    for (int i = 0; i < 16; i++) worst[2] = fmax(worst[2], fabs(h1[i] - h2[i]) / scale);
  }
  nm_check_range("2-D density on axisymmetric fields = density.c: value (max relative difference)", worst[0], 0, 1e-13);
  nm_check_range("2-D density on axisymmetric fields = density.c: gradient (max difference / |H|max)", worst[1], 0, 1e-13);
  nm_check_range("2-D density on axisymmetric fields = density.c: Hessian (max difference / |H|max)", worst[2], 0, 1e-13);
}

#define K_(K, i, j) (K)[(i)*NM_MODE_NZ + (j)]

static void closed_form_tests(void)
{
  const double base[4] = {0, 0, 0.7, 0}, r = 0.37;
  double       K[NM_MODE_NZ * NM_MODE_NZ];
  char         what[128];

  for (int m = 1; m <= 4; m++) {
    /* planar director, k1 = k3 = k: r^2 (splay^2 + bend^2) = (1 + B_theta)^2 + B_t^2 */
    const NMModuli dir = {0, 0, 0.3, 0.2, 0.3};
    nm_mode_hessian(&dir, r, base, m, K);
    snprintf(what, sizeof(what), "m = %d: director B-B entry = 2 pi k m^2", m);
    nm_check_rel(what, K_(K, NM_MODE_BC, NM_MODE_BC), 2 * M_PI * 0.3 * m * m, 1e-13);
    snprintf(what, sizeof(what), "m = %d: director B_t-B_t entry = 2 pi k", m);
    nm_check_rel(what, K_(K, NM_MODE_BC + 1, NM_MODE_BC + 1), 2 * M_PI * 0.3, 1e-13);
    snprintf(what, sizeof(what), "m = %d: director B-B_t entry = 0, sin = cos", m);
    nm_check(fabs(K_(K, NM_MODE_BC, NM_MODE_BC + 1)) < 1e-13 && fabs(K_(K, NM_MODE_BS, NM_MODE_BS) - K_(K, NM_MODE_BC, NM_MODE_BC)) < 1e-12, what, K_(K, NM_MODE_BC, NM_MODE_BC + 1), 0);
    /* bending and tension only: kB/4 (U_tt + 2 U_t + (1 - m^2) U)^2 cos^2 + sigma r^2 |grad h|^2 / 2 */
    const NMModuli bt   = {0.13, 0.07, 0, 0, 0};
    const double   v[3] = {1.0 - m * m, 2.0, 1.0}, e[3] = {1.0, 1.0, 0.0};
    double         err = 0.0;
    nm_mode_hessian(&bt, r, base, m, K);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        const double want = 0.5 * M_PI * bt.kB * v[i] * v[j] + bt.sigma * r * r * M_PI * (e[i] * e[j] + (i == 0 && j == 0 ? m * m : 0.0));
        err               = fmax(err, fabs(K_(K, NM_MODE_UC + i, NM_MODE_UC + j) - want));
        err               = fmax(err, fabs(K_(K, NM_MODE_US + i, NM_MODE_US + j) - want));
      }
    snprintf(what, sizeof(what), "m = %d: shape block of bending + tension (max difference)", m);
    nm_check_range(what, err, 0, 1e-13);
  }
}

/* The flat state is even under h -> -h: no shape-director entry. The aster and the
   vortex are even under theta -> -theta: no cos-sin entry. */
static void block_tests(void)
{
  const NMModuli mod = {0.13, 0.07, 0.41, 0.23, 0.37};
  double         K[NM_MODE_NZ * NM_MODE_NZ], big = 0;
  char           what[128];
  for (int m = 0; m <= 3; m++)
    for (int k = 0; k < 3; k++) {
      const double psi[3] = {0.0, 0.6, M_PI / 2}, base[4] = {0, 0, psi[k], 0};
      double       sd = 0.0, cs = 0.0, sym = 0.0;
      nm_mode_hessian(&mod, 0.5, base, m, K);
      for (int i = 0; i < NM_MODE_NZ; i++)
        for (int j = 0; j < NM_MODE_NZ; j++) {
          big = fmax(big, fabs(K_(K, i, j)));
          sym = fmax(sym, fabs(K_(K, i, j) - K_(K, j, i)));
          if (i < NM_MODE_BC && j >= NM_MODE_BC) sd = fmax(sd, fabs(K_(K, i, j)));
          const int ic = i < NM_MODE_BC ? i < NM_MODE_US : i < NM_MODE_BS;
          const int jc = j < NM_MODE_BC ? j < NM_MODE_US : j < NM_MODE_BS;
          if (ic != jc) cs = fmax(cs, fabs(K_(K, i, j)));
        }
      snprintf(what, sizeof(what), "m = %d psi = %.2f: mode Hessian symmetric", m, psi[k]);
      nm_check_range(what, sym, 0, 1e-13);
      snprintf(what, sizeof(what), "m = %d psi = %.2f: flat state, shape-director block = 0", m, psi[k]);
      nm_check_range(what, sd, 0, 1e-13);
      if (k != 1) {
        snprintf(what, sizeof(what), "m = %d psi = %.2f: aster/vortex, cos-sin block = 0", m, psi[k]);
        nm_check_range(what, cs, 0, 1e-13);
      } else if (m > 0) {
        snprintf(what, sizeof(what), "m = %d psi = %.2f: spiral, cos-sin block nonzero (chirality)", m, psi[k]);
        nm_check_range(what, cs, 1e-6, 1e9);
      }
    }
}

static void core_tests(void)
{
  const NMModuli mod = {0.13, 0.07, 0.41, 0.23, 0.37};
  double         C[4], d2;
  nm_core_energy(&mod, 0.03, 0.0, NULL, &d2);
  nm_mode_core_hessian(&mod, 0.03, 0, C);
  nm_check_rel("projected cap at m = 0: d2/dphi0^2 of the core cap (U_t entry)", C[3], d2, 1e-14);
  nm_check(fabs(C[0] - d2) < 1e-14 * d2 && fabs(C[1] - d2) < 1e-14 * d2, "projected cap at m = 0 depends on phi0 = U + U_t only", C[0], d2);
  /* m = 1: a uniform U (the tilt h = r cos theta, harmonic) costs only the cap's tension */
  nm_mode_core_hessian(&mod, 0.03, 1, C);
  nm_check_rel("projected cap at m = 1: the tilt U = 1 costs sigma pi Delta^2 (|grad h|^2 = 1 on the disc)", C[0], mod.sigma * M_PI * 0.03 * 0.03, 1e-13);
}

/* The intrinsic core: a core of fixed in-surface radius Delta. Two cases by geometry,
   without the general formula: a tilt h = a x (m = 1, U = a) lifts the projected disc
   r < Delta to an ellipse of semi-axes Delta sqrt(1 + a^2), Delta in the surface, so the
   projected core excises more of the surface than the intrinsic one, and the intrinsic
   annulus keeps K int ln sqrt(1 + a^2 cos^2 theta) dtheta = K pi a^2 / 2 more at second
   order: Hessian pi K. The spherical cap of slope phi0 at Delta (m = 0, U_t = phi0) has
   in-surface radius int_0^Delta sqrt(1 + (r phi0 / Delta)^2) dr = Delta (1 + phi0^2 / 6):
   the annulus gains 2 pi K phi0^2 / 6, Hessian 2 pi K / 3. For m = 1..3 the ring
   -rho / Delta = int_0^Delta h_r^2 dr / (2 Delta) by Simpson's rule on the cap of the
   projected core (its A, B solved from the height and slope at Delta). */
static void intrinsic_core_tests(void)
{
  const double K = 0.37;
  double       C[4];
  nm_mode_core_intrinsic_hessian(0.01, 1, K, C);
  nm_check_rel("intrinsic core, m = 1: the tilt U = 1 gains pi K", C[0], M_PI * K, 1e-14);
  nm_mode_core_intrinsic_hessian(0.01, 0, K, C);
  nm_check_rel("intrinsic core, m = 0: the cap of slope phi0 gains 2 pi K phi0^2 / 6 (U_t entry)", C[3], 2 * M_PI * K / 3, 1e-14);
  nm_check(fabs(C[0] - C[3]) < 1e-14 && fabs(C[1] - C[3]) < 1e-14, "intrinsic core, m = 0: depends on phi0 = U + U_t only", C[0], C[3]);
  for (int m = 1; m <= 3; m++) {
    const double D = 0.02, U = 0.3, Ut = -0.7;
    /* w = A r^m + B r^(m+2): w(D) = D U, w_r(D) = U + U_t */
    const double a11 = pow(D, m), a12 = pow(D, m + 2), a21 = m * pow(D, m - 1), a22 = (m + 2) * pow(D, m + 1);
    const double det = a11 * a22 - a12 * a21, A = (D * U * a22 - a12 * (U + Ut)) / det, B = (a11 * (U + Ut) - a21 * D * U) / det;
    const int    ns = 2000;
    double       I  = 0.0;
    char         what[128];
    for (int k = 0; k <= ns; k++) {
      const double r = D * k / ns, hr = m * A * pow(r, m - 1) + (m + 2) * B * pow(r, m + 1);
      I += (k == 0 || k == ns ? 1 : (k % 2 ? 4 : 2)) * hr * hr;
    }
    I *= D / ns / 3.0;
    const double E = K * M_PI * I / (2.0 * D); /* K c_m int (-rho/Delta) dtheta-average, c_m = pi */
    nm_mode_core_intrinsic_hessian(D, m, K, C);
    const double quad = 0.5 * (C[0] * U * U + 2 * C[1] * U * Ut + C[3] * Ut * Ut);
    snprintf(what, sizeof(what), "intrinsic core, m = %d: the ring's energy = K pi int_0^Delta h_r^2 dr / (2 Delta) (Simpson)", m);
    nm_check_rel(what, quad, E, 1e-10);
  }
}

int main(void)
{
  axisymmetric_tests();
  closed_form_tests();
  block_tests();
  core_tests();
  intrinsic_core_tests();
  return nm_test_finish();
}
