/* The smooth test amplitudes Uc, Us (height) and Bc, Bs (director) of
   tests/test_modes_fd2d.py and their t-derivatives (d = 0, 1, 2; the director's to 1),
   shared by tests/modes_form.c and tests/test_modes_assembly.c. */
#ifndef NM_TEST_MODES_AMPLITUDES_H
#define NM_TEST_MODES_AMPLITUDES_H

#include <math.h>

static inline double Uc(double t, int d)
{
  const double e = exp(0.7 * t), p = 1.0 + 0.3 * t, dp = 0.3;
  if (d == 0) return p * e;
  if (d == 1) return (dp + 0.7 * p) * e;
  return (2 * 0.7 * dp + 0.49 * p) * e;
}
static inline double Us(double t, int d)
{
  return 0.4 * (d == 0 ? sin(t) : (d == 1 ? cos(t) : -sin(t)));
}
static inline double Bc(double t, int d)
{
  return d == 0 ? 0.5 + 0.2 * sin(2 * t) : 0.4 * cos(2 * t);
}
static inline double Bs(double t, int d)
{
  return d == 0 ? 0.3 * cos(t) : -0.3 * sin(t);
}

#endif
