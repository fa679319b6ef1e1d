/* A few check helpers shared by the C tests: one line per check and a closing
   "N passed, M failed" line; the exit status is the number of failures. */
#ifndef NM_TEST_H
#define NM_TEST_H

#include <math.h>
#include <stdio.h>

static int nm_test_passed, nm_test_failed;

static inline void nm_check(int ok, const char *what, double got, double want)
{
  if (ok) nm_test_passed++;
  else nm_test_failed++;
  printf("%s %s: got %.10g, want %.10g\n", ok ? "PASS" : "FAIL", what, got, want);
}

/* got within [lo, hi] */
static inline void nm_check_range(const char *what, double got, double lo, double hi)
{
  int ok = got >= lo && got <= hi;
  if (ok) nm_test_passed++;
  else nm_test_failed++;
  printf("%s %s: got %.10g, want in [%.6g, %.6g]\n", ok ? "PASS" : "FAIL", what, got, lo, hi);
}

static inline void nm_check_rel(const char *what, double got, double want, double rtol)
{
  nm_check(fabs(got - want) <= rtol * fabs(want), what, got, want);
}

static inline int nm_test_finish(void)
{
  printf("%d passed, %d failed\n", nm_test_passed, nm_test_failed);
  return nm_test_failed != 0;
}

#endif
