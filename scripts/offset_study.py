#!/usr/bin/python3
"""The offset of the flat/deformed boundary from Eq. 5 against the core radius, along
one line through Fig. 1b and one through Fig. 2a (issue #7, docs/validation.md).

    /usr/bin/python3 scripts/offset_study.py [--exe build/nemamorph] [--png docs/figures/offset_vs_core.png]
        [--radii 1e-2,1e-4,1e-8] [--n 200,400] [--markdown FILE]

For each line, core radius Delta and grid size n it finds
  (a) Eq. 5's crossing (SI-consistent, docs/analytic.md), from `nemamorph analytic`;
  (b) the finite-core linear threshold, the zero of the flat aster's lowest shape
      eigenvalue (`nemamorph threshold`, docs/stability.md);
  (c) the numerical flat/deformed boundary from nonlinear solves: a `nemamorph sweep`
      line of 21 points (full multi-start plus continuation at every point) across
      (b); the last flat and the first deformed answer bracket the boundary, and a
      quadratic fit of apex_height^2 against the parameter on the deformed side
      (the normal form of a supercritical pitchfork: h^2 = a (p - p_c) + O((p - p_c)^2))
      gives p_c. Continuity is checked, not assumed: no deformed minimum may exist on
      the flat side (a subcritical transition would show one, with the boundary
      before (b)), and h^2 must be nearly linear in the distance from p_c.
and prints a markdown table (the offsets (b) - (a), (c) - (a), the discretization
change n -> 2n, and a Robin-problem estimate of the offset, explained in
docs/validation.md) and draws the offset against Delta.

Lines (the energy is linear in the moduli, so a line through a vertex of the Fig. 1b
triangle is a one-parameter family):
  Fig. 1b: k1 = k2 = k3 = 0.3 (k = 0.9), sigma = 0.1, kB varied; in the triangle's
           coordinates (kB, sigma, k)/(1 + kB), the segment from (0, 0.1, 0.9) to the
           kB corner. Deformed for kB below the boundary.
  Fig. 2a: kB = sigma = 0.1, k3 = 0.4, k1 varied, k2 = 0.6 - k1 (a row of the simplex
           sweep, through the green star k1 = 0.5). The flat aster's shape Hessian does
           not contain k2 (the twist vanishes to second order at psi = 0), and neither
           does the aster branch near onset (psi = 0 on it); the script checks the first
           (thresholds at two k2) and solves the sweep at k2 = 0.6 - (b), fixed.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCENE = ["-bc_slope", "free", "-bc_phase", "free", "-phase_mode", "field"]

LINES = {
    "fig1b": dict(title="Fig. 1b: k1 = k2 = k3 = 0.3, sigma = 0.1, kB varied", param="kB", fixed=["-k", "0.9", "-sigma", "0.1"],
                  k1=0.3, k3=0.3, kB=None, range=(0.05, 0.9), deformed_below=True, window=0.01),
    "fig2a": dict(title="Fig. 2a: kB = sigma = 0.1, k3 = 0.4, k2 = 0.6 - k1, k1 varied", param="k1", fixed=["-kB", "0.1", "-sigma", "0.1", "-k3", "0.4"],
                  k1=None, k3=0.4, kB=0.1, range=(0.0, 0.3), deformed_below=False, window=0.002),
}


def run_json(exe, *args):
    p = subprocess.run([exe, *args, "-summary_format", "json"], capture_output=True, text=True)
    if p.returncode:
        sys.exit("offset_study: %s failed:\n%s" % (" ".join([exe, *args]), p.stderr))
    return json.loads(p.stdout)


def eq5_crossing(exe, line, delta):
    """(a): Eq. 5 on the line, from `nemamorph analytic` (eq5_k1 = kB/2 + sigma (1 - D^2)/(2 ln(1/D)))."""
    if line["param"] == "k1":
        return run_json(exe, "analytic", *line["fixed"], "-k1", "0.1", "-k2", "0.5", "-core_radius", repr(delta))["eq5_k1"]
    # kB varied: eq5_k1 is linear in kB; solve eq5_k1(kB) = k1 from two evaluations
    f = [run_json(exe, "analytic", *line["fixed"], "-kB", repr(b), "-core_radius", repr(delta))["eq5_k1"] for b in (0.2, 0.6)]
    slope = (f[1] - f[0]) / 0.4
    return 0.2 + (line["k1"] - f[0]) / slope


def linear_threshold(exe, line, delta, n, k2=None):
    """(b): the zero of the flat aster's lowest shape eigenvalue (`nemamorph threshold`)."""
    extra = ["-k2", repr(k2)] if k2 is not None else []
    d = run_json(exe, "threshold", *line["fixed"], *extra, "-threshold_param", line["param"], "-threshold_range", "%r,%r" % line["range"],
                 "-threshold_core_radii", repr(delta), "-n", str(n), "-threshold_tol", "1e-10")
    if d["critical_value"] is None:
        sys.exit("offset_study: no threshold of %s in %s" % (line["param"], line["range"]))
    return d["critical_value"]


def nonlinear_boundary(exe, line, delta, n, p_lin, tmp):
    """(c): a 20-point sweep line across p_lin (p_lin halfway between two points); returns
    the bracket, the fitted p_c and the checks."""
    w = line["window"]
    lo, hi = p_lin - w, p_lin + w
    extra = ["-k2", repr(0.6 - p_lin)] if line["param"] == "k1" else []
    out = os.path.join(tmp, "line.h5")
    p = subprocess.run([exe, "sweep", *line["fixed"], *extra, *SCENE, "-core_radius", repr(delta), "-n", str(n), "-tao_type", "bnls",
                        "-sweep_space", "line", "-sweep_param", line["param"], "-sweep_range", "%r,%r" % (lo, hi), "-sweep_points", "20",
                        "-sweep_output", out, "-sweep_quiet", "-sweep_overwrite"], capture_output=True, text=True)
    if p.returncode:
        sys.exit("offset_study: sweep failed:\n" + p.stderr)
    with h5py.File(out, "r") as f:
        s, m = f["sweep"], f["minima"]
        pv = s[line["param"]][:]
        h = np.abs(s["apex_height"][:])
        ok = (s["converged"][:] == 1) & (s["stable"][:] == 1)
        off = m["offset"][:]
        mh = np.abs(m["apex_height"][:])
        labels = [(x.decode() if isinstance(x, bytes) else x) for x in s["state"][:]]
        mlabels = [(x.decode() if isinstance(x, bytes) else x) for x in m["state"][:]]
        # every stable minimum at every point that is not flat (max |phi| >= 1e-3 rad): a
        # deformed state coexisting with the flat one
        minima_deformed = [[(mlabels[j], float(mh[j])) for j in range(off[i], off[i + 1]) if not mlabels[j].startswith("flat")] for i in range(len(pv))]
    if not ok.all():
        sys.exit("offset_study: the sweep has answers that are not converged stable minima: %s" % labels)
    # deformed: the answer's label is not flat (max |phi| >= 1e-3 rad, docs/model.md); near
    # the threshold a flat answer keeps a small residual tilt (state error ~ gatol / lambda,
    # lambda -> 0 there), so the apex height alone is not the criterion
    deformed = np.array([not x.startswith("flat") for x in labels])
    # along the line from the flat side to the deformed side
    order = np.argsort(-pv if line["deformed_below"] else pv)
    seq = deformed[order]
    first = int(np.argmax(seq))
    monotone = bool(seq.any() and not seq[:first].any() and seq[first:].all())
    if not monotone:
        sys.exit("offset_study: flat and deformed answers do not form one boundary along the line: %s" % list(zip(pv[order], h[order])))
    flat_side = order[:first]
    coexisting = sum(len(minima_deformed[i]) for i in flat_side)
    bracket = sorted((float(pv[order[first - 1]]), float(pv[order[first]]))) if first > 0 else None
    dpts = order[first:]
    coef = np.polyfit(pv[dpts], h[dpts] ** 2, 2)
    roots = np.roots(coef)
    roots = roots[np.isreal(roots)].real
    p_c = float(roots[np.argmin(np.abs(roots - p_lin))])
    slope = np.polyval(np.polyder(coef), p_c)
    # the quadratic term's share of h^2 at the far end of the window: small for a pitchfork
    dist = np.abs(pv[dpts] - p_c).max()
    curvature_share = abs(coef[0]) * dist ** 2 / abs(slope * dist)
    return dict(bracket=bracket, p_c=p_c, coexisting=coexisting, curvature_share=curvature_share, npoints=len(pv), h_max=float(h.max()))


def robin_estimate(line, delta):
    """The offset predicted by the shape block of the flat aster per unit t = ln r
    (docs/stability.md): (kB/4 + k3) phi_t^2 + (kB/4 - k1/2 + sigma e^{2t}/2) phi^2 on
    [ln Delta, 0], with Robin terms kB/4 phi^2 at both ends (the edge, and the core with
    its cap). With the tension to first order (its mean over the constant mode, which is
    Eq. 5's term), the threshold is k1 = Eq. 5 + 2 c kappa^2, with c = kB/4 + k3, beta = kB/4
    and x = kappa T/2 the root of x tan x = beta T/(2 c), T = ln(1/Delta). Small beta T/c:
    2 c kappa^2 = kB/T - kB^2/(24 c) + ... (the cap); k3 = 0: (kB/2) pi^2/(T + 2)^2 (stability.md)."""
    T = math.log(1 / delta)

    def bump(kB, k3):
        c, beta = kB / 4 + k3, kB / 4
        eps = beta * T / (2 * c)
        lo, hi = 0.0, math.pi / 2 - 1e-15
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if mid * math.tan(mid) < eps else (lo, mid)
        kappa = 2 * lo / T
        return 2 * c * kappa ** 2

    sigma = 0.1
    eq5 = lambda kB: kB / 2 + sigma * (1 - delta ** 2) / (2 * T)  # noqa: E731
    if line["param"] == "k1":
        return bump(line["kB"], line["k3"])
    # kB varied: solve k1 = eq5(kB) + bump(kB) for kB, minus Eq. 5's kB
    lo, hi = 0.0, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if eq5(mid) + bump(mid, line["k3"]) < line["k1"] else (lo, mid)
    kb_eq5 = 2 * (line["k1"] - sigma * (1 - delta ** 2) / (2 * T))
    return lo - kb_eq5


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--exe", default="build/nemamorph")
    ap.add_argument("--png", default="docs/figures/offset_vs_core.png")
    ap.add_argument("--radii", default="1e-2,1e-4,1e-8")
    ap.add_argument("--n", default="200,400")
    ap.add_argument("--markdown", help="also write the table to this file")
    a = ap.parse_args()
    radii = [float(x) for x in a.radii.split(",")]
    ns = [int(x) for x in a.n.split(",")]
    rows, results = [], {}
    with tempfile.TemporaryDirectory(prefix="nm-offset-") as tmp:
        for key, line in LINES.items():
            if line["param"] == "k1":
                t1 = linear_threshold(a.exe, line, radii[0], ns[0], k2=0.1)
                t2 = linear_threshold(a.exe, line, radii[0], ns[0], k2=0.9)
                if abs(t1 - t2) > 1e-9:
                    sys.exit("offset_study: the flat aster's threshold depends on k2 (%r, %r): the Fig. 2a line needs k2 = 0.6 - k1 in the search" % (t1, t2))
            for delta in radii:
                eq5 = eq5_crossing(a.exe, line, delta)
                est = robin_estimate(line, delta)
                for n in ns:
                    p_lin = linear_threshold(a.exe, line, delta, n)
                    nl = nonlinear_boundary(a.exe, line, delta, n, p_lin, tmp)
                    results[(key, delta, n)] = dict(eq5=eq5, lin=p_lin, est=est, **nl)
                    print("  %s Delta %g n %d: Eq. 5 %.7f, linear %.7f, nonlinear %.7f (bracket %s)" % (key, delta, n, eq5, p_lin, nl["p_c"], nl["bracket"]), file=sys.stderr)
    # the table
    out = []
    out.append("| line | Delta | n | (a) Eq. 5 | (b) linear threshold | (c) nonlinear boundary (fit) | (c) bracket: last flat, first deformed | (c) - (b) | offset (b) - (a) | offset change n -> 2n | Robin estimate of the offset | deformed minima on the flat side | curvature share of h^2 |")
    out.append("|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|")
    for key, line in LINES.items():
        for delta in radii:
            for k, n in enumerate(ns):
                r = results[(key, delta, n)]
                change = "" if k == 0 else "%+.2e" % ((r["lin"] - r["eq5"]) - (results[(key, delta, ns[k - 1])]["lin"] - r["eq5"]))
                br = "[%.6f, %.6f]" % tuple(r["bracket"]) if r["bracket"] else "none"
                out.append("| %s (%s) | %g | %d | %.7f | %.7f | %.7f | %s | %+.1e | %+.7f | %s | %+.7f | %d | %.3f |"
                           % (key, line["param"], delta, n, r["eq5"], r["lin"], r["p_c"], br, r["p_c"] - r["lin"], r["lin"] - r["eq5"], change, r["est"], r["coexisting"], r["curvature_share"]))
    text = "\n".join(out)
    print(text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text + "\n")
    # the plot
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.3), dpi=120)
    dense = np.logspace(-1.5, -9, 80)
    for ax, (key, line) in zip(axes, LINES.items()):
        for n, mk in zip(ns, ("o", "s")):
            ax.plot(radii, [results[(key, d, n)]["lin"] - results[(key, d, n)]["eq5"] for d in radii], mk + "-", mfc="none", ms=8, label="(b) linear threshold - Eq. 5, n = %d" % n)
            ax.plot(radii, [results[(key, d, n)]["p_c"] - results[(key, d, n)]["eq5"] for d in radii], "x", ms=7, label="(c) nonlinear boundary - Eq. 5, n = %d" % n)
        ax.plot(dense, [robin_estimate(line, d) for d in dense], "--", color="gray", lw=1, label="Robin estimate (cap + edge, constant-mode relaxation)")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xscale("log")
        ax.invert_xaxis()
        ax.set_xlabel("core radius Delta")
        ax.set_ylabel("boundary - Eq. 5, in %s" % line["param"])
        ax.set_title(line["title"], fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(a.png) or ".", exist_ok=True)
    fig.savefig(a.png)
    print("\nwrote " + a.png, file=sys.stderr)


if __name__ == "__main__":
    main()
