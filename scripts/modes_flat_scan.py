#!/usr/bin/env python3
"""The angular modes of the flat states of Fig. 1b and 1c (issue 13, phase 1): the lowest
shape eigenvalue of every m in 0..M along lines of the two phase diagrams, from
`nemamorph stability -stability_modes 0:M` (projected core), and per m the first value
of the line where it is negative. Prints markdown tables (docs/stability.md).

With --convergence: instead, the lowest shape and director eigenvalues of m = 1, 2, 4
of the flat aster and vortex of Fig. 2c's moduli against n, with observed orders.

With --intrinsic: the tables with -core_model intrinsic.

Usage: /usr/bin/python3 scripts/modes_flat_scan.py [BUILD_DIR] [--convergence] [--intrinsic]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
EXE = os.path.join(ARGS[0] if ARGS else "build", "nemamorph")
M = 4
N = 200


def lowest_shape(args):
    core = ["-core_model", "intrinsic" if "--intrinsic" in sys.argv else "projected"]
    js = nemamorph.run("stability", exe=EXE, args=["-n", str(N), "-stability_modes", "0:%d" % M] + core + args)
    # None: the eigen-solve of that block did not converge (printed n/c)
    return {b["m"]: (b["eigenvalues"][0] if b["converged"] and b["eigenvalues"] else None) for b in js["modes"] if b["block"] == "shape"}


def table(title, name, values, make_args):
    print("\n%s\n" % title)
    print("| %s | " % name + " | ".join("m = %d" % m for m in range(M + 1)) + " |")
    print("|---:|" + "---:|" * (M + 1))
    rows = []
    for v in values:
        lam = lowest_shape(make_args(v))
        rows.append((v, lam))
        print("| %g | " % v + " | ".join("n/c" if lam[m] is None else "%.4f" % lam[m] for m in range(M + 1)) + " |")
    first = []
    for m in range(M + 1):
        neg = [v for v, lam in rows if lam[m] is not None and lam[m] < 0]
        first.append("%g" % neg[0] if neg else "none")
    print("| first negative | " + " | ".join(first) + " |")


def convergence():
    import math
    fig2c = ["-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4"]
    ns = [100, 200, 400, 800]
    for psi, label in (("0", "aster"), ("1.5707963267948966", "vortex")):
        print("\nFlat %s, Fig. 2c moduli: lowest eigenvalue per m and block against n\n" % label)
        print("| m | block | " + " | ".join("n = %d" % n for n in ns) + " | observed orders |")
        print("|---:|---|" + "---:|" * len(ns) + "---|")
        vals = {}
        for n in ns:
            js = nemamorph.run("stability", exe=EXE, args=["-n", str(n), "-phase", psi, "-stability_modes", "1,2,4", "-stability_nev", "1"] + fig2c)
            for b in js["modes"]:
                vals.setdefault((b["m"], b["block"]), []).append(b["eigenvalues"][0])
        for (m, block), v in sorted(vals.items()):
            orders = [math.log2(abs(v[i] - v[i + 1]) / abs(v[i + 1] - v[i + 2])) for i in range(len(v) - 2)]
            print("| %d | %s | " % (m, block) + " | ".join("%.9f" % x for x in v) + " | " + ", ".join("%.2f" % o for o in orders) + " |")


def main():
    if "--convergence" in sys.argv:
        convergence()
        return
    ks = [0.3, 0.4, 0.5, 0.55, 0.6, 0.65, 0.7, 0.8]
    for sigma in (0.0, 0.1):
        table("Fig. 1b, aster (free phase), k1 = k2 = k3 = k/3, kB = 1 - k - sigma, sigma = %g: lowest shape eigenvalue" % sigma, "k", ks,
              lambda k, s=sigma: ["-kB", repr(1 - k - s), "-sigma", repr(s), "-k1", repr(k / 3), "-k2", repr(k / 3), "-k3", repr(k / 3)])
    ratios = [0.0, 0.25, 0.5, 0.75, 1.0]
    for psi, label in ((0.0, "aster psi = 0"), (0.3927, "spiral psi = pi/8"), (1.5707963267948966, "vortex psi = pi/2")):
        table("Fig. 1c, %s (prescribed), kB = sigma = 0.1, k2 = 0, k1 + k3 = 1: lowest shape eigenvalue" % label, "k1/(k1+k3)", ratios,
              lambda x, p=psi: ["-kB", "0.1", "-sigma", "0.1", "-k1", repr(x), "-k2", "0", "-k3", repr(1 - x), "-phase_mode", "prescribed", "-phase", repr(p)])


if __name__ == "__main__":
    main()
