/* The state labels of docs/model.md ("State labels") on synthetic profiles built here:
   each rule of the shape table and of the director table, once. */
#include <string.h>

#include "nemamorph.h"
#include "nm_test.h"

#define N 100

static NMProfile make(double (*phi)(double), double (*psi)(double))
{
  static PetscReal r[N + 1], p[N + 1], q[N + 1];
  NMProfile        prof = {0};
  prof.n                = N;
  prof.r                = r;
  prof.phi              = p;
  prof.psi              = q;
  prof.max_abs_phi      = 0;
  for (int i = 0; i <= N; i++) {
    const double s   = (double)i / N;
    r[i]             = 0.01 + 0.99 * s;
    p[i]             = phi(s);
    q[i]             = psi(s);
    prof.max_abs_phi = fmax(prof.max_abs_phi, fabs(p[i]));
  }
  prof.psi_center = q[0];
  prof.psi_edge   = q[N];
  return prof;
}

static double zero(double s)
{
  return 0.0 * s;
}
static double tiny(double s)
{
  return -5e-4 * (1 - s);
}
static double cone(double s)
{
  return -1.0 - 0.2 * s;
}
static double dome(double s)
{
  return -1.3 * sin(2.5 * s) * (s < 0.9 ? 1 : 10 * (1 - s));
}
static double pointy(double s)
{
  return -1.2 * (1 - s) * (1 - s);
}
/* |phi(1)| / max |phi| on either side of the pointy rule's 0.2 */
static double pointy_edge_015(double s)
{
  return -1.2 * (0.85 * (1 - s) * (1 - s) + 0.15);
}
static double concave_edge_025(double s)
{
  return -1.2 * (0.75 * (1 - s) * (1 - s) + 0.25);
}
static double concave(double s)
{
  return -1.2 + 0.9 * s;
}
static double inverted(double s)
{
  return -cos(3.14159 * s);
}
static double vortex(double s)
{
  return 1.5707963267948966 + 0.0 * s;
}
static double dip(double s)
{
  return 1.5707963267948966 - 1.2 * sin(3.14159 * s);
}
static double edge_aster_center_vortex(double s)
{
  return 1.5707963267948966 * (1 - s);
}
static double spiral_edge(double s)
{
  return 0.004 + 1.4 * s;
}

static void expect(const char *what, NMProfile prof, const char *want)
{
  char label[64];
  NMLabelState(&prof, label, sizeof(label));
  const int ok = strcmp(label, want) == 0;
  nm_test_passed += ok;
  nm_test_failed += !ok;
  printf("%s %s: got \"%s\", want \"%s\"\n", ok ? "PASS" : "FAIL", what, label, want);
}

int main(void)
{
  expect("flat: max |phi| < 1e-3", make(tiny, zero), "flat aster");
  expect("flat vortex", make(zero, vortex), "flat vortex");
  expect("conical: min |phi| >= 2/3 max", make(cone, zero), "conical aster");
  expect("domed: steepest at r > 0.5, flat top", make(dome, edge_aster_center_vortex), "domed aster-to-vortex");
  expect("pointy: flat at the edge", make(pointy, zero), "pointy aster");
  expect("pointy: |phi(1)| = 0.15 max |phi|, below the rule's 0.2", make(pointy_edge_015, zero), "pointy aster");
  expect("not pointy: |phi(1)| = 0.25 max |phi|, above the rule's 0.2", make(concave_edge_025, zero), "concave aster");
  expect("concave: slope decreasing outward", make(concave, zero), "concave aster");
  expect("inverted: both signs", make(inverted, zero), "inverted aster");
  expect("spiral edge, aster centre", make(concave, spiral_edge), "concave spiral-to-aster");
  expect("vortex at both ends, spiral between", make(zero, dip), "flat vortex-spiral-vortex");
  return nm_test_finish();
}
