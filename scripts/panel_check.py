#!/usr/bin/python3
"""Numbers for docs/validation.md "Phase diagrams against the paper": what a sweep file
says about the points the paper's text and captions make, panel by panel.

    /usr/bin/python3 scripts/panel_check.py PANEL SWEEP.h5 [SWEEP2.h5 SWEEP3.h5] [--exe build/nemamorph]

PANEL is one of
  fig1b  (triangle k + kB + sigma = 1): per sigma row, the flat/deformed boundary in kB
         (last deformed, first flat answer), the linear threshold interpolated from the
         recorded flat-state eigenvalue lambda_min_shape, Eq. 5 (SI-consistent and as
         printed, with the factor-2 slip, shared/paper/README.md); the director of the
         deformed answers; the gauge-limited points;
  fig1c  (ratio over the prescribed phase): per phase row, the deformed range of
         k1/(k1+k3) and the zero of SI eq:m2SI (the green line); per ratio, the phase
         of the highest answer; the height of the vortex row;
  fig2ab (simplex): per k3 row, the flat-aster/deformed boundary against Eq. 5 and the
         linear threshold, the deformed/flat-vortex boundary against Eq. 6 (red line),
         the director at the core of the deformed answers, where the edge phase is a
         spiral; the answer at the green star;
  fig3ab (ratio over psi_R, clamped edge): the map of answer labels (one letter each)
         and the answers at the stars;
  fig4a  (three k2 lines: black, cyan, magenta): apex height against k2.
The closed forms come from `nemamorph analytic` (docs/analytic.md), never re-coded here.
Flat means the answer's label is flat (max |phi| < 1e-3 rad, docs/model.md).
"""
import argparse
import json
import math
import subprocess
import sys

import h5py
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        s = f["sweep"]
        d = {k: s[k][:] for k in s.keys() if k not in ("state", "start")}
        d["state"] = np.array([(x.decode() if isinstance(x, bytes) else x) for x in s["state"][:]])
        d["start"] = np.array([(x.decode() if isinstance(x, bytes) else x) for x in s["start"][:]])
        d["attrs"] = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        d["n"] = int(f["parameters"].attrs["n"])
        d["core_radius"] = float(f["parameters"].attrs["core_radius"])
    d["flat"] = np.array([x.startswith("flat") for x in d["state"]])
    d["ok"] = (d["converged"] == 1) & (d["stable"] == 1)
    return d


class Analytic:
    def __init__(self, exe):
        self.exe = exe

    def __call__(self, *args):
        p = subprocess.run([self.exe, "analytic", *args, "-summary_format", "json"], capture_output=True, text=True)
        if p.returncode:
            sys.exit("panel_check: nemamorph analytic %s failed: %s" % (" ".join(args), p.stderr))
        return json.loads(p.stdout)


def sign_change(x, y):
    """Linear interpolation of the first sign change of y along x (sorted), or None."""
    for k in range(len(x) - 1):
        if np.isfinite(y[k]) and np.isfinite(y[k + 1]) and (y[k] < 0) != (y[k + 1] < 0):
            return x[k] + (x[k + 1] - x[k]) * y[k] / (y[k] - y[k + 1])
    return None


def rows(d, key, order):
    """(value, indices sorted by `order`) per distinct value of d[key]; the value as stored."""
    for v in np.unique(d[key].round(12)):
        i = np.where(np.abs(d[key] - v) < 1e-9)[0]
        yield float(d[key][i[0]]), i[np.argsort(d[order][i])]


def header(d, path):
    print("file %s: %s, n %d, Delta %g, starts %s, %d points: %d converged stable minima, %d not converged"
          % (path, d["attrs"].get("description"), d["n"], d["core_radius"], d["attrs"].get("starts"), len(d["energy"]), d["ok"].sum(), (d["converged"] == 0).sum()))


def fig1b(d, an):
    c1 = an("-kB", "0", "-sigma", "1", "-k", "1", "-core_radius", repr(d["core_radius"]))["eq5_k1"]  # Eq. 5 = kB/2 + c1 sigma
    print("Eq. 5 (SI-consistent): k/3 = kB/2 + %.6f sigma; as printed: k/3 = kB/2 + %.6f sigma. With k = 1 - kB - sigma the crossing is kB* = 1.2 ((1 - sigma)/3 - c sigma)." % (c1, 2 * c1))
    print("| sigma | last deformed kB | first flat kB | linear threshold kB (lambda_min_shape = 0) | Eq. 5 kB* | Eq. 5 as printed kB* | deformed answers: labels |")
    print("|---:|---:|---:|---:|---:|---:|---|")
    for sg, i in rows(d, "sigma", "kB"):
        kb, flat = d["kB"][i], d["flat"][i]
        dj = i[~flat]
        last_def = kb[~flat].max() if (~flat).any() else None
        first_flat = kb[flat & (kb > (last_def if last_def is not None else -1))].min() if flat.any() else None
        lin = sign_change(kb, d["lambda_min_shape"][i])
        eq5 = 1.2 * ((1 - sg) / 3 - c1 * sg)
        eq5p = 1.2 * ((1 - sg) / 3 - 2 * c1 * sg)
        labs = sorted(set(d["state"][dj]))
        fmt = lambda v: "-" if v is None else "%.2f" % v  # noqa: E731
        print("| %.2f | %s | %s | %s | %s | %s | %s |" % (sg, fmt(last_def), fmt(first_flat), "-" if lin is None else "%.4f" % lin,
                                                         "%.4f" % eq5 if eq5 > 0 else "none", "%.4f" % eq5p if eq5p > 0 else "none", ", ".join(labs)))
    dd = ~d["flat"] & d["ok"]
    print("deformed answers: %d; psi at the core in [%.3g, %.3g], at the edge in [%.3g, %.3g]; apex height %.3g to %.3g; %d at kB = 0 with apex height > 10 (gauge-limited cones)"
          % (dd.sum(), d["psi_center"][dd].min(), d["psi_center"][dd].max(), d["psi_edge"][dd].min(), d["psi_edge"][dd].max(),
             d["apex_height"][dd].min(), d["apex_height"][dd].max(), ((d["kB"] == 0) & (d["apex_height"] > 10)).sum()))
    bad = np.where(~d["ok"])[0]
    for j in bad:
        print("not a converged minimum: kB %.2f sigma %.2f k %.2f: %s (%s)" % (d["kB"][j], d["sigma"][j], 3 * d["k1"][j], d["state"][j], d["start"][j][:90]))
    flats = d["flat"] & d["ok"]
    print("flat answers: %d (%s)" % (flats.sum(), ", ".join("%d %s" % (np.sum(d["state"][flats] == s), s) for s in sorted(set(d["state"][flats])))))


def fig1c(d, an):
    delta = repr(d["core_radius"])
    print("| psi | deformed k1/(k1+k3) | SI eq:m2SI = 0 at k1/(k1+k3) | max apex height in the row (at k1/(k1+k3)) |")
    print("|---:|---|---:|---|")
    for psi, i in rows(d, "phase", "axis0"):
        x, flat, h = d["axis0"][i], d["flat"][i], d["apex_height"][i]
        m2 = lambda r: an("-kB", "0.1", "-sigma", "0.1", "-k1", repr(r), "-k2", "0", "-k3", repr(1 - r), "-phase_mode", "prescribed", "-phase", repr(float(psi)), "-core_radius", delta)["cone_slope2"]  # noqa: E731
        a, b = 0.0, 1.0
        fa, fb = m2(a), m2(b)
        root = "m^2 %s 0 for every ratio" % (">" if fa > 0 else "<")
        if (fa < 0) != (fb < 0):
            for _ in range(30):  # regula falsi (Illinois); m2 is smooth in the ratio
                c = b - fb * (b - a) / (fb - fa)
                fc = m2(c)
                if abs(fc) < 1e-10 or abs(b - a) < 1e-7:
                    break
                if (fc < 0) == (fb < 0):
                    fa *= 0.5
                else:
                    a, fa = b, fb
                b, fb = c, fc
            root = "%.4f" % c
        dx = x[~flat]
        rng = "none" if len(dx) == 0 else ("%.2f-%.2f" % (dx.min(), dx.max()) if len(dx) == np.sum(~flat) else "")
        if len(dx) and not np.all(np.isin(np.round(x[(x >= dx.min()) & (x <= dx.max())], 9), np.round(dx, 9))):
            rng += " (not contiguous)"
        k = np.argmax(h)
        print("| %.4f | %s | %s | %.3f (%.2f) |" % (psi, rng, root, h[k], x[k]))
    print("| k1/(k1+k3) | phase of the highest answer | its apex height | apex height at psi = 0 |")
    print("|---:|---:|---:|---:|")
    for r, i in rows(d, "axis0", "phase"):
        h = d["apex_height"][i]
        k = np.argmax(h)
        print("| %.2f | %.4f | %.3f | %.3f |" % (r, d["phase"][i][k], h[k], h[0]))


def fig2ab(d, an):
    delta = repr(d["core_radius"])
    eq5 = an("-kB", "0.1", "-sigma", "0.1", "-core_radius", delta)["eq5_k1"]
    print("Eq. 5 (SI-consistent): k1 = %.5f (any k3)" % eq5)
    print("| k3 | first deformed k1 from k1 = 0 | linear threshold k1 | last deformed k1 | first flat k1 above it (its state) | Eq. 6 k1 (red line) | deformed answers: labels | psi_edge > 0.05 at k1 |")
    print("|---:|---:|---:|---:|---|---:|---|---|")
    for k3, i in rows(d, "k3", "k1"):
        if abs(k3 * 10 - round(k3 * 10)) > 1e-9:
            continue  # every 0.1 in k3
        k1, flat = d["k1"][i], d["flat"][i]
        defo = np.where(~flat)[0]
        lin = sign_change(k1, d["lambda_min_shape"][i])
        eq6 = an("-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0", "-k3", repr(float(k3)), "-core_radius", delta)["eq6_k1"]
        if len(defo):
            first_def, last_def = k1[defo[0]], k1[defo[-1]]
            above = [j for j in range(defo[-1] + 1, len(i)) if flat[j]]
            after = "%.2f (%s)" % (k1[above[0]], d["state"][i][above[0]]) if above else "none (deformed to k2 = 0)"
            labs = ", ".join("%d %s" % (np.sum(d["state"][i][defo] == s), s) for s in sorted(set(d["state"][i][defo])))
        else:
            first_def = last_def = None
            after, labs = "-", "none"
        sp = k1[(d["psi_edge"][i] > 0.05) & ~flat]
        fmt = lambda v: "-" if v is None else "%.2f" % v  # noqa: E731
        print("| %.1f | %s | %s | %s | %s | %s | %s | %s |" % (k3, fmt(first_def), "-" if lin is None else "%.4f" % lin, fmt(last_def), after,
                                                            "%.4f" % eq6 if eq6 <= 1 - k3 else "%.4f (beyond k2 = 0)" % eq6, labs,
                                                            "%.2f-%.2f" % (sp.min(), sp.max()) if len(sp) else "none"))
    dd = ~d["flat"] & d["ok"]
    print("deformed answers: %d, psi at the core above 0.05 at %d of them (max %.3g); edge phase a spiral (0.05 < psi_edge < pi/2 - 0.05) at %d; flat answers: %d flat aster, %d flat vortex"
          % (dd.sum(), np.sum(d["psi_center"][dd] > 0.05), d["psi_center"][dd].max(), np.sum((d["psi_edge"] > 0.05) & (d["psi_edge"] < math.pi / 2 - 0.05) & dd),
             np.sum(d["state"] == "flat aster"), np.sum(d["state"] == "flat vortex")))
    j = np.where((np.abs(d["k1"] - 0.5) < 1e-9) & (np.abs(d["k3"] - 0.4) < 1e-9))[0]
    if len(j):
        j = j[0]
        print("green star (0.5, 0.1, 0.4): %s, apex height %.4f, energy %.8f" % (d["state"][j], d["apex_height"][j], d["energy"][j]))


LETTERS = {"flat aster": "a", "flat vortex": "v"}


def fig3ab(d, an):
    del an
    codes = {}
    print("Answer labels over k1/(k1+k3) (columns, 0 to 1) and psi_R (rows, pi/2 at the top); key below.\n")
    print("```")
    xs = np.unique(d["axis0"].round(12))
    for psi, i in sorted(rows(d, "phase_edge", "axis0"), key=lambda t: -t[0]):
        line = ""
        for j in i:
            s = d["state"][j]
            if s not in codes:
                codes[s] = LETTERS.get(s, chr(ord("A") + len([c for c in codes if c not in LETTERS])))
            line += codes[s]
        print("psi_R %.3f  %s" % (psi, line))
    print("k1/(k1+k3)  %s" % "".join("|" if abs(10 * x - round(10 * x)) < 1e-9 else " " for x in xs) + "  (| at 0, 0.1, ..., 1)")
    print("```\n")
    print("| letter | label | points | apex height range |")
    print("|---|---|---:|---|")
    for s, c in codes.items():
        m = d["state"] == s
        print("| %s | %s | %d | %.3g - %.3g |" % (c, s, m.sum(), d["apex_height"][m].min(), d["apex_height"][m].max()))
    for name, r, psi in (("black (Fig. 3c)", 0.75, 0.0), ("turquoise (Fig. 3d)", 1.0, 0.0), ("pink (Fig. 3e)", 0.0, math.pi / 2)):
        j = np.where((np.abs(d["axis0"] - r) < 1e-9) & (np.abs(d["phase_edge"] - psi) < 1e-9))[0]
        if len(j):
            j = j[0]
            print("%s star, k1/(k1+k3) = %.2f, psi_R = %.4f: %s, apex height %.4f, psi_center %.3f, energy %.6f" % (name, r, psi, d["state"][j], d["apex_height"][j], d["psi_center"][j], d["energy"][j]))


def fig4a(ds, an):
    del an
    names = ("black (k1 = 1/2, k3 = 1/6, psi_R = 0)", "cyan (k1 = 2/3, k3 = 0, psi_R = 0)", "magenta (k1 = 0, k3 = 2/3, psi_R = pi/2)")
    k2 = ds[0]["k2"]
    print("| k2 | " + " | ".join(names[:len(ds)]) + " |")
    print("|---:|" + "---|" * len(ds))
    for j in range(len(k2)):
        print("| %.2f | " % k2[j] + " | ".join("%.4f %s" % (d["apex_height"][j], d["state"][j]) + ("" if d["ok"][j] else " (NOT a converged minimum)") for d in ds) + " |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("panel", choices=("fig1b", "fig1c", "fig2ab", "fig3ab", "fig4a"))
    ap.add_argument("files", nargs="+")
    ap.add_argument("--exe", default="build/nemamorph")
    a = ap.parse_args()
    ds = [load(p) for p in a.files]
    for d, p in zip(ds, a.files):
        header(d, p)
    an = Analytic(a.exe)
    if a.panel == "fig4a":
        fig4a(ds, an)
    else:
        globals()[a.panel](ds[0], an)


if __name__ == "__main__":
    main()
