/* No odd-even (hourglass) director modes with two-point Gauss quadrature; the
   midpoint rule has them.

   The state: a cone phi = -0.8 (uniform, so p = r phi_r = 0 and the density does not
   depend on t on the log grid) with a uniform director, (a) the vortex psi = pi/2 with
   k1 = 0, (b) the aster psi = 0 with k3 = 0, the edge phase fixed to that value. There
   the density has no (psi_r)^2 term: with C = cos psi, S = sin psi, the q^2 terms of
   model.md are k1 c^2 S^2 q^2 (splay) and k3 c^2 C^2 q^2 (bend), zero in both cases.
   The director block of the Hessian is then, from the formulas of model.md expanded
   to second order in the perturbation delta of psi (c = cos phi, s = sin phi, per
   unit t, g = r^2 f / c):
     (a) g_pp = 2 (k2 s^2 - k3 c^2 - 2 k3 s^2) / c,   (b) g_pp = 2 (k2 s^2 - k1 c^2) / c,
   times int delta^2 dt, plus a cross term g_pq int delta delta_t = boundary terms
   (the edge is fixed, the core's is >= 0). So the quadratic form is at least
   g_pp int delta_h^2 dt. Two-point Gauss integrates delta_h^2 (a quadratic on each
   P1 cell) exactly, and on a cell with nodal values a, b,
   int delta_h^2 = h (a^2 + ab + b^2)/3 >= (1/3) h (a^2 + b^2)/2, the lumped mass: so
   the lowest eigenvalue of H v = lambda M v (M the lumped mass of the spectrum,
   2 pi dt) is at least g_pp / 3 for every n, and tends to it (the alternating mode).
   The midpoint rule sees delta_h only at the midpoint, where the alternating pattern
   vanishes: its quadratic form is g_pp sum h delta_mid^2 + boundary terms, so the
   alternating vector under a smooth envelope that vanishes at the ends costs only
   O(h^2) per unit mass, and lambda_min -> 0 (measured: like n^-2).

   The test asserts both, for n = 100, 200, 400, 800: Gauss's lambda_min in
   [g_pp/3 (1 - 1e-8), 1.05 g_pp / 3]; the midpoint rule's below g_pp/30 at n = 800
   and shrinking by at least 1.6x per doubling of n from n = 200 on. The lowest
   eigenvalue of the (tridiagonal) director block is found by Sturm bisection, with
   no eigen-solver, on the free nodes 0 .. n-1. */
#include "nemamorph.h"
#include "nemamorph/private/problemimpl.h" /* the test reads the problem's Hessian matrix and grid */
#include "nm_test.h"

/* Number of eigenvalues below x of the symmetric tridiagonal (a, b) of size m. */
static PetscInt sturm_count(PetscInt m, const PetscReal *a, const PetscReal *b, PetscReal x)
{
  PetscInt  count = 0;
  PetscReal d     = 1.0;

  for (PetscInt i = 0; i < m; i++) {
    d = (a[i] - x) - (i > 0 ? b[i - 1] * b[i - 1] / d : 0.0);
    if (d == 0.0) d = -1e-300;
    if (d < 0.0) count++;
  }
  return count;
}

/* Lowest eigenvalue of H_psipsi v = lambda M v on nodes 0 .. n-1 at the cone state. */
static PetscErrorCode director_lambda_min(NMQuadratureType quad, PetscInt n, const NMModuli *mod, PetscReal psi, PetscReal *lambda)
{
  NMParams   p;
  NMProblem  prob;
  Vec        X;
  PetscReal *a, *b, lo = PETSC_MAX_REAL, hi = -PETSC_MAX_REAL;

  PetscFunctionBeginUser;
  PetscCall(NMParamsSetDefaults(&p));
  p.moduli     = *mod;
  p.n          = n;
  p.bc_phase   = NM_EDGE_PHASE_FIXED;
  p.phase_edge = psi;
  PetscCall(NMProblemCreate(PETSC_COMM_SELF, &p, &prob));
  PetscCall(NMProblemSetQuadrature(prob, quad));
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  {
    NMNode *x;
    PetscCall(DMDAVecGetArray(prob->da, X, &x));
    for (PetscInt i = 0; i <= n; i++) {
      x[i].phi = -0.8;
      x[i].psi = psi;
    }
    PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
  }
  PetscCall(NMProblemHessian(prob, X, prob->hessian));
  PetscCall(PetscMalloc2(n, &a, n, &b));
  for (PetscInt i = 0; i < n; i++) {
    /* lumped mass of 2 pi dt: half of each neighbouring cell */
    const PetscReal mi  = 2.0 * PETSC_PI * 0.5 * ((i > 0 ? prob->x[i] - prob->x[i - 1] : 0.0) + (prob->x[i + 1] - prob->x[i]));
    const PetscReal mj  = 2.0 * PETSC_PI * 0.5 * ((prob->x[i + 1] - prob->x[i]) + (i + 2 <= n ? prob->x[i + 2] - prob->x[i + 1] : 0.0));
    PetscInt        row = 2 * i + 1, cols[2] = {2 * i + 1, 2 * i + 3};
    PetscScalar     v[2];
    PetscCall(MatGetValues(prob->hessian, 1, &row, 2, cols, v));
    a[i] = PetscRealPart(v[0]) / mi;
    b[i] = PetscRealPart(v[1]) / PetscSqrtReal(mi * mj); /* b[n-1] couples to the fixed edge node: unused */
  }
  for (PetscInt i = 0; i < n; i++) { /* Gershgorin */
    const PetscReal r = (i > 0 ? PetscAbsReal(b[i - 1]) : 0.0) + (i < n - 1 ? PetscAbsReal(b[i]) : 0.0);
    lo                = PetscMin(lo, a[i] - r);
    hi                = PetscMax(hi, a[i] + r);
  }
  for (int it = 0; it < 200 && hi - lo > 1e-14 * PetscMax(1.0, PetscAbsReal(lo)); it++) {
    const PetscReal mid = 0.5 * (lo + hi);
    if (sturm_count(n, a, b, mid) >= 1) hi = mid;
    else lo = mid;
  }
  *lambda = 0.5 * (lo + hi);
  PetscCall(PetscFree2(a, b));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode study(const char *name, const NMModuli *mod, PetscReal psi, PetscReal g_pp)
{
  const PetscInt ns[4] = {100, 200, 400, 800};
  PetscReal      mid[4];
  char           what[160];

  PetscFunctionBeginUser;
  for (int k = 0; k < 4; k++) {
    PetscReal gauss;
    PetscCall(director_lambda_min(NM_QUADRATURE_GAUSS, ns[k], mod, psi, &gauss));
    PetscCall(director_lambda_min(NM_QUADRATURE_MIDPOINT, ns[k], mod, psi, &mid[k]));
    PetscCall(PetscSNPrintf(what, sizeof(what), "%s, gauss, n = %d: lambda_min of the director block in [g_pp/3, 1.05 g_pp/3] (g_pp = %.6f)", name, (int)ns[k], (double)g_pp));
    nm_check_range(what, gauss, (1.0 - 1e-8) * g_pp / 3.0, 1.05 * g_pp / 3.0);
    PetscCall(PetscSNPrintf(what, sizeof(what), "%s, midpoint, n = %d: lambda_min (odd-even mode), reported", name, (int)ns[k]));
    nm_check_range(what, mid[k], -PETSC_MAX_REAL, g_pp / 3.0);
  }
  PetscCall(PetscSNPrintf(what, sizeof(what), "%s, midpoint: lambda_min at n = 800 below g_pp/30 (goes to zero)", name));
  nm_check_range(what, mid[3], -PETSC_MAX_REAL, g_pp / 30.0);
  for (int k = 2; k < 4; k++) {
    PetscCall(PetscSNPrintf(what, sizeof(what), "%s, midpoint: lambda_min(n = %d) / lambda_min(n = %d) (shrinks with n, or is <= 0)", name, (int)ns[k - 1], (int)ns[k]));
    nm_check_range(what, mid[k] <= 0.0 ? PETSC_MAX_REAL : mid[k - 1] / mid[k], 1.6, PETSC_MAX_REAL);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  const PetscReal c = PetscCosReal(0.8), s = PetscSinReal(0.8);
  /* NMModuli: kB, sigma, k1, k2, k3 */
  const NMModuli vortex = {0.1, 0.1, 0.0, 1.0, 0.1};
  const NMModuli aster  = {0.1, 0.1, 0.1, 1.0, 0.0};

  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(study("vortex psi = pi/2, k1 = 0", &vortex, PETSC_PI / 2, 2.0 * (vortex.k2 * s * s - vortex.k3 * c * c - 2.0 * vortex.k3 * s * s) / c));
  PetscCall(study("aster psi = 0, k3 = 0", &aster, 0.0, 2.0 * (aster.k2 * s * s - aster.k1 * c * c) / c));
  PetscCall(SlepcFinalize());
  return nm_test_finish();
}
