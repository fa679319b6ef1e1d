/* The assembled Hessian of mode m >= 1 about a deformed state (issue 13, phase 2:
   src/stability/modes.c, NMModeHessian) against the continuous quadratic form: for the
   state phi(t) = atan(zeta_r), zeta = A (1 - r^2)^2, psi(t) = PSI + C r^2 (not
   stationary: the form is the energy's second derivative at any state) and smooth
   amplitudes U, B, v^T H v (v the nodal U, S = U + U_t, B of the amplitudes, the core
   cap's term removed) against int z^T K z dt with K = nm_mode_hessian() at the exact
   state's (phi, phi_t, psi, psi_t) at each t (Gauss-Legendre on a fine grid). The
   assembly interpolates the state by P1 and U by Hermite cubics, so the difference
   falls at order 2 in n. Guards the per-point state fields (their r-dependence, the
   slopes), the cell map and the core's removal. */
#include <slepcsys.h>

#include "modes_amplitudes.h"
#include "nemamorph/model.h"
#include "nemamorph/stability.h"
#include "nm_test.h"

#define DELTA 0.05
#define A_DOME 0.3
#define C_PSI 0.4
#define PSI0 0.3

static const NMModuli MOD = {0.13, 0.07, 0.41, 0.23, 0.37};

/* the state: zeta = A (1 - r^2)^2, psi = PSI0 + C r^2, as (phi, phi_t, psi, psi_t) */
static void state(double t, double base[4])
{
  const double r = exp(t), zr = -4 * A_DOME * r * (1 - r * r), zrr = -4 * A_DOME + 12 * A_DOME * r * r;
  base[0] = atan(zr);
  base[1] = r * zrr / (1 + zr * zr);
  base[2] = PSI0 + C_PSI * r * r;
  base[3] = 2 * C_PSI * r * r;
}

/* int_{ln Delta}^0 z^T K z dt at the exact state */
static double continuous_form(int m)
{
  const int    ncell = 500;
  const double t0 = log(DELTA), gx[3] = {-sqrt(0.6), 0.0, sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  double       Q = 0.0;
  for (int i = 0; i < ncell; i++)
    for (int q = 0; q < 3; q++) {
      const double h = -t0 / ncell, t = t0 + (i + 0.5 + 0.5 * gx[q]) * h, w = 0.5 * h * gw[q];
      double       K[NM_MODE_NZ * NM_MODE_NZ], z[NM_MODE_NZ] = {0}, base[4];
      state(t, base);
      nm_mode_hessian(&MOD, exp(t), base, m, K);
      for (int d = 0; d < 3; d++) z[NM_MODE_UC + d] = Uc(t, d), z[NM_MODE_US + d] = Us(t, d);
      for (int d = 0; d < 2; d++) z[NM_MODE_BC + d] = Bc(t, d), z[NM_MODE_BS + d] = Bs(t, d);
      for (int a = 0; a < NM_MODE_NZ; a++)
        for (int b = 0; b < NM_MODE_NZ; b++) Q += w * z[a] * K[a * NM_MODE_NZ + b] * z[b];
    }
  return Q;
}

/* v^T H v of the assembled mode Hessian on n cells, less the core cap's term */
static PetscErrorCode discrete_form(PetscInt n, int m, double *form)
{
  NMParams         p;
  NMProblem        prob;
  DM               da, dm;
  Mat              H;
  Vec              X, mass, v, Hv;
  NMNode          *x;
  PetscScalar     *vv, vHv;
  const PetscReal *radii;
  PetscReal        C[4];
  const double     t0 = log(DELTA);

  PetscFunctionBeginUser;
  PetscCall(NMParamsSetDefaults(&p));
  p.moduli      = MOD;
  p.n           = n;
  p.core_radius = DELTA;
  p.grid        = NM_GRID_LOG;
  PetscCall(NMProblemCreate(PETSC_COMM_SELF, &p, &prob));
  PetscCall(NMProblemGetDM(prob, &da));
  PetscCall(NMProblemGetRadii(prob, &radii));
  PetscCall(DMCreateGlobalVector(da, &X));
  PetscCall(DMDAVecGetArray(da, X, &x));
  for (PetscInt i = 0; i <= n; i++) {
    double base[4];
    state(log(radii[i]), base);
    x[i].phi = base[0];
    x[i].psi = base[2];
  }
  PetscCall(DMDAVecRestoreArray(da, X, &x));
  PetscCall(NMModeHessian(prob, X, m, NM_CORE_PROJECTED, &dm, &H, &mass));
  PetscCall(DMCreateGlobalVector(dm, &v));
  PetscCall(VecDuplicate(v, &Hv));
  PetscCall(VecGetArray(v, &vv));
  for (PetscInt i = 0; i <= n; i++) {
    const double t = log(radii[i]);
    vv[6 * i + 0]  = Uc(t, 0);
    vv[6 * i + 1]  = Uc(t, 0) + Uc(t, 1);
    vv[6 * i + 2]  = Us(t, 0);
    vv[6 * i + 3]  = Us(t, 0) + Us(t, 1);
    vv[6 * i + 4]  = Bc(t, 0);
    vv[6 * i + 5]  = Bs(t, 0);
  }
  PetscCall(VecRestoreArray(v, &vv));
  PetscCall(MatMult(H, v, Hv));
  PetscCall(VecDot(v, Hv, &vHv));
  /* the projected cap, in (U, U_t) at Delta, of the cos and of the sin part */
  nm_mode_core_hessian(&MOD, DELTA, m, C);
  *form = PetscRealPart(vHv);
  {
    const double zc[2] = {Uc(t0, 0), Uc(t0, 1)}, zs[2] = {Us(t0, 0), Us(t0, 1)};
    for (int a = 0; a < 2; a++)
      for (int b = 0; b < 2; b++) *form -= C[2 * a + b] * (zc[a] * zc[b] + zs[a] * zs[b]);
  }
  PetscCall(VecDestroy(&v));
  PetscCall(VecDestroy(&Hv));
  PetscCall(VecDestroy(&mass));
  PetscCall(MatDestroy(&H));
  PetscCall(DMDestroy(&dm));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  for (int m = 1; m <= 3; m++) {
    const double exact = continuous_form(m);
    double       q[3], err[3];
    char         what[128];
    for (int k = 0; k < 3; k++) {
      PetscCall(discrete_form(100 << k, m, &q[k]));
      err[k] = fabs(q[k] - exact);
    }
    printf("m = %d: continuous form %.12g, assembled %.12g %.12g %.12g (n = 100, 200, 400)\n", m, exact, q[0], q[1], q[2]);
    snprintf(what, sizeof(what), "m = %d: assembled form's order against the continuous one (n = 100, 200, 400)", m);
    nm_check_range(what, log2(err[1] / err[2]), 1.8, 2.2);
    snprintf(what, sizeof(what), "m = %d: Richardson extrapolation of n = 200, 400 within 1e-6 (relative) of the continuous form", m);
    nm_check_rel(what, q[2] + (q[2] - q[1]) / 3.0, exact, 1e-6);
  }
  PetscCall(SlepcFinalize());
  return nm_test_finish();
}
