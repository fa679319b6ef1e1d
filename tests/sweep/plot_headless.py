"""sweep_plot: scripts/plot_phase.py draws a PNG headless from small sweeps of every
kind of space, with the analytic lines; bad input gives one line and exit status 2.

Usage: plot_headless.py NM_EXE PLOT_PHASE_PY

The sweeps: a line (4 points), a simplex at step 0.25 (Eq. 5 and Eq. 6 drawn), a
triangle at step 0.25 (Eq. 5), a 3 x 3 ratio over the prescribed phase (eq:m2SI). Each
PNG must exist, have the requested size, and not be blank (several colours). The
script's Eq. 5 and Eq. 6 must agree with `nemamorph analytic`'s closed forms (SI-
consistent) for the simplex scene.
"""
import json
import os
import sys

sys.dont_write_bytecode = True
from sweep_common import FAST, SCENE, Checker, TempDir, run

EXE, PLOT = sys.argv[1], sys.argv[2]
PY = sys.executable

SWEEPS = {
    "line": SCENE + ["-sweep_param", "k1", "-sweep_range", "0.03,0.6", "-sweep_points", "4"],
    "simplex": SCENE + ["-sweep_space", "simplex", "-sweep_step", "0.25"],
    "triangle": ["-sweep_space", "triangle", "-sweep_step", "0.25"],
    "ratio": ["-k1", "0.5", "-k2", "0", "-k3", "0.5", "-phase_mode", "prescribed", "-sweep_space", "ratio", "-sweep_points", "3", "-sweep_points2", "3"],
}


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def main():
    chk = Checker("sweep_plot")
    env = {"MPLBACKEND": "Agg", "DISPLAY": ""}
    with TempDir("nm_sweep_plot_") as d:
        for name, args in SWEEPS.items():
            h5 = os.path.join(d, name + ".h5")
            rc, so, se = run([EXE, "sweep"] + args + FAST + ["-n", "40", "-sweep_output", h5, "-sweep_quiet"])
            if not chk.check(rc == 0, "%s sweep exits 0 (rc %d): %s" % (name, rc, se[-1000:])):
                continue
            png = os.path.join(d, name + ".png")
            rc, so, se = run([PY, PLOT, h5, "-o", png, "--size", "900x400"], env=env)
            chk.check(rc == 0, "plot_phase.py %s exits 0 (rc %d): %s" % (name, rc, se[-1000:]))
            ok = chk.check(os.path.exists(png) and os.path.getsize(png) > 5000, "%s: a non-empty PNG" % name)
            if ok:
                chk.check(png_size(png) == (900, 400), "%s: 900x400 pixels (got %s)" % (name, png_size(png)))
                import matplotlib.image as mpimg
                import numpy as np
                img = mpimg.imread(png)
                ncolors = len(np.unique((img[..., :3] * 255).astype(int).reshape(-1, 3), axis=0))
                chk.check(ncolors > 20, "%s: the picture is not blank (%d colours)" % (name, ncolors))
            if name == "simplex":
                png2 = os.path.join(d, "simplex_psi.png")
                rc, so, se = run([PY, PLOT, h5, "-o", png2, "--quantity", "psi_edge"], env=env)
                chk.check(rc == 0 and os.path.exists(png2), "--quantity psi_edge (Fig. 2b) works: %s" % se[-300:])
                rc, so, se = run([PY, PLOT, h5, "-o", png2, "--quantity", "nonsense"], env=env)
                chk.check(rc == 2 and se.count("\n") == 1 and "nonsense" in se, "an unknown --quantity: one line, exit 2 (rc %d): %r" % (rc, se))
        rc, so, se = run([PY, PLOT, os.path.join(d, "missing.h5"), "-o", os.path.join(d, "x.png")], env=env)
        chk.check(rc == 2 and se.count("\n") == 1 and "no such file" in se, "a missing file: one line, exit 2 (rc %d): %r" % (rc, se))
        notsweep = os.path.join(d, "solve.h5")
        rc, so, se = run([EXE, "solve"] + SCENE + FAST + ["-n", "20", "-output", notsweep])
        if rc == 0:
            rc, so, se = run([PY, PLOT, notsweep, "-o", os.path.join(d, "x.png")], env=env)
            chk.check(rc == 2 and "not a nemamorph sweep file" in se, "a solve file is refused in one line (rc %d): %r" % (rc, se))
        # the script's lines against the C closed forms
        sys.path.insert(0, os.path.dirname(PLOT))
        import plot_phase
        rc, so, se = run([EXE, "analytic", "-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-summary_format", "json"])
        if chk.check(rc == 0, "nemamorph analytic -summary_format json exits 0: %s" % se[-300:]):
            js = json.loads(so)
            eq5 = plot_phase.eq5_k1(0.1, 0.1, 0.01)
            eq6 = plot_phase.eq6_k1(0.1, 0.4, plot_phase.si_B(0.1, 0.1, 0.01))
            chk.check(abs(eq5 - js["eq5_k1"]) <= 1e-13, "Eq. 5 of the script %.15g vs analytic's eq5_k1 %.15g" % (eq5, js["eq5_k1"]))
            chk.check(abs(eq6 - js["eq6_k1"]) <= 1e-13, "Eq. 6 of the script %.15g vs analytic's eq6_k1 %.15g" % (eq6, js["eq6_k1"]))
            chk.check(abs(plot_phase.si_B(0.1, 0.1, 0.01) - js["B"]) <= 1e-13, "the script's B is analytic's (SI-consistent)")
    chk.finish()



if __name__ == "__main__":
    main()
