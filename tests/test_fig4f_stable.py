#!/usr/bin/python3
"""fig4f_stable: Fig. 4f's inverted vortex-to-aster state (options/fig4f.opts: k1 = 0,
edge phase fixed to pi/2, slope clamped to 1) is a stable minimum in the default
discretization (two-point Gauss), and the midpoint rule reports the same state as a
saddle.

Why the verdict depends on the quadrature: with k1 = 0 the density has no (psi_r)^2
term where psi = pi/2 (docs/model.md), and the state has psi = pi/2 over the outer
part of the membrane. The midpoint rule sees psi there only through the cell average,
so an alternating psi pattern costs nothing in the gradient terms and the rest of the
density can make it negative (tests/test_oddeven.c shows the mechanism on a cone). Two-
point Gauss integrates the P1 products exactly and has no such mode.

Checks, from one start (cone, psi = 0, both signs; bnls), at n = 200 and 400:
- Gauss (no -quadrature option: the default): a converged minimum labelled
  "inverted vortex-to-aster" with apex up, lambda_min > 0 (the solve's saddle check,
  docs/stability.md), and its energy changes by less than 0.01 from n = 200 to 400
  (the same state on both grids);
- the control, -quadrature midpoint: the state of that label is listed as a saddle
  (lambda_min < 0), not as a minimum, at an energy within 0.01 of Gauss's (the same
  state). If the midpoint rule stops showing the defect, this test says so.
"""
import json
import sys

sys.dont_write_bytecode = True
from testlib import Checker, TempDir, run

EXE = sys.argv[1]
OPTS = sys.argv[2]
LABEL = "inverted vortex-to-aster"
ARGS = ["solve", "-options_file", OPTS, "-tao_type", "bnls", "-starts", "cone", "-start_phases", "0", "-summary_format", "json"]


def solve(chk, d, n, extra):
    rc, so, se = run([EXE] + ARGS + ["-n", str(n)] + extra, cwd=d, timeout=120)
    if not chk.check(rc == 0, "solve n = %d %s exits 0: %s" % (n, " ".join(extra), se[-500:])):
        return None
    return json.loads(so)


def of_label(states):
    return [m for m in states if m["state"].replace(" (saddle)", "") == LABEL]


def main():
    chk = Checker("fig4f_stable")
    d = TempDir("nm_fig4f_").path
    energies = {}
    for n in (200, 400):
        js = solve(chk, d, n, [])
        if js is None:
            continue
        found = of_label(js["minima"])
        if not chk.check(len(found) == 1, "gauss n = %d: one minimum labelled %r (minima: %s)" % (n, LABEL, [m["state"] for m in js["minima"]])):
            continue
        m = found[0]
        energies[n] = m["energy"]
        chk.check(m["converged"] and m["apex_height"] > 0, "gauss n = %d: converged, apex up (apex %r)" % (n, m["apex_height"]))
        chk.check(m["lambda_min"] is not None and m["lambda_min"] > 0 and m["stable"], "gauss n = %d: stable, lambda_min %r > 0" % (n, m["lambda_min"]))
        chk.check(not of_label(js.get("saddles", [])), "gauss n = %d: no saddle of that label" % n)
        mid = solve(chk, d, n, ["-quadrature", "midpoint"])
        if mid is None:
            continue
        chk.check(not of_label(mid["minima"]), "midpoint n = %d: no minimum labelled %r (the control)" % (n, LABEL))
        sad = of_label(mid.get("saddles", []))
        chk.check(len(sad) >= 1 and all(s["lambda_min"] < 0 for s in sad), "midpoint n = %d: the state is a saddle (lambda_min %s)" % (n, [s["lambda_min"] for s in sad]))
        chk.check(any(abs(s["energy"] - m["energy"]) < 0.01 for s in sad), "midpoint n = %d: the saddle is the same state (energies %s vs gauss %r)" % (n, [s["energy"] for s in sad], m["energy"]))
    if len(energies) == 2:
        chk.check(abs(energies[200] - energies[400]) < 0.01, "gauss: energy n = 200 -> 400 changes by %.3g < 0.01" % abs(energies[200] - energies[400]))
    chk.finish()


main()
