/* The arclength gauge (src/problem/arclength.c): Taylor tests of its gradient and of its
   exact Hessian product at random states that overhang (|phi| up to about 2.4), with both
   quadratures and element orders 1 to 4 (also on 2 ranks), the product's symmetry, and
   the energy of a prescribed overhanging meridian - a sphere of radius R cut beyond its
   equator, psi uniform - against its closed form (scripts/arclength_closed_forms.py
   derives it; the constant here is written out again from that derivation), converging
   like n^-2k for elements of order k = 1, 2, 3. */
#include "nemamorph.h"
#include "nemamorph/private/problemimpl.h" /* the test reads the problem's DMDA and Hessian */
#include "nm_taylor.h"
#include "nm_test.h"

static const NMModuli test_moduli = {1.0, 0.3, 0.7, 0.4, 0.9};

static PetscErrorCode make_problem(NMQuadratureType quad, PetscInt order, PetscInt n, PetscReal core_radius, NMProblem *prob)
{
  NMParams p;

  PetscFunctionBeginUser;
  PetscCall(NMParamsSetDefaults(&p));
  p.moduli      = test_moduli;
  p.core_radius = core_radius;
  p.n           = n;
  PetscCall(NMProblemCreate(PETSC_COMM_WORLD, &p, prob));
  PetscCall(NMProblemSetType(*prob, NMPROBLEMARCLENGTH));
  PetscCall(NMProblemSetQuadrature(*prob, quad));
  PetscCall(NMProblemSetFEOrder(*prob, order));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* a random state of the arclength gauge: phi from 0.3 to about -2.4 (overhanging), psi in (0.1, 1.4) */
static PetscErrorCode random_state(NMProblem prob, PetscRandom rnd, Vec X)
{
  NMNode  *x;
  PetscInt xs, xm;

  PetscFunctionBeginUser;
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) {
    PetscReal a, b;
    PetscCall(PetscRandomGetValueReal(rnd, &a));
    PetscCall(PetscRandomGetValueReal(rnd, &b));
    x[i].phi = 0.3 - 2.4 * PetscSinReal(PETSC_PI * prob->x[i]) - 0.2 * a;
    x[i].psi = 0.1 + 1.3 * b;
  }
  PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode taylor_tests(void)
{
  PetscRandom rnd;

  PetscFunctionBeginUser;
  PetscCall(PetscRandomCreate(PETSC_COMM_WORLD, &rnd));
  PetscCall(PetscRandomSetSeed(rnd, 20261221));
  PetscCall(PetscRandomSeed(rnd));
  for (int c = 0; c < 5; c++) { /* P1 with either rule, then orders 2, 3, 4 (Gauss) */
    const NMQuadratureType quad = c == 0 ? NM_QUADRATURE_MIDPOINT : NM_QUADRATURE_GAUSS;
    const PetscInt         k    = c == 0 ? 1 : c;
    NMProblem              prob;
    Vec                    X, D, E, HD, HE;
    PetscReal              order[2], dHe, eHd, scale;
    char                   what[128];

    PetscCall(make_problem(quad, k, 60, 0.05, &prob));
    PetscCall(DMCreateGlobalVector(prob->da, &X));
    PetscCall(VecDuplicate(X, &D));
    PetscCall(VecDuplicate(X, &E));
    PetscCall(VecDuplicate(X, &HD));
    PetscCall(VecDuplicate(X, &HE));
    PetscCall(random_state(prob, rnd, X));
    PetscCall(VecSetRandom(D, rnd));
    PetscCall(VecShift(D, -0.5));
    PetscCall(VecSetRandom(E, rnd));
    PetscCall(VecShift(E, -0.5));
    PetscCall(nm_taylor_orders(prob, X, D, 1e-3, order));
    PetscCall(PetscSNPrintf(what, sizeof(what), "arclength, %s, order %d: gradient Taylor remainder order", NMQuadratureTypes[quad], (int)k));
    nm_check_range(what, order[0], 1.9, 2.1);
    PetscCall(PetscSNPrintf(what, sizeof(what), "arclength, %s, order %d: Hessian-product Taylor remainder order", NMQuadratureTypes[quad], (int)k));
    nm_check_range(what, order[1], 2.9, 3.1);
    /* the product is of a symmetric matrix: d.He = e.Hd to rounding */
    PetscCall(MatMult(prob->hessian, D, HD));
    PetscCall(MatMult(prob->hessian, E, HE));
    PetscCall(VecDot(D, HE, &dHe));
    PetscCall(VecDot(E, HD, &eHd));
    PetscCall(VecNorm(HD, NORM_2, &scale));
    PetscCall(PetscSNPrintf(what, sizeof(what), "arclength, %s, order %d: |d.He - e.Hd| / |Hd|", NMQuadratureTypes[quad], (int)k));
    nm_check(PetscAbsReal(dHe - eHd) <= 1e-12 * scale, what, PetscAbsReal(dHe - eHd) / scale, 0.0);
    PetscCall(VecDestroy(&X));
    PetscCall(VecDestroy(&D));
    PetscCall(VecDestroy(&E));
    PetscCall(VecDestroy(&HD));
    PetscCall(VecDestroy(&HE));
    PetscCall(NMProblemDestroy(&prob));
  }
  PetscCall(PetscRandomDestroy(&rnd));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The sphere of radius R from the core circle r = Delta near its top pole over its
   equator down to r = 1 (polar angles theta0, theta1 with R sin theta = Delta, 1), psi
   uniform: phi = -theta, tau = ln tan(theta / 2), T = acosh(R) + acosh(R / Delta). With
   b = cos theta0 - cos theta1 (the integral of sin^2 theta over tau) the annulus energy is
   2 pi [(kB + sigma R^2 + k3) b + (k1 cos^2 psi + k3 sin^2 psi)(T - b)], the core cap that
   of the same sphere: 2 pi kB (1 - cos theta0) + 2 pi sigma Delta^2 / (1 + cos theta0). */
static PetscReal sphere_energy(PetscReal R, PetscReal core_radius, PetscReal psi, PetscReal *T)
{
  const NMModuli *m  = &test_moduli;
  const PetscReal c0 = PetscSqrtReal(1.0 - core_radius * core_radius / (R * R)), c1 = -PetscSqrtReal(1.0 - 1.0 / (R * R));
  const PetscReal b = c0 - c1, C = PetscCosReal(psi), S = PetscSinReal(psi);

  *T = PetscAcoshReal(R) + PetscAcoshReal(R / core_radius);
  return 2.0 * PETSC_PI * ((m->kB + m->sigma * R * R + m->k3) * b + (m->k1 * C * C + m->k3 * S * S) * (*T - b)) + 2.0 * PETSC_PI * m->kB * (1.0 - c0) + 2.0 * PETSC_PI * m->sigma * core_radius * core_radius / (1.0 + c0);
}

/* The discrete energy of the sphere on n cells, and its profile's geometry: the apex
   height (the pole above the edge plane, R (1 + sqrt(1 - 1/R^2)), apex up), overhang (the
   zone passes the equator), the neck (none: r rises to R and falls to 1, so the core
   radius) and no self-contact. */
static PetscErrorCode sphere_discrete(NMQuadratureType quad, PetscInt order, PetscInt n, PetscReal R, PetscReal core_radius, PetscReal psi, PetscReal *F, NMProfile *prof)
{
  NMProblem prob;
  Vec       X;
  NMNode   *x;
  PetscInt  xs, xm;
  PetscReal T, t0 = PetscSqrtReal(1.0 - core_radius * core_radius / (R * R));

  PetscFunctionBeginUser;
  (void)sphere_energy(R, core_radius, psi, &T);
  t0 = (1.0 - t0) * R / core_radius; /* tan(theta0 / 2) = (1 - cos theta0) / sin theta0 */
  PetscCall(make_problem(quad, order, n, core_radius, &prob));
  PetscCall(DMCreateGlobalVector(prob->da, &X));
  PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
  PetscCall(DMDAVecGetArray(prob->da, X, &x));
  for (PetscInt i = xs; i < xs + xm; i++) x[i] = (NMNode){-2.0 * PetscAtanReal(t0 * PetscExpReal(T * prob->x[i])), psi};
  PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
  PetscCall(NMProblemEnergy(prob, X, F, NULL));
  PetscCall(NMProfileCompute(prob, X, prof));
  PetscCall(VecDestroy(&X));
  PetscCall(NMProblemDestroy(&prob));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode sphere_tests(void)
{
  const PetscReal cases[][3] = {{1.5, 0.1, 0.0}, {1.2, 0.05, PETSC_PI / 4}, {3.0, 0.25, PETSC_PI / 2}};
  /* the rule, the element order, the coarsest n (then 2n, 4n), the band of the order
     observed from 2n to 4n (2k: the design order), the bounds on |F_4n - F| / F and on the
     apex's relative error at 4n (order 3 starts at n = 48: at 384 its error is rounding) */
  const struct {
    NMQuadratureType quad;
    PetscInt         order, n;
    PetscReal        lo, hi, tol, apex_tol;
  } schemes[] = {
      {NM_QUADRATURE_MIDPOINT, 1, 96, 1.9, 2.1, 1e-4, 1e-4},
      {NM_QUADRATURE_GAUSS, 1, 96, 1.9, 2.1, 1e-4, 1e-4},
      {NM_QUADRATURE_GAUSS, 2, 96, 3.8, 4.2, 1e-9, 1e-8},
      {NM_QUADRATURE_GAUSS, 3, 48, 5.7, 6.3, 1e-11, 1e-9},
  };

  PetscFunctionBeginUser;
  for (size_t sc = 0; sc < sizeof(schemes) / sizeof(schemes[0]); sc++)
    for (size_t c = 0; c < sizeof(cases) / sizeof(cases[0]); c++) {
      const NMQuadratureType quad = schemes[sc].quad;
      const PetscInt         k    = schemes[sc].order;
      PetscReal              T, exact = sphere_energy(cases[c][0], cases[c][1], cases[c][2], &T), err[3];
      char                   what[160];

      for (int l = 0; l < 3; l++) {
        PetscReal F;
        NMProfile prof;
        PetscCall(sphere_discrete(quad, k, schemes[sc].n << l, cases[c][0], cases[c][1], cases[c][2], &F, &prof));
        err[l] = PetscAbsReal(F - exact);
        if (l == 2) {
          const PetscReal R = cases[c][0], apex = R * (1.0 + PetscSqrtReal(1.0 - 1.0 / (R * R)));
          PetscCall(PetscSNPrintf(what, sizeof(what), "sphere R = %g, %s, order %d: apex height at n = %d", (double)R, NMQuadratureTypes[quad], (int)k, (int)(4 * schemes[sc].n)));
          nm_check_rel(what, prof.apex_height, apex, schemes[sc].apex_tol);
          PetscCall(PetscSNPrintf(what, sizeof(what), "sphere R = %g, %s, order %d: overhang, no neck, no self-contact", (double)R, NMQuadratureTypes[quad], (int)k));
          nm_check(prof.overhang && prof.min_radius == cases[c][1] && !prof.self_contact, what, (double)prof.overhang + 10 * (double)prof.self_contact, 1.0);
        }
        PetscCall(NMProfileDestroy(&prof));
      }
      PetscCall(PetscSNPrintf(what, sizeof(what), "sphere R = %g, Delta = %g, psi = %g, %s, order %d: |F_384 - F| / F", (double)cases[c][0], (double)cases[c][1], (double)cases[c][2], NMQuadratureTypes[quad], (int)k));
      nm_check(err[2] <= schemes[sc].tol * exact, what, err[2] / exact, 0.0);
      PetscCall(PetscSNPrintf(what, sizeof(what), "sphere R = %g, Delta = %g, psi = %g, %s, order %d: observed order 192 -> 384", (double)cases[c][0], (double)cases[c][1], (double)cases[c][2], NMQuadratureTypes[quad], (int)k));
      nm_check_range(what, PetscLog2Real(err[1] / err[2]), schemes[sc].lo, schemes[sc].hi);
    }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* The flat disc (phi = 0, T = ln(1/Delta)) with a phase winding linearly, psi = a tau:
   per unit tau g = k1 (C - a S)^2 + k3 (a C + S)^2 + sigma r^2, so with the integrals of
   cos^2, sin^2 and 2 a C S = a sin(2 psi) over [0, T] the energy is 2 pi [k1 (IC - J +
   a^2 IS) + k3 (a^2 IC + J + IS) + sigma (1 - Delta^2)/2] + pi sigma Delta^2 (the flat
   cap), IC, IS = T/2 +- sin(2 a T)/(4 a), J = (1 - cos(2 a T))/2. The cross term J carries
   the sign of the splay's S q and the bend's C q (k1 != k3 here). psi and ln r are then
   exactly P1 and phi is zero: the only error is the two-point Gauss rule's on cos^2 and
   sin^2 of a linear function, O(h^4). */
static PetscErrorCode winding_tests(void)
{
  const NMModuli *m           = &test_moduli;
  const PetscReal core_radius = 0.05, a = 0.3, T = -PetscLogReal(core_radius);
  const PetscReal IC = T / 2 + PetscSinReal(2 * a * T) / (4 * a), IS = T / 2 - PetscSinReal(2 * a * T) / (4 * a), J = (1 - PetscCosReal(2 * a * T)) / 2;
  const PetscReal exact = 2 * PETSC_PI * (m->k1 * (IC - J + a * a * IS) + m->k3 * (a * a * IC + J + IS) + m->sigma * (1 - core_radius * core_radius) / 2) + PETSC_PI * m->sigma * core_radius * core_radius;
  PetscReal       err[2];

  PetscFunctionBeginUser;
  for (int k = 0; k < 2; k++) {
    NMProblem prob;
    Vec       X;
    NMNode   *x;
    PetscInt  xs, xm;
    PetscReal F;

    PetscCall(make_problem(NM_QUADRATURE_GAUSS, 1, 200 << k, core_radius, &prob));
    PetscCall(DMCreateGlobalVector(prob->da, &X));
    PetscCall(DMDAGetCorners(prob->da, &xs, NULL, NULL, &xm, NULL, NULL));
    PetscCall(DMDAVecGetArray(prob->da, X, &x));
    for (PetscInt i = xs; i < xs + xm; i++) x[i] = (NMNode){0.0, a * T * prob->x[i]};
    PetscCall(DMDAVecRestoreArray(prob->da, X, &x));
    PetscCall(NMProblemEnergy(prob, X, &F, NULL));
    err[k] = PetscAbsReal(F - exact);
    PetscCall(VecDestroy(&X));
    PetscCall(NMProblemDestroy(&prob));
  }
  nm_check(err[1] <= 1e-11 * exact, "flat disc, psi = 0.3 tau: |F_400 - F| / F", err[1] / exact, 0.0);
  nm_check_range("flat disc, psi = 0.3 tau: observed order 200 -> 400 (the Gauss rule's 4)", PetscLog2Real(err[0] / err[1]), 3.8, 4.2);
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(taylor_tests());
  PetscCall(sphere_tests());
  PetscCall(winding_tests());
  PetscCall(SlepcFinalize());
  return nm_test_finish();
}
