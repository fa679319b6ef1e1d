/* The pointwise physics of nemamorph: the energy density of a nematic membrane of
   revolution and the defect-core cap, with exact first and second derivatives.
   Pure C (no PETSc objects); every energy, gradient and Hessian of the program
   comes from these two functions. */
#ifndef NEMAMORPH_MODEL_H
#define NEMAMORPH_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Elastic moduli: bending rigidity, surface tension, splay, twist, bend. */
typedef struct {
  double kB, sigma, k1, k2, k3;
} NMModuli;

/* Order of the four arguments of the density: tangent angle, its derivative in the
   grid coordinate x, director phase, its derivative in x. */
enum { NM_ARG_PHI = 0, NM_ARG_DPHI = 1, NM_ARG_PSI = 2, NM_ARG_DPSI = 3, NM_NARG = 4 };

/* Where the density is evaluated: the radius r and dr/dx of the grid coordinate
   (x = r: drdx = 1; x = ln r: drdx = r). */
typedef struct {
  double r, drdx;
} NMMetric;

/* The energy density split into its terms, per unit membrane area, with the mean
   and Gaussian curvature at the same point. */
typedef struct {
  double bending, tension, splay, twist, bend, total;
  double mean_curvature, gaussian_curvature;
} NMDensityTerms;

/*
  nm_density - energy per unit grid coordinate x and per radian of azimuth,
  g = f r J dr/dx with f = kB H^2 + sigma + k1 S^2 + k2 T^2 + k3 B^2 and J = 1/cos(phi),
  so that the energy of an annulus is F = 2 pi integral g dx.

  Input:
+ mod   - moduli
. met   - radius and dr/dx at the point
. u     - (phi, dphi/dx, psi, dpsi/dx), |phi| < pi/2
- order - 0: value only; 1: and grad; 2: and hess

  Output:
+ grad  - dg/du (order >= 1; may be NULL otherwise)
. hess  - d2g/du2, row-major 4x4 (order >= 2; may be NULL otherwise)
- terms - the terms per unit area and the curvatures (may be NULL)

  Returns g.
*/
double nm_density(const NMModuli *mod, NMMetric met, const double u[NM_NARG], int order, double grad[NM_NARG], double hess[NM_NARG * NM_NARG], NMDensityTerms *terms);

/* Arguments of the arclength-gauge density (docs/model.md, "The arclength gauge"): the
   tangent angle and its derivative in the grid coordinate x = tau / T, the director phase
   and its derivative in x, rho = ln r, and T (the conformal length of the meridian). */
enum { NM_ARC_PHI = 0, NM_ARC_DPHI = 1, NM_ARC_PSI = 2, NM_ARC_DPSI = 3, NM_ARC_RHO = 4, NM_ARC_T = 5, NM_ARC_NARG = 6 };

/*
  nm_density_arclength - energy per unit x and per radian of azimuth of a meridian
  parametrized by x = tau / T (dtau = ds / r): g = T r^2 f, with r^2 f = kB (p + s)^2 / 4 +
  sigma r^2 + k1 (c C - S q)^2 + k2 S^2 C^2 (p - s)^2 + k3 ((C q + c S)^2 + (p C^2 +
  s S^2)^2), p = dphi/dx / T, q = dpsi/dx / T, r = exp(rho), so that F = 2 pi integral g dx
  over [0, 1]. Any phi (no gauge bound).

  Input: mod, u = (phi, dphi/dx, psi, dpsi/dx, rho, T) with T > 0, order as nm_density().
  Output: grad (6), hess (row-major 6 x 6), terms (per unit area, as nm_density()).
  Returns g.
*/
double nm_density_arclength(const NMModuli *mod, const double u[NM_ARC_NARG], int order, double grad[NM_ARC_NARG], double hess[NM_ARC_NARG * NM_ARC_NARG], NMDensityTerms *terms);

/*
  nm_core_energy - energy of the spherical cap over r < core_radius that meets the
  membrane with tangent angle phi0: 2 pi kB (1 - cos phi0) + 2 pi sigma Delta^2 / (1 + cos phi0).

  Output: d1, d2 - first and second derivative in phi0 (may be NULL).
*/
double nm_core_energy(const NMModuli *mod, double core_radius, double phi0, double *d1, double *d2);

/* nm_cap_height - height of the core cap, Delta tan(phi0/2): zeta(0) = zeta(Delta) - nm_cap_height(). */
double nm_cap_height(double core_radius, double phi0);

/* The full two-dimensional density (src/model/density2d.c): a graph z = h(x, y) with a
   tangent director, at an angle chi from the unit lift of e_r (psi on a surface of
   revolution). docs/stability.md, "Non-axisymmetric modes". */

/* nm_density2d_axisymmetric - the two-dimensional density on an axisymmetric field, in
   nm_density()'s arguments and units (g, its gradient and Hessian; both may be NULL):
   the same function, computed from the general formulas. */
double nm_density2d_axisymmetric(const NMModuli *mod, NMMetric met, const double u[NM_NARG], double grad[NM_NARG], double hess[NM_NARG * NM_NARG]);

/* The amplitudes of a mode-m perturbation at a point, h = r U(t, theta) over the state,
   U = Uc(t) cos(m theta) + Us(t) sin(m theta), and chi = psi + Bc cos(m theta) + Bs sin(m theta):
   (Uc, Uc_t, Uc_tt, Us, Us_t, Us_tt, Bc, Bc_t, Bs, Bs_t), t = ln r. */
enum { NM_MODE_UC = 0, NM_MODE_US = 3, NM_MODE_BC = 6, NM_MODE_BS = 8, NM_MODE_NZ = 10 };

/*
  nm_mode_hessian - the Hessian in the amplitudes z of r^2 f sqrt(g) (the energy per unit
  t and theta) integrated over theta in [0, 2 pi) by the equispaced rule of 2m + 2 points
  (exact: the integrand is a trigonometric polynomial of degree 2m in theta).

  Input: base = (phi, phi_t, psi, psi_t) of the axisymmetric state at radius r; m >= 0.
  Output: K, row-major NM_MODE_NZ x NM_MODE_NZ.
*/
void nm_mode_hessian(const NMModuli *mod, double r, const double base[NM_NARG], int m, double K[NM_MODE_NZ * NM_MODE_NZ]);

/*
  nm_mode_core_hessian - the Hessian in (U, U_t) at r = Delta of the energy of the
  projected core cap of mode m on a flat state: the linearized-bending minimizer over
  r < Delta matched in height and slope at Delta, with its bending and tension. At m = 0
  it is nm_core_energy()'s second derivative in phi0 = U + U_t at phi0 = 0.
  Output: C, row-major 2 x 2.
*/
void nm_mode_core_hessian(const NMModuli *mod, double core_radius, int m, double C[4]);

/*
  nm_mode_core_intrinsic_hessian - what a core of fixed in-surface radius Delta adds to
  nm_mode_core_hessian() (the core model `intrinsic`): the ring the annulus gains when the
  surface near the core tilts, in (U, U_t) at r = Delta, for a flat state whose nematic
  energy per unit t and theta at the core is K (k1 cos^2 psi + k3 sin^2 psi). It does not
  depend on Delta (scale invariance). A tilt U = 1 at m = 1 gets pi K.
  Output: C, row-major 2 x 2.
*/
void nm_mode_core_intrinsic_hessian(double core_radius, int m, double K, double C[4]);

#ifdef __cplusplus
}
#endif
#endif
