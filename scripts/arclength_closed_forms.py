#!/usr/bin/python3
"""Closed-form energies of prescribed overhanging meridians in the arclength gauge (issue 16).

    /usr/bin/python3 scripts/arclength_closed_forms.py --n N      # JSON, phi at x_j = j/N
    /usr/bin/python3 scripts/arclength_closed_forms.py --selftest # exits 1 on a failed check

Reference values for the C implementation of docs/model.md "The arclength gauge (issue 16)".
Cases: (R, Delta) in {(1.5, 0.1), (1.2, 0.05), (3, 0.25)} times a uniform psi in
{0, pi/4, pi/2}, moduli kB, sigma, k1, k2, k3 = 1, 0.3, 0.7, 0.4, 0.9. Each JSON case has
name, moduli, core_radius, psi, R, T, max_abs_phi_deg, annulus_energy (2 pi int_0^T g dtau),
core_energy (F_core(phi(0))), energy (their sum), phi_nodes (phi at x_j = j/N), and for
checking annulus_terms (bending, tension, splay, twist, bend = both k3 terms), apex_height
(the top pole above the edge plane, R (1 - cos theta1)), r_nodes and z_nodes at the same x_j.

Nothing here comes from nemamorph's C code or from scripts/arclength_reference.py: the
values are closed forms derived by hand below; scipy.integrate.quad of the model's
integrand is only the selftest's cross-check.

The model (docs/model.md). Meridian with tangent angle phi (dr/ds = cos phi, dz/ds = sin phi;
negative phi = apex up), conformal coordinate tau (dtau = ds / r) on [0, T], core r = Delta
at tau = 0, edge r = 1, z = 0 at tau = T, director phase psi:

    F = 2 pi int_0^T g dtau + F_core(phi(0)),
    g = kB (p + s)^2/4 + sigma r^2 + k1 (c C - S q)^2 + k2 S^2 C^2 (p - s)^2
        + k3 ((C q + c S)^2 + (p C^2 + s S^2)^2),
    F_core = 2 pi kB (1 - cos phi0) + 2 pi sigma Delta^2 / (1 + cos phi0),

p = dphi/dtau, q = dpsi/dtau, c, s = cos, sin phi, C, S = cos, sin psi.

The shape. A sphere of radius R > 1, theta the polar angle from its top pole. The membrane
is the zone theta0 <= theta <= theta1 with

    R sin theta0 = Delta  (theta0 < pi/2, the core circle near the top pole),
    R sin theta1 = 1      (theta1 > pi/2, the edge below the equator r = R),

so cos theta0 = +sqrt(1 - Delta^2/R^2) =: c0 and cos theta1 = -sqrt(1 - 1/R^2) =: c1.
Walking outward from the core, r = R sin theta, z = R (cos theta - c1) (z = 0 at the edge,
the top above it: apex up), ds = R dtheta, dr/ds = cos theta, dz/ds = -sin theta, hence

    phi = -theta,  |phi| runs from theta0 to theta1 > pi/2 (the overhang), max |phi| = theta1.

The conformal coordinate: dtau = ds / r = dtheta / sin theta, so tau = ln tan(theta/2) + const,

    T = ln tan(theta1/2) - ln tan(theta0/2).
    tan(theta1/2) = (1 - c1)/sin theta1 = R + sqrt(R^2 - 1)                -> ln = acosh(R),
    tan(theta0/2) = sin theta0/(1 + c0) = Delta / (R + sqrt(R^2 - Delta^2)) -> ln = -acosh(R/Delta),
    T = acosh(R) + acosh(R / Delta).

With x = tau / T in [0, 1] and a = tan(theta0/2):

    theta(x) = 2 atan(a exp(T x)),  phi(x) = -theta(x),
    r(x) = R sin theta(x),  z(x) = R (cos theta(x) - c1);  r(0) = Delta, r(1) = 1, z(1) = 0.

(Check of the gauge: dtheta/dtau = 2 a e^tau / (1 + a^2 e^(2 tau)) = sin theta, so
dr/dtau = R cos theta sin theta = r cos phi, the model's r(tau) = Delta exp(int cos phi).)

The integrand on the sphere, term by term. p = dphi/dtau = -sin theta, s = sin phi = -sin theta,
c = cos theta, psi uniform so q = 0. Then p + s = -2 sin theta, p - s = 0, and
p C^2 + s S^2 = -sin theta:

    bending  kB (p + s)^2/4          = kB sin^2 theta
    tension  sigma r^2               = sigma R^2 sin^2 theta
    splay    k1 (c C - S q)^2        = k1 C^2 cos^2 theta
    twist    k2 S^2 C^2 (p - s)^2    = 0                      (the sphere is umbilic)
    bend     k3 (C q + c S)^2        = k3 S^2 cos^2 theta
             k3 (p C^2 + s S^2)^2    = k3 sin^2 theta

Per dtau = dtheta / sin theta the two kinds of integrand have the antiderivatives

    int sin^2 theta dtau = int sin theta dtheta = -cos theta,
    int cos^2 theta dtau = int (1/sin theta - sin theta) dtheta = ln tan(theta/2) + cos theta,

so over [theta0, theta1], with the band b = c0 - c1 = sqrt(1 - Delta^2/R^2) + sqrt(1 - 1/R^2):

    int_0^T sin^2 theta dtau = b,      int_0^T cos^2 theta dtau = T - b,

    annulus energy = 2 pi [ (kB + sigma R^2 + k3) b + (k1 C^2 + k3 S^2) (T - b) ].

(The bending part is kB H^2 times the zone's area 2 pi R^2 b with H = 1/R; the tension part
sigma times that area: the textbook facts the selftest also checks.) The core: phi0 = -theta0,
the cap of radius Delta / |sin phi0| = R, i.e. the top of the same sphere, area
2 pi R^2 (1 - c0) = 2 pi Delta^2 / (1 + c0):

    core energy = 2 pi kB (1 - c0) + 2 pi sigma Delta^2 / (1 + c0).

Cross-checks in --selftest (all by scipy.integrate.quad, none used for the values):
  (a) 2 pi T int_0^1 g dx with phi(x) as the JSON nodes are sampled and p = phi_x / T by a
      complex-step derivative of that phi(x) (no hand derivative), r from r(x);
  (b) int of the geometric density (model.md: kappa_1 = kappa_2 = -1/R, splay C cos(theta)/r,
      bend S cos(theta)/r and 1/R) times dA = 2 pi R^2 sin theta dtheta over [theta0, theta1];
  (c) the core as the zone [0, theta0] of the sphere, (kB / R^2 + sigma) 2 pi R^2 sin theta;
  (d) T from the edge constraint T = ln(1/Delta) / int_0^1 cos phi dx, and from ln tan;
  (e) r(x) = Delta exp(T int_0^x cos phi) and z(x) = -T int_x^1 r sin phi at interior x,
      r(0) = Delta, r(1) = 1, z(1) = 0, max |phi| > 90 deg and = theta1 on a fine grid;
  (f) bending and area of core + annulus = those of the whole cap [0, theta1].
"""
import argparse
import json
import math
import sys

import numpy as np
from scipy.integrate import quad

MODULI = dict(kB=1.0, sigma=0.3, k1=0.7, k2=0.4, k3=0.9)
GEOMETRIES = ((1.5, 0.1), (1.2, 0.05), (3.0, 0.25))  # (R, Delta)
PHASES = (("0", 0.0), ("pi/4", math.pi / 4), ("pi/2", math.pi / 2))
RTOL = 1e-10


# --- the closed forms ----------------------------------------------------------------------


class Zone:
    """The zone theta0 <= theta <= theta1 of the sphere of radius R: core r = Delta, edge r = 1."""

    def __init__(self, R, Delta):
        if not (R > 1 and 0 < Delta < 1):
            raise ValueError("need R > 1 and 0 < Delta < 1, got R %r Delta %r" % (R, Delta))
        self.R, self.Delta = R, Delta
        self.c0 = math.sqrt(1 - (Delta / R) ** 2)  # cos theta0
        self.c1 = -math.sqrt(1 - 1 / R ** 2)  # cos theta1 (below the equator)
        self.theta0 = math.asin(Delta / R)
        self.theta1 = math.pi - math.asin(1 / R)
        self.a = Delta / (R + math.sqrt(R * R - Delta * Delta))  # tan(theta0 / 2)
        self.T = math.acosh(R) + math.acosh(R / Delta)
        self.band = self.c0 - self.c1  # int_0^T sin^2 theta dtau

    def theta(self, x):
        return 2 * np.arctan(self.a * np.exp(self.T * x))

    def phi(self, x):
        return -self.theta(x)

    def r(self, x):
        return self.R * np.sin(self.theta(x))

    def z(self, x):
        return self.R * (np.cos(self.theta(x)) - self.c1)

    def apex_height(self):
        """The top pole above the edge plane: R (1 - c1)."""
        return self.R * (1 - self.c1)


def annulus_terms(zone, psi, m):
    """2 pi int_0^T (each term of g) dtau, from the antiderivatives in the docstring."""
    C2, S2 = math.cos(psi) ** 2, math.sin(psi) ** 2
    b, cos2 = zone.band, zone.T - zone.band
    two_pi = 2 * math.pi
    return dict(bending=two_pi * m["kB"] * b, tension=two_pi * m["sigma"] * zone.R ** 2 * b,
                splay=two_pi * m["k1"] * C2 * cos2, twist=0.0,
                bend=two_pi * m["k3"] * (S2 * cos2 + b))


def core_energy(zone, m):
    return 2 * math.pi * m["kB"] * (1 - zone.c0) + 2 * math.pi * m["sigma"] * zone.Delta ** 2 / (1 + zone.c0)


def cases():
    for R, Delta in GEOMETRIES:
        for label, psi in PHASES:
            yield "sphere_R%g_Delta%g_psi%s" % (R, Delta, label), Zone(R, Delta), psi


def case_json(name, zone, psi, n):
    terms = annulus_terms(zone, psi, MODULI)
    ann, core = sum(terms.values()), core_energy(zone, MODULI)
    x = np.arange(n + 1) / n
    return dict(name=name, moduli=dict(MODULI), core_radius=zone.Delta, psi=psi, R=zone.R, T=zone.T,
                max_abs_phi_deg=math.degrees(zone.theta1), annulus_energy=ann, core_energy=core,
                energy=ann + core, annulus_terms=terms, apex_height=zone.apex_height(),
                phi_nodes=[float(v) for v in zone.phi(x)], r_nodes=[float(v) for v in zone.r(x)],
                z_nodes=[float(v) for v in zone.z(x)])


# --- the independent quadratures (selftest only) -----------------------------------------


def g_model(phi, p, psi, q, r2, m):
    """docs/model.md's g, written out again term by term."""
    c, s, C, S = math.cos(phi), math.sin(phi), math.cos(psi), math.sin(psi)
    return (m["kB"] * (p + s) ** 2 / 4 + m["sigma"] * r2 + m["k1"] * (c * C - S * q) ** 2
            + m["k2"] * S * S * C * C * (p - s) ** 2 + m["k3"] * ((C * q + c * S) ** 2 + (p * C * C + s * S * S) ** 2))


def phi_x_complex_step(zone, x, h=1e-30):
    return float(np.imag(zone.phi(complex(x, h)))) / h


def quad_annulus_in_x(zone, psi, m):
    """(a): 2 pi T int_0^1 g dx, p = phi_x / T by a complex step of phi(x), q = 0."""
    def integrand(x):
        p = phi_x_complex_step(zone, x) / zone.T
        return zone.T * g_model(float(zone.phi(x)), p, psi, 0.0, float(zone.r(x)) ** 2, m)
    return 2 * math.pi * quad(integrand, 0.0, 1.0, epsabs=0, epsrel=1e-13, limit=200)[0]


def quad_annulus_in_theta(zone, psi, m):
    """(b): the geometric density of model.md on the sphere times dA = 2 pi R^2 sin theta dtheta."""
    R, C, S = zone.R, math.cos(psi), math.sin(psi)
    k = -1.0 / R  # both principal curvatures (dphi/ds and sin(phi)/r with phi = -theta)

    def density(th):
        cos_over_r = math.cos(th) / (R * math.sin(th))  # cos(phi)/r
        f = (m["kB"] * (k + k) ** 2 / 4 + m["sigma"] + m["k1"] * (C * cos_over_r) ** 2
             + m["k2"] * (S * C * (k - k)) ** 2 + m["k3"] * ((S * cos_over_r) ** 2 + (k * C * C + k * S * S) ** 2))
        return 2 * math.pi * R * R * math.sin(th) * f
    return quad(density, zone.theta0, zone.theta1, epsabs=0, epsrel=1e-13, limit=200)[0]


def quad_cap(zone, m, th_end):
    """(c), (f): bending + tension of the sphere's cap [0, th_end] (H = 1/R, dA = 2 pi R^2 sin)."""
    R = zone.R
    return quad(lambda th: 2 * math.pi * R * R * math.sin(th) * (m["kB"] / R ** 2 + m["sigma"]), 0.0, th_end,
                epsabs=0, epsrel=1e-13)[0]


def quad_x(f, lo, hi):
    return quad(f, lo, hi, epsabs=1e-15, epsrel=1e-13, limit=200)[0]


def selftest():
    ok = True

    def check(good, text):
        nonlocal ok
        ok &= bool(good)
        print("%s: %s" % ("ok" if good else "FAIL", text))

    def close(a, b, tol=RTOL):
        return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)

    m = MODULI
    for name, zone, psi in cases():
        print("%s (theta0 %.6f, theta1 %.6f deg, T %.15f)" % (name, math.degrees(zone.theta0), math.degrees(zone.theta1), zone.T))
        ann = sum(annulus_terms(zone, psi, m).values())
        qa, qb = quad_annulus_in_x(zone, psi, m), quad_annulus_in_theta(zone, psi, m)
        check(close(ann, qa) and close(ann, qb), "annulus closed form %.15f, quad over x %.15f, over theta %.15f (rel %.1e, %.1e)"
              % (ann, qa, qb, abs(ann - qa) / ann, abs(ann - qb) / ann))
        core, qc = core_energy(zone, m), quad_cap(zone, m, zone.theta0)
        check(close(core, qc), "core closed form %.15f, the sphere's cap [0, theta0] by quad %.15f" % (core, qc))
        terms = annulus_terms(zone, psi, m)
        whole = quad_cap(zone, m, zone.theta1)
        check(close(core + terms["bending"] + terms["tension"], whole),
              "bending + tension of core + annulus %.15f = whole cap [0, theta1] %.15f" % (core + terms["bending"] + terms["tension"], whole))
        T_ln = math.log(math.tan(zone.theta1 / 2)) - math.log(math.tan(zone.theta0 / 2))
        T_con = math.log(1 / zone.Delta) / quad_x(lambda x: math.cos(zone.phi(x)), 0.0, 1.0)
        check(close(zone.T, T_ln) and close(zone.T, T_con), "T %.15f, ln tan %.15f, edge constraint %.15f" % (zone.T, T_ln, T_con))
        ends = (abs(zone.r(0.0) - zone.Delta) <= 1e-14, abs(zone.r(1.0) - 1) <= 1e-14, abs(zone.z(1.0)) <= 1e-14)
        check(all(ends), "r(0) - Delta %.1e, r(1) - 1 %.1e, z(1) %.1e" % (zone.r(0.0) - zone.Delta, zone.r(1.0) - 1, zone.z(1.0)))
        worst = 0.0
        for x in (0.1, 0.37, 0.5, 0.81, 0.97):
            r_int = zone.Delta * math.exp(zone.T * quad_x(lambda t: math.cos(zone.phi(t)), 0.0, x))
            z_int = -zone.T * quad_x(lambda t: float(zone.r(t)) * math.sin(zone.phi(t)), x, 1.0)
            worst = max(worst, abs(r_int - zone.r(x)) / zone.r(x), abs(z_int - zone.z(x)) / max(zone.R, abs(zone.z(x))))
        check(worst <= RTOL, "r(x), z(x) against Delta exp(T int cos phi), -T int r sin phi: worst rel %.1e" % worst)
        xf = np.linspace(0, 1, 20001)
        amax = math.degrees(np.abs(zone.phi(xf)).max())
        check(amax > 90 and abs(amax - math.degrees(zone.theta1)) <= 1e-9 and zone.r(xf).max() > 1,
              "overhang: max |phi| %.10f deg (theta1 %.10f), widest r %.6f > 1" % (amax, math.degrees(zone.theta1), zone.r(xf).max()))
    print("selftest: %s" % ("all passed" if ok else "FAILED"))
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description="Closed-form energies of prescribed overhanging meridians (spherical zones over "
                                 "their equator) in the arclength gauge; JSON on stdout.")
    ap.add_argument("--n", type=int, default=16, help="phi_nodes at x_j = j/N, j = 0..N (default 16)")
    ap.add_argument("--selftest", action="store_true", help="check the closed forms against quadrature; exit 1 on failure")
    args = ap.parse_args()
    if args.selftest:
        return selftest()
    if args.n < 1:
        ap.error("--n must be a positive integer, got %d" % args.n)
    print(json.dumps(dict(cases=[case_json(name, zone, psi, args.n) for name, zone, psi in cases()]), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
