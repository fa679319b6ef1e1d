#!/usr/bin/python3
"""An independent reference solver of the continuum problem in the arclength gauge
(issue 16; docs/model.md "The arclength gauge (issue 16)", docs/validation.md "An
arclength reference (issue 16)").

    /usr/bin/python3 scripts/arclength_reference.py fig2c|fig3d|fig4c-text|fig4e [--json] [--modes 16,24,...]
    /usr/bin/python3 scripts/arclength_reference.py selftest [--json]

Nothing here comes from nemamorph's C code. The generic tools (the second-order jets, the
Gauss-Legendre rule, Chebyshev evaluation and the Newton iteration) are imported from
scripts/spectral_reference.py; the gauge, the density, the constraint and the observables
are written here from docs/model.md's arclength section.

The problem. The meridian is parametrized by the conformal coordinate tau, dtau = ds / r
(s the arclength), on [0, T] with the core r = Delta at tau = 0 and the edge r = 1 at
tau = T; on the flat disc tau = ln(r / Delta). With phi the tangent angle
(dr/ds = cos phi, dz/ds = sin phi: the Monge phi = atan(zeta_r) where |phi| < pi/2),

    dr/dtau = r cos phi,   r(tau) = Delta exp(int_0^tau cos phi),
    F = 2 pi int_0^T g dtau + F_core(phi(0)),
    g = kB (p + s)^2/4 + sigma r^2 + k1 (c C - S q)^2 + k2 S^2 C^2 (p - s)^2
        + k3 ((C q + c S)^2 + (p C^2 + s S^2)^2),

p = dphi/dtau, q = dpsi/dtau, c, s = cos, sin phi, C, S = cos, sin psi: model.md's
integrand times r^2 (dA = 2 pi r ds = 2 pi r^2 dtau). No 1/cos phi: phi is unbounded.
The unknowns are phi(x), psi(x) on x = tau / T in [0, 1], polynomials of degree N held by
their values at the N + 1 Chebyshev-Gauss-Lobatto points (node 0 the core, node N the
edge). The edge constraint r(T) = 1, i.e. T int_0^1 cos phi dx = ln(1/Delta), is
eliminated exactly: T = ln(1/Delta) / int_0^1 cos phi dx (a smooth function of the
nodal values where the integral is positive; F = +inf elsewhere). The integrals use an
M-point Gauss rule, M = 3 N + 24; the running integral in r is that of the degree M - 1
Legendre interpolant of cos phi at the Gauss points. The energy of the free nodal values
is differentiated exactly by jets over all nodal unknowns (dense: the Hessian is
non-local through T and r), and minimized by Newton's method (spectral_reference.newton).

Outputs: F, the largest |phi| (degrees), T, the apex height (z(1) = 0, the cap's
Delta tan(phi0/2) included), the neck (the smallest interior local minimum of r(s), if
any), the widest radius, psi range, whether the meridian crosses itself, and the lowest
eigenvalue of the reduced Hessian (T eliminated; nodal coordinates: only its sign
means something).
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from spectral_reference import FreeNodes, Jet, cheb_eval, cos, gauss_legendre, newton, recip, sin, sq  # noqa: E402


def exp(x):
    if isinstance(x, Jet):
        e = np.exp(x.v)
        return x.chain(e, e, e)
    return np.exp(x)


def lin(A, x):
    """A @ x along the point axis, for a jet or an array."""
    if isinstance(x, Jet):
        return Jet(A @ x.v, x.g @ A.T, x.h @ A.T)
    return A @ x


# --- the model in the conformal gauge (docs/model.md, "The arclength gauge") -----------


def density(phi, p, psi, q, r2, m):
    """g per unit tau (the integrand of F / (2 pi)), r^2 times model.md's integrand."""
    c, s = cos(phi), sin(phi)
    C, S = cos(psi), sin(psi)
    return (m["kB"] / 4.0) * sq(p + s) + m["sigma"] * r2 + m["k1"] * sq(c * C - S * q) \
        + m["k2"] * sq(S) * sq(C) * sq(p - s) + m["k3"] * (sq(C * q + c * S) + sq(p * sq(C) + s * sq(S)))


def core_energy(phi0, m):
    """The spherical cap over the core meeting the membrane with tangent angle phi0,
    |phi0| < pi: radius R = Delta / |sin phi0|, area 2 pi R^2 (1 - cos phi0), H = 1/R."""
    return 2 * math.pi * m["kB"] * (1 - cos(phi0)) + 2 * math.pi * m["sigma"] * m["Delta"] ** 2 * recip(1 + cos(phi0))


# --- the discretization -----------------------------------------------------------------


def running_integral_matrix(xi_eval, xi, w):
    """Q with (Q f)_p = int_{xi_eval_p}^{1} f dxi / 2 for f sampled at the Gauss points xi
    (weights w): the integral of f's Legendre interpolant of degree len(xi) - 1, which is
    int_0^x f dx' with x = (1 - xi)/2."""
    M = len(xi)
    L = np.polynomial.legendre
    coef = ((2 * np.arange(M) + 1) / 2.0)[:, None] * (L.legvander(xi, M - 1).T * w[None, :])
    anti = L.legint(coef, lbnd=-1, axis=0)
    at = L.legvander(np.asarray(xi_eval, dtype=float), M)
    return 0.5 * (L.legvander(np.array([1.0]), M) @ anti - at @ anti)


class Disc:
    """CGL nodes in x in [0, 1] (x_0 = 0 the core, x_N = 1 the edge) and an M-point Gauss rule."""

    def __init__(self, N, M=None):
        self.N = N
        self.M = 3 * N + 24 if M is None else M
        j = np.arange(N + 1)
        self.xin = np.cos(np.pi * j / N)
        self.xn = 0.5 * (1 - self.xin)
        jk = np.outer(j, j) % (2 * N)
        half = np.ones(N + 1)
        half[0] = half[N] = 0.5
        self.C = (2.0 / N) * np.cos(np.pi * jk / N) * half[None, :] * half[:, None]
        xi, wq = gauss_legendre(self.M)
        self.xi, self.wxi = xi, wq
        self.xq = 0.5 * (1 - xi)
        self.wq = 0.5 * wq
        T, dT = cheb_eval(xi, N)
        self.I = T @ self.C
        self.D = -2.0 * (dT @ self.C)
        self.Q = running_integral_matrix(xi, xi, wq)
        self.core, self.edge = 0, N

    def at(self, x, values):
        """The polynomial with nodal values `values` at the points x of [0, 1]."""
        T, _ = cheb_eval(1 - 2 * np.asarray(x, dtype=float), self.N)
        return T @ (self.C @ values)


class Problem(FreeNodes):
    """The discrete energy of one scene as a function of the free nodal values."""

    def __init__(self, disc, m, psi_mode, edge_angle=None, edge_phase=None, phase=0.0):
        self.d, self.m = disc, m
        psi_free = psi_mode == "field"
        phi_fixed = {} if edge_angle is None else {disc.edge: edge_angle}
        psi_fixed = {disc.edge: edge_phase} if (psi_free and edge_phase is not None) else {}
        self.set_free(disc.N + 1, psi_free, phi_fixed, psi_fixed, 0.0 if psi_mode == "zero" else phase)
        self.L0 = math.log(1.0 / m["Delta"])

    def _seed(self, A, Phi, Psi, which):
        """The jet of A @ field over all free unknowns."""
        K, n1 = self.nfree, self.d.N + 1
        E = np.zeros((n1, K))
        idx = self.phi_idx if which == 0 else self.psi_idx
        off = 0 if which == 0 else len(self.phi_idx)
        for k, i in enumerate(idx):
            E[i, off + k] = 1.0
        f = Phi if which == 0 else Psi
        v = A @ f
        return Jet(v, (A @ E).T, np.zeros((K, K) + v.shape))

    def evaluate(self, u, order=2):
        """Energy, gradient and Hessian in the free unknowns (order 0: energy only)."""
        d, m = self.d, self.m
        Phi, Psi = self.fields(u)
        if abs(Phi[d.core]) >= math.pi or float(d.wq @ np.cos(d.I @ Phi)) <= 0:
            return math.inf, None, None
        e0 = np.zeros((1, d.N + 1))
        e0[0, d.core] = 1.0
        if order == 0:
            ph, phx, phi0 = d.I @ Phi, d.D @ Phi, Phi[d.core]
            ps, psx = d.I @ Psi, d.D @ Psi
        else:
            ph, phx, phi0 = self._seed(d.I, Phi, Psi, 0), self._seed(d.D, Phi, Psi, 0), self._seed(e0, Phi, Psi, 0)
            if self.psi_free:
                ps, psx = self._seed(d.I, Phi, Psi, 1), self._seed(d.D, Phi, Psi, 1)
            else:
                ps, psx = d.I @ Psi, d.D @ Psi
        c = cos(ph)
        T = self.L0 * recip(lin(d.wq[None, :], c))  # the edge constraint r(T) = 1, eliminated
        r2 = m["Delta"] ** 2 * exp(2.0 * (T * lin(d.Q, c)))
        rT = recip(T)
        g = density(ph, phx * rT, ps, psx * rT, r2, m)
        E = 2 * math.pi * (T * lin(d.wq[None, :], g)) + core_energy(phi0, m)
        if order == 0:
            return float(np.asarray(E).ravel()[0]), None, None
        return float(E.v[0]), E.g[:, 0].copy(), 0.5 * (E.h[:, :, 0] + E.h[:, :, 0].T)

    def observables(self, u, nfine=4001):
        d, m = self.d, self.m
        Phi, Psi = self.fields(u)
        E = self.evaluate(u, order=0)[0]
        ph = d.I @ Phi
        T = self.L0 / float(d.wq @ np.cos(ph))
        xf = np.linspace(0.0, 1.0, nfine)
        Qf = running_integral_matrix(1 - 2 * xf, d.xi, d.wxi)
        rf = m["Delta"] * np.exp(T * (Qf @ np.cos(ph)))
        rq = m["Delta"] * np.exp(T * (d.Q @ np.cos(ph)))
        zint = T * (Qf @ (rq * np.sin(ph)))  # int_0^x r sin phi dtau
        zf = zint - zint[-1]  # z(edge) = 0
        phi0 = float(Phi[d.core])
        apex = float(zf[0] - m["Delta"] * math.tan(phi0 / 2))
        phif = d.at(xf, Phi)
        psif = d.at(xf, Psi)
        imin = [i for i in range(1, nfine - 1) if rf[i] < rf[i - 1] and rf[i] <= rf[i + 1]]
        neck = min((rf[i] for i in imin), default=None)
        return dict(energy=E, T=T, edge_radius=float(rf[-1]), apex_height=apex, phi_center=phi0,
                    phi_edge=float(Phi[d.edge]), max_angle_deg=float(np.degrees(np.abs(phif).max())),
                    max_angle_signed_deg=float(np.degrees(phif[np.abs(phif).argmax()])),
                    overhang=bool(np.abs(phif).max() > math.pi / 2), neck_radius=None if neck is None else float(neck),
                    max_radius=float(rf.max()), psi_center=float(Psi[d.core]), psi_edge=float(Psi[d.edge]),
                    psi_min=float(psif.min()), psi_max=float(psif.max()),
                    self_intersecting=meridian_crosses(rf[::5], zf[::5]))


def meridian_crosses(r, z):
    """Whether the polyline (r, z) crosses itself (non-adjacent segments intersect)."""
    P = np.stack([r, z], axis=1)
    a, b = P[:-1], P[1:]
    n = len(a)

    def orient(p, q, s):
        return np.sign((q[..., 0] - p[..., 0]) * (s[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (s[..., 0] - p[..., 0]))

    A, B = a[:, None, :], b[:, None, :]
    Cc, Dd = a[None, :, :], b[None, :, :]
    hit = (orient(A, B, Cc) * orient(A, B, Dd) < 0) & (orient(Cc, Dd, A) * orient(Cc, Dd, B) < 0)
    i, j = np.triu_indices(n, k=2)
    return bool(hit[i, j].any())


# --- scenes -------------------------------------------------------------------------------

SCENES = {
    # options/*.opts; all kB = sigma = 0.1, Delta = 0.01
    "fig2c": dict(k1=0.5, k2=0.1, k3=0.4, slope=None, psi="zero", edge_phase=None,
                  starts=["cone"], modes="16,24,32,48,64", what="conical aster, free slope, free edge phase"),
    "fig3d": dict(k1=0.6666666666666667, k2=0.3333333333333333, k3=0.0, slope=0.0, psi="field", edge_phase=0.0,
                  starts=["bulb", "dome"], modes="16,24,32,40,48",
                  what="domed aster-to-vortex mode, slope clamped to 0, edge phase fixed to 0"),
    "fig4c-text": dict(k1=0.6666666666666667, k2=1.0, k3=0.0, slope=0.0, psi="field", edge_phase=0.0,
                       starts=["bulb", "dome"], modes="16,24,32,40,48",
                       what="Fig. 4c as the main text describes it: the domed mode at k2 = 1, slope clamped to 0, edge phase fixed to 0"),
    "fig4e": dict(k1=0.6666666666666667, k2=0.3333333333333333, k3=0.0, slope=1.0, psi="field", edge_phase=0.0,
                  starts=["inverted_bulb", "inverted_dome", "bulb_down", "dome_down"], modes="16,24,32,40,48",
                  what="inverted domed mode, slope clamped to 1, edge phase fixed to 0"),
}


def start_fields(disc, kind, edge_angle):
    x = disc.xn
    ea = 0.0 if edge_angle is None else edge_angle
    psi = 0.8 * np.sqrt(np.sin(np.pi * x)) * (1 - x)  # spiral inside, aster at both ends
    if kind == "cone":
        return -np.ones_like(x), np.zeros_like(x)
    if kind == "bulb":  # apex up, tangent angle beyond -pi/2 near the edge: an overhang
        return -2.0 * np.sin(np.pi * x) * x + ea * x, psi
    if kind == "dome":  # apex up, steep near the edge, no overhang
        return -1.3 * np.sin(np.pi * x) * x + ea * x, psi
    if kind == "inverted_bulb":  # apex up, overhang, the slope changes sign near the edge
        return -2.0 * np.sin(np.pi * x) + ea * x, psi
    if kind == "inverted_dome":
        return -1.2 * np.sin(np.pi * x) + ea * x, psi
    if kind == "bulb_down":  # apex down, overhang
        return 2.0 * np.sin(np.pi * x) * x + ea * x, psi
    if kind == "dome_down":
        return 1.3 * np.sin(np.pi * x) * x + ea * x, psi
    raise ValueError(kind)


def scene_params(name):
    sc = SCENES[name]
    return sc, dict(kB=0.1, sigma=0.1, k1=sc["k1"], k2=sc["k2"], k3=sc["k3"], Delta=0.01)


def solve_branch(name, start, modes):
    sc, m = scene_params(name)
    edge_angle = None if sc["slope"] is None else math.atan(sc["slope"])
    rows, prev = [], None
    for N in modes:
        disc = Disc(N)
        prob = Problem(disc, m, sc["psi"], edge_angle, sc["edge_phase"])
        if prev is None:
            Phi, Psi = start_fields(disc, start, edge_angle)
        else:
            pd, pu = prev
            Phi0, Psi0 = pd.fields(pu)
            Phi, Psi = pd.d.at(disc.xn, Phi0), pd.d.at(disc.xn, Psi0)
        try:
            u, info = newton(prob, prob.pack(Phi, Psi))
        except SystemExit as e:
            return dict(start=start, failed=str(e), table=rows)
        obs = prob.observables(u)
        obs.update(info, N=N, M=disc.M)
        if sc["psi"] == "zero":  # the aster with psi free: still a minimum?
            full = Problem(disc, m, "field", edge_angle, sc["edge_phase"])
            Phi_, Psi_ = prob.fields(u)
            obs["lambda_min_psi_free"] = float(np.linalg.eigvalsh(full.evaluate(full.pack(Phi_, Psi_))[2])[0])
        rows.append(obs)
        prev = (prob, u)
    return dict(start=start, table=rows, final=rows[-1])


def solve_scene(name, modes, starts=None):
    sc, m = scene_params(name)
    branches = [solve_branch(name, s, modes) for s in (starts or sc["starts"])]
    return dict(scene=name, description=sc["what"], parameters=m, slope=sc["slope"], edge_phase=sc["edge_phase"],
                psi_mode=sc["psi"], branches=branches, final=branches[0].get("final"))


# --- self-test: derivatives and closed forms of overhanging shapes ----------------------


def sphere_beyond_equator(theta1, psi, m, N):
    """A sphere of radius R0 = 1/sin(theta1) from the core (polar angle theta0,
    R0 sin theta0 = Delta) over its equator to the edge at polar angle theta1 > pi/2,
    uniform phase psi; phi = -theta (apex up). Returns (script F, closed form F, script
    observables, closed-form apex and max angle)."""
    R0 = 1.0 / math.sin(theta1)
    th0 = math.asin(m["Delta"] / R0)
    tau = lambda th: math.log(math.tan(th / 2))  # noqa: E731   dtau = dtheta / sin(theta)
    T = tau(theta1) - tau(th0)
    disc = Disc(N)
    prob = Problem(disc, m, "prescribed", None, None, phase=psi)
    th = 2 * np.arctan(math.tan(th0 / 2) * np.exp(T * disc.xn))
    u = prob.pack(-th, np.full(disc.N + 1, psi))
    E = prob.evaluate(u, order=0)[0]
    C2, S2 = math.cos(psi) ** 2, math.sin(psi) ** 2
    # by hand: H = 1/R0, K = 1/R0^2 (umbilic: T = 0, normal curvature 1/R0), psi_s = 0,
    # r S = cos(phi) cos(psi), r^2 B^2 = cos^2 phi sin^2 psi + r^2/R0^2, dA = 2 pi R0^2 sin(theta) dtheta;
    # int cos^2(theta)/sin(theta) dtheta = ln tan(theta/2) + cos(theta)
    band = math.cos(th0) - math.cos(theta1)
    frank = (tau(theta1) + math.cos(theta1)) - (tau(th0) + math.cos(th0))
    want = 2 * math.pi * ((m["kB"] + m["k3"]) * band + m["sigma"] * R0 ** 2 * band + (m["k1"] * C2 + m["k3"] * S2) * frank) \
        + float(core_energy(-th0, m))
    obs = prob.observables(u)
    return E, want, obs, R0 * (1 - math.cos(theta1)), math.degrees(theta1), T


def selftest(as_json=False):
    rng = np.random.default_rng(11)
    ok, checks = True, []

    def report(good, text, **vals):
        nonlocal ok
        ok &= bool(good)
        checks.append(dict(ok=bool(good), what=text, **vals))
        if not as_json:
            print("%s: %s" % ("ok" if good else "FAIL", text))

    m = dict(kB=0.13, sigma=0.17, k1=0.41, k2=0.23, k3=0.31, Delta=0.01)
    # (1) Taylor remainders of the discrete energy at random overhanging fields
    for psi_mode, ea, ep in (("field", 0.7, 0.2), ("zero", None, None)):
        disc = Disc(10)
        prob = Problem(disc, m, psi_mode, ea, ep)
        Phi = -1.9 * np.sin(np.pi * disc.xn) + 0.2 * rng.standard_normal(disc.N + 1)
        Psi = 0.6 + 0.3 * rng.standard_normal(disc.N + 1)
        u = prob.pack(Phi, Psi)
        E, G, H = prob.evaluate(u)
        dv = rng.standard_normal(prob.nfree)
        r1, r2 = [], []
        for h in (2e-3, 1e-3, 5e-4):
            Eh = prob.evaluate(u + h * dv, order=0)[0]
            r1.append(abs(Eh - E - h * G @ dv))
            r2.append(abs(Eh - E - h * G @ dv - 0.5 * h * h * dv @ H @ dv))
        o1, o2 = math.log2(r1[1] / r1[2]), math.log2(r2[1] / r2[2])
        report(1.95 < o1 < 2.05 and 2.9 < o2 < 3.1, "Taylor remainders (psi %s, max |phi| %.0f deg): orders %.3f (want 2), %.3f (want 3)"
               % (psi_mode, math.degrees(np.abs(Phi).max()), o1, o2), order1=o1, order2=o2)
    # (2) the flat disc with uniform phase: F = L (k1 cos^2 psi + k3 sin^2 psi) + pi sigma (cap included)
    L = 2 * math.pi * math.log(1 / m["Delta"])
    for psi in (0.0, 0.9, math.pi / 2):
        disc = Disc(8)
        prob = Problem(disc, m, "prescribed", None, None, phase=psi)
        E = prob.evaluate(prob.pack(np.zeros(9), np.full(9, psi)), order=0)[0]
        want = L * (m["k1"] * math.cos(psi) ** 2 + m["k3"] * math.sin(psi) ** 2) + math.pi * m["sigma"]
        report(abs(E - want) <= 1e-12 * want, "flat disc psi = %.2f: F %.15f, closed form %.15f" % (psi, E, want), F=E, want=want)
    # (3) an exact cone of slope M, uniform phase: SI eq:FSI + F_core (the twist term enters)
    Mm = math.pi * (1 - m["Delta"] ** 2)
    for mslope, psi in ((1.7, 0.6), (0.4, 1.2)):
        disc = Disc(8)
        prob = Problem(disc, m, "prescribed", None, None, phase=psi)
        a = math.atan(mslope)
        E = prob.evaluate(prob.pack(np.full(9, -a), np.full(9, psi)), order=0)[0]
        C2, S2, rt = math.cos(psi) ** 2, math.sin(psi) ** 2, math.sqrt(1 + mslope ** 2)
        want = L * (m["k1"] * C2 + m["k3"] * S2) / rt + L * (m["k2"] * S2 * C2 + m["k3"] * S2 * S2 + m["kB"] / 4) * mslope ** 2 / rt \
            + Mm * m["sigma"] * rt + float(core_energy(-a, m))
        report(abs(E - want) <= 1e-12 * want, "exact cone slope %.1f, psi %.1f: F %.15f, SI eq:FSI + F_core %.15f" % (mslope, psi, E, want), F=E, want=want)
    # (4) spheres cut beyond their equator (edge tangent angle 110 and 135 degrees)
    for th1, psi in ((math.radians(110), 0.0), (math.radians(135), 0.7)):
        E, want, obs, apex, amax, T = sphere_beyond_equator(th1, psi, m, 64)
        report(abs(E - want) <= 1e-10 * want, "sphere beyond the equator, edge angle %.0f deg, psi %.1f: F %.15f, closed form %.15f (|diff| %.1e)"
               % (math.degrees(th1), psi, E, want, abs(E - want)), F=E, want=want)
        report(abs(obs["apex_height"] - apex) <= 1e-10 and abs(obs["max_angle_deg"] - amax) <= 1e-8 and abs(obs["T"] - T) <= 1e-10
               and abs(obs["edge_radius"] - 1) <= 1e-12,
               "  its apex %.12f (R0 (1 - cos theta1) %.12f), max angle %.9f deg (%.9f), T %.12f (%.12f), r(edge) %.15f"
               % (obs["apex_height"], apex, obs["max_angle_deg"], amax, obs["T"], T, obs["edge_radius"]))
    # (5) the cap beyond a hemisphere: area 2 pi R^2 (1 - cos phi0) and 2 pi kB (1 - cos phi0), R = Delta/sin phi0
    for phi0 in (2.0, -2.6):
        R = m["Delta"] / abs(math.sin(phi0))
        want = 2 * math.pi * R * R * (1 - math.cos(phi0)) * (m["kB"] / R ** 2 + m["sigma"])
        got = float(core_energy(phi0, m))
        report(abs(got - want) <= 1e-13 * want, "cap at phi0 = %.1f (beyond a hemisphere): %.15f, by hand %.15f" % (phi0, got, want))
    if not as_json:
        print("selftest: %s" % ("all passed" if ok else "FAILED"))
    else:
        print(json.dumps(dict(ok=bool(ok), checks=checks), indent=1))
    return 0 if ok else 1


def print_scene(res):
    m = res["parameters"]
    print("%s: %s; kB %g sigma %g k1 %.16g k2 %.16g k3 %.16g Delta %g" % (res["scene"], res["description"], m["kB"], m["sigma"],
                                                                          m["k1"], m["k2"], m["k3"], m["Delta"]))
    for br in res["branches"]:
        print("start %s%s" % (br["start"], (": FAILED " + br["failed"]) if "failed" in br else ""))
        print("%4s %20s %10s %9s %9s %9s %9s %9s %4s %10s" % ("N", "F", "|dF|", "maxang", "apex", "neck", "r_max", "T", "it", "lambda_min"))
        last = br["table"][-1]["energy"] if br["table"] else 0
        for row in br["table"]:
            neck = "-" if row["neck_radius"] is None else "%.5f" % row["neck_radius"]
            print("%4d %20.13f %10.2e %9.4f %9.5f %9s %9.5f %9.5f %4d %10.3e" % (
                row["N"], row["energy"], abs(row["energy"] - last), row["max_angle_signed_deg"], row["apex_height"], neck,
                row["max_radius"], row["T"], row["iterations"], row["lambda_min"]))
        if "final" in br:
            f = br["final"]
            print("  psi in [%.4f, %.4f], psi(core) %.6f, self-intersecting %s, %s" % (
                f["psi_min"], f["psi_max"], f["psi_center"], f["self_intersecting"],
                "strict local minimum" if f["lambda_min"] > 0 else "NOT a minimum (negative Hessian eigenvalue)"))


def main():
    ap = argparse.ArgumentParser(description="Independent arclength-gauge (conformal) reference values of the continuum problem.")
    ap.add_argument("scene", choices=sorted(SCENES) + ["selftest"])
    ap.add_argument("--modes", help="comma-separated polynomial degrees N (increasing); default per scene")
    ap.add_argument("--starts", help="comma-separated start names (default per scene)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    args = ap.parse_args()
    if args.scene == "selftest":
        return selftest(args.json)
    try:
        modes = [int(v) for v in (args.modes or SCENES[args.scene]["modes"]).split(",")]
    except ValueError:
        ap.error("--modes must be comma-separated integers, got %r" % args.modes)
    if any(n < 4 for n in modes) or modes != sorted(set(modes)):
        ap.error("--modes must be increasing integers >= 4, got %r" % args.modes)
    res = solve_scene(args.scene, modes, args.starts.split(",") if args.starts else None)
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        print_scene(res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
