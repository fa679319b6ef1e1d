"""direct_sweep_saddle: a sweep records only stable minima at a point; a saddle that the
point's multi-start finds is never one of them (docs/sweep.md: "every distinct stable
minimum found"; include/nemamorph/sweep.h, NMSweepRecord).

Usage: sweep_saddle.py NM_EXE

Fig. 2d's scene (k1 0.65, k2 0.1, k3 0.25, kB = sigma = 0.1), n = 60, Newton, the one
start flat with psi = 0: `solve` ends it on the conical aster, a saddle (lambda_min
about -0.43), and its escape on the stable pointy spiral-to-aster. A two-point sweep
line in k1 (0.65, 0.66) with the same start, full multi-start at each point, with each
stability check (-sweep_check inertia, the default, and spectrum): every minimum
recorded in the sweep file is stable (flag 1; with spectrum lambda_min above -1e-6,
with inertia lambda_min NaN, not computed: docs/sweep.md "Stability check"), none has
the saddle's energy that `solve` reports at that point, and each point's minima are
the energies of solve's minima.
"""
import json
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, rel_diff, run  # noqa: E402

EXE = sys.argv[1]
SCENE = ["-kB", "0.1", "-sigma", "0.1", "-k2", "0.1", "-k3", "0.25", "-n", "60", "-tao_type", "bnls", "-starts", "flat", "-start_phases", "0"]
K1 = [0.65, 0.66]


def main():
    import h5py
    import numpy as np

    chk = Checker("direct_sweep_saddle")
    with TempDir("nm-sweep-saddle-") as d:
        for check in ("inertia", "spectrum"):
            out = os.path.join(d, "s-%s.h5" % check)
            rc, so, se = run([EXE, "sweep"] + SCENE + ["-sweep_param", "k1", "-sweep_range", "%r,%r" % tuple(K1), "-sweep_points", "2", "-sweep_starts", "full", "-sweep_check", check, "-sweep_output", out, "-sweep_quiet"])
            if not chk.check(rc == 0, "sweep (%s) exits 0 (%d): %s" % (check, rc, se[-300:])):
                chk.finish()
            with h5py.File(out, "r") as f:
                mins = {k: f["minima/" + k][:] for k in f["minima"].keys()}
            off = mins["offset"]
            for p, k1 in enumerate(K1):
                sel = slice(off[p], off[p + 1])
                energies = sorted(mins["energy"][sel].tolist())
                chk.check(np.all(mins["stable"][sel] == 1), "%s, point %d: every recorded minimum is stable (%s)" % (check, p, mins["stable"][sel].tolist()))
                if check == "spectrum":
                    chk.check(np.all(mins["lambda_min"][sel] > -1e-6), "spectrum, point %d: every recorded lambda_min is >= 0 (%s)" % (p, mins["lambda_min"][sel].tolist()))
                else:
                    chk.check(np.all(np.isnan(mins["lambda_min"][sel])), "inertia, point %d: every recorded lambda_min is NaN, not computed (%s)" % (p, mins["lambda_min"][sel].tolist()))
                rc, so, se = run([EXE, "solve", "-k1", repr(k1)] + SCENE + ["-summary_format", "json"])
                if not chk.check(rc == 0, "solve at k1 = %r exits 0" % k1):
                    continue
                js = json.loads(so)
                saddles = [m["energy"] for m in js["saddles"]]
                if chk.check(len(saddles) >= 1, "solve at k1 = %r finds the conical saddle (%s)" % (k1, saddles)):
                    chk.check(all(rel_diff(e, s) > 1e-6 for e in energies for s in saddles), "point %d: no recorded minimum is solve's saddle (minima %s, saddles %s)" % (p, energies, saddles))
                want = sorted(m["energy"] for m in js["minima"])
                chk.check(len(energies) >= len(want) and all(any(rel_diff(e, w) < 1e-8 for e in energies) for w in want),
                          "point %d: solve's minima %s are recorded (%s)" % (p, want, energies))
    chk.finish()


if __name__ == "__main__":
    main()
