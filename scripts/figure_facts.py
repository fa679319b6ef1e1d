#!/usr/bin/python3
"""Print the numbers docs/figures.md quotes about each panel, from the sweep files that
scripts/figures.sh leaves in BUILD_DIR/figures/.

    /usr/bin/python3 scripts/figure_facts.py [BUILD_DIR/figures]

Only reads the files (h5py) and the contours plot_phase.py draws; no formula of the
paper is evaluated here (Eq. 5 and Eq. 6 k1 values are k1 - eq5_margin, k1 - eq6_margin,
the closed forms nemamorph wrote per point).
"""
import collections
import json
import math
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_phase  # noqa: E402

W = sys.argv[1] if len(sys.argv) > 1 else "build/figures"
FLAT = plot_phase.FLAT_HEIGHT


def sweep(name):
    s = h5py.File(os.path.join(W, name), "r")["sweep"]
    d = {k: s[k][()] for k in s.keys()}
    if "state" in d:
        d["state"] = np.array([(x.decode() if isinstance(x, bytes) else x) for x in d["state"]])
    return d


def at(d, key, v):
    return np.abs(d[key] - v) < 1e-9


def fig1b():
    d = sweep("fig1b.h5")
    h, ok = np.abs(d["apex_height"]), d["converged"] == 1
    print("Fig. 1b (k = 1 - kB - sigma; Eq. 5's k from k/3 - eq5_margin at the row's points):")
    for sg in (0.0, 0.1, 0.25, 0.4, 0.5, 0.6, 0.7):
        row = at(d, "sigma", sg) & ok
        k = 1 - d["kB"] - d["sigma"]
        de, fl = row & (h > FLAT), row & (h <= FLAT)
        # Eq. 5 along the row: k/3 - eq5_margin is Eq. 5's k1 = k/3 at the threshold; it varies
        # with kB, so take the zero of eq5_margin by linear interpolation along the row
        i = np.nonzero(row)[0][np.argsort(d["kB"][row])]
        e5, kk = d["eq5_margin"][i], k[i]
        j = np.nonzero(np.sign(e5[:-1]) != np.sign(e5[1:]))[0]
        k5 = kk[j[0]] + (kk[j[0] + 1] - kk[j[0]]) * e5[j[0]] / (e5[j[0]] - e5[j[0] + 1]) if len(j) else float("nan")
        print("  sigma %.2f: smallest deformed k %.3f, largest flat k %.3f; Eq. 5 k %.3f"
              % (sg, k[de].min() if de.any() else float("nan"), k[fl].max() if fl.any() else float("nan"), k5))
    e = at(d, "kB", 0.0) & ok
    print("  kB = 0 edge: largest apex height %.4g R; not converged: %s"
          % (np.nanmax(h[e]), [(float(d["kB"][i]), float(d["sigma"][i]), d["state"][i]) for i in np.nonzero(~ok)[0]]))


def fig1c():
    d, a = sweep("fig1c.h5"), sweep("lines1c.h5")
    h = d["apex_height"]
    print("Fig. 1c (psi in units of pi):")
    print("  largest height on the vortex row psi = pi/2: %.3g" % h[at(d, "axis1", math.pi / 2)].max())
    for rho in (0.0, 0.5, 1.0):
        m = at(d, "axis0", rho)
        i = np.argmax(np.where(m, h, -1))
        dm = m & (h > FLAT)
        am = at(a, "axis0", rho) & (a["cone_slope2"] > 0)
        print("  k1/(k1+k3) = %.1f: largest height %.4f R at psi %.4f; deformed psi %.4f - %.4f; eq:m2SI > 0 for psi %.4f - %.4f"
              % (rho, h[i], d["axis1"][i] / math.pi, d["axis1"][dm].min() / math.pi, d["axis1"][dm].max() / math.pi,
                 a["axis1"][am].min() / math.pi, a["axis1"][am].max() / math.pi))
    m = at(d, "axis0", 0.0) & (h > FLAT)
    print("  states at k1 = 0 (deformed):", dict(collections.Counter(d["state"][m])))


def fig2():
    d = sweep("fig2ab.h5")
    h, k1, k3 = np.abs(d["apex_height"]), d["k1"], d["k3"]
    print("Fig. 2a-b:")
    print("  states:", dict(collections.Counter(d["state"]).most_common()))
    devs, first = [], set()
    for r in np.unique(np.round(k3, 9)):
        row = np.abs(k3 - r) < 1e-9
        de = row & (h > FLAT)
        if not de.any():
            continue
        first.add(round(float(k1[de].min()), 3))
        i = np.nonzero(row & (np.abs(k1 - k1[de].max()) < 1e-9))[0][0]
        eq6 = k1[i] - d["eq6_margin"][i]
        if r >= 0.07 and eq6 <= 1 - r and (row & (k1 > k1[i] + 1e-9)).any():
            devs.append((float(r), round(float(k1[i] + 0.01 - eq6), 3)))
    print("  aster side: smallest deformed k1 of the rows: %s; Eq. 5 k1 %.4f" % (sorted(first), k1[0] - d["eq5_margin"][0]))
    print("  Eq. 6 side: (k3, midpoint of the numerical crossing - Eq. 6 k1):", devs)
    for name, (a, b) in (("green", (0.5, 0.4)), ("blue", (0.65, 0.25))):
        near = [(float(k1[i]), float(k3[i]), d["state"][i]) for i in np.nonzero((np.abs(k1 - a) <= 0.0101) & (np.abs(k3 - b) <= 0.0101))[0]]
        print("  %s star (%g, %g): grid points within 0.01: %s" % (name, a, b, near))
    sp = np.array([("spiral" in x) and not x.startswith("flat") for x in d["state"]])
    print("  deformed answers with a spiral edge: %d %s; k2 <= %.2f, k3 %.2f - %.2f, psi(R) %.2f - %.2f rad"
          % (sp.sum(), dict(collections.Counter(d["state"][sp])), (1 - k1 - k3)[sp].max(), k3[sp].min(), k3[sp].max(),
             d["psi_edge"][sp].min(), d["psi_edge"][sp].max()))


def fig3():
    d = sweep("fig3ab.h5")
    st, rho, psr, pc, h = d["state"], d["axis0"], d["axis1"] / math.pi, d["psi_center"] / math.pi, d["apex_height"]
    print("Fig. 3a-b (phases in units of pi):")
    for w in ("flat", "pointy", "domed"):
        m = np.array([x.startswith(w) for x in st])
        print("  %s: %d, k1/(k1+k3) %.2f - %.2f, psi_R %.3f - %.3f, psi(0) min/median/max %s, height max %.3f; %s"
              % (w, m.sum(), rho[m].min(), rho[m].max(), psr[m].min(), psr[m].max(), np.round(np.percentile(pc[m], [0, 50, 100]), 4),
                 h[m].max(), dict(collections.Counter(st[m]).most_common(6))))
    m = np.array([x.startswith("domed") for x in st])
    print("  domed psi(0) at k1/(k1+k3) < 1: %.3f - %.3f; at 1: %s" % (pc[m & (rho < 1)].min(), pc[m & (rho < 1)].max(), np.round(pc[m & (rho == 1)], 4)))
    for name, (k1, k3, ps) in (("black", (0.5, 1 / 6, 0)), ("turquoise", (2 / 3, 0, 0)), ("pink", (0, 2 / 3, 0.5))):
        i = np.nonzero((np.abs(d["k1"] - k1) < 1e-9) & (np.abs(d["k3"] - k3) < 1e-9) & (np.abs(psr - ps) < 1e-9))[0][0]
        print("  %s star: %s, height %.4f R" % (name, st[i], h[i]))


def fig4():
    print("Fig. 4a:")
    for c in ("black", "cyan", "magenta"):
        d = sweep("fig4a-%s.h5" % c)
        h, k2 = np.abs(d["apex_height"]), d["k2"]
        de = h > FLAT
        print("  %s: height %.4f at k2 = 0, %.4f at k2 = 0.05, %.4f at k2 = 1 (%.4f at 0.975); deformed up to k2 %.3f%s; states %s"
              % (c, h[0], h[2], h[-1], h[-2], k2[de].max(), ", flat from %.3f" % k2[~de].min() if (~de).any() else "",
                 dict(collections.Counter(d["state"]))))


def si():
    print("Fig. S1, S2: cone_height_max of the JSON summaries:")
    for f in ("figS1a", "figS1b", "figS1c", "figS2a", "figS2b", "figS2c"):
        js = json.load(open(os.path.join(W, f + ".json")))
        print("  %s: %d points, eq:m2SI > 0 at %d, largest height %.4f" % (f, js["points"], js["cone_points"], js["cone_height_max"]))
    print("Fig. S3: the boundary along one cut per sub-panel (plot_phase.py --boundaries contours):")
    radii = ["1e-1", "1e-2", "1e-3", "1e-4", "1e-5", "1e-6", "1e-7", "1e-8"]
    for sub, axis, value, what in (("a", 1, 0.3, "kB at sigma = 0.3"), ("b", 0, 0.5, "psi [rad] at k1/(k1+k3) = 1/2"), ("c", 1, 0.2, "k1 at k3 = 0.2")):
        files = [os.path.join(W, "figS3%s-%s.h5" % (sub, D)) for D in radii] + [os.path.join(W, "figS3%s-0.h5" % sub)]
        info, _ = plot_phase.render([files], os.devnull, boundaries=True)
        row = []
        for key, paths in info[0]["boundaries"].items():
            # crossings of the cut: interpolate between consecutive vertices on either side
            xs = []
            for p in paths:
                for a, b in zip(p[:-1], p[1:]):
                    if (a[axis] - value) * (b[axis] - value) <= 0 and a[axis] != b[axis]:
                        t = (value - a[axis]) / (b[axis] - a[axis])
                        xs.append(a[1 - axis] + t * (b[1 - axis] - a[1 - axis]))
            row.append("%s: %s" % (key, ", ".join("%.3f" % x for x in sorted(set(np.round(xs, 4))))))
        print("  (%s) %s: %s" % (sub, what, "; ".join(row)))


if __name__ == "__main__":
    for f in (fig1b, fig1c, fig2, fig3, fig4, si):
        f()
