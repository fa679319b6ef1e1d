#!/usr/bin/python3
"""Convergence study and reference values of model.md, through the nemamorph CLI.

1. Fig. 2c, one start, on both grids: the observed order of F and zeta(0) from three
   grids (Richardson, p = log2((q_n - q_2n)/(q_2n - q_4n)), independent of any reference)
   lies in [1.8, 2.2].
2. Fig. 2c at n = 400 (log grid): F within 1e-5 relative and zeta(0), psi within 1e-4
   absolute of model.md's continuum reference (an independent spectral solver).
3. Fig. 2d at n = 400 (log grid), full multi-start: the spiral cone with an aster core is
   found and matches model.md's row; the flat vortex is found, matches L k3 + pi sigma,
   and is reported as the lower state (the answer).
Prints one line per check and "N passed, M failed"; exits non-zero on a failure.
"""
import json
import math
import subprocess
import sys

EXE = sys.argv[1]
FIG2C = ["-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4"]
FIG2D = ["-kB", "0.1", "-sigma", "0.1", "-k1", "0.65", "-k2", "0.1", "-k3", "0.25"]
REF_2C = dict(energy=7.78099871, apex_height=2.9061272, psi_center=0.0, psi_edge=0.0)
REF_2D = dict(energy=8.62385586, apex_height=0.4669954, psi_center=0.0048699, psi_edge=1.4273177)
passed = failed = 0


def check(ok, what, got, want):
    global passed, failed
    passed += bool(ok)
    failed += not ok
    print(f"{'PASS' if ok else 'FAIL'} {what}: got {got!r}, want {want}")


def solve(args):
    out = subprocess.run([EXE, "solve", *args, "-summary_format", "json"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def one_start(scene, grid, n):
    d = solve(scene + ["-grid", grid, "-n", str(n), "-starts", "cone", "-start_phases", "0",
                       "-tao_type", "bnls", "-tao_gatol", "1e-11"])
    check(d["converged"], f"Fig. 2c {grid} n={n} converged", d["converged"], True)
    return d


def convergence_study():
    for grid, ns in (("log", (100, 200, 400)), ("uniform", (400, 800, 1600))):
        runs = [one_start(FIG2C, grid, n) for n in ns]
        for key in ("energy", "apex_height"):
            q = [r[key] for r in runs]
            p = math.log2(abs(q[0] - q[1]) / abs(q[1] - q[2]))
            check(1.8 <= p <= 2.2, f"Fig. 2c {grid} grid observed order of {key} (n={ns})", p, "[1.8, 2.2]")


def compare(state, ref, what):
    check(abs(state["energy"] - ref["energy"]) <= 1e-5 * ref["energy"], f"{what} energy", state["energy"], ref["energy"])
    for key in ("apex_height", "psi_center", "psi_edge"):
        check(abs(state[key] - ref[key]) <= 1e-4, f"{what} {key}", state[key], ref[key])


def reference_rows():
    compare(one_start(FIG2C, "log", 400), REF_2C, "Fig. 2c n=400 conical aster")
    d = solve(FIG2D + ["-n", "400", "-tao_type", "bnls"])
    spiral = [m for m in d["minima"] if abs(m["apex_height"] - REF_2D["apex_height"]) < 0.05]
    check(len(spiral) == 1, "Fig. 2d spiral cone found once", len(spiral), 1)
    if spiral:
        compare(spiral[0], REF_2D, "Fig. 2d n=400 spiral cone, aster core")
    L = 2 * math.pi * math.log(100.0)
    vortex_energy = L * 0.25 + math.pi * 0.1
    check(abs(d["energy"] - vortex_energy) <= 1e-5 * vortex_energy, "Fig. 2d answer energy = L k3 + pi sigma", d["energy"], vortex_energy)
    check(d["state"] == "flat vortex", "Fig. 2d answer is the flat vortex", d["state"], "flat vortex")
    check(d["minima"][0]["energy"] < (spiral[0]["energy"] if spiral else -1), "Fig. 2d flat vortex lower than spiral cone",
          d["minima"][0]["energy"], "< spiral cone")


convergence_study()
reference_rows()
print(f"{passed} passed, {failed} failed")
sys.exit(failed != 0)
