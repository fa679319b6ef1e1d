#!/usr/bin/env python3
"""An independent check of the per-mode reduction of issue 13 (docs/stability.md,
"Non-axisymmetric modes"): the full two-dimensional energy of the paper (SI Eq. 1 with
the three-dimensional div and curl of SI Eq. 7, div n = e^a . d_a n and
curl n = e^a x d_a n with the surface's dual basis e^a), discretized by finite
differences on an (t = ln r, theta) grid over the annulus Delta < r < 1, around the flat
state phi = 0, psi uniform; its second derivative along h = eps r U(t, theta),
chi = psi + eps B(t, theta) (the director at the angle chi from the unit lift of e_r),
with U = Uc cos(m theta) + Us sin(m theta), B likewise, by central differences in eps.
It uses none of src/model: it builds the surface, its normal, metric and second
fundamental form, and the director, as 3-D vectors. Also around deformed states
z = zeta(r) = A (1 - r^2)^2 with psi(r) = PSI + C r^2 (issue 13 phase 2; not stationary,
which does not matter: h = zeta + eps r U and chi = psi + eps B are affine in eps, so the
second derivative is the quadratic form at any state). Compared with the mode Hessian
nm_mode_hessian() integrated over t (tests/modes_form.c): they agree at the
discretization error of the finite differences (O(h^2), checked by its decrease on a
grid twice finer). Test-only tool.

Usage: test_modes_fd2d.py MODES_FORM_EXE
"""
import subprocess
import sys

import numpy as np

DELTA = 0.05


def amplitudes(t, m):
    e = np.exp(0.7 * t)
    uc = (1.0 + 0.3 * t) * e
    us = 0.4 * np.sin(t) if m else 0 * t
    bc = 0.5 + 0.2 * np.sin(2 * t)
    bs = 0.3 * np.cos(t) if m else 0 * t
    return uc, us, bc, bs


def energy(mod, psi, m, nt, nth, eps_h, eps_b, deform=(0.0, 0.0)):
    kB, sigma, k1, k2, k3 = mod
    t = np.linspace(np.log(DELTA), 0.0, nt)
    th = np.arange(nth) * 2 * np.pi / nth
    T, TH = np.meshgrid(t, th, indexing="ij")
    uc, us, bc, bs = amplitudes(T, m)
    r = np.exp(T)
    U = uc * np.cos(m * TH) + us * np.sin(m * TH)
    B = bc * np.cos(m * TH) + bs * np.sin(m * TH)
    A, C = deform
    h = A * (1 - r**2) ** 2 + eps_h * r * U
    chi = psi + C * r**2 + eps_b * B
    X = np.stack([r * np.cos(TH), r * np.sin(TH), h], axis=-1)
    dt, dth = t[1] - t[0], th[1] - th[0]

    def d_t(F):
        return np.gradient(F, dt, axis=0, edge_order=2)

    def d_th(F):
        return (np.roll(F, -1, axis=1) - np.roll(F, 1, axis=1)) / (2 * dth)

    Xt, Xth = d_t(X), d_th(X)
    Xtt, Xtth, Xthth = d_t(Xt), d_th(Xt), (np.roll(X, -1, 1) - 2 * X + np.roll(X, 1, 1)) / dth**2
    cross = np.cross(Xt, Xth)
    area = np.linalg.norm(cross, axis=-1)
    N = cross / area[..., None]
    g = np.empty(X.shape[:2] + (2, 2))
    g[..., 0, 0] = np.sum(Xt * Xt, -1)
    g[..., 0, 1] = g[..., 1, 0] = np.sum(Xt * Xth, -1)
    g[..., 1, 1] = np.sum(Xth * Xth, -1)
    gi = np.linalg.inv(g)
    b = np.empty_like(g)
    b[..., 0, 0] = np.sum(Xtt * N, -1)
    b[..., 0, 1] = b[..., 1, 0] = np.sum(Xtth * N, -1)
    b[..., 1, 1] = np.sum(Xthth * N, -1)
    H = 0.5 * np.einsum("...ab,...ab->...", gi, b)
    e1 = Xt / np.linalg.norm(Xt, axis=-1)[..., None]
    e2 = np.cross(N, e1)
    n = np.cos(chi)[..., None] * e1 + np.sin(chi)[..., None] * e2
    dn = [d_t(n), d_th(n)]
    basis = [Xt, Xth]
    dual = [gi[..., a, 0, None] * Xt + gi[..., a, 1, None] * Xth for a in range(2)]
    div = sum(np.sum(dual[a] * dn[a], -1) for a in range(2))
    curl = sum(np.cross(dual[a], dn[a]) for a in range(2))
    twist = np.sum(n * curl, -1)
    bend = np.cross(n, curl)
    f = kB * H**2 + sigma + k1 * div**2 + k2 * twist**2 + k3 * np.sum(bend * bend, -1)
    w = np.full(nt, dt)
    w[0] = w[-1] = 0.5 * dt
    del basis
    return np.sum(f * area * w[:, None]) * dth


def second_variation(mod, psi, m, nt, nth, which, deform):
    d = 1e-3
    eh, eb = {"shape": (1, 0), "director": (0, 1), "both": (1, 1)}[which]
    E = [energy(mod, psi, m, nt, nth, s * d * eh, s * d * eb, deform) for s in (-1, 0, 1)]
    return (E[0] - 2 * E[1] + E[2]) / d**2


def main():
    exe = sys.argv[1]
    failures = 0
    flat = (0.0, 0.0)
    # deformed: a dome of height 0.3 with the phase rising by 0.4 (a spiral), and an
    # aster on the dome (the (U cos, B sin) coupling of the reflection theta -> -theta)
    dome_spiral, dome_aster = (0.3, 0.4), (0.3, 0.0)
    # the last entry: theta points per unit m + 1 of the coarse grid. On the dome the t and
    # theta errors of m = 1's shape form nearly cancel at 16 (error ratio 2.6, not an
    # order), so that case takes 12 (ratios 4.57, 3.91, 3.93).
    cases = [
        (0, 0.0, (0.1, 0.1, 0.5, 0.1, 0.4), flat, 16),
        (1, 0.0, (0.1, 0.1, 0.5, 0.1, 0.4), flat, 16),
        (2, np.pi / 2, (0.1, 0.1, 0.5, 0.1, 0.4), flat, 16),
        (1, 0.6, (0.13, 0.07, 0.41, 0.23, 0.37), flat, 16),
        (3, 0.6, (0.13, 0.07, 0.41, 0.23, 0.37), flat, 16),
        (0, 0.3, (0.13, 0.07, 0.41, 0.23, 0.37), dome_spiral, 16),
        (1, 0.3, (0.13, 0.07, 0.41, 0.23, 0.37), dome_spiral, 12),
        (2, 0.3, (0.13, 0.07, 0.41, 0.23, 0.37), dome_spiral, 16),
        (1, 0.0, (0.1, 0.1, 0.5, 0.1, 0.4), dome_aster, 16),
    ]
    for m, psi, mod, deform, per_m in cases:
        extra = [repr(x) for x in deform] if deform != flat else []
        out = subprocess.run([exe, str(m), repr(psi)] + [repr(x) for x in mod] + [repr(DELTA)] + extra, check=True, capture_output=True, text=True).stdout.split()
        ref = dict(zip(("shape", "director", "both"), map(float, out)))
        for which in ("shape", "director", "both"):
            coarse = second_variation(mod, psi, m, 241, per_m * (m + 1), which, deform)
            fine = second_variation(mod, psi, m, 481, 2 * per_m * (m + 1), which, deform)
            e_c, e_f = abs(coarse - ref[which]), abs(fine - ref[which])
            ratio = e_c / e_f
            # the finite differences converge to the mode form at their order 2: the
            # error against it falls by 4 when h halves (3.5 to 4.5 on the flat states,
            # observed 3.90 to 3.98; on the dome 3.4 to 4.6, observed 3.62 to 4.57: there the
            # t and theta errors have opposite signs and are of one size, so their sum is
            # not yet asymptotic at these grids), and the Richardson extrapolation of the
            # two grids agrees with it to 2e-3
            extrapolated = fine + (fine - coarse) / 3.0
            rel = abs(extrapolated - ref[which]) / abs(ref[which])
            lo, hi = (3.5, 4.5) if deform == flat else (3.4, 4.6)
            ok = lo <= ratio <= hi and rel < 2e-3
            failures += not ok
            print(f"{'PASS' if ok else 'FAIL'} m = {m} psi = {psi:.3f} (A, C) = {deform} {which}: mode form {ref[which]:.10g}, "
                  f"2-D FD {coarse:.10g} (coarse), {fine:.10g} (fine), error ratio {ratio:.2f}, "
                  f"extrapolated {extrapolated:.10g} (rel. difference {rel:.1e})")
    print(f"{failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
