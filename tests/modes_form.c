/* Test tool of tests/test_modes_fd2d.py: the second variation of the energy over the
   annulus Delta < r < 1 (no core cap) of the axisymmetric state z = zeta(r) =
   A (1 - r^2)^2, psi(r) = PSI + C r^2 (A = C = 0: the flat state) along the
   perturbation h = zeta + r U(t, theta), chi = psi + B(t, theta) of test_modes_fd2d.py,
   from the mode Hessian nm_mode_hessian() at the state's (phi, phi_t, psi, psi_t) at
   each point: int z(t)^T K(t) z(t) dt by Gauss-Legendre on many cells (exact to
   rounding for these smooth amplitudes). The state need not be stationary: the
   perturbation is affine in its amplitude, so this is the energy's second derivative.
   Usage: modes_form m psi kB sigma k1 k2 k3 Delta [A C]; prints "shape director both". */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "modes_amplitudes.h"
#include "nemamorph/model.h"

int main(int argc, char **argv)
{
  if (argc != 9 && argc != 11) {
    fprintf(stderr, "usage: modes_form m psi kB sigma k1 k2 k3 Delta [A C]\n");
    return 2;
  }
  const int      m   = atoi(argv[1]);
  const double   psi = atof(argv[2]);
  const NMModuli mod = {atof(argv[3]), atof(argv[4]), atof(argv[5]), atof(argv[6]), atof(argv[7])};
  const double   t0  = log(atof(argv[8]));
  const double   A = argc == 11 ? atof(argv[9]) : 0.0, C = argc == 11 ? atof(argv[10]) : 0.0;
  const int      ncell = 400;
  const double   gx[3] = {-sqrt(0.6), 0.0, sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  double         Q[3] = {0, 0, 0};

  for (int i = 0; i < ncell; i++)
    for (int q = 0; q < 3; q++) {
      const double h = -t0 / ncell, t = t0 + (i + 0.5 + 0.5 * gx[q]) * h, w = 0.5 * h * gw[q];
      const double r = exp(t), zr = -4 * A * r * (1 - r * r), zrr = -4 * A + 12 * A * r * r;
      /* phi = atan(zeta_r), phi_t = r zeta_rr / (1 + zeta_r^2), psi, psi_t = 2 C r^2 */
      const double base[4] = {atan(zr), r * zrr / (1 + zr * zr), psi + C * r * r, 2 * C * r * r};
      double       K[NM_MODE_NZ * NM_MODE_NZ], z[3][NM_MODE_NZ] = {{0}};
      nm_mode_hessian(&mod, r, base, m, K);
      for (int d = 0; d < 3; d++) {
        z[0][NM_MODE_UC + d] = z[2][NM_MODE_UC + d] = Uc(t, d);
        z[0][NM_MODE_US + d] = z[2][NM_MODE_US + d] = m ? Us(t, d) : 0.0;
      }
      for (int d = 0; d < 2; d++) {
        z[1][NM_MODE_BC + d] = z[2][NM_MODE_BC + d] = Bc(t, d);
        z[1][NM_MODE_BS + d] = z[2][NM_MODE_BS + d] = m ? Bs(t, d) : 0.0;
      }
      for (int k = 0; k < 3; k++)
        for (int a = 0; a < NM_MODE_NZ; a++)
          for (int b = 0; b < NM_MODE_NZ; b++) Q[k] += w * z[k][a] * K[a * NM_MODE_NZ + b] * z[k][b];
    }
  printf("%.15e %.15e %.15e\n", Q[0], Q[1], Q[2]);
  return 0;
}
