#!/usr/bin/python3
"""An independent spectral reference solver of the continuum problem of
shared/docs/model.md (docs/validation.md, "An independent spectral reference").

    /usr/bin/python3 scripts/spectral_reference.py fig2c|fig3c|fig2d [--json] [--modes 8,12,...]
    /usr/bin/python3 scripts/spectral_reference.py selftest

Nothing here comes from nemamorph's C code: the density is written from model.md's
formulas, the discretization is different (one global polynomial, not cells), and the
energy's derivatives are exact (forward-mode second-order jets, class Jet).

The problem. In t = ln r on [ln Delta, 0] (dr = r dt) the energy of model.md is

    F = 2 pi int g dt + F_core(phi(Delta)),
    g = [kB (c p + s)^2/4 + sigma r^2 + k1 c^2 (C - S q)^2 + k2 S^2 C^2 (c p - s)^2
         + k3 (c^2 (C q + S)^2 + (c p C^2 + s S^2)^2)] / c,

with c, s = cos, sin(phi), C, S = cos, sin(psi), p = phi_t = r phi_r, q = psi_t: each
term of model.md's integrand times r^2 (r kappa_1 = c p, r kappa_2 = s, r S = c (C - S q),
r T = S C (c p - s), r^2 B^2 as written), times J = 1/c. F_core = 2 pi kB (1 - cos phi0)
+ 2 pi sigma Delta^2/(1 + cos phi0).

The discretization (a Ritz method). phi and psi are polynomials of degree N in t, held by
their values at the N + 1 Chebyshev-Gauss-Lobatto points (so both ends are nodes: the
core value phi0 and the edge values are unknowns or fixed values directly). Their values
and t-derivatives at the points of an M-point Gauss-Legendre rule, M = 3 N + 24 (much
finer than the collocation, so that an odd-even pattern of the nodes is not invisible
to the rule: model.md's pitfall), come from the Chebyshev coefficients (class Disc).
The Gauss rule is refined to rounding in extended precision and the sums are correctly
rounded (math.fsum): with numpy's leggauss and a plain dot product F wandered by 1e-13
with M.
The discrete energy is a smooth function of the free nodal values; it is minimized by
Newton's method with the exact Hessian (dense; a Levenberg shift while the Hessian is
not positive definite, an Armijo line search far from the minimum). Clamped values are
fixed nodes; free boundaries are natural (nothing is imposed). psi = 0 identically may
be fixed (the aster scenes): it is a stationary set by psi -> -psi, and the minimality
of the aster with psi free is checked by the lowest eigenvalue of the full Hessian.
The bound psi in [0, pi/2] is not imposed but checked on the answer (inactive for
fig2d); |phi| < pi/2 is enforced by F = +inf. The Hessian eigenvalues printed are
those of the nodal coordinates (no mass matrix): only their sign means something.

Outputs: F, zeta(0) = zeta(Delta) - Delta tan(phi0/2) with zeta(Delta) = -int tan(phi) r dt
(the same Gauss rule), psi(Delta), psi(1), for each N of the convergence table; the
values of the largest N with 14 significant digits. `selftest` checks the jets (Taylor
remainders of the discrete energy) and the density against closed forms (an exact cone
with uniform phase, SI eq:FSI + F_core; a spherical cap, umbilic).
"""
import argparse
import json
import math
import sys

import numpy as np


# --- forward-mode jets: value, gradient and Hessian with respect to K variables ------


class Jet:
    """A second-order jet over arrays: v (shape P), g (K, P), h (K, K, P)."""

    __array_priority__ = 100

    def __init__(self, v, g, h):
        self.v, self.g, self.h = v, g, h

    @staticmethod
    def var(values, k, nvar):
        v = np.asarray(values, dtype=float)
        g = np.zeros((nvar,) + v.shape)
        g[k] = 1.0
        return Jet(v, g, np.zeros((nvar, nvar) + v.shape))

    def _lift(self, o):
        if isinstance(o, Jet):
            return o
        o = np.asarray(o, dtype=float)
        shape = np.broadcast(o, self.v).shape
        k = self.g.shape[0]
        return Jet(np.broadcast_to(o, shape), np.zeros((k,) + shape), np.zeros((k, k) + shape))

    def __add__(self, o):
        o = self._lift(o)
        return Jet(self.v + o.v, self.g + o.g, self.h + o.h)

    __radd__ = __add__

    def __neg__(self):
        return Jet(-self.v, -self.g, -self.h)

    def __sub__(self, o):
        return self + (-self._lift(o))

    def __rsub__(self, o):
        return self._lift(o) + (-self)

    def __mul__(self, o):
        if not isinstance(o, Jet):
            o = np.asarray(o, dtype=float)
            return Jet(self.v * o, self.g * o, self.h * o)
        gg = self.g[:, None] * o.g[None, :]
        return Jet(self.v * o.v, self.g * o.v + self.v * o.g, self.h * o.v + self.v * o.h + gg + np.swapaxes(gg, 0, 1))

    __rmul__ = __mul__

    def chain(self, f0, f1, f2):
        """f(self) from the values f0, f1, f2 of f, f', f'' at self.v."""
        return Jet(f0, f1 * self.g, f1 * self.h + f2 * (self.g[:, None] * self.g[None, :]))

    def __truediv__(self, o):
        if not isinstance(o, Jet):
            return self * (1.0 / np.asarray(o, dtype=float))
        return self * recip(o)


def sin(x):
    return x.chain(np.sin(x.v), np.cos(x.v), -np.sin(x.v)) if isinstance(x, Jet) else np.sin(x)


def cos(x):
    return x.chain(np.cos(x.v), -np.sin(x.v), -np.cos(x.v)) if isinstance(x, Jet) else np.cos(x)


def recip(x):
    return x.chain(1.0 / x.v, -1.0 / x.v**2, 2.0 / x.v**3) if isinstance(x, Jet) else 1.0 / x


def sq(x):
    return x * x


# --- the model (shared/docs/model.md) -------------------------------------------------


def density(phi, p, psi, q, r2, m):
    """g per unit t (the integrand of F / (2 pi)); arguments jets or arrays."""
    c, s = cos(phi), sin(phi)
    C, S = cos(psi), sin(psi)
    bend_in = sq(c) * sq(C * q + S)  # cos^2 phi (cos psi psi_r + sin psi / r)^2, times r^2
    bend_out = sq(c * p * sq(C) + s * sq(S))  # (kappa_1 cos^2 psi + kappa_2 sin^2 psi)^2, times r^2
    num = (m["kB"] / 4.0) * sq(c * p + s) + m["sigma"] * r2 + m["k1"] * sq(c) * sq(C - S * q) \
        + m["k2"] * sq(S) * sq(C) * sq(c * p - s) + m["k3"] * (bend_in + bend_out)
    return num * recip(c)


def core_energy(phi0, m):
    """F_core and its first two derivatives in phi0."""
    d2 = m["Delta"] ** 2
    c, s = math.cos(phi0), math.sin(phi0)
    f0 = 2 * math.pi * m["kB"] * (1 - c) + 2 * math.pi * m["sigma"] * d2 / (1 + c)
    f1 = 2 * math.pi * m["kB"] * s + 2 * math.pi * m["sigma"] * d2 * s / (1 + c) ** 2
    f2 = 2 * math.pi * m["kB"] * c + 2 * math.pi * m["sigma"] * d2 * (c / (1 + c) ** 2 + 2 * s * s / (1 + c) ** 3)
    return f0, f1, f2


SCENES = {
    # model.md's reference table and docs/validation.md; all kB = sigma = 0.1, Delta = 0.01
    "fig2c": dict(k1=0.5, k2=0.1, k3=0.4, slope=None, psi="zero", edge_phase=None,
                  start="cone", what="conical aster, free slope, free edge phase"),
    "fig3c": dict(k1=0.5, k2=0.3333333333333333, k3=0.1666666666666667,  # options/fig3c.opts
                  slope=0.0, psi="zero", edge_phase=0.0,
                  start="pointy", what="pointy aster, slope clamped to 0, edge phase fixed 0"),
    "fig2d": dict(k1=0.65, k2=0.1, k3=0.25, slope=None, psi="field", edge_phase=None,
                  start="spiral", what="spiral cone with an aster core, free slope, free edge phase"),
}


# --- the spectral discretization -----------------------------------------------------


class Disc:
    """Chebyshev-Gauss-Lobatto nodes in t on [ln Delta, 0] and an M-point Gauss rule.

    The nodal values f_j are mapped to Chebyshev coefficients (the discrete Chebyshev
    transform, matrix C); the values and t-derivatives at the Gauss points are those of
    sum_k c_k T_k, with T_k = cos(k theta) and T_k' = k sin(k theta)/sin(theta) at
    x = cos(theta): both matrices describe the same polynomial to rounding (a
    differentiation matrix built from differences of rounded nodes does not, and its
    inconsistency shows in F at the 1e-13 level)."""

    def __init__(self, N, Delta, M=None):
        self.N, self.Delta = N, Delta
        self.a = math.log(Delta)
        M = 3 * N + 24 if M is None else M
        self.M = M
        j = np.arange(N + 1)
        self.x = np.cos(np.pi * j / N)  # x_0 = 1 is the edge t = 0, x_N = -1 the core t = ln Delta
        self.tn = 0.5 * self.a * (1 - self.x)
        jk = np.outer(j, j) % (2 * N)  # cos(pi j k / N) from the reduced integer argument
        half = np.ones(N + 1)
        half[0] = half[N] = 0.5
        self.C = (2.0 / N) * np.cos(np.pi * jk / N) * half[None, :] * half[:, None]  # c = C f
        xi, wq = gauss_legendre(M)
        self.tq = 0.5 * self.a * (1 - xi)
        self.wq = wq * (-self.a) / 2.0
        T, dT = cheb_eval(xi, N)
        dxdt = 2.0 / (-self.a)
        self.I = T @ self.C
        self.Dq = (dT @ self.C) * dxdt
        self.rq = np.exp(self.tq)
        self.core, self.edge = N, 0  # node indices

    def interp_from(self, other, values):
        """Nodal values of other's polynomial (nodal values `values`) at this grid's nodes."""
        T, _ = cheb_eval(self.x, other.N)
        return T @ (other.C @ values)


_GL_CACHE = {}


def gauss_legendre(M):
    """The M-point Gauss-Legendre rule on [-1, 1], accurate to rounding: numpy's leggauss
    nodes (whose errors reach 1e-14 relative in integrals at M = 800) refined by Newton's
    method on the three-term recurrence in extended precision (np.longdouble), weights
    2/((1 - x^2) P_M'(x)^2) there, rounded to double."""
    if M in _GL_CACHE:
        return _GL_CACHE[M]
    x0, _ = np.polynomial.legendre.leggauss(M)
    x = x0.astype(np.longdouble)

    def legendre(x):
        p0, p1 = np.ones_like(x), x.copy()
        for k in range(2, M + 1):
            p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
        return p1, M * (x * p1 - p0) / (x * x - 1)

    for _ in range(3):
        p, dp = legendre(x)
        x = x - p / dp
    _, dp = legendre(x)
    w = 2 / ((1 - x * x) * dp * dp)
    _GL_CACHE[M] = (x.astype(float), w.astype(float))
    return _GL_CACHE[M]


def cheb_eval(x, N):
    """T_k(x) and T_k'(x), k = 0..N, at points x in [-1, 1] (derivative only inside)."""
    th = np.arccos(np.clip(x, -1.0, 1.0))
    k = np.arange(N + 1)
    T = np.cos(np.outer(th, k))
    with np.errstate(divide="ignore", invalid="ignore"):
        dT = k[None, :] * np.sin(np.outer(th, k)) / np.sin(th)[:, None]
    return T, dT


class FreeNodes:
    """The free nodal values of phi and psi on N + 1 nodes: phi_fixed and psi_fixed map a
    node to its fixed value (an edge condition), psi is a field only when psi_free (else
    uniform, `phase`); u, the vector of the free values, is phi's then psi's. Shared with
    scripts/arclength_reference.py."""

    def set_free(self, n1, psi_free, phi_fixed, psi_fixed, phase=0.0):
        self.n1, self.psi_free, self.phase = n1, psi_free, phase
        self.phi_fixed, self.psi_fixed = phi_fixed, psi_fixed
        self.phi_idx = [i for i in range(n1) if i not in self.phi_fixed]
        self.psi_idx = [i for i in range(n1) if i not in self.psi_fixed] if self.psi_free else []
        self.nfree = len(self.phi_idx) + len(self.psi_idx)

    def fields(self, u):
        Phi, Psi = np.zeros(self.n1), np.full(self.n1, self.phase)
        for i, v in self.phi_fixed.items():
            Phi[i] = v
        for i, v in self.psi_fixed.items():
            Psi[i] = v
        Phi[self.phi_idx] = u[: len(self.phi_idx)]
        if self.psi_free:
            Psi[self.psi_idx] = u[len(self.phi_idx):]
        return Phi, Psi

    def pack(self, Phi, Psi):
        u = list(np.asarray(Phi)[self.phi_idx])
        if self.psi_free:
            u += list(np.asarray(Psi)[self.psi_idx])
        return np.array(u)


class Problem(FreeNodes):
    """The discrete energy of one scene on one Disc, as a function of the free nodal values."""

    def __init__(self, disc, m, psi_mode, slope, edge_phase):
        self.d, self.m = disc, m
        psi_free = psi_mode == "field"
        phi_fixed = {} if slope is None else {disc.edge: math.atan(slope)}
        psi_fixed = {disc.edge: edge_phase} if (psi_free and edge_phase is not None) else {}
        self.set_free(disc.N + 1, psi_free, phi_fixed, psi_fixed)

    def evaluate(self, u, order=2):
        """Energy, gradient and Hessian in the free unknowns (order 0: energy only)."""
        d = self.d
        Phi, Psi = self.fields(u)
        phq = d.I @ Phi
        if np.any(np.abs(phq) >= math.pi / 2) or abs(Phi[d.core]) >= math.pi / 2:
            return math.inf, None, None
        pq = d.Dq @ Phi
        sq_ = d.I @ Psi
        qq = d.Dq @ Psi
        r2 = d.rq**2
        fc = core_energy(Phi[d.core], self.m)
        if order == 0:
            g = density(phq, pq, sq_, qq, r2, self.m)
            return 2 * math.pi * math.fsum(d.wq * g) + fc[0], None, None
        nv = 4 if self.psi_free else 2
        args = [Jet.var(phq, 0, nv), Jet.var(pq, 1, nv)]
        if self.psi_free:
            args += [Jet.var(sq_, 2, nv), Jet.var(qq, 3, nv)]
        else:
            args += [sq_, qq]
        g = density(args[0], args[1], args[2], args[3], r2, self.m)
        n1 = d.N + 1
        w = 2 * math.pi * d.wq
        E = float(w @ g.v) + fc[0]
        maps = [(0, d.I), (0, d.Dq), (1, d.I), (1, d.Dq)][:nv]
        G = np.zeros(2 * n1)
        H = np.zeros((2 * n1, 2 * n1))
        for k, (fk, Ak) in enumerate(maps):
            G[fk * n1:(fk + 1) * n1] += Ak.T @ (w * g.g[k])
            for l, (fl, Al) in enumerate(maps):
                H[fk * n1:(fk + 1) * n1, fl * n1:(fl + 1) * n1] += Ak.T @ ((w * g.h[k, l])[:, None] * Al)
        G[d.core] += fc[1]
        H[d.core, d.core] += fc[2]
        idx = list(self.phi_idx) + [n1 + i for i in self.psi_idx]
        return E, G[idx], H[np.ix_(idx, idx)]

    def observables(self, u):
        d = self.d
        Phi, Psi = self.fields(u)
        E = self.evaluate(u, order=0)[0]
        zeta_core = -math.fsum(d.wq * np.tan(d.I @ Phi) * d.rq)
        phi0 = Phi[d.core]
        apex = zeta_core - d.Delta * math.tan(phi0 / 2)
        psiq = d.I @ Psi
        return dict(energy=E, apex_height=apex, psi_center=float(Psi[d.core]), psi_edge=float(Psi[d.edge]),
                    phi_center=float(phi0), phi_edge=float(Phi[d.edge]), phi_max_abs=float(max(np.abs(Phi).max(), np.abs(d.I @ Phi).max())),
                    psi_min=float(min(Psi.min(), psiq.min())), psi_max=float(max(Psi.max(), psiq.max())))


def newton(prob, u, maxit=200, verbose=False):
    """Minimize prob's energy from u: Newton with the exact Hessian, a Levenberg shift while
    it is not positive definite and an Armijo line search; near the minimum full steps
    until the step stops shrinking. Returns (u, info)."""
    E, G, H = prob.evaluate(u)
    if not math.isfinite(E):
        raise SystemExit("spectral_reference: the start is outside |phi| < pi/2")
    small = 0
    for it in range(maxit):
        lam = 0.0
        scale = max(1.0, np.abs(np.diag(H)).max())
        while True:
            try:
                Lc = np.linalg.cholesky(H + lam * np.eye(len(u)))
                break
            except np.linalg.LinAlgError:
                lam = max(2 * lam, 1e-8 * scale) * 4
        step = -np.linalg.solve(Lc.T, np.linalg.solve(Lc, G))
        if lam == 0.0 and np.abs(step).max() < 1e-6:
            un = u + step  # quadratic convergence: the energy change is rounding, take the step
            En, Gn, Hn = prob.evaluate(un)
        else:
            alpha = 1.0
            slope = float(G @ step)
            while True:
                un = u + alpha * step
                En = prob.evaluate(un, order=0)[0]
                if math.isfinite(En) and En <= E + 1e-4 * alpha * slope:
                    break
                alpha *= 0.5
                if alpha < 1e-12:
                    raise SystemExit("spectral_reference: the line search failed at iteration %d" % it)
            En, Gn, Hn = prob.evaluate(un)
        dmax = float(np.abs(un - u).max())
        if verbose:
            print("  it %2d  E %.15f  |g| %.2e  step %.2e  shift %.1e" % (it, En, np.abs(Gn).max(), dmax, lam))
        u, E, G, H = un, En, Gn, Hn
        if dmax < 1e-13 * max(1.0, np.abs(u).max()):
            small += 1
            if small >= 2:
                break
        elif dmax < 1e-10:
            small += 1
            if small >= 6:
                break
    else:
        raise SystemExit("spectral_reference: Newton did not converge in %d iterations" % maxit)
    lmin = float(np.linalg.eigvalsh(H)[0])
    return u, dict(iterations=it + 1, gradient=float(np.abs(G).max()), lambda_min=lmin)


def start_fields(disc, kind):
    r = np.exp(disc.tn)
    s = (r - disc.Delta) / (1 - disc.Delta)
    if kind == "cone":  # model.md's cone start, apex up
        return -1.0 * np.ones_like(r), np.zeros_like(r)
    if kind == "pointy":  # slope largest at the core
        return -1.0 * (1 - s), np.zeros_like(r)
    if kind == "spiral":  # pointy shape, phase from aster at the core to near vortex at the edge
        return -1.0 * (1 - s), 1.4 * s
    raise ValueError(kind)


def scene_params(name):
    sc = SCENES[name]
    m = dict(kB=0.1, sigma=0.1, k1=sc["k1"], k2=sc["k2"], k3=sc["k3"], Delta=0.01)
    return sc, m


def solve_scene(name, modes, verbose=False):
    sc, m = scene_params(name)
    rows = []
    prev = None
    for N in modes:
        disc = Disc(N, m["Delta"])
        prob = Problem(disc, m, sc["psi"], sc["slope"], sc["edge_phase"])
        if prev is None:
            Phi, Psi = start_fields(disc, sc["start"])
            if sc["slope"] is not None:
                Phi[disc.edge] = math.atan(sc["slope"])
        else:
            pd, pu = prev
            Phi0, Psi0 = pd.fields(pu)
            Phi, Psi = disc.interp_from(pd.d, Phi0), disc.interp_from(pd.d, Psi0)
        u, info = newton(prob, prob.pack(Phi, Psi), verbose=verbose)
        obs = prob.observables(u)
        obs.update(info)
        obs["N"] = N
        obs["M"] = disc.M
        if sc["psi"] == "zero":
            # the aster with psi free (edge phase as in the scene): the lowest eigenvalue of the
            # full Hessian at psi = 0 must be positive for the aster to be a local minimum there
            full = Problem(disc, m, "field", sc["slope"], sc["edge_phase"])
            Phi_, Psi_ = prob.fields(u)
            obs["lambda_min_psi_free"] = float(np.linalg.eigvalsh(full.evaluate(full.pack(Phi_, Psi_))[2])[0])
        rows.append(obs)
        prev = (prob, u)
    # quadrature check at the finest N: twice as many Gauss points, same polynomial degree
    prob, u = prev
    Phi, Psi = prob.fields(u)
    disc2 = Disc(prob.d.N, m["Delta"], M=2 * prob.d.M)
    prob2 = Problem(disc2, m, sc["psi"], sc["slope"], sc["edge_phase"])
    u2, _ = newton(prob2, prob2.pack(Phi, Psi))
    quad = prob2.observables(u2)
    return dict(scene=name, description=sc["what"], parameters=m, slope=sc["slope"], edge_phase=sc["edge_phase"],
                psi_mode=sc["psi"], table=rows, final=rows[-1],
                quadrature_check=dict(M=disc2.M, energy=quad["energy"], apex_height=quad["apex_height"],
                                      psi_center=quad["psi_center"], psi_edge=quad["psi_edge"]))


# --- self-test: the jets' derivatives and closed forms --------------------------------


def selftest():
    rng = np.random.default_rng(7)
    ok = True
    m = dict(kB=0.13, sigma=0.17, k1=0.41, k2=0.23, k3=0.31, Delta=0.01)
    # (1) Taylor remainders of the discrete energy at random fields (psi free with a clamped
    # slope and edge phase; psi = 0 fixed with free ends): orders 2 and 3
    for psi_mode, slope, edge in (("field", 0.3, 0.2), ("zero", None, None)):
        disc = Disc(10, m["Delta"])
        prob = Problem(disc, m, psi_mode, slope, edge)
        u = 0.3 * rng.standard_normal(prob.nfree)
        E, G, H = prob.evaluate(u)
        dvec = rng.standard_normal(prob.nfree)
        r1, r2 = [], []
        for h in (2.5e-3, 1.25e-3, 6.25e-4):
            Eh = prob.evaluate(u + h * dvec, order=0)[0]
            r1.append(abs(Eh - E - h * G @ dvec))
            r2.append(abs(Eh - E - h * G @ dvec - 0.5 * h * h * dvec @ H @ dvec))
        o1 = math.log2(r1[1] / r1[2])
        o2 = math.log2(r2[1] / r2[2])
        good = 1.95 < o1 < 2.05 and 2.9 < o2 < 3.1
        ok &= good
        print("%s: Taylor remainders of the discrete energy (psi %s): orders %.3f (want 2), %.3f (want 3)" % ("ok" if good else "FAIL", psi_mode, o1, o2))
    # (2) exact cone with uniform phase: SI eq:FSI + F_core (model.md's closed form)
    L = 2 * math.pi * math.log(1 / m["Delta"])
    Mm = math.pi * (1 - m["Delta"] ** 2)
    disc = Disc(8, m["Delta"])
    for mslope, psi in ((0.0, 0.0), (0.0, math.pi / 2), (1.7, 0.6), (0.4, 1.2)):
        prob = Problem(disc, m, "field", None, None)
        phi = math.atan(mslope)
        E = prob.evaluate(prob.pack(np.full(disc.N + 1, -phi), np.full(disc.N + 1, psi)), order=0)[0]
        C2, S2 = math.cos(psi) ** 2, math.sin(psi) ** 2
        rt = math.sqrt(1 + mslope**2)
        want = L * (m["k1"] * C2 + m["k3"] * S2) / rt + L * (m["k2"] * S2 * C2 + m["k3"] * S2 * S2 + m["kB"] / 4) * mslope**2 / rt \
            + Mm * m["sigma"] * rt + core_energy(phi, m)[0]
        good = abs(E - want) <= 1e-13 * want
        ok &= good
        print("%s: exact cone m = %.1f, psi = %.1f: F %.15f, SI eq:FSI + F_core %.15f" % ("ok" if good else "FAIL", mslope, psi, E, want))
    # (3) a spherical cap of radius R0 with uniform phase (umbilic: kappa_1 = kappa_2 = 1/R0,
    # so H = 1/R0, T = 0, the normal curvature along n is 1/R0 and S, B's in-plane part are
    # those of the flat director times cos(phi)): the p-dependent curvature terms against
    # closed-form integrals, phi = -asin(r/R0) interpolated at N = 64 (analytic in t)
    R0, psi = 2.0, 0.7
    disc = Disc(64, m["Delta"])
    prob = Problem(disc, m, "field", None, None)
    rn = np.exp(disc.tn)
    E = prob.evaluate(prob.pack(-np.arcsin(rn / R0), np.full(disc.N + 1, psi)), order=0)[0]
    D = m["Delta"]
    area = R0**2 * (math.sqrt(1 - D**2 / R0**2) - math.sqrt(1 - 1 / R0**2))  # int r / cos(phi) dr

    def prim(x):  # an antiderivative of sqrt(1 - x^2)/x
        return math.sqrt(1 - x * x) - math.log((1 + math.sqrt(1 - x * x)) / x)

    frank = prim(1 / R0) - prim(D / R0)  # int cos(phi) / r dr
    C2, S2 = math.cos(psi) ** 2, math.sin(psi) ** 2
    want = 2 * math.pi * (((m["kB"] + m["k3"]) / R0**2 + m["sigma"]) * area + (m["k1"] * C2 + m["k3"] * S2) * frank) \
        + core_energy(-math.asin(D / R0), m)[0]
    good = abs(E - want) <= 1e-13 * want
    ok &= good
    print("%s: spherical cap R0 = %.1f, psi = %.1f: F %.15f, closed form %.15f" % ("ok" if good else "FAIL", R0, psi, E, want))
    print("selftest: %s" % ("all passed" if ok else "FAILED"))
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description="Independent Chebyshev-spectral reference values of model.md's continuum problem.")
    ap.add_argument("scene", choices=sorted(SCENES) + ["selftest"])
    ap.add_argument("--modes", default="8,12,16,24,32,48,64,96,128",
                    help="comma-separated polynomial degrees N of the convergence table (increasing)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    ap.add_argument("--verbose", action="store_true", help="print every Newton iteration")
    args = ap.parse_args()
    if args.scene == "selftest":
        return selftest()
    try:
        modes = [int(v) for v in args.modes.split(",")]
    except ValueError:
        ap.error("--modes must be comma-separated integers, got %r" % args.modes)
    if any(n < 4 for n in modes) or modes != sorted(set(modes)):
        ap.error("--modes must be increasing integers >= 4, got %r" % args.modes)
    res = solve_scene(args.scene, modes, verbose=args.verbose)
    if args.json:
        print(json.dumps(res, indent=1))
        return 0
    m = res["parameters"]
    print("%s: %s; kB %g sigma %g k1 %.16g k2 %.16g k3 %.16g Delta %g" % (args.scene, res["description"], m["kB"], m["sigma"],
                                                                          m["k1"], m["k2"], m["k3"], m["Delta"]))
    last = res["final"]
    print("%5s %5s %22s %10s %22s %10s %18s %18s %4s %10s" % ("N", "M", "F", "|F-F_last|", "zeta(0)", "|dzeta|", "psi(Delta)", "psi(1)", "it", "lambda_min"))
    for row in res["table"]:
        print("%5d %5d %22.15f %10.2e %22.15f %10.2e %18.14f %18.14f %4d %10.3e" % (row["N"], row["M"], row["energy"], abs(row["energy"] - last["energy"]),
              row["apex_height"], abs(row["apex_height"] - last["apex_height"]), row["psi_center"], row["psi_edge"], row["iterations"], row["lambda_min"]))
    q = res["quadrature_check"]
    print("quadrature check, N %d with M %d: F %.15f (diff %.1e), zeta(0) %.15f (diff %.1e)" % (last["N"], q["M"], q["energy"], abs(q["energy"] - last["energy"]),
          q["apex_height"], abs(q["apex_height"] - last["apex_height"])))
    if "lambda_min_psi_free" in last:
        print("lowest Hessian eigenvalue with psi free at the aster: %.6e" % last["lambda_min_psi_free"])
    print("psi range over nodes and Gauss points: [%.3e, %.14f] (bound [0, pi/2]); max |phi| %.6f; apex %s" % (
        last["psi_min"], last["psi_max"], last["phi_max_abs"], "up" if last["apex_height"] >= 0 else "DOWN"))
    print("converged (N = %d): F = %.13e  zeta(0) = %.13e  psi(Delta) = %.13e  psi(1) = %.13e" % (last["N"], last["energy"], last["apex_height"],
          last["psi_center"], last["psi_edge"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
