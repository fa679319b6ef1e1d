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

/*
  nm_core_energy - energy of the spherical cap over r < core_radius that meets the
  membrane with tangent angle phi0: 2 pi kB (1 - cos phi0) + 2 pi sigma Delta^2 / (1 + cos phi0).

  Output: d1, d2 - first and second derivative in phi0 (may be NULL).
*/
double nm_core_energy(const NMModuli *mod, double core_radius, double phi0, double *d1, double *d2);

/* nm_cap_height - height of the core cap, Delta tan(phi0/2): zeta(0) = zeta(Delta) - nm_cap_height(). */
double nm_cap_height(double core_radius, double phi0);

#ifdef __cplusplus
}
#endif
#endif
