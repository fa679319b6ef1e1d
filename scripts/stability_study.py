#!/usr/bin/python3
"""Convergence tables of the stability module and the plot of the critical k1 against
the core radius, for docs/stability.md.

Usage: scripts/stability_study.py [--exe build/nemamorph] [--png docs/figures/threshold_vs_core.png]
Prints markdown tables on stdout.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib.pyplot as plt  # noqa: E402


def run(exe, *args):
    return nemamorph.run(args[0], exe=exe, args=args[1:])


def convergence_in_n(exe):
    print("### Lowest eigenvalues of the flat states against n (dt mass, Delta = 0.01)\n")
    print("Flat vortex (psi = pi/2) and flat aster (psi = 0), kB = sigma = 0.1, k1 = 0.5, k2 = 0.1, k3 = 0.4.\n")
    print("| grid | n | vortex lambda_shape | vortex lambda_director | aster lambda_shape | aster lambda_director |")
    print("|---|---:|---:|---:|---:|---:|")
    scene = ["-k1", "0.5", "-k2", "0.1", "-k3", "0.4"]
    for grid, ns in (("log", (100, 200, 400, 800, 1600)), ("uniform", (400, 800, 1600, 3200))):
        rows = []
        for n in ns:
            v = run(exe, "stability", *scene, "-grid", grid, "-n", str(n), "-phase", repr(math.pi / 2))
            a = run(exe, "stability", *scene, "-grid", grid, "-n", str(n), "-phase", "0")
            rows.append((n, v["lambda_min_shape"], v["lambda_min_director"], a["lambda_min_shape"], a["lambda_min_director"]))
        for n, *vals in rows:
            print(f"| {grid} | {n} | " + " | ".join(f"{x:.9f}" for x in vals) + " |")
        q = [r[1] for r in rows]
        orders = [math.log2(abs(q[k] - q[k + 1]) / abs(q[k + 1] - q[k + 2])) for k in range(len(q) - 2)]
        print(f"| {grid} | observed order (vortex shape) | " + ", ".join(f"{p:.3f}" for p in orders) + " | | | |")
    print()


def thresholds(exe, radii):
    series = {}
    cases = {
        "aster, sigma = 0": ["-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0"],
        "aster, sigma = 0.1": ["-kB", "0.1", "-sigma", "0.1", "-k2", "0", "-k3", "0"],
        "spiral psi = pi/8, sigma = 0": ["-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0.2", "-phase_mode", "prescribed", "-phase", repr(math.pi / 8)],
    }
    for name, args in cases.items():
        d = run(exe, "threshold", *args, "-threshold_core_radii", ",".join(f"{r:g}" for r in radii))
        series[name] = ([e["critical_value"] for e in d["by_core_radius"]], d["extrapolated_value"], d["analytic_value"])
    print("### Critical k1 of the flat state against the core radius (n = 200, log grid)\n")
    print("Eq. 5 (SI-consistent) is the energy crossing of the flat aster with the exact cone, kB/2 + sigma (1 - Delta^2) / (2 ln(1/Delta)).\n")
    head = " | ".join(series)
    print(f"| Delta | {head} | Eq. 5, sigma = 0.1 |")
    print("|---:|" + "---:|" * (len(series) + 1))
    for k, r in enumerate(radii):
        eq5 = 0.05 + 0.1 * (1 - r * r) / (2 * math.log(1 / r))
        print(f"| {r:g} | " + " | ".join(f"{v[0][k]:.7f}" for v in series.values()) + f" | {eq5:.7f} |")
    print("| extrapolated (a + b/ln(1/Delta)^2) | " + " | ".join(f"{v[1]:.7f}" for v in series.values()) + " | 0.05 |")
    print("| SI eq:43 (Delta -> 0) | " + " | ".join(f"{v[2]:.7f}" for v in series.values()) + " | |")
    print()
    return series


def plot(series, radii, png):
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    colours = ["tab:blue", "tab:red", "tab:green"]
    for (name, (crit, _, analytic)), c in zip(series.items(), colours):
        ax.plot(radii, crit, "o-", color=c, label=f"nemamorph: {name}")
        ax.axhline(analytic, color=c, ls=":", lw=1)
    dense = [10 ** (-e / 4) for e in range(8, 65)]
    ax.plot(dense, [0.05 + 0.1 * (1 - r * r) / (2 * math.log(1 / r)) for r in dense], "--", color="tab:red", lw=1, label="Eq. 5 (SI-consistent), sigma = 0.1")
    ax.set_xscale("log")
    ax.set_xlabel("core radius Delta")
    ax.set_ylabel("critical k1 (flat state loses shape stability)")
    ax.set_title("Linear threshold of the flat disc; dotted: SI eq:43 (Delta -> 0)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", default="build/nemamorph")
    ap.add_argument("--png", default="docs/figures/threshold_vs_core.png")
    a = ap.parse_args()
    convergence_in_n(a.exe)
    radii = [1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 1e-12, 1e-16]
    series = thresholds(a.exe, radii)
    plot(series, radii, a.png)
    print(f"Plot: {a.png}")


if __name__ == "__main__":
    main()
