"""plots_headless: scripts/plot_surface.py runs without a display on a small solved state
and writes a non-empty PNG of exactly the requested pixel size, with and without the
profile panel, for the answer and for --minimum; bad input gives one line and exit 2.

Usage: plot_headless.py NM_EXE
"""
import os
import sys

sys.dont_write_bytecode = True
from plots_common import PLOT, SMALL_SOLVE, Checker, TempDir, png_size, run

EXE = sys.argv[1]
PY = sys.executable
c = Checker("plots_headless")

with TempDir("nm-plots-") as tmp:
    h5 = os.path.join(tmp, "small.h5")
    rc, out, err = run([EXE, "solve"] + SMALL_SOLVE + ["-output", h5])
    if not c.check(rc == 0 and os.path.exists(h5), "solve -output exits 0 and writes the file (rc %d): %s" % (rc, err[-500:])):
        c.finish()

    env = {"DISPLAY": ""}  # no X server: only Agg can work
    cases = [([], (1200, 900)),  # the default size
             (["--size", "640x480"], (640, 480)),
             (["--size", "1000x500", "--profile"], (1000, 500)),
             (["--size", "333x222", "--dpi", "100"], (333, 222)),
             (["--size", "800x600", "--minimum", "0", "--profile"], (800, 600))]
    for k, (extra, size) in enumerate(cases):
        png = os.path.join(tmp, "out%d.png" % k)
        rc, out, err = run([PY, PLOT, h5, "-o", png] + extra, env=env)
        c.check(rc == 0, "plot_surface.py %s exits 0 (rc %d): %s" % (" ".join(extra), rc, err.strip()[-500:]))
        ok = os.path.exists(png) and os.path.getsize(png) > 5000
        c.check(ok, "%s: a non-empty PNG (%s bytes)" % (png, os.path.getsize(png) if os.path.exists(png) else "no"))
        if ok:
            got = png_size(png)
            c.check(got == size, "%s: %s pixels, asked %s" % (" ".join(extra) or "default", got, size))
            import matplotlib.image as mpimg

            img = mpimg.imread(png)
            c.check(img.shape[:2] == (size[1], size[0]), "matplotlib reads %s as %s" % (png, img.shape))
            # not a blank canvas: the surface and the director are drawn
            c.check(img[..., :3].std() > 0.05, "the picture is not blank (std %.3f)" % img[..., :3].std())

    # errors: one line on stderr, exit status 2, no picture
    bad = os.path.join(tmp, "bad.png")
    nostate = os.path.join(tmp, "nostate.h5")
    import h5py

    with h5py.File(nostate, "w") as f:
        f.create_group("other")
    for argv, what in [([os.path.join(tmp, "missing.h5"), "-o", bad], "missing file"),
                       ([nostate, "-o", bad], "file without /state"),
                       ([h5, "-o", bad, "--minimum", "7"], "--minimum out of range"),
                       ([h5, "-o", bad, "--minimum", "-1"], "negative --minimum"),
                       ([h5, "-o", bad, "--minimum", "one"], "non-integer --minimum"),
                       ([h5, "-o", bad, "--size", "big"], "bad --size"),
                       ([h5], "no -o")]:
        rc, out, err = run([PY, PLOT] + argv, env=env)
        lines = [l for l in err.splitlines() if l.strip()]
        c.check(rc == 2, "%s: exit status 2 (got %d)" % (what, rc))
        c.check(len(lines) == 1 and "error" in lines[0], "%s: one error line (got %r)" % (what, err))
        c.check(not os.path.exists(bad), "%s: no picture written" % what)

c.finish()
