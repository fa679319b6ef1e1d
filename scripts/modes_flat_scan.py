#!/usr/bin/env python3
"""The angular modes of the flat states of Fig. 1b and 1c (issue 13, phase 1): the lowest
shape eigenvalue of every m in 0..M along lines of the two phase diagrams, from
`nemamorph stability -stability_modes 0:M` (projected core), and per m the first value
of the line where it is negative. Prints markdown tables (docs/stability.md).

Usage: /usr/bin/python3 scripts/modes_flat_scan.py [BUILD_DIR] (default build)
"""
import json
import os
import subprocess
import sys

EXE = os.path.join(sys.argv[1] if len(sys.argv) > 1 else "build", "nemamorph")
M = 4
N = 200


def lowest_shape(args):
    out = subprocess.run([EXE, "stability", "-n", str(N), "-summary_format", "json", "-stability_modes", "0:%d" % M] + args, check=True, capture_output=True, text=True).stdout
    js = json.loads(out)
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


def main():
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
