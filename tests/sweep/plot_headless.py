"""sweep_plot: scripts/plot_phase.py draws every layout of the paper's panels headless from
small sweeps, with the analytic lines where they belong; files of the wrong kind and
bad options give one line and exit status 2.

Usage: plot_headless.py NM_EXE PLOT_PHASE_PY

Numeric sweeps (n = 40): a line (4 points) and a second line (3 points) for a two-curve
Fig. 4a-like panel, a simplex at step 0.25 (the Fig. 2a scene), a triangle at step 0.25,
a 3 x 3 ratio over the prescribed phase (the Fig. 1c scene). Analytic sweeps
(-sweep_solve analytic, milliseconds): the same spaces on fine grids, and the simplex at
two core radii and in the limit Delta -> 0 for the Fig. S3 boundaries.

Every PNG must exist, have the requested size, and not be blank (two cases run the
script as a separate headless process, the others call its main() in this process). The layouts (ternary
for simplex and triangle, rectangular for ratio, curves for lines, boundaries) and the
lines and stars each panel draws are checked through plot_phase.render's report, and
the lines' positions against closed forms worked here:
- Eq. 5 (SI-consistent) for kB = sigma = 0.1, Delta = 0.01: k1 = 0.05 + 0.1 (0.9999)/(2 ln 100)
  = 0.0608562763113765376 (tests/test_analytic.c); the contour of eq5_margin, linear in
  k1, must pass exactly there (1e-12);
- Eq. 6 (SI B) at k3 = 1/4: k1 = 0.499435746618838665 (test_analytic.c): the contour
  crosses the grid row k3 = 1/4, along which eq6_margin is linear in k1, exactly there;
- on the triangle, Eq. 5 with k1 = k/3 is the straight line (1 - kB - sigma)/3 =
  kB/2 + sigma (0.9999)/(2 ln 100): every vertex of the contour must lie on it;
- the green SI eq:m2SI = 0 line meets psi = 0 at k1/(k1+k3) = Eq. 5's k1 (eq:m2SI at
  psi = 0 is eq:SMend, whose zero is Eq. 5), within the interpolation error of a ratio of
  linear functions on a 0.01 grid (1e-3);
- Fig. S3: the buckled/flat boundary of the simplex runs along Eq. 5, which moves with
  Delta: 0.0608562763 at 1e-2, 0.05 + 0.1 (1 - 1e-8)/(2 ln 1e4) = 0.0554286810 at 1e-4,
  and kB/2 = 0.05 in the limit.
"""
import math
import os
import re
import sys

sys.dont_write_bytecode = True
from sweep_common import FAST, SCENE, Checker, TempDir, run

EXE, PLOT = sys.argv[1], sys.argv[2]
PY = sys.executable
OPTS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "options")

NUMERIC = {
    "line": SCENE + ["-sweep_param", "k1", "-sweep_range", "0.03,0.6", "-sweep_points", "4"],
    "line2": SCENE + ["-k3", "0.2", "-sweep_param", "k1", "-sweep_range", "0.03,0.6", "-sweep_points", "3"],
    "simplex": SCENE + ["-sweep_space", "simplex", "-sweep_step", "0.25"],
    "triangle": ["-sweep_space", "triangle", "-sweep_step", "0.25"],
    "ratio": ["-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0", "-k3", "0.5", "-phase_mode", "prescribed", "-sweep_space", "ratio", "-sweep_points", "3", "-sweep_points2", "3"],
}
S1 = ["-options_file", os.path.join(OPTS, "figS1.opts")]
ANALYTIC = {
    "a_simplex": S1 + ["-sweep_space", "simplex", "-sweep_step", "0.01"],
    "a_triangle": S1 + ["-sweep_space", "triangle", "-sweep_step", "0.02"],
    "a_ratio": S1 + ["-sweep_space", "ratio", "-sweep_points", "101", "-sweep_points2", "21"],
    "a_simplex_1e-4": S1 + ["-sweep_space", "simplex", "-sweep_step", "0.01", "-core_radius", "1e-4"],
    "a_simplex_0": S1 + ["-sweep_space", "simplex", "-sweep_step", "0.01", "-sweep_solve", "analytic_delta0"],
    "a_simplex_kB": S1 + ["-sweep_space", "simplex", "-sweep_step", "0.1", "-kB", "0.2"],
}
EQ5 = 0.060856276311376538
EQ6_K3_QUARTER = 0.49943574661883866


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def check_png(chk, png, size, tag):
    ok = chk.check(os.path.exists(png) and os.path.getsize(png) > 5000, "%s: a non-empty PNG" % tag)
    if ok:
        chk.check(png_size(png) == size, "%s: %dx%d pixels (got %s)" % (tag, size[0], size[1], png_size(png)))
        import matplotlib.image as mpimg
        import numpy as np
        img = mpimg.imread(png)
        ncolors = len(np.unique((img[..., :3] * 255).astype(int).reshape(-1, 3), axis=0))
        chk.check(ncolors > 20, "%s: the picture is not blank (%d colours)" % (tag, ncolors))


def call_main(module, argv):
    """plot_phase.main(argv) in this process: (exit status, stdout, stderr)."""
    import contextlib
    import io
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = module.main(argv)
        except SystemExit as e:  # argparse
            rc = e.code
    return rc, out.getvalue(), err.getvalue()


def vertices(info, key):
    import numpy as np
    paths = info["lines"].get(key, [])
    return np.vstack(paths) if paths else np.zeros((0, 2))


def main():
    chk = Checker("sweep_plot")
    env = {"MPLBACKEND": "Agg", "DISPLAY": ""}
    with TempDir("nm_sweep_plot_") as d:
        h5 = {}
        for name, args in NUMERIC.items():
            path = os.path.join(d, name + ".h5")
            rc, so, se = run([EXE, "sweep"] + args + FAST + ["-n", "40", "-sweep_output", path, "-sweep_quiet"])
            if chk.check(rc == 0, "%s sweep exits 0 (rc %d): %s" % (name, rc, se[-1000:])):
                h5[name] = path
        for name, args in ANALYTIC.items():
            path = os.path.join(d, name + ".h5")
            rc, so, se = run([EXE, "sweep"] + args + ["-sweep_output", path])
            if chk.check(rc == 0, "%s analytic sweep exits 0 (rc %d): %s" % (name, rc, se[-1000:])):
                h5[name] = path
        # a numeric file carries the closed forms per point too (Eq. 6 at k1 = 1/2, k3 = 1/4)
        if "simplex" in h5:
            import h5py
            import numpy as np
            with h5py.File(h5["simplex"], "r") as f:
                s = f["sweep"]
                i = np.nonzero((np.abs(s["k1"][:] - 0.5) < 1e-12) & (np.abs(s["k3"][:] - 0.25) < 1e-12))[0]
                ok = len(i) == 1 and abs(s["eq6_margin"][i[0]] - (0.5 - EQ6_K3_QUARTER)) <= 1e-13
                chk.check(ok, "the numeric simplex file holds eq6_margin = 0.5 - Eq. 6 at k3 = 1/4")
                chk.check(f.attrs["solve"] in (b"numeric", "numeric"), "the numeric file says solve = numeric")

        # every layout through the command line: exit 0, the PNG of the asked size
        cases = [("line", [h5.get("line", "")], (900, 400), []),
                 ("simplex", [h5.get("simplex", "")], (900, 400), []),
                 ("triangle", [h5.get("triangle", "")], (900, 400), []),
                 ("ratio", [h5.get("ratio", "")], (900, 400), []),
                 ("simplex_psi", [h5.get("simplex", "")], (800, 700), ["--quantity", "psi_edge", "--analytic", h5.get("a_simplex", "")]),
                 ("simplex_states", [h5.get("simplex", "")], (1400, 600), ["--states", "--quantity", "lambda_min_shape"]),
                 ("fig4a_like", [h5.get("line", "") + "," + h5.get("line2", "")], (700, 500), []),
                 ("S1_like", [h5.get("a_triangle", ""), h5.get("a_ratio", ""), h5.get("a_simplex", "")], (2100, 600), []),
                 ("S3_like", ["--boundaries", ",".join(h5.get(k, "") for k in ("a_simplex", "a_simplex_1e-4", "a_simplex_0"))], (700, 600), [])]
        sys.path.insert(0, os.path.dirname(PLOT))
        import plot_phase
        for k, (tag, files, size, extra) in enumerate(cases):
            png = os.path.join(d, tag + ".png")
            argv = files + ["-o", png, "--size", "%dx%d" % size] + extra
            # two through a separate headless process, the rest through the same main() in this one
            rc, so, se = run([PY, PLOT] + argv, env=env) if k in (1, 8) else call_main(plot_phase, argv)
            if chk.check(rc == 0, "plot_phase.py %s exits 0 (rc %d): %s" % (tag, rc, se[-1000:])):
                check_png(chk, png, size, tag)
                counts = re.findall(r"(\d+) points, (\d+) converged", so)
                chk.check(("closed forms" in so) != bool(counts) and all(a == b for a, b in counts),
                          "%s: stdout reports every file, numeric ones with all points converged: %r" % (tag, so[-300:]))
        # the default size: 900x720 for one panel, 700 N x 600 for N panels
        png = os.path.join(d, "default.png")
        rc, so, se = run([PY, PLOT, h5.get("a_triangle", ""), h5.get("a_simplex", ""), "-o", png], env=env)
        if chk.check(rc == 0, "two panels, default size: exit 0: %s" % se[-300:]):
            check_png(chk, png, (1400, 600), "two panels, default size")

        # what each panel draws, from the script's own report
        import numpy as np
        out = os.path.join(d, "r.png")
        if "simplex" in h5 and "a_simplex" in h5:
            info, report = plot_phase.render([[h5["simplex"]]], out, lines_path=h5["a_simplex"])
            p = info[0]
            chk.check(p["layout"] == "ternary", "Fig. 2a: ternary axes (got %s)" % p["layout"])
            chk.check(p["stars"] == ["green", "blue"], "Fig. 2a: the green and blue stars (got %s)" % p["stars"])
            for key in ("eq5", "eq6", "flat_deformed", "linear_threshold"):
                chk.check(len(p["lines"].get(key, [])) > 0, "Fig. 2a draws %s" % key)
            v5 = vertices(p, "eq5")
            chk.check(len(v5) > 10 and np.max(np.abs(v5[:, 0] - EQ5)) <= 1e-12,
                      "Eq. 5 at k1 = %.16f (max deviation %.3g)" % (EQ5, np.max(np.abs(v5[:, 0] - EQ5)) if len(v5) else -1))
            v6 = vertices(p, "eq6")
            row = v6[np.abs(v6[:, 1] - 0.25) <= 1e-9]
            chk.check(len(row) >= 1 and np.max(np.abs(row[:, 0] - EQ6_K3_QUARTER)) <= 1e-12,
                      "Eq. 6 crosses k3 = 1/4 at k1 = %.16f (got %s)" % (EQ6_K3_QUARTER, row[:, 0] if len(row) else "nothing"))
            chk.check(len(v6) and np.min(v6[:, 1]) >= EQ5 - 0.011, "Eq. 6 is drawn only where the cone exists, k3 >= Eq. 5's k1 (lowest k3 %.4f)" % (np.min(v6[:, 1]) if len(v6) else -1))
            # the same panel without --analytic: the lines from the sweep's own points
            info, report = plot_phase.render([[h5["simplex"]]], out)
            v5 = vertices(info[0], "eq5")
            chk.check(len(v5) > 0 and np.max(np.abs(v5[:, 0] - EQ5)) <= 1e-12, "without --analytic, Eq. 5 from the sweep's own closed forms")
            info, report = plot_phase.render([[h5["simplex"]]], out, quantity="lambda_min_shape")
            chk.check(len(info[0]["lines"].get("eq43", [])) > 0, "a stability map draws SI eq:43")
            info, report = plot_phase.render([[h5["simplex"]]], out, lines=False, stars=False)
            chk.check(not info[0]["lines"] and not info[0]["stars"], "--no-lines --no-stars draw neither")
        if "a_triangle" in h5:
            info, report = plot_phase.render([[h5["a_triangle"]]], out)
            p = info[0]
            chk.check(p["layout"] == "ternary" and not p["stars"], "Fig. 1b/S1a: ternary, no stars")
            v = vertices(p, "eq5")
            resid = (1 - v[:, 0] - v[:, 1]) / 3 - v[:, 0] / 2 - v[:, 1] * (1 - 1e-4) / (2 * math.log(100)) if len(v) else np.array([1.0])
            chk.check(len(v) > 10 and np.max(np.abs(resid)) <= 1e-12, "triangle: Eq. 5 with k1 = k/3 (max residual %.3g)" % np.max(np.abs(resid)))
        if "a_ratio" in h5 and "ratio" in h5:
            info, report = plot_phase.render([[h5["ratio"]]], out, lines_path=h5["a_ratio"])
            p = info[0]
            chk.check(p["layout"] == "rect", "Fig. 1c: rectangular axes (got %s)" % p["layout"])
            chk.check(p["stars"] == ["white", "red"], "Fig. 1c: the white and red stars (got %s)" % p["stars"])
            v = vertices(p, "m2si")
            low = v[np.abs(v[:, 1]) <= 1e-12]
            chk.check(len(low) >= 1 and np.min(np.abs(low[:, 0] - EQ5)) <= 1e-3, "the green line meets psi = 0 at Eq. 5's k1 (got %s)" % low[:, 0])
        if all(k in h5 for k in ("a_simplex", "a_simplex_1e-4", "a_simplex_0")):
            info, report = plot_phase.render([[h5["a_simplex"], h5["a_simplex_1e-4"], h5["a_simplex_0"]]], out, boundaries=True)
            b = info[0]["boundaries"]
            chk.check(info[0]["layout"] == "boundaries" and sorted(b) == ["0.0001", "0.01", "delta0"], "Fig. S3: one boundary per file (got %s)" % sorted(b))
            for key, k1 in (("0.01", EQ5), ("0.0001", 0.05 + 0.1 * (1 - 1e-8) / (2 * math.log(1e4))), ("delta0", 0.05)):
                v = np.vstack(b[key]) if b.get(key) else np.zeros((0, 2))
                chk.check(len(v) and np.min(np.abs(v[:, 0] - k1)) <= 1e-12, "Fig. S3: at Delta %s the boundary runs along Eq. 5, k1 = %.10f" % (key, k1))
        if "line" in h5 and "line2" in h5:
            info, report = plot_phase.render([[h5["line"], h5["line2"]]], out)
            chk.check(info[0]["layout"] == "line" and len(info[0]["curves"]) == 2, "a line panel: one curve per file (%s)" % info[0].get("curves"))

        # files of the wrong kind and bad options: one line, exit 2, no picture
        bad = os.path.join(d, "bad.png")
        notsweep = os.path.join(d, "solve.h5")
        rc, so, se = run([EXE, "solve"] + SCENE + FAST + ["-n", "20", "-output", notsweep])
        refusals = [([os.path.join(d, "missing.h5")], "no such file"),
                    ([notsweep], "not a nemamorph sweep file"),
                    ([h5.get("simplex", ""), "--quantity", "nonsense"], "nonsense"),
                    ([h5.get("a_simplex", ""), "--quantity", "apex_height"], "not in"),
                    ([h5.get("simplex", ""), "--analytic", h5.get("triangle", "")], "not an analytic sweep"),
                    ([h5.get("simplex", ""), "--analytic", h5.get("a_triangle", "")], "another parameter space"),
                    ([h5.get("simplex", ""), "--analytic", h5.get("a_simplex_kB", "")], "another scene"),
                    (["--boundaries", h5.get("simplex", "") + "," + h5.get("a_simplex", "")], "numeric"),
                    ([h5.get("line", "") + "," + h5.get("simplex", "")], "cannot share a panel"),
                    ([h5.get("a_simplex", "") + "," + h5.get("a_simplex_1e-4", "")], "--boundaries"),
                    ([h5.get("a_simplex", ""), "--states"], "without states"),
                    ([h5.get("simplex", ""), "--size", "big"], "--size")]
        for k, (argv, what) in enumerate(refusals):
            rc, so, se = run([PY, PLOT] + argv + ["-o", bad], env=env) if k == 1 else call_main(plot_phase, argv + ["-o", bad])
            lines = [l for l in se.splitlines() if l.strip()]
            chk.check(rc == 2 and len(lines) == 1 and what in lines[0], "%s: one line with %r, exit 2 (rc %d): %r" % (" ".join(argv)[-80:], what, rc, se[-300:]))
            chk.check(not os.path.exists(bad), "%s: no picture written" % what)
    chk.finish()


if __name__ == "__main__":
    main()
