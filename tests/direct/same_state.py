"""direct_same_state: the rule that says two minima are the same (docs/model.md "Distinct
minima": energies within 1e-7 relative and nodal fields within 1e-3 rad in max norm),
in `solve` and in `sweep`, on states whose distance is known exactly.

Usage: same_state.py NM_EXE

The scene: k1 = k2 = k3 (one Frank constant), kB = sigma = 1 (the flat disc is stable).
There the flat state with any uniform phase psi is stationary with the same energy
L k + pi sigma (the Frank terms S^2 + B^2 = 1 + q^2 do not depend on psi), so a flat
start of phase psi0 converges to itself with BLMVM on PETSc's scalar initial matrix
(-solve_lmvm_h0 scalar: its gradient steps hardly move psi along the family of equal
energy): the minima of starts psi0 differ by exactly the difference of their phases,
at equal energy. A Newton-like method (bnls, or BLMVM with the Hessian as its initial
matrix, the default) steps along the family's null direction and lands elsewhere on
it, so the test pins the scalar initial matrix. With the starts
psi = 0.3, 0.3005, 0.302, 1.0:
  - 0.3 and 0.3005 (5e-4 apart) are two copies of one minimum and must be merged;
  - 0.3 and 0.302 (2e-3 apart, energies equal to rounding) are two distinct minima of
    nearly equal energy and must be kept apart; so must 1.0.
So solve lists 3 minima, and every point of a sweep line in sigma records 3 (the sweep
adds continued states from the neighbours: each is one of these and must be merged).
The field tolerance widened (x 1000) merges them all; narrowed below 5e-4 it keeps 4.
The scene runs with -quadrature midpoint: the rule is quadrature-independent, and with
the default Gauss rule at n = 50 the start psi = 0.302 does not converge (BLMVM and then
the Newton polish stall at a projected gradient of 8.5e-9 > gatol 1e-9 on this scene's
neutral psi direction; n = 60 and 100 converge), so the test would count a failed start
instead of checking the rule.
"""
import json
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import h5py  # noqa: E402
import numpy as np  # noqa: E402
from testlib import Checker, TempDir, run  # noqa: E402

EXE = sys.argv[1]
SCENE = ["-k1", "0.1", "-k2", "0.1", "-k3", "0.1", "-kB", "1", "-sigma", "1", "-n", "50", "-starts", "flat", "-solve_lmvm_h0", "scalar", "-quadrature", "midpoint"]
PHASES = "0.3,0.3005,0.302,1.0"
WANT = [0.3, 0.302, 1.0]  # the distinct minima's phases (the first of each merged group)


def check_phases(chk, tag, phases):
    phases = sorted(phases)
    chk.check(len(phases) == len(WANT), "%s: %d distinct minima (phases %s), want %d: 0.3 and 0.3005 merged, 0.302 and 1.0 apart" % (tag, len(phases), phases, len(WANT)))
    if len(phases) == len(WANT):
        chk.check(all(abs(p - w) < 1e-5 for p, w in zip(phases, WANT)), "%s: the minima have the phases of their starts %s: %s" % (tag, WANT, phases))


def main():
    chk = Checker("direct_same_state")
    with TempDir("nm-same-") as d:
        rc, so, se = run([EXE, "solve"] + SCENE + ["-start_phases", PHASES, "-summary_format", "json"])
        if chk.check(rc == 0, "solve exits 0 (%d): %s" % (rc, se[-500:])):
            js = json.loads(so)
            minima = js["minima"]
            energies = [m["energy"] for m in minima]
            chk.check(len(energies) > 1 and max(energies) - min(energies) <= 1e-12 * abs(energies[0]),
                      "solve: the minima have equal energies to rounding (%s)" % energies)
            chk.check(all(m["state"] == "flat spiral" for m in minima), "solve: every minimum is a flat spiral")
            chk.check(all(m["converged"] for m in minima), "solve: every minimum converged")
            check_phases(chk, "solve", [m["psi_edge"] for m in minima])
            # the starts that were merged are not lost: as many starts as given
            chk.check(js["starts"] == 4, "solve: 4 starts run (%s)" % js.get("starts"))

        # one start per phase on its own gives one minimum each: the phases above are
        # the minima's, not an artefact of the multi-start
        rc, so, se = run([EXE, "solve"] + SCENE + ["-start_phases", "0.3005", "-summary_format", "json"])
        if chk.check(rc == 0, "single solve exits 0"):
            m = json.loads(so)["minima"]
            chk.check(len(m) == 1 and abs(m[0]["psi_edge"] - 0.3005) < 1e-6, "single start 0.3005: its own phase (%s)" % [x["psi_edge"] for x in m])

        out = os.path.join(d, "s.h5")
        rc, so, se = run([EXE, "sweep"] + SCENE + ["-start_phases", PHASES, "-sweep_param", "sigma", "-sweep_range", "0.9,1.0",
                                                   "-sweep_points", "3", "-sweep_output", out, "-sweep_quiet"])
        if chk.check(rc == 0 and os.path.exists(out), "sweep exits 0 and writes its file (%d): %s" % (rc, se[-500:])):
            with h5py.File(out, "r") as f:
                nmin = f["sweep/nminima"][:]
                point = f["minima/point"][:]
                psi = f["minima/psi_edge"][:]
                energy = f["minima/energy"][:]
            chk.check(list(nmin) == [3, 3, 3], "sweep: 3 distinct minima at every point (%s)" % list(nmin))
            for p in range(3):
                sel = point == p
                check_phases(chk, "sweep point %d" % p, list(psi[sel]))
                e = energy[sel]
                chk.check(len(e) > 0 and np.ptp(e) <= 1e-12 * abs(e[0]), "sweep point %d: equal energies to rounding" % p)
    chk.finish()


if __name__ == "__main__":
    main()
