#!/usr/bin/env python3
"""The convergence of the arclength gauge with n (issue 16; docs/validation.md, "The
arclength gauge"): one start of Fig. 2c (interior: the conical aster) and of Fig. 3d (the
overhanging bulb) at n = 100, 200, ..., 1600, the energy, its successive differences and
the observed order p = log2(|F_n - F_2n| / |F_2n - F_4n|), the largest tangent angle and
the neck, and for Fig. 2c the error against model.md's continuum value (an independent
spectral solver). Prints a markdown table.

Usage: scripts/arclength_convergence.py [NEMAMORPH] (default build/nemamorph)
"""
import json
import math
import os
import subprocess
import sys

EXE = sys.argv[1] if len(sys.argv) > 1 else "build/nemamorph"
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
NS = [100, 200, 400, 800, 1600]
SCENES = [("fig2c", ["-starts", "cone", "-start_phases", "0"], 7.7809987103021), ("fig3d", ["-starts", "flat", "-start_phases", "0.8"], None)]


def solve(scene, starts, n):
    argv = [EXE, "solve", "-options_file", os.path.join(ROOT, "options", scene + ".opts"), "-n", str(n), "-gauge", "arclength", "-tao_type", "bnls", "-solve_stability", "false", "-tao_gatol", "1e-11", "-summary_format", "json", "-quiet"] + starts
    d = json.loads(subprocess.run(argv, check=True, capture_output=True, text=True).stdout)
    if not d["converged"]:
        sys.exit("%s n %d did not converge" % (scene, n))
    return d


for scene, starts, reference in SCENES:
    rows = [solve(scene, starts, n) for n in NS]
    F = [r["energy"] for r in rows]
    print("### %s (`%s`)\n" % (scene, " ".join(["nemamorph solve -options_file options/%s.opts -gauge arclength -tao_type bnls -solve_stability false -tao_gatol 1e-11" % scene] + starts + ["-n N"])))
    print("| n | F | F_n - F_2n | observed order | max angle (deg) | neck | apex |%s" % (" F - F_continuum |" if reference else ""))
    print("|---:|---:|---:|---:|---:|---:|---:|%s" % ("---:|" if reference else ""))
    for k, n in enumerate(NS):
        diff = F[k] - F[k + 1] if k + 1 < len(F) else None
        order = math.log2(abs(F[k] - F[k + 1]) / abs(F[k + 1] - F[k + 2])) if k + 2 < len(F) else None
        r = rows[k]
        cells = [str(n), "%.10f" % F[k], "%.3e" % diff if diff is not None else "-", "%.2f" % order if order is not None else "-", "%.2f" % (r["max_abs_phi"] * 180 / math.pi), "%.4f" % r["min_radius"], "%.5f" % r["apex_height"]]
        if reference:
            cells.append("%.3e" % (F[k] - reference))
        print("| " + " | ".join(cells) + " |")
    print()
