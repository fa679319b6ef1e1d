"""sweep_analytic: `nemamorph sweep -sweep_solve analytic` (and analytic_delta0) writes the
closed forms of src/analytic at every point, without a solver, and the values are the
paper's formulas at points worked independently here.

Usage: analytic_sweep.py NM_EXE MPIEXEC

Expected values, and why each is right:
- Fig. 2a scene (kB = sigma = 1/10, Delta = 0.01, aster psi = 0), point k1 = 1/2, k3 = 4/10:
  SI eq:m2SI = (L 0.45 - 0.1 M)/(L 0.025 + 0.1 M) = 12.2473320953657206 (mpmath, 30
  digits: tests/test_analytic.c, "eq:m2SI Fig. 2c"); the cone height is its square root
  (SI 2.3: m); Eq. 5 (SI-consistent) k1 = 0.05 + 0.1 (0.9999)/(2 ln 100) =
  0.0608562763113765376 (test_analytic.c), so eq5_margin = 0.5 - that; SI eq:43 at psi = 0
  is k1 - kB/2 = 0.45 exactly.
- Same scene, k1 = 1/2, k3 = 1/4: Eq. 6 (SI B) k1 = 0.499435746618838665
  (test_analytic.c), eq6_margin = 0.5 - that.
- The limit Delta -> 0 (-sweep_solve analytic_delta0) at the same points: eq:m2SI is
  SI eq:36, (k1 - kB/2)/(kB/4) = 18; Eq. 5 is kB/2 (eq5_margin 0.45); Eq. 6 is SI eq:310,
  kB ((k3/kB)^2 + 1/4) = 0.65 at k3 = 1/4 (eq6_margin -0.15).
- Fig. 1c space (prescribed phase), k1 = 0, k3 = 1, psi = pi/8 (the red star): SI eq:43
  margin k3 (sqrt2 - 1)/4 - kB/2 = 0.0535533905932737622 (test_analytic.c); eq:m2SI
  evaluated below from the SI formula with sin^2(pi/8) = (1 - cos(pi/4))/2.
- Fig. 1b space (triangle), kB = sigma = 0.2, k = 0.6: main-text Eq. 3 with the SI's B,
  (A - 2 - B)/(1 + B), A = 4k/(3kB), B = 4 M sigma/(L kB) -- another form of eq:m2SI at
  k1 = k2 = k3 = k/3, psi = 0 (SI 2.3) -- and eq5_margin = k/3 - kB/2 - sigma (1 -
  Delta^2)/(2 ln(1/Delta)).
The sweep writes no solver datasets and no /minima, takes well under the time of one
solve, and gives identical files on 1 and 2 ranks.
"""
import json
import math
import os
import sys

sys.dont_write_bytecode = True
from sweep_common import Checker, TempDir, compare_sweeps, mpi_argv, read_sweep, run

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] not in ("", "NOTFOUND") else None
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPTS = os.path.join(ROOT, "options")
L = 28.935137649661859  # 2 pi ln 100 (test_analytic.c)
M = math.pi * (1 - 1e-4)


def point(s, **where):
    """The index of the single point whose values match `where` (to 1e-12)."""
    import numpy as np
    m = np.ones(len(s["sweep/k1"]), bool)
    for k, v in where.items():
        m &= np.abs(s["sweep/" + k] - v) <= 1e-12
    idx = np.nonzero(m)[0]
    return int(idx[0]) if len(idx) == 1 else None


def sweep(chk, out, args, tag):
    rc, so, se = run([EXE, "sweep"] + args + ["-sweep_output", out, "-summary_format", "json"])
    if not chk.check(rc == 0, "%s: exit 0 (rc %d): %s" % (tag, rc, se[-800:])):
        return None, None, None
    js = json.loads(so)
    s, attrs = read_sweep(out)
    return js, s, attrs


def near(chk, got, want, tol, what):
    chk.check(abs(got - want) <= tol * max(1.0, abs(want)), "%s: %.17g, expected %.17g" % (what, got, want))


def main():
    chk = Checker("sweep_analytic")
    with TempDir("nm_sweep_analytic_") as d:
        # Fig. 2a scene, Delta = 0.01
        out = os.path.join(d, "simplex.h5")
        r = sweep(chk, out, ["-options_file", os.path.join(OPTS, "fig2ab.opts"), "-sweep_solve", "analytic", "-sweep_step", "0.05"], "simplex analytic")
        if r[0] is not None:
            js, s, attrs = r
            chk.check(js["points"] == 231 and js["solve"] == "analytic", "231 points, solve analytic: %r" % {k: js.get(k) for k in ("points", "solve")})
            # no solver: a numeric sweep of these 231 points takes > 10 s (docs/sweep.md)
            chk.check(js["wall_time"] < 5.0, "no solver runs: %.3f s for 231 points" % js["wall_time"])
            chk.check(attrs["solve"] in (b"analytic", "analytic"), "root attribute solve = analytic (got %r)" % attrs.get("solve"))
            chk.check("sweep/energy" not in s and "sweep/converged" not in s and not any(k.startswith("minima/") for k in s),
                      "no answers and no /minima in an analytic file")
            i = point(s, k1=0.5, k3=0.4)
            if chk.check(i is not None, "the point k1 = 0.5, k3 = 0.4 is on the grid"):
                near(chk, s["sweep/cone_slope2"][i], 12.247332095365721, 1e-13, "eq:m2SI at Fig. 2c")
                near(chk, s["sweep/cone_height"][i], math.sqrt(12.247332095365721), 1e-13, "cone height = sqrt(eq:m2SI)")
                near(chk, s["sweep/eq5_margin"][i], 0.5 - 0.060856276311376538, 1e-14, "k1 - Eq. 5")
                near(chk, s["sweep/stability_margin"][i], 0.45, 1e-14, "SI eq:43 margin at psi = 0")
                near(chk, s["sweep/analytic_phase"][i], 0.0, 0.0, "the aster phase")
            i = point(s, k1=0.5, k3=0.25)
            if chk.check(i is not None, "the point k1 = 0.5, k3 = 0.25 is on the grid"):
                near(chk, s["sweep/eq6_margin"][i], 0.5 - 0.49943574661883866, 1e-13, "k1 - Eq. 6 at k3 = 1/4")
            import numpy as np
            chk.check(np.all(s["sweep/cone_height"] >= 0), "the cone height is never negative (m = 0 where m^2 < 0)")
            neg = s["sweep/cone_slope2"] < 0
            chk.check(neg.any() and np.all(s["sweep/cone_height"][neg] == 0), "where eq:m2SI < 0 the height is 0 (%d such points)" % neg.sum())
            # 1 and 2 ranks: the same file
            out2 = os.path.join(d, "simplex_np2.h5")
            if not MPIEXEC:
                print("no mpiexec: the 2-rank comparison is skipped")
            else:
                rc, so, se = run(mpi_argv(MPIEXEC, 2, EXE) + ["sweep", "-options_file", os.path.join(OPTS, "fig2ab.opts"), "-sweep_solve", "analytic", "-sweep_step", "0.05", "-sweep_output", out2])
                if chk.check(rc == 0, "2 ranks: exit 0 (rc %d): %s" % (rc, se[-500:])):
                    compare_sweeps(chk, out, out2, "analytic simplex, 1 vs 2 ranks")
        # the limit Delta -> 0
        r = sweep(chk, os.path.join(d, "simplex0.h5"), ["-options_file", os.path.join(OPTS, "fig2ab.opts"), "-sweep_solve", "analytic_delta0", "-sweep_step", "0.05"], "simplex analytic_delta0")
        if r[0] is not None:
            js, s, attrs = r
            i = point(s, k1=0.5, k3=0.4)
            if i is not None:
                near(chk, s["sweep/cone_slope2"][i], 18.0, 1e-14, "Delta -> 0: eq:m2SI = SI eq:36")
                near(chk, s["sweep/eq5_margin"][i], 0.45, 1e-14, "Delta -> 0: Eq. 5 = kB/2")
            i = point(s, k1=0.5, k3=0.25)
            if i is not None:
                near(chk, s["sweep/eq6_margin"][i], -0.15, 1e-13, "Delta -> 0: Eq. 6 = SI eq:310")
        # Fig. 1c space, the red star
        r = sweep(chk, os.path.join(d, "ratio.h5"), ["-options_file", os.path.join(OPTS, "figS1.opts"), "-sweep_space", "ratio", "-sweep_points", "3", "-sweep_points2", "5"], "ratio analytic")
        if r[0] is not None:
            js, s, attrs = r
            i = point(s, k1=0.0, k3=1.0, phase=math.pi / 8)
            if chk.check(i is not None, "the point k1 = 0, k3 = 1, psi = pi/8 is on the grid"):
                near(chk, s["sweep/analytic_phase"][i], math.pi / 8, 1e-15, "the prescribed phase")
                near(chk, s["sweep/stability_margin"][i], 0.053553390593273762, 1e-13, "SI eq:43 margin at the Fig. 1e star")
                s2 = (1 - math.cos(math.pi / 4)) / 2
                a, b = 1.0 * s2, 1.0 * s2 * s2 + 0.1 / 4
                near(chk, s["sweep/cone_slope2"][i], (L * (a - 2 * b) - 0.1 * M) / (L * b + 0.1 * M), 1e-12, "eq:m2SI at the Fig. 1e star")
        # Fig. 1b space
        r = sweep(chk, os.path.join(d, "triangle.h5"), ["-options_file", os.path.join(OPTS, "figS1.opts"), "-sweep_space", "triangle", "-sweep_step", "0.1"], "triangle analytic")
        if r[0] is not None:
            js, s, attrs = r
            i = point(s, kB=0.2, sigma=0.2)
            if chk.check(i is not None, "the point kB = sigma = 0.2 is on the grid"):
                k, kB, sg = 0.6, 0.2, 0.2
                A, B = 4 * k / (3 * kB), 4 * M * sg / (L * kB)
                near(chk, s["sweep/cone_slope2"][i], (A - 2 - B) / (1 + B), 1e-12, "eq:m2SI = main-text Eq. 3 (SI B), k = 0.6")
                near(chk, s["sweep/eq5_margin"][i], k / 3 - kB / 2 - sg * (1 - 1e-4) / (2 * math.log(100)), 1e-13, "k/3 - Eq. 5")
    chk.finish()


if __name__ == "__main__":
    main()
