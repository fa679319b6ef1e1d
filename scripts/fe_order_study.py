#!/usr/bin/python3
"""Convergence of the element orders (-fe_order k): energy errors of Fig. 2c and Fig. 3c
against their continuum values, and the flat aster's lowest director eigenvalue against
its closed form, for k = 1..4 and a range of n; observed orders between successive n.

Usage: scripts/fe_order_study.py NM_EXE [--sizes "24 48 96 192 384 768"] [--markdown] [--contact]

--contact: instead, the self-convergence of a state whose psi sits on a bound over part of
the membrane (Fig. 3e's pointy vortex-to-aster: psi = pi/2 from a contact point to the
edge), with no reference: the energies at each n and the observed orders
log2((E_n - E_2n) / (E_2n - E_4n)) of three successive sizes (the default 15 starts; the
minimum of that label).

The continuum energies REF are the independent spectral solver's (scripts/spectral_reference.py,
docs/validation.md "An independent spectral reference": 14 digits, spread <= 2e-14);
the eigenvalue's closed form is derived in tests/validation/fe_order.py. One start per
solve (the state the scene's answer is: the conical aster of Fig. 2c from a cone, the
pointy aster of Fig. 3c from the flat start), the default solver. tests/validation/fe_order.py
uses the functions below.
"""
import argparse
import math
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OPTS = os.path.join(ROOT, "options")
REF = {"fig2c": 7.7809987103021, "fig3c": 9.5144406224565}
START = {"fig2c": ["-starts", "cone", "-start_phases", "0"], "fig3c": ["-starts", "flat", "-start_phases", "0"]}
K1, K3 = 0.5, 0.4  # Fig. 2c's moduli, for the eigenvalue
DIRECTOR_EXACT = 2 * (K3 - K1) - 2 * (K1 - K3) ** 2 / K3


def summary(exe, args, ranks=1, timeout=120):
    """The JSON summary of a nemamorph command; (returncode, dict or None, stderr)."""
    mpiexec = (shutil.which("mpiexec") or "mpiexec") if ranks > 1 else None
    try:
        return 0, nemamorph.run(args[0], exe=exe, args=args[1:], mpiexec=mpiexec, ranks=ranks, timeout=timeout), ""
    except nemamorph.NemamorphError as e:
        return e.returncode, None, e.stderr


def solve_args(scene, k, n, extra=()):
    return ["solve", "-options_file", os.path.join(OPTS, scene + ".opts"), "-fe_order", str(k), "-n", str(n)] + START[scene] + list(extra)


def stability_args(k, n):
    return ["stability", "-options_file", os.path.join(OPTS, "fig2c.opts"), "-fe_order", str(k), "-n", str(n)]


def order(e_coarse, e_fine):
    return math.log2(e_coarse / e_fine) if e_coarse > 0 and e_fine > 0 else float("nan")


def table(title, rows, sizes, markdown):
    print("\n" + title)
    head = ["k"] + ["n = %d" % n for n in sizes]
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
    else:
        print("  ".join("%-18s" % h for h in head))
    for k, cells in rows:
        line = [str(k)] + cells
        print(("| " + " | ".join(line) + " |") if markdown else "  ".join("%-18s" % c for c in line))


def rows(sizes, measure):
    """One row per order k: measure(k, n) (an error, or None for a failed run) at each n, with
    the observed order from the previous n."""
    out = []
    for k in (1, 2, 3, 4):
        cells, prev = [], None
        for n in sizes:
            if n % k or n < 4:
                cells.append("-")
                continue
            err = measure(k, n)
            if err is None:
                cells.append("failed")
                prev = None
                continue
            cells.append("%.2e" % err + (" (%.2f)" % order(prev, err) if prev else ""))
            prev = err
        out.append((k, cells))
    return out


def contact_study(exe, sizes, markdown):
    label = "pointy vortex-to-aster"
    out = []
    for k in (1, 2, 3, 4):
        energies = []
        for n in sizes:
            rc, d, se = summary(exe, ["solve", "-options_file", os.path.join(OPTS, "fig3e.opts"), "-fe_order", str(k), "-n", str(n)])
            e = [m["energy"] for m in d["minima"] if m["state"] == label] if rc == 0 else []
            energies.append(e[0] if e else float("nan"))
        cells = ["%.10f" % e for e in energies]
        for i in range(2, len(energies)):
            d1, d2 = energies[i - 2] - energies[i - 1], energies[i - 1] - energies[i]
            cells[i] += " (%.2f)" % (math.log2(abs(d1 / d2)) if d2 else float("nan"))
        out.append((k, cells))
    table("Fig. 3e, %s: F (observed order of the last three sizes)" % label, out, sizes, markdown)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("exe")
    ap.add_argument("--sizes", default="12 24 48 96 192 384 768")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--contact", action="store_true")
    a = ap.parse_args()
    sizes = [int(s) for s in a.sizes.split()]
    if a.contact:
        contact_study(a.exe, sizes, a.markdown)
        return 0

    def energy_error(scene):
        def measure(k, n):
            rc, d, se = summary(a.exe, solve_args(scene, k, n))
            return abs(d["energy"] - REF[scene]) / REF[scene] if rc == 0 and d["converged"] else None
        return measure

    def eigen_error(k, n):
        rc, d, se = summary(a.exe, stability_args(k, n))
        return abs(d["lambda_min_director"] - DIRECTOR_EXACT) if rc == 0 else None

    for scene in ("fig2c", "fig3c"):
        table("%s: relative error of F against %.13g (observed order from the previous n)" % (scene, REF[scene]), rows(sizes, energy_error(scene)), sizes, a.markdown)
    table("flat aster (Fig. 2c moduli): error of the lowest director eigenvalue against %.6f" % DIRECTOR_EXACT, rows(sizes, eigen_error), sizes, a.markdown)
    return 0


if __name__ == "__main__":
    sys.exit(main())
