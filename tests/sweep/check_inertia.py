"""sweep_check: the sweep's stability check by Sylvester's count (-sweep_check inertia,
the default) gives the same answers as the check by the spectrum (-sweep_check spectrum)
on small sweeps, and records lambda_min as docs/sweep.md says.

Usage: check_inertia.py NM_EXE

Two sweeps at n = 60, four starts, each run with both checks:
- the Fig. 2a simplex at step 0.1 (66 points, -sweep_starts track -sweep_reverse as
  options/fig2ab.opts), which meets saddles (flat states carried past their threshold);
- the Fig. 1b triangle at step 0.25 (15 points), whose answers at k = 0 are flat
  states with a lowest eigenvalue inside +-marginal_tol (marginal: a minimum for both
  checks; a count below +marginal_tol instead of -marginal_tol makes them saddles).
Every dataset of /sweep and /minima (energies, states, labels, stable flags, starts,
minima per point) must be identical bit for bit, lambda_min and the timings aside. The
spectrum's file must hold the marginal answers that make the comparison sensitive to the
sign of the shift. lambda_min: with spectrum, every recorded minimum's is >= -1e-8 (the
default -stability_marginal_tol: no minimum has an eigenvalue below it); with inertia,
NaN (not computed) for every stable answer and minimum, and the spectrum's value for every
answer that is not a stable minimum.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
from sweep_common import FAST, SCENE, TIMING, Checker, TempDir, read_sweep, run

EXE = sys.argv[1]
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASES = {
    "simplex": SCENE + FAST + ["-sweep_space", "simplex", "-sweep_step", "0.1", "-sweep_starts", "track", "-sweep_reverse"],
    "triangle": ["-options_file", os.path.join(ROOT, "options", "fig1b.opts")] + FAST + ["-sweep_step", "0.25"],
}
TOL = 1e-8  # -stability_marginal_tol's default


def main():
    chk = Checker("sweep_check")
    marginal = 0
    with TempDir("nm_sweep_check_") as d:
        for case, argv in CASES.items():
            data = {}
            for check in ("spectrum", "inertia"):
                out = os.path.join(d, "%s_%s.h5" % (case, check))
                rc, so, se = run([EXE, "sweep"] + argv + ["-sweep_check", check, "-sweep_quiet", "-sweep_output", out])
                if not chk.check(rc == 0, "%s, %s: exit 0 (rc %d): %s" % (case, check, rc, se[-1000:])):
                    chk.finish()
                data[check] = read_sweep(out)[0]
            spec, inert = data["spectrum"], data["inertia"]
            chk.check(sorted(spec) == sorted(inert), "%s: the same datasets" % case)
            for k in sorted(set(spec) & set(inert)):
                name = k.split("/")[-1]
                if name in TIMING or name == "lambda_min":
                    continue
                x, y = spec[k], inert[k]
                same = x.shape == y.shape and (np.array_equal(x, y, equal_nan=True) if x.dtype.kind == "f" else np.array_equal(x, y))
                if not chk.check(same, "%s: %s identical with both checks" % (case, k)) and x.shape == y.shape:
                    bad = np.nonzero(~((x == y) | ((x != x) & (y != y))))[0][:5] if x.dtype.kind == "f" else np.nonzero(x != y)[0][:5]
                    for i in bad:
                        print("   entry %d: spectrum %r, inertia %r" % (i, x[i], y[i]))
            stable = spec["sweep/stable"] == 1
            lam = spec["sweep/lambda_min"]
            marginal += int(np.sum(stable & (np.abs(lam) <= TOL)))
            chk.check(np.all(spec["minima/lambda_min"] >= -TOL), "%s, spectrum: every recorded minimum's lambda_min >= -%g" % (case, TOL))
            chk.check(np.all(np.isnan(inert["minima/lambda_min"])), "%s, inertia: every recorded minimum's lambda_min is NaN (not computed)" % case)
            chk.check(np.all(np.isnan(inert["sweep/lambda_min"][stable])), "%s, inertia: lambda_min NaN at the %d stable answers" % (case, int(stable.sum())))
            other = ~stable
            chk.check(np.array_equal(inert["sweep/lambda_min"][other], lam[other], equal_nan=True),
                      "%s, inertia: the spectrum's lambda_min at the %d answers that are no stable minimum" % (case, int(other.sum())))
        chk.check(marginal > 0, "the sweeps hold marginal answers (|lambda_min| <= %g): %d" % (TOL, marginal))
    chk.finish()


if __name__ == "__main__":
    main()
