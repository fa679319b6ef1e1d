"""plots_colors: the curvature colours of scripts/plot_surface.py. curvature_colors()
gives blue for K < 0, red for K > 0 and a neutral grey for K = 0, clipped at the limit;
curvature_limit() is the area-weighted percentile of |K|; and in a picture rendered by
the script from a synthetic state of known curvature (a Gaussian bump: K > 0 on the cap,
K < 0 on the ring around it, written here with h5py in the layout of docs/output.md),
the pixels where the cap and the ring land are red and blue.

Usage: plot_colors.py
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
from plots_common import PLOT, SCRIPTS, Checker, TempDir, run

sys.path.insert(0, SCRIPTS)
import plot_surface as ps  # noqa: E402

c = Checker("plots_colors")


def is_blue(rgb, margin=0.15):
    r, g, b = rgb[:3]
    return b > r + margin and b >= g


def is_red(rgb, margin=0.15):
    r, g, b = rgb[:3]
    return r > b + margin and r >= g


# 1. the mapping itself
for limit in (0.01, 2.0, 300.0):
    col = ps.curvature_colors(np.array([-limit, -0.5 * limit, 0.0, 0.5 * limit, limit, -10 * limit, 10 * limit]), limit)
    c.check(col.shape == (7, 4), "curvature_colors returns RGBA per value (shape %s)" % (col.shape,))
    c.check(is_blue(col[0]) and is_blue(col[1], 0.05), "limit %g: K < 0 is blue: %s %s" % (limit, col[0], col[1]))
    c.check(is_red(col[4]) and is_red(col[3], 0.05), "limit %g: K > 0 is red: %s %s" % (limit, col[4], col[3]))
    c.check(abs(col[2][0] - col[2][2]) < 0.05, "limit %g: K = 0 is neutral: %s" % (limit, col[2]))
    c.check(np.allclose(col[5], col[0]) and np.allclose(col[6], col[4]), "limit %g: clipped beyond +-limit" % limit)
    c.check(col[0][2] - col[0][0] > col[1][2] - col[1][0], "limit %g: bluer for more negative K" % limit)
    # symmetric limits: -K and +K are equally far from the neutral centre
    d_neg = np.abs(col[1][:3] - col[2][:3]).sum()
    d_pos = np.abs(col[3][:3] - col[2][:3]).sum()
    c.check(abs(d_neg - d_pos) < 0.25 * max(d_neg, d_pos), "limit %g: symmetric about zero (%.3f, %.3f)" % (limit, d_neg, d_pos))
one = ps.curvature_colors(-1.0, 1.0)
c.check(np.shape(one) == (4,) and is_blue(one), "a scalar K gives one RGBA: %s" % (one,))

# 2. the limit: area-weighted percentile, robust against a huge K on a tiny area
K = np.linspace(-1.0, 1.0, 201)
A = np.ones_like(K)
lim = ps.curvature_limit(K, A, percentile=98)
c.check(abs(lim - 0.98) < 0.02, "equal areas: the 98th percentile of |K| on [-1, 1] is 0.98 (got %.4f)" % lim)
K2, A2 = np.append(K, 1e4), np.append(A, 1e-6)
c.check(abs(ps.curvature_limit(K2, A2) - lim) < 1e-12, "a core value K = 1e4 on a tiny area does not move the limit")
c.check(ps.curvature_limit(np.full(10, 1e-12), np.ones(10)) == ps.LIMIT_FLOOR, "a flat state gets the floor limit")

# 3. a synthetic state of known curvature: zeta = h (exp(-r^2/w^2) - exp(-1/w^2))
h, w, n, delta = 0.25, 0.35, 200, 0.01
r = np.exp(np.linspace(math.log(delta), 0.0, n + 1))
rm = np.sqrt(r[1:] * r[:-1])


def derivatives(x):
    e = np.exp(-x**2 / w**2)
    return -2 * h * x / w**2 * e, -2 * h / w**2 * e * (1 - 2 * x**2 / w**2)


zr, zrr = derivatives(r)
zeta = h * (np.exp(-r**2 / w**2) - math.exp(-1 / w**2))
phi = np.arctan(zr)
mr, mrr = derivatives(rm)
k1 = mrr / (1 + mr**2) ** 1.5
k2 = mr / (rm * np.sqrt(1 + mr**2))
Kc, Hc = k1 * k2, 0.5 * (k1 + k2)

with TempDir("nm-colors-") as tmp:
    import h5py

    path = os.path.join(tmp, "bump.h5")
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "nemamorph-solve-2"
        f.attrs["nminima"] = 1
        p = f.create_group("parameters")
        for k, v in dict(kB=0.1, sigma=0.1, k1=0.5, k2=0.1, k3=0.4, core_radius=delta, slope=0.0, phase_edge=0.0,
                         phase=0.0, gauge_margin=1e-3).items():
            p.attrs[k] = v
        p.attrs["n"] = n
        for k, v in dict(grid="log", bc_slope="free", bc_phase="free", phase_mode="field", tao_type="bnls").items():
            p.attrs[k] = np.bytes_(v)
        for g in ("state", "minima/0"):
            s = f.create_group(g)
            for k, v in dict(r=r, zeta=zeta, phi=phi, psi=np.zeros_like(r), r_mid=rm, H=Hc, K=Kc).items():
                s[k] = v
            s.attrs["state"] = np.bytes_("synthetic bump")
            s.attrs["energy"] = 0.0
            s.attrs["apex_height"] = zeta[0] - delta * math.tan(phi[0] / 2)
            s.attrs["converged"] = 1
            s.attrs["gauge_limited"] = 0

    st = ps.load_state(path)
    limit = ps.curvature_limit(st["K"], ps.cell_area(st))
    i_pos = int(np.argmin(np.abs(rm - 0.10)))  # on the cap
    i_neg = int(np.argmin(Kc))  # the most negative cell, on the ring
    c.check(Kc[i_pos] > 0.2 * limit and Kc[i_neg] < -0.2 * limit,
            "the probe points have |K| well inside the colour range (K %.3g, %.3g, limit %.3g)" % (Kc[i_pos], Kc[i_neg], limit))
    c.check(is_red(ps.curvature_colors(Kc[i_pos], limit)), "cap cell (K = %.3g) is assigned red" % Kc[i_pos])
    c.check(is_blue(ps.curvature_colors(Kc[i_neg], limit)), "ring cell (K = %.3g) is assigned blue" % Kc[i_neg])

    # render with the script, seen from straight above, and look at the pixels
    size, elev, azim = (800, 800), 90.0, -60.0
    png = os.path.join(tmp, "bump.png")
    rc, out, err = run([sys.executable, PLOT, path, "-o", png, "--size", "%dx%d" % size, "--elev", str(elev),
                        "--azim", str(azim)])
    if not c.check(rc == 0 and os.path.exists(png), "plot_surface.py renders the synthetic state (rc %d): %s" % (rc, err)):
        c.finish()
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt

    img = mpimg.imread(png)
    fig, ax3, lim2 = ps.build_figure(st, size=size, elev=elev, azim=azim)
    c.check(abs(lim2 - limit) < 1e-12 * limit, "the picture uses the limit curvature_limit gives")
    for name, i, pred in (("cap", i_pos, is_red), ("ring", i_neg, is_blue)):
        votes = []
        for th in np.linspace(0, 2 * math.pi, 8, endpoint=False):
            x, y = ps.pixel_of(fig, ax3, (rm[i] * math.cos(th), rm[i] * math.sin(th), float(np.interp(rm[i], r, zeta))))
            col, row = int(round(x)), int(round(y))
            win = img[max(row - 3, 0):row + 4, max(col - 3, 0):col + 4, :3].reshape(-1, 3)
            win = win[win.max(axis=1) > 0.35]  # leave out the black director segments
            if len(win):
                votes.append(pred(np.median(win, axis=0), 0.1))
        c.check(len(votes) >= 6 and all(votes), "%s (r = %.3f, K = %.3g): the pixels are %s at %d/8 angles"
                % (name, rm[i], Kc[i], "red" if pred is is_red else "blue", sum(votes)))
    plt.close(fig)

c.finish()
