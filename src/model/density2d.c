/* The full two-dimensional energy density of a nematic membrane z = h(x, y) with a
   tangent director (main text Eq. 2 with the three-dimensional div and curl of SI
   Eq. 1 and Eq. 7), written once with second-order jets, and what the stability of
   every angular mode m needs from it: the Hessian of the density in the amplitudes of
   a perturbation cos(m theta), sin(m theta) of the height and of the director angle,
   integrated over theta by a rule exact for the Fourier products (docs/stability.md,
   "Non-axisymmetric modes"). On an axisymmetric field it is density.c's density
   (tests/test_density.c checks value, gradient and Hessian). Pure C, no PETSc. */
#include <math.h>
#include <string.h>

#include "jet.h"
#include "nemamorph/model.h"

#define ORD 2

static inline NMJet j_add(NMJet a, NMJet b)
{
  return nm_jet_add(a, b, ORD);
}
static inline NMJet j_sub(NMJet a, NMJet b)
{
  return nm_jet_axpby(1.0, a, -1.0, b, ORD);
}
static inline NMJet j_mul(NMJet a, NMJet b)
{
  return nm_jet_mul(a, b, ORD);
}
static inline NMJet j_scale(double c, NMJet a)
{
  return nm_jet_scale(c, a, ORD);
}
static inline NMJet j_sqr(NMJet a)
{
  return nm_jet_sqr(a, ORD);
}
static inline NMJet j_div(NMJet a, NMJet b)
{
  return nm_jet_mul(a, nm_jet_recip(b, ORD), ORD);
}
static inline NMJet j_sqrt(NMJet a)
{
  const double s = sqrt(a.v);
  return nm_jet_compose(a, s, 0.5 / s, -0.25 / (s * a.v), ORD);
}
static inline NMJet j_tan(NMJet a)
{
  const double t = tan(a.v), sec2 = 1.0 + t * t;
  return nm_jet_compose(a, t, sec2, 2.0 * sec2 * t, ORD);
}

/* The local fields at a point, in the frame (e_r, e_theta) of the point, with D_r = r d/dr
   and D_t = d/dtheta: the gradient of the height p = (h_r, h_theta / r), the derivatives
   of its two components, the director angle chi from the unit lift of e_r to the surface
   (chi = psi of model.md on a surface of revolution) and its derivatives. */
typedef struct {
  NMJet pr, pt, Dr_pr, Dt_pr, Dr_pt, Dt_pt, chi, Dr_chi, Dt_chi;
} NMLocalFields;

/* r^2 f sqrt(g) at a point of a graph: p the gradient of h, R = r Hess(h) (Cartesian, in
   a fixed frame), the planar director angle A (its horizontal projection has the
   direction (cos A, sin A); given as ca, sa) and rA = r grad A. The director is the unit
   lift n of (cos A, sin A); f = kB H^2 + sigma + k1 (div n)^2 + k2 (n . curl n)^2 +
   k3 |n x curl n|^2, where for a tangent unit field div n is the surface divergence,
   n . curl n = +-C(n, t) and |n x curl n|^2 = kappa_g^2 + C(n, n)^2 (C the second
   fundamental form, t = N x n, kappa_g the geodesic curvature of the director lines). */
static NMJet graph_density(const NMModuli *mod, double r, const NMJet p[2], NMJet R[2][2], NMJet ca, NMJet sa, const NMJet rA[2])
{
  const NMJet one  = nm_jet_const(1.0);
  const NMJet s2   = j_add(one, j_add(j_sqr(p[0]), j_sqr(p[1])));
  const NMJet s    = j_sqrt(s2);
  const NMJet v[2] = {ca, sa}, vp[2] = {j_scale(-1.0, sa), ca};
  const NMJet cv  = j_add(j_mul(p[0], ca), j_mul(p[1], sa));
  const NMJet pvp = j_add(j_mul(p[0], vp[0]), j_mul(p[1], vp[1]));
  const NMJet L2  = j_add(one, j_sqr(cv));
  const NMJet L   = j_sqrt(L2);
  NMJet       n[3], Dn[3][2], Ds[2], N[3], t[3];

  n[0] = j_div(ca, L);
  n[1] = j_div(sa, L);
  n[2] = j_div(cv, L);
  for (int j = 0; j < 2; j++) {
    const NMJet Dcv = j_add(j_add(j_mul(R[j][0], ca), j_mul(R[j][1], sa)), j_mul(pvp, rA[j]));
    const NMJet DL  = j_div(j_mul(cv, Dcv), L);
    for (int i = 0; i < 2; i++) Dn[i][j] = j_sub(j_div(j_mul(vp[i], rA[j]), L), j_div(j_mul(v[i], DL), L2));
    Dn[2][j] = j_sub(j_div(Dcv, L), j_div(j_mul(cv, DL), L2));
    Ds[j]    = j_div(j_add(j_mul(p[0], R[0][j]), j_mul(p[1], R[1][j])), s);
  }
  /* r div n = D_i n^i + n^i D_i sqrt(g) / sqrt(g) */
  const NMJet rdiv = j_add(j_add(Dn[0][0], Dn[1][1]), j_div(j_add(j_mul(n[0], Ds[0]), j_mul(n[1], Ds[1])), s));
  N[0]             = j_div(j_scale(-1.0, p[0]), s);
  N[1]             = j_div(j_scale(-1.0, p[1]), s);
  N[2]             = j_div(one, s);
  t[0]             = j_sub(j_mul(N[1], n[2]), j_mul(N[2], n[1]));
  t[1]             = j_sub(j_mul(N[2], n[0]), j_mul(N[0], n[2]));
  t[2]             = j_sub(j_mul(N[0], n[1]), j_mul(N[1], n[0]));
  /* r C(a, b) = R_ij a^i b^j / sqrt(g) on the coordinate components */
  const NMJet rCnn = j_div(j_add(j_add(j_mul(R[0][0], j_sqr(n[0])), j_scale(2.0, j_mul(R[0][1], j_mul(n[0], n[1])))), j_mul(R[1][1], j_sqr(n[1]))), s);
  const NMJet rCnt = j_div(j_add(j_add(j_mul(R[0][0], j_mul(n[0], t[0])), j_mul(R[0][1], j_add(j_mul(n[0], t[1]), j_mul(n[1], t[0])))), j_mul(R[1][1], j_mul(n[1], t[1]))), s);
  /* r kappa_g = (n^j D_j n) . t, with the three components of n */
  NMJet rkg = nm_jet_const(0.0);
  for (int k = 0; k < 3; k++) rkg = j_add(rkg, j_mul(j_add(j_mul(n[0], Dn[k][0]), j_mul(n[1], Dn[k][1])), t[k]));
  /* r H = g^ij R_ij / (2 sqrt(g)), g^ij = delta_ij - p_i p_j / (1 + |p|^2) */
  NMJet trace = nm_jet_const(0.0);
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) {
      NMJet gij = j_scale(-1.0, j_div(j_mul(p[i], p[j]), s2));
      if (i == j) gij = j_add(gij, one);
      trace = j_add(trace, j_mul(gij, R[i][j]));
    }
  const NMJet rH  = j_div(j_scale(0.5, trace), s);
  NMJet       r2f = nm_jet_const(mod->sigma * r * r);
  r2f             = j_add(r2f, j_scale(mod->kB, j_sqr(rH)));
  r2f             = j_add(r2f, j_scale(mod->k1, j_sqr(rdiv)));
  r2f             = j_add(r2f, j_scale(mod->k2, j_sqr(rCnt)));
  r2f             = j_add(r2f, j_scale(mod->k3, j_add(j_sqr(rkg), j_sqr(rCnn))));
  return j_mul(s, r2f);
}

/* r^2 f sqrt(g) (per unit t = ln r and theta) from the local fields: the planar angle of
   the director and its gradient from chi (the angle from the unit lift of e_r), then the
   graph's density. With e1 the unit lift of e_r and e2 = N x e1, the director at chi has
   the planar direction (X, Y), X = s cos(chi) - p_r p_t sin(chi), Y = (1 + p_r^2) sin(chi),
   s = sqrt(1 + |p|^2); the planar angle is A = theta + atan2(Y, X) and its gradient
   follows by the chain rule in (chi, p_r, p_t). */
static NMJet local_density(const NMModuli *mod, double r, const NMLocalFields *f)
{
  const NMJet one = nm_jet_const(1.0);
  const NMJet p1 = f->pr, p2 = f->pt;
  const NMJet s    = j_sqrt(j_add(one, j_add(j_sqr(p1), j_sqr(p2))));
  const NMJet s1sq = j_add(one, j_sqr(p1));
  const NMJet C = nm_jet_cos(f->chi, ORD), S = nm_jet_sin(f->chi, ORD);
  const NMJet p12  = j_mul(p1, p2);
  const NMJet Y    = j_mul(s1sq, S);
  const NMJet X    = j_sub(j_mul(s, C), j_mul(p12, S));
  const NMJet rho2 = j_add(j_sqr(X), j_sqr(Y));
  const NMJet rho  = j_sqrt(rho2);
  /* partial derivatives of X and Y in chi, p1, p2 */
  const NMJet Ychi = j_mul(s1sq, C), Yp1 = j_scale(2.0, j_mul(p1, S));
  const NMJet Xchi = j_scale(-1.0, j_add(j_mul(s, S), j_mul(p12, C)));
  const NMJet Xp1  = j_sub(j_div(j_mul(p1, C), s), j_mul(p2, S));
  const NMJet Xp2  = j_sub(j_div(j_mul(p2, C), s), j_mul(p1, S));
  const NMJet Achi = j_div(j_sub(j_mul(X, Ychi), j_mul(Y, Xchi)), rho2);
  const NMJet Ap1  = j_div(j_sub(j_mul(X, Yp1), j_mul(Y, Xp1)), rho2);
  const NMJet Ap2  = j_div(j_scale(-1.0, j_mul(Y, Xp2)), rho2);
  NMJet       p[2] = {p1, p2}, R[2][2], rA[2];

  rA[0]   = j_add(j_add(j_mul(Achi, f->Dr_chi), j_mul(Ap1, f->Dr_pr)), j_mul(Ap2, f->Dr_pt));
  rA[1]   = j_add(one, j_add(j_add(j_mul(Achi, f->Dt_chi), j_mul(Ap1, f->Dt_pr)), j_mul(Ap2, f->Dt_pt)));
  R[0][0] = f->Dr_pr;
  R[0][1] = R[1][0] = f->Dr_pt;
  R[1][1]           = j_add(f->Dt_pt, f->pr);
  return graph_density(mod, r, p, R, j_div(X, rho), j_div(Y, rho), rA);
}

double nm_density2d_axisymmetric(const NMModuli *mod, NMMetric met, const double u[NM_NARG], double grad[NM_NARG], double hess[NM_NARG * NM_NARG])
{
  const double  rx  = met.r / met.drdx; /* r d/dr = rx d/dx */
  const NMJet   phi = nm_jet_var(u[NM_ARG_PHI], NM_ARG_PHI);
  const NMJet   tp  = j_tan(phi);
  NMLocalFields f;

  memset(&f, 0, sizeof(f));
  f.pr          = tp;
  f.Dr_pr       = j_mul(j_scale(rx, nm_jet_var(u[NM_ARG_DPHI], NM_ARG_DPHI)), j_add(nm_jet_const(1.0), j_sqr(tp)));
  f.chi         = nm_jet_var(u[NM_ARG_PSI], NM_ARG_PSI);
  f.Dr_chi      = j_scale(rx, nm_jet_var(u[NM_ARG_DPSI], NM_ARG_DPSI));
  const NMJet g = j_scale(met.drdx / met.r, local_density(mod, met.r, &f));
  if (grad)
    for (int i = 0; i < NM_NARG; i++) grad[i] = g.g[i];
  if (hess)
    for (int i = 0; i < NM_NARG; i++)
      for (int j = 0; j < NM_NARG; j++) hess[i * NM_NARG + j] = g.h[nm_jet_hidx(i, j)];
  return g.v;
}

/* The local fields as affine functions of the amplitudes z of the perturbation at one
   theta: base + sum_k lin[.][k] z_k, in the order of NMLocalFields. */
#define NM_NLOCAL 9

static void mode_linear_map(int m, double theta, double lin[NM_NLOCAL][NM_MODE_NZ])
{
  const double c = cos(m * theta), s = sin(m * theta), dm = (double)m;
  /* U = c Uc + s Us and its t-derivatives; U_theta = m (c Us - s Uc); U_thetatheta = -m^2 U */
  double U[3][NM_MODE_NZ], Uth[2][NM_MODE_NZ], Uthth[NM_MODE_NZ], B[2][NM_MODE_NZ], Bth[NM_MODE_NZ];

  memset(U, 0, sizeof(U));
  memset(Uth, 0, sizeof(Uth));
  memset(Uthth, 0, sizeof(Uthth));
  memset(B, 0, sizeof(B));
  memset(Bth, 0, sizeof(Bth));
  for (int d = 0; d < 3; d++) {
    U[d][NM_MODE_UC + d] = c;
    U[d][NM_MODE_US + d] = s;
  }
  for (int d = 0; d < 2; d++) {
    Uth[d][NM_MODE_UC + d] = -dm * s;
    Uth[d][NM_MODE_US + d] = dm * c;
    B[d][NM_MODE_BC + d]   = c;
    B[d][NM_MODE_BS + d]   = s;
  }
  Uthth[NM_MODE_UC] = -dm * dm * c;
  Uthth[NM_MODE_US] = -dm * dm * s;
  Bth[NM_MODE_BC]   = -dm * s;
  Bth[NM_MODE_BS]   = dm * c;
  for (int k = 0; k < NM_MODE_NZ; k++) {
    lin[0][k] = U[0][k] + U[1][k];     /* p_r = h_r = U + U_t (h = r U) */
    lin[1][k] = Uth[0][k];             /* p_t = h_theta / r = U_theta */
    lin[2][k] = U[1][k] + U[2][k];     /* D_r p_r = U_t + U_tt */
    lin[3][k] = Uth[0][k] + Uth[1][k]; /* D_t p_r = U_theta + U_ttheta */
    lin[4][k] = Uth[1][k];             /* D_r p_t = U_ttheta */
    lin[5][k] = Uthth[k];              /* D_t p_t */
    lin[6][k] = B[0][k];               /* chi = psi + B */
    lin[7][k] = B[1][k];               /* D_r chi = psi_t + B_t */
    lin[8][k] = Bth[k];                /* D_t chi = B_theta */
  }
}

void nm_mode_hessian(const NMModuli *mod, double r, const double base[NM_NARG], int m, double K[NM_MODE_NZ * NM_MODE_NZ])
{
  /* the base state: phi, phi_t, psi, psi_t (t = ln r), as local fields */
  const double tp            = tan(base[NM_ARG_PHI]);
  double       f0[NM_NLOCAL] = {tp, 0.0, base[NM_ARG_DPHI] * (1.0 + tp * tp), 0.0, 0.0, 0.0, base[NM_ARG_PSI], base[NM_ARG_DPSI], 0.0};
  /* the amplitudes in pairs; the Hessian entries of two pairs from one 4-variable jet */
  const int    npairs = NM_MODE_NZ / 2;
  const int    ntheta = 2 * m + 2; /* exact for trigonometric polynomials of degree <= 2m + 1 */
  const double w      = 2.0 * M_PI / ntheta;

  memset(K, 0, sizeof(double) * NM_MODE_NZ * NM_MODE_NZ);
  for (int q = 0; q < ntheta; q++) {
    double lin[NM_NLOCAL][NM_MODE_NZ];
    mode_linear_map(m, 2.0 * M_PI * q / ntheta, lin);
    for (int a = 0; a < npairs; a++)
      for (int b = a + 1; b < npairs; b++) {
        const int     var[4] = {2 * a, 2 * a + 1, 2 * b, 2 * b + 1};
        NMJet         in[NM_NLOCAL];
        NMLocalFields f;
        for (int i = 0; i < NM_NLOCAL; i++) {
          in[i] = nm_jet_const(f0[i]);
          for (int j = 0; j < 4; j++) in[i].g[j] = lin[i][var[j]];
        }
        f.pr          = in[0];
        f.pt          = in[1];
        f.Dr_pr       = in[2];
        f.Dt_pr       = in[3];
        f.Dr_pt       = in[4];
        f.Dt_pt       = in[5];
        f.chi         = in[6];
        f.Dr_chi      = in[7];
        f.Dt_chi      = in[8];
        const NMJet g = local_density(mod, r, &f);
        for (int i = 0; i < 4; i++)
          for (int j = 0; j < 4; j++) {
            /* a pair's own entries come from every evaluation that holds it: take those of
               pair g from the evaluation with the lowest other pair (pair 1 for g = 0, else 0) */
            const int gi = i < 2 ? a : b, gj = j < 2 ? a : b;
            if (gi == gj && gi == a && !(a == 0 && b == 1)) continue;
            if (gi == gj && gi == b && a != 0) continue;
            K[var[i] * NM_MODE_NZ + var[j]] += w * g.h[nm_jet_hidx(i, j)];
          }
      }
  }
}

void nm_mode_core_hessian(const NMModuli *mod, double core_radius, int m, double C[4])
{
  /* The cap over r < Delta that minimizes the linearized bending kB/4 int (Lap h)^2 with
     h = w(r) cos(m theta) matched to w and w_r at Delta: w = A r^m + B r^(m+2). In
     U = w / r and U_t at Delta: beta = B Delta^(m+2) = Delta (U_t + (1 - m) U) / 2,
     alpha = A Delta^m = Delta U - beta. Its bending c_m kB (m + 1)/2 (U_t + (1 - m) U)^2
     and tension (sigma/2) int |grad h|^2 = (sigma c_m / 2)(m alpha^2 + 2 m alpha beta +
     (m^2 + 2m + 2)/(m + 2) beta^2), c_m = int cos^2(m theta) dtheta (2 pi at m = 0). */
  const double dm = (double)m, D = core_radius;
  const double cm = m == 0 ? 2.0 * M_PI : M_PI;
  const NMJet  U = nm_jet_var(0.0, 0), Ut = nm_jet_var(0.0, 1);
  const NMJet  g     = j_add(Ut, j_scale(1.0 - dm, U));
  const NMJet  beta  = j_scale(0.5 * D, g);
  const NMJet  alpha = j_sub(j_scale(D, U), beta);
  const NMJet  bend  = j_scale(cm * mod->kB * (dm + 1.0) / 2.0, j_sqr(g));
  NMJet        tens  = j_add(j_scale(dm, j_sqr(alpha)), j_scale(2.0 * dm, j_mul(alpha, beta)));
  tens               = j_add(tens, j_scale((dm * dm + 2.0 * dm + 2.0) / (dm + 2.0), j_sqr(beta)));
  const NMJet E      = j_add(bend, j_scale(0.5 * mod->sigma * cm, tens));
  C[0]               = E.h[nm_jet_hidx(0, 0)];
  C[1] = C[2] = E.h[nm_jet_hidx(0, 1)];
  C[3]        = E.h[nm_jet_hidx(1, 1)];
}

void nm_mode_core_intrinsic_hessian(double core_radius, int m, double K, double C[4])
{
  /* A core of fixed in-surface radius Delta: along a ray the in-surface distance is
     int_0^r sqrt(1 + h_r^2) dr', so the core's boundary is at r = Delta + rho(theta),
     rho = -(1/2) int_0^Delta h_r^2 dr to second order, and the annulus gains the ring
     between, K int (-rho / Delta) dtheta, K the flat state's r^2 f without tension at the
     core (the tension of the ring and of the cap cancel). With the cap of
     nm_mode_core_hessian, h_r = m A r^(m-1) + (m+2) B r^(m+1):
       int_0^Delta h_r^2 dr = (m^2 alpha^2/(2m-1) + 2m(m+2) alpha beta/(2m+1) + (m+2)^2 beta^2/(2m+3)) / Delta
     (the first two absent at m = 0). */
  const double dm = (double)m, D = core_radius;
  const double cm = m == 0 ? 2.0 * M_PI : M_PI;
  const NMJet  U = nm_jet_var(0.0, 0), Ut = nm_jet_var(0.0, 1);
  const NMJet  g     = j_add(Ut, j_scale(1.0 - dm, U));
  const NMJet  beta  = j_scale(0.5, g); /* beta / Delta */
  const NMJet  alpha = j_sub(U, beta);  /* alpha / Delta */
  NMJet        I     = j_scale((dm + 2.0) * (dm + 2.0) / (2.0 * dm + 3.0), j_sqr(beta));
  if (m > 0) {
    I = j_add(I, j_scale(dm * dm / (2.0 * dm - 1.0), j_sqr(alpha)));
    I = j_add(I, j_scale(2.0 * dm * (dm + 2.0) / (2.0 * dm + 1.0), j_mul(alpha, beta)));
  }
  /* K c_m / (2 Delta^2) * Delta^2 I */
  const NMJet E = j_scale(0.5 * K * cm, I);
  (void)D;
  C[0] = E.h[nm_jet_hidx(0, 0)];
  C[1] = C[2] = E.h[nm_jet_hidx(0, 1)];
  C[3]        = E.h[nm_jet_hidx(1, 1)];
}
