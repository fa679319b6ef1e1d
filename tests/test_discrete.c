/* The discrete energy: Taylor tests of the assembled gradient and Hessian at random,
   non-symmetric fields on both grids, with both quadratures for P1 and with Gauss for
   the element orders 2, 3 and 4 (also on 2 ranks: the elements cross the ranks'
   ownership boundaries, ghost width k), and flat-disc and
   exact-cone energies against the closed forms of model.md with errors that shrink
   like n^-2 with the midpoint rule and n^-4 with two-point Gauss (the fields are
   uniform, so the integrand is smooth in x and only the rule's error is left). */
#include "nemamorph.h"
#include "nemamorph/analytic.h"
#include "nemamorph/private/problemimpl.h" /* the test reads the problem's DMDA, radii and Hessian matrix */
#include "nm_taylor.h"
#include "nm_test.h"

static PetscErrorCode make_problem_order(NMGridType grid, NMQuadratureType quad, PetscInt order, PetscInt n, NMProblem *prob)
{
  NMParams p;

  PetscFunctionBeginUser;
  PetscCall(NMParamsSetDefaults(&p));
  p.moduli = (NMModuli){0.1, 0.1, 0.5, 0.1, 0.4};
  p.grid   = grid;
  p.n      = n;
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &p, prob));
  PetscCall(NMProblemSetQuadrature(*prob, quad));
  PetscCall(NMProblemSetFEOrder(*prob, order));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode make_problem(NMGridType grid, NMQuadratureType quad, PetscInt n, NMProblem *prob)
{
  PetscFunctionBeginUser;
  PetscCall(make_problem_order(grid, quad, 1, n, prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode taylor_tests(void)
{
  PetscRandom rnd;

  PetscFunctionBeginUser;
  PetscCall(PetscRandomCreate(PETSC_COMM_WORLD, &rnd));
  PetscCall(PetscRandomSetSeed(rnd, 20261212));
  PetscCall(PetscRandomSeed(rnd));
  for (int cs = 0; cs < 10; cs++) { /* P1 with both rules, then orders 2..4 with Gauss; both grids */
    const int              grid     = cs % 2;
    const NMQuadratureType quad     = cs < 4 ? (NMQuadratureType)(cs / 2) : NM_QUADRATURE_GAUSS;
    const PetscInt         fe_order = cs < 4 ? 1 : cs / 2;
    NMProblem              prob;
    Vec                    X, D;
    NMNode                *x;
    PetscInt               xs, xm;
    PetscReal              order[2];
    char                   what[96];

    PetscCall(make_problem_order((NMGridType)grid, quad, fe_order, 60, &prob));
    PetscCall(DMCreateGlobalVector(prob->da, &X));
    PetscCall(VecDuplicate(X, &D));
    PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
    PetscCall(DMDAVecGetArray(prob->da, X, &x));
    for (PetscInt i = xs; i < xs + xm; i++) {
      PetscReal a, b;
      PetscCall(PetscRandomGetValueReal(rnd, &a));
      PetscCall(PetscRandomGetValueReal(rnd, &b));
      x[i].phi = 0.3 - 1.2 * a * prob->r[i]; /* no reflection symmetry, phi of both signs */
      x[i].psi = 0.1 + 1.3 * b;
    }
    PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
    PetscCall(VecSetRandom(D, rnd));
    PetscCall(VecShift(D, -0.5));
    PetscCall(nm_taylor_orders(prob, X, D, 1e-3, order));
    PetscCall(PetscSNPrintf(what, sizeof(what), "%s grid, %s, fe_order %d: gradient Taylor remainder order", NMGridTypes[grid], NMQuadratureTypes[quad], (int)fe_order));
    nm_check_range(what, order[0], 1.9, 2.1);
    PetscCall(PetscSNPrintf(what, sizeof(what), "%s grid, %s, fe_order %d: Hessian Taylor remainder order", NMGridTypes[grid], NMQuadratureTypes[quad], (int)fe_order));
    nm_check_range(what, order[1], 2.9, 3.1);
    PetscCall(VecDestroy(&X));
    PetscCall(VecDestroy(&D));
    PetscCall(NMProblemDestroy(&prob));
  }
  PetscCall(PetscRandomDestroy(&rnd));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* F of uniform fields phi, psi on an n-cell grid */
static PetscErrorCode uniform_energy(NMGridType grid, NMQuadratureType quad, PetscInt n, PetscReal phi, PetscReal psi, PetscReal *F)
{
  NMProblem prob;
  Vec       X;
  NMNode   *x;
  PetscInt  xs, xm;

  PetscFunctionBeginUser;
  PetscCall(make_problem(grid, quad, n, &prob));
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    x[i].phi = phi;
    x[i].psi = psi;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
  PetscCall(NMProblemEnergy(prob, X, F, NULL));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* errors at n, 2n, 4n against `exact`: the finest error is small and the observed
   order between the two finest grids is 2 (midpoint) or 4 (Gauss) */
static PetscErrorCode closed_form_study(const char *name, NMGridType grid, NMQuadratureType quad, PetscInt n0, PetscReal phi, PetscReal psi, PetscReal exact)
{
  const PetscReal want = quad == NM_QUADRATURE_GAUSS ? 4.0 : 2.0;
  PetscReal       err[3];
  char            what[128];

  PetscFunctionBeginUser;
  for (int k = 0; k < 3; k++) {
    PetscReal F;
    PetscCall(uniform_energy(grid, quad, n0 << k, phi, psi, &F));
    err[k] = PetscAbsReal(F - exact) / exact;
  }
  PetscCall(PetscSNPrintf(what, sizeof(what), "%s, %s grid, %s: relative error at n = %d", name, NMGridTypes[grid], NMQuadratureTypes[quad], (int)(n0 << 2)));
  nm_check_range(what, err[2], 0.0, 1e-4);
  PetscCall(PetscSNPrintf(what, sizeof(what), "%s, %s grid, %s: observed order n = %d..%d", name, NMGridTypes[grid], NMQuadratureTypes[quad], (int)(n0 << 1), (int)(n0 << 2)));
  nm_check_range(what, PetscLog2Real(err[1] / err[2]), want - 0.2, want + 0.2);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode closed_form_tests(void)
{
  const NMAnModuli mod   = {0.1, 0.1, 0.5, 0.1, 0.4};
  const PetscReal  delta = 0.01, slope = 1.7, spiral = 0.6;
  const PetscInt   n0[2] = {100, 400}; /* the uniform grid must resolve the core, h << Delta */

  PetscFunctionBeginUser;
  for (int cs = 0; cs < 4; cs++) {
    const int              grid = cs % 2;
    const NMQuadratureType quad = (NMQuadratureType)(cs / 2);
    PetscCall(closed_form_study("flat aster", (NMGridType)grid, quad, n0[grid], 0.0, 0.0, nm_an_flat_energy(mod.k1, mod.k3, mod.sigma, delta, 0.0)));
    PetscCall(closed_form_study("flat vortex", (NMGridType)grid, quad, n0[grid], 0.0, PETSC_PI / 2, nm_an_flat_energy(mod.k1, mod.k3, mod.sigma, delta, PETSC_PI / 2)));
    PetscCall(closed_form_study("flat spiral psi = 0.6", (NMGridType)grid, quad, n0[grid], 0.0, spiral, nm_an_flat_energy(mod.k1, mod.k3, mod.sigma, delta, spiral)));
    /* apex up: phi = -atan(slope) */
    PetscCall(closed_form_study("exact cone m = 1.7, psi = 0.6", (NMGridType)grid, quad, n0[grid], -PetscAtanReal(slope), spiral, nm_an_cone_total_energy(&mod, delta, spiral, slope)));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* a polynomial of degree `degree` in the grid coordinate, for each field */
static PetscReal poly(PetscInt degree, PetscReal x, PetscInt field)
{
  PetscReal p = 0.0;
  for (PetscInt d = degree; d >= 0; d--) p = p * x + (field ? 0.3 : -0.2) * (PetscReal)(d + 1);
  return p;
}

/* Grid sequencing's interpolation reproduces at every fine node a field that is a
   polynomial of degree k in the coordinate on the coarse grid (order k elements hold it
   exactly), on both grids and for k = 1..4. */
static PetscErrorCode interpolation_tests(void)
{
  PetscFunctionBeginUser;
  for (int cs = 0; cs < 8; cs++) {
    const int      grid = cs % 2;
    const PetscInt k    = 1 + cs / 2;
    NMProblem      fine, coarse;
    Vec            Xc, Xf;
    NMNode        *x;
    PetscInt       xs, xm;
    PetscReal      err = 0.0, all;
    char           what[96];

    PetscCall(make_problem_order((NMGridType)grid, NM_QUADRATURE_GAUSS, k, 48, &fine));
    PetscCall(NMProblemGetCoarse(fine, &coarse));
    PetscCall(DMCreateGlobalVector(coarse->da, &Xc));
    PetscCall(DMCreateGlobalVector(fine->da, &Xf));
    PetscCall(DMDAGetCorners(coarse->da, &xs, NULL, NULL, &xm, NULL, NULL));
    PetscCall(DMDAVecGetArray(coarse->da, Xc, &x));
    for (PetscInt i = xs; i < xs + xm; i++) {
      x[i].phi = poly(k, coarse->x[i], 0);
      x[i].psi = poly(k, coarse->x[i], 1);
    }
    PetscCall(DMDAVecRestoreArray(coarse->da, Xc, &x));
    PetscCall(NMProblemInterpolate(coarse, Xc, Xf));
    PetscCall(DMDAGetCorners(fine->da, &xs, NULL, NULL, &xm, NULL, NULL));
    PetscCall(DMDAVecGetArray(fine->da, Xf, &x));
    for (PetscInt i = xs; i < xs + xm; i++) {
      err = PetscMax(err, PetscAbsReal(x[i].phi - poly(k, fine->x[i], 0)));
      err = PetscMax(err, PetscAbsReal(x[i].psi - poly(k, fine->x[i], 1)));
    }
    PetscCall(DMDAVecRestoreArray(fine->da, Xf, &x));
    PetscCall(MPIU_Allreduce(&err, &all, 1, MPIU_REAL, MPIU_MAX, PETSC_COMM_WORLD));
    PetscCall(PetscSNPrintf(what, sizeof(what), "%s grid, fe_order %d: interpolation error of a degree-%d field", NMGridTypes[grid], (int)k, (int)k));
    nm_check_range(what, all, 0.0, 1e-12);
    PetscCall(VecDestroy(&Xc));
    PetscCall(VecDestroy(&Xf));
    PetscCall(NMProblemDestroy(&fine));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(taylor_tests());
  PetscCall(interpolation_tests());
  PetscCall(closed_form_tests());
  PetscCall(SlepcFinalize());
  return nm_test_finish();
}
