/* Second-order forward-mode jets in four variables: a value, its gradient and its
   (symmetric, packed) Hessian. The pointwise density is written once with these
   operations and so yields its exact gradient and Hessian; no finite differences.
   Pure C, no PETSc. `order` selects how much is propagated: 0 value, 1 + gradient,
   2 + Hessian. */
#ifndef NM_MODEL_JET_H
#define NM_MODEL_JET_H

#include <math.h>

#ifndef M_PI
#  define M_PI 3.14159265358979323846
#endif

#define NM_JET_NVAR 4
#define NM_JET_NHESS 10 /* packed upper triangle of a 4x4 symmetric matrix */

typedef struct {
  double v;
  double g[NM_JET_NVAR];
  double h[NM_JET_NHESS];
} NMJet;

/* index of (i, j) in the packed upper triangle */
static inline int nm_jet_hidx(int i, int j)
{
  static const int idx[NM_JET_NVAR][NM_JET_NVAR] = {{0, 1, 2, 3}, {1, 4, 5, 6}, {2, 5, 7, 8}, {3, 6, 8, 9}};
  return idx[i][j];
}

static inline NMJet nm_jet_const(double v)
{
  NMJet a = {0};
  a.v     = v;
  return a;
}

/* the independent variable number `var` at value v */
static inline NMJet nm_jet_var(double v, int var)
{
  NMJet a  = nm_jet_const(v);
  a.g[var] = 1.0;
  return a;
}

static inline NMJet nm_jet_add(NMJet a, NMJet b, int order)
{
  a.v += b.v;
  if (order >= 1)
    for (int i = 0; i < NM_JET_NVAR; i++) a.g[i] += b.g[i];
  if (order >= 2)
    for (int k = 0; k < NM_JET_NHESS; k++) a.h[k] += b.h[k];
  return a;
}

/* alpha a + beta b */
static inline NMJet nm_jet_axpby(double alpha, NMJet a, double beta, NMJet b, int order)
{
  NMJet c = {0};
  c.v     = alpha * a.v + beta * b.v;
  if (order >= 1)
    for (int i = 0; i < NM_JET_NVAR; i++) c.g[i] = alpha * a.g[i] + beta * b.g[i];
  if (order >= 2)
    for (int k = 0; k < NM_JET_NHESS; k++) c.h[k] = alpha * a.h[k] + beta * b.h[k];
  return c;
}

static inline NMJet nm_jet_scale(double alpha, NMJet a, int order)
{
  return nm_jet_axpby(alpha, a, 0.0, a, order);
}

static inline NMJet nm_jet_mul(NMJet a, NMJet b, int order)
{
  NMJet c = {0};
  c.v     = a.v * b.v;
  if (order >= 1)
    for (int i = 0; i < NM_JET_NVAR; i++) c.g[i] = a.v * b.g[i] + b.v * a.g[i];
  if (order >= 2)
    for (int i = 0; i < NM_JET_NVAR; i++)
      for (int j = i; j < NM_JET_NVAR; j++) {
        const int k = nm_jet_hidx(i, j);
        c.h[k]      = a.v * b.h[k] + b.v * a.h[k] + a.g[i] * b.g[j] + a.g[j] * b.g[i];
      }
  return c;
}

static inline NMJet nm_jet_sqr(NMJet a, int order)
{
  return nm_jet_mul(a, a, order);
}

/* f(a) given f, f' and f'' at a.v */
static inline NMJet nm_jet_compose(NMJet a, double f0, double f1, double f2, int order)
{
  NMJet c = {0};
  c.v     = f0;
  if (order >= 1)
    for (int i = 0; i < NM_JET_NVAR; i++) c.g[i] = f1 * a.g[i];
  if (order >= 2)
    for (int i = 0; i < NM_JET_NVAR; i++)
      for (int j = i; j < NM_JET_NVAR; j++) {
        const int k = nm_jet_hidx(i, j);
        c.h[k]      = f1 * a.h[k] + f2 * a.g[i] * a.g[j];
      }
  return c;
}

static inline NMJet nm_jet_sin(NMJet a, int order)
{
  const double s = sin(a.v), c = cos(a.v);
  return nm_jet_compose(a, s, c, -s, order);
}

static inline NMJet nm_jet_cos(NMJet a, int order)
{
  const double s = sin(a.v), c = cos(a.v);
  return nm_jet_compose(a, c, -s, -c, order);
}

/* 1/a, for a away from zero */
static inline NMJet nm_jet_recip(NMJet a, int order)
{
  const double inv = 1.0 / a.v;
  return nm_jet_compose(a, inv, -inv * inv, 2.0 * inv * inv * inv, order);
}

#endif
