"""sweep_line_vs_solve: a 1-D sweep gives, point by point, the answer of `nemamorph solve`.

Usage: line_vs_solve.py NM_EXE

A line over k1 in [0.03, 0.8] (8 points, Fig. 2a-b scene) crosses the Eq. 5 threshold
(flat aster below k1 ~ 0.061, conical aster above) and ends on a spiral-to-aster
cone. Each point is re-solved alone with `solve` and the same options (the value of k1
passed with 17 digits, as the sweep file stores it). The sweep's answer is the lowest
stable minimum of the multi-start and of the continuation, so its energy can only be
lower; on this line the states are unique and it must be the same state: energies to
1e-9 relative, apex heights to 1e-6, labels exactly, and psi at the centre and the edge
to 1e-6. The line must contain both a flat and a conical state (it tests something).
"""
import json
import os
import sys

sys.dont_write_bytecode = True
from sweep_common import FAST, SCENE, Checker, TempDir, read_sweep, run

EXE = sys.argv[1]
E_RTOL, APEX_TOL, PSI_TOL = 1e-9, 1e-6, 1e-6


def main():
    chk = Checker("sweep_line_vs_solve")
    with TempDir("nm_sweep_line_") as d:
        out = os.path.join(d, "line.h5")
        rc, so, se = run([EXE, "sweep"] + SCENE + FAST + ["-sweep_space", "line", "-sweep_param", "k1", "-sweep_range", "0.03,0.8", "-sweep_points", "8", "-sweep_output", out, "-sweep_quiet", "-summary_format", "json"])
        if not chk.check(rc == 0, "sweep exits 0 (rc %d): %s" % (rc, se[-2000:])):
            chk.finish()
        js = json.loads(so)
        chk.check(js["points"] == 8 and js["rows"] == 1 and js["output"] == out, "summary: 8 points in 1 row, output named")
        s, attrs = read_sweep(out)
        k1 = s["sweep/k1"]
        chk.check(abs(k1[0] - 0.03) < 1e-15 and abs(k1[-1] - 0.8) < 1e-15 and len(k1) == 8, "k1 runs over [0.03, 0.8] in 8 points")
        chk.check(all(s["sweep/axis0"] == k1), "axis0 is k1")
        labels = [(x.decode() if isinstance(x, bytes) else x) for x in s["sweep/state"]]
        chk.check(any(l.startswith("flat") for l in labels) and any(l.startswith("conical") for l in labels), "the line holds flat and conical states: %s" % labels)
        for i, v in enumerate(k1):
            rc, so, se = run([EXE, "solve"] + SCENE + FAST + ["-k1", repr(float(v)), "-summary_format", "json"])
            if not chk.check(rc == 0, "solve k1 = %r exits 0: %s" % (v, se[-500:])):
                continue
            ref = json.loads(so)
            tag = "point %d (k1 = %.6g): " % (i, v)
            e, er = s["sweep/energy"][i], ref["energy"]
            chk.check(e <= er + E_RTOL * abs(er), tag + "sweep energy %r not above solve's %r" % (e, er))
            chk.check(abs(e - er) <= E_RTOL * abs(er), tag + "energy %r vs solve %r" % (e, er))
            chk.check(abs(s["sweep/apex_height"][i] - ref["apex_height"]) <= APEX_TOL, tag + "apex height %r vs solve %r" % (s["sweep/apex_height"][i], ref["apex_height"]))
            chk.check(labels[i] == ref["state"], tag + "state %r vs solve %r" % (labels[i], ref["state"]))
            chk.check(abs(s["sweep/psi_center"][i] - ref["psi_center"]) <= PSI_TOL and abs(s["sweep/psi_edge"][i] - ref["psi_edge"]) <= PSI_TOL, tag + "psi_center, psi_edge agree")
            chk.check(bool(s["sweep/converged"][i]) and bool(s["sweep/stable"][i]) == ref["minima"][0]["stable"], tag + "converged and stable as solve")
            # every minimum of solve is among the sweep's minima at this point
            o0, o1 = s["minima/offset"][i], s["minima/offset"][i + 1]
            swept = sorted(s["minima/energy"][o0:o1])
            for m in ref["minima"]:
                chk.check(any(abs(x - m["energy"]) <= 1e-7 * abs(m["energy"]) for x in swept), tag + "solve's minimum %s (E %r) is among the sweep's %s" % (m["state"], m["energy"], swept))
    chk.finish()


if __name__ == "__main__":
    main()
