#!/usr/bin/python3
"""Compare a phase diagram in the two gauges, point by point: the numbers of
docs/figures.md (Fig. 3a, 3b, 4a) and docs/validation.md ("Fig. 3a-b and 4a in the
arclength gauge").

    /usr/bin/python3 scripts/phase_gauges.py MONGE.h5 ARCLENGTH.h5 [--list N]

Both files are sweeps of the same points (matched by their scene values), the first in
the Monge gauge, the second with -gauge arclength, made with -sweep_store_fields (the
answers' gauge_limited and max_abs_phi; overhang is max |phi| > pi/2; near_gauge_bound is max |phi| within 5
degrees of the gauge's bound, pi/2 or pi, and not limited, as in docs/output.md).
Prints, for each file, the points per shape word (the first word of the state label) and
the gauge flags; then the shape words of Monge against arclength (how many points went
from which to which), the points whose label changed, and, for the Monge points that are
gauge-limited or near the bound, what the arclength answers there are: overhanging or
not, their shape words, F(arclength) - F(Monge) and the apex heights; for ratio sweeps
the k1/(k1+k3) and psi_R ranges of each group. --list N prints the first N points of
each group. For line sweeps: where the shape word changes along the line in each gauge,
and --at X,Y,... prints both answers at the points nearest to those parameter values."""
import argparse
import math
import os
import sys
from collections import Counter

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

VALUES = ("k1", "k2", "k3", "kB", "sigma", "phase", "phase_edge", "core_radius", "slope")
BOUND = {"monge": math.pi / 2, "arclength": math.pi}


def gauge_of(f):
    words = str(f.parameters.get("options", "")).split()
    return next((words[k + 1] for k, w in enumerate(words[:-1]) if w == "-gauge"), "monge")


def load(path):
    f = nemamorph.read_sweep(path)
    s = f.points
    npts = len(s["energy"])
    d = {k: np.asarray(s[k], float) for k in VALUES + ("energy", "apex_height", "psi_center", "axis0", "axis1")}
    d["state"] = np.asarray(s["state"]).astype(str)
    d["ok"] = np.asarray(s["converged"]).astype(bool) & np.asarray(s["stable"]).astype(bool)
    d["gauge"] = gauge_of(f)
    d["space"] = f.space
    d["param"] = str(f.attrs.get("param", "axis0"))
    d["known"] = np.zeros(npts, bool)
    d["limited"], d["near"], d["overhang"] = (np.zeros(npts, bool) for _ in range(3))
    d["max_angle"] = np.full(npts, np.nan)
    for k, st in f.fields.items():
        d["known"][k] = True
        d["limited"][k] = bool(st.attrs.get("gauge_limited", 0))
        phi = float(st.attrs.get("max_abs_phi", 0.0))
        d["max_angle"][k] = math.degrees(phi)
        d["near"][k] = not d["limited"][k] and phi >= BOUND[d["gauge"]] - math.radians(5.0)
        d["overhang"][k] = phi > math.pi / 2  # the C rule; /fields/K's own overhang attribute is not filled in
    d["shape"] = np.array([x.split(" ", 1)[0] for x in d["state"]])
    return d


def span(d, m):
    """The k1/(k1+k3) and psi_R ranges of the points of m (ratio sweeps), else the axis0 range."""
    if not m.any():
        return "-"
    a0, a1 = d["axis0"][m], d["axis1"][m]
    if d["space"] == "ratio":
        return "k1/(k1+k3) %.2f-%.2f, psi_R %.3f-%.3f pi" % (a0.min(), a0.max(), a1.min() / math.pi, a1.max() / math.pi)
    return "%s %.3f-%.3f" % (d["param"], a0.min(), a0.max())


def describe(name, d):
    print("%s (%s gauge): %d points, %d converged stable minima; %d with a stored state" % (name, d["gauge"], len(d["energy"]), d["ok"].sum(), d["known"].sum()))
    for w, c in sorted(Counter(d["shape"]).items(), key=lambda t: -t[1]):
        print("  %-10s %5d  %s" % (w, c, span(d, d["shape"] == w)))
    for key in ("limited", "near", "overhang"):
        m = d[key]
        print("  %-10s %5d  %s" % ({"limited": "gauge-lim.", "near": "near bound"}.get(key, key), m.sum(), span(d, m)))
    if d["known"].any():
        print("  largest angle over the points: %.2f deg" % np.nanmax(d["max_angle"]))


def listing(mo, ar, idx, n):
    for i in idx[:n]:
        print("    k1 %.4f k3 %.4f k2 %.4f psi_R %.4f: %s F %.6f h %.4f %.1f deg -> %s F %.6f h %.4f %.1f deg%s"
              % (mo["k1"][i], mo["k3"][i], mo["k2"][i], mo["phase_edge"][i], mo["state"][i], mo["energy"][i], mo["apex_height"][i], mo["max_angle"][i],
                 ar["state"][i], ar["energy"][i], ar["apex_height"][i], ar["max_angle"][i], " overhang" if ar["overhang"][i] else ""))


def group(mo, ar, m, title, n):
    dF = ar["energy"][m] - mo["energy"][m]
    rel = dF / np.abs(mo["energy"][m])
    print("%s: %d points, %s" % (title, m.sum(), span(mo, m)))
    if not m.any():
        return
    print("  Monge shape words %s; arclength answers: %d overhang; shape words %s"
          % (dict(Counter(mo["shape"][m])), ar["overhang"][m].sum(), dict(Counter(ar["shape"][m]))))
    print("  F(arclength) - F(Monge): min %.4g, median %.4g, max %.4g (relative min %.3g, median %.3g, max %.3g)"
          % (dF.min(), np.median(dF), dF.max(), rel.min(), np.median(rel), rel.max()))
    print("  apex height Monge %.4f-%.4f, arclength %.4f-%.4f; largest angle Monge %.2f deg, arclength %.2f-%.2f deg"
          % (mo["apex_height"][m].min(), mo["apex_height"][m].max(), ar["apex_height"][m].min(), ar["apex_height"][m].max(),
             np.nanmax(mo["max_angle"][m]), np.nanmin(ar["max_angle"][m]), np.nanmax(ar["max_angle"][m])))
    print("  psi(0)/pi Monge %.3f-%.3f (median %.3f), arclength %.3f-%.3f (median %.3f)"
          % tuple(v / math.pi for v in (mo["psi_center"][m].min(), mo["psi_center"][m].max(), np.median(mo["psi_center"][m]),
                                         ar["psi_center"][m].min(), ar["psi_center"][m].max(), np.median(ar["psi_center"][m]))))
    if n:
        listing(mo, ar, np.nonzero(m)[0], n)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("monge")
    ap.add_argument("arclength")
    ap.add_argument("--list", type=int, default=0, help="print the first N points of each group")
    ap.add_argument("--at", default="", help="line sweeps: parameter values at which to print both answers (comma-separated)")
    a = ap.parse_args()
    mo, ar = load(a.monge), load(a.arclength)
    if (mo["gauge"], ar["gauge"]) != ("monge", "arclength"):
        sys.exit("phase_gauges: error: want a Monge file and an arclength file, got %s and %s" % (mo["gauge"], ar["gauge"]))
    key = lambda d, i: tuple(round(float(d[k][i]), 12) for k in VALUES)  # noqa: E731
    where = {key(ar, i): i for i in range(len(ar["energy"]))}
    order = [where.get(key(mo, i)) for i in range(len(mo["energy"]))]
    if None in order or len(order) != len(ar["energy"]):
        sys.exit("phase_gauges: error: the files hold different points")
    for k, v in ar.items():
        if isinstance(v, np.ndarray) and v.size == len(order):
            ar[k] = v[order]
    describe(a.monge, mo)
    describe(a.arclength, ar)
    both = mo["ok"] & ar["ok"]
    print("both converged stable minima: %d of %d" % (both.sum(), len(order)))
    print("shape words, Monge -> arclength (points):")
    for (w1, w2), c in sorted(Counter(zip(mo["shape"][both], ar["shape"][both])).items(), key=lambda t: -t[1]):
        print("  %-10s -> %-10s %5d  %s" % (w1, w2, c, span(mo, both & (mo["shape"] == w1) & (ar["shape"] == w2))))
    same = both & (mo["state"] == ar["state"]) & ~mo["limited"] & ~mo["near"]
    dF = ar["energy"][same] - mo["energy"][same]
    if same.any():
        print("same label, Monge neither limited nor near the bound: %d points; F(arclength) - F(Monge) median %.3g, max |.| %.3g "
              "(relative median %.3g); apex heights differ by %.3g at most"
              % (same.sum(), np.median(dF), np.max(np.abs(dF)), np.median(dF / np.abs(mo["energy"][same])),
                 np.max(np.abs(ar["apex_height"][same] - mo["apex_height"][same]))))
        for w in sorted(set(mo["shape"][same])):
            m = same & (mo["shape"] == w)
            r = (ar["energy"][m] - mo["energy"][m]) / np.abs(mo["energy"][m])
            print("  %-8s %5d points: relative F(arclength) - F(Monge) from %.3g to %.3g (median %.3g); apex differs by %.3g at most; %s"
                  % (w, m.sum(), r.min(), r.max(), np.median(r), np.max(np.abs(ar["apex_height"][m] - mo["apex_height"][m])), span(mo, m)))
    relabel = both & (mo["state"] != ar["state"]) & (mo["shape"] == ar["shape"])
    print("same shape word, other director words: %d points, %s" % (relabel.sum(), span(mo, relabel)))
    if a.list:
        for (l1, l2), c in sorted(Counter(zip(mo["state"][relabel], ar["state"][relabel])).items(), key=lambda t: -t[1])[:a.list]:
            print("  %s -> %s: %d" % (l1, l2, c))
    if mo["space"] == "line":
        x = mo["axis0"]
        for name, d in (("Monge", mo), ("arclength", ar)):
            for i in range(len(x) - 1):
                if d["shape"][i] != d["shape"][i + 1]:
                    print("%s: the shape word changes between %s = %.4f (%s, h %.4f) and %.4f (%s, h %.4f)"
                          % (name, d["param"], x[i], d["state"][i], d["apex_height"][i], x[i + 1], d["state"][i + 1], d["apex_height"][i + 1]))
        for v in [float(t) for t in a.at.split(",") if t]:
            i = int(np.argmin(np.abs(x - v)))
            listing(mo, ar, [i], 1)
    group(mo, ar, both & (mo["state"] != ar["state"]), "label changed", a.list)
    group(mo, ar, both & mo["limited"], "Monge gauge-limited", a.list)
    group(mo, ar, both & mo["near"], "Monge near the bound (not limited)", a.list)
    group(mo, ar, both & ar["overhang"], "arclength answer overhangs", a.list)
    group(mo, ar, both & ar["overhang"] & ~mo["near"] & ~mo["limited"], "arclength overhangs, Monge neither limited nor near", a.list)
    return 0


if __name__ == "__main__":
    sys.exit(main())
