#!/usr/bin/env python3
"""The angular modes of the solved states of Fig. 2c, 2d and 3c (issue 13, phase 2):
per state, core model and core radius, the lowest eigenvalue of every m in 0..4 (the
lowest of its blocks: mixed where shape and director couple) and its verdict, from
`nemamorph stability -stability_state solved -stability_modes 0:4`. Prints a markdown
table (docs/stability.md, "phase 2: solved states").

With --convergence: the lowest eigenvalue of m = 1, 2 of the Fig. 2c and 3c states
against n (100, 200, 400, 800) with the observed orders.

Usage: /usr/bin/python3 scripts/modes_solved_scan.py [BUILD_DIR] [--convergence]
"""
import json
import math
import os
import subprocess
import sys

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
EXE = os.path.join(ARGS[0] if ARGS else "build", "nemamorph")
N = 200
# Fig. 2d's answer is the flat vortex; its spiral cone is reached from a cone start
STATES = [("Fig. 2c", ["-options_file", "options/fig2c.opts"]),
          ("Fig. 2d", ["-options_file", "options/fig2d.opts", "-starts", "cone", "-start_phases", "0.8"]),
          ("Fig. 3c", ["-options_file", "options/fig3c.opts"])]


def run(args, modes, n):
    out = subprocess.run([EXE, "stability", "-stability_state", "solved", "-n", str(n), "-summary_format", "json", "-stability_nev", "2", "-stability_modes", modes] + args,
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def lowest(js, m):
    blocks = [b for b in js["modes"] if b["m"] == m]
    values = [b["eigenvalues"][0] for b in blocks if b["eigenvalues"]]
    verdicts = {b["verdict"] for b in blocks}
    verdict = "unstable" if "unstable" in verdicts else ("stable" if verdicts == {"stable"} else "/".join(sorted(verdicts)))
    kinds = "+".join(b["block"][0] for b in blocks)
    return min(values) if values else float("nan"), verdict, kinds


def table():
    print("| state | core | Delta | " + " | ".join("m = %d" % m for m in range(5)) + " |")
    print("|---|---|---:|" + "---|" * 5)
    for name, args in STATES:
        for core in ("projected", "intrinsic"):
            for delta in ("0.01", "0.005", "0.02"):
                if core == "intrinsic" and delta != "0.01":
                    continue
                js = run(args + ["-core_model", core, "-core_radius", delta], "0:4", N)
                cells = []
                for m in range(5):
                    lam, verdict, kinds = lowest(js, m)
                    cells.append("%.4g %s (%s)" % (lam, verdict, kinds))
                print("| %s (%s) | %s | %s | %s |" % (name, js["state"], core, delta, " | ".join(cells)))


def convergence():
    ns = (100, 200, 400, 800)
    print("| state | m | " + " | ".join("n = %d" % n for n in ns) + " | observed orders |")
    print("|---|---:|" + "---:|" * len(ns) + "---|")
    for name, args in (STATES[0], STATES[2]):
        runs = [run(args, "1,2", n) for n in ns]
        for m in (1, 2):
            lam = [lowest(js, m)[0] for js in runs]
            orders = [math.log2(abs(lam[k] - lam[k + 1]) / abs(lam[k + 1] - lam[k + 2])) for k in range(len(ns) - 2)]
            print("| %s | %d | %s | %s |" % (name, m, " | ".join("%.9f" % v for v in lam), ", ".join("%.2f" % o for o in orders)))


if __name__ == "__main__":
    convergence() if "--convergence" in sys.argv else table()
