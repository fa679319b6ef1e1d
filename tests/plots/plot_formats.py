"""plots_formats: the plot scripts write the format -o names, draw the profile's dashes
on the curve, and keep rounding noise out of titles (issue 15 item 7).

Usage: plot_formats.py NM_EXE

- plot_phase.py on an analytic ratio sweep (31 x 31 points): -o x.pdf writes a PDF
  (starts with %PDF-, ends with %%EOF), -o x.svg an SVG that parses as XML (root
  <svg>) with more than 256 distinct fill colours (the colour field is not quantized to
  a 256-colour palette), -o x.png still a PNG; -o x.jpg is refused in one line (exit 2);
- plot_surface.py --profile -o x.pdf / x.svg likewise;
- the title of a flat state (the flat vortex of Fig. 2d's moduli, zeta = 0 up to
  rounding) shows zeta(0) = 0, that of a cone (Fig. 3c, one cone start) its height;
- every director dash of the profile panel has its midpoint on the red zeta(r) line
  (distance below 1e-9 of the panel's size) and lies along it.
"""
import io
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from plots_common import SCRIPTS, SMALL_SOLVE, Checker, TempDir, run

EXE = sys.argv[1]
PY = sys.executable
PHASE = os.path.join(SCRIPTS, "plot_phase.py")
SURFACE = os.path.join(SCRIPTS, "plot_surface.py")
c = Checker("plots_formats")


def check_pdf(path, what):
    data = open(path, "rb").read() if os.path.exists(path) else b""
    c.check(data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF"), "%s: a PDF (%d bytes, starts %r)" % (what, len(data), data[:8]))


def check_svg(path, what, min_colours=0):
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        c.check(False, "%s: an SVG that parses as XML (%s)" % (what, e))
        return
    c.check(root.tag.endswith("svg"), "%s: the root element is <svg> (got %s)" % (what, root.tag))
    if min_colours:
        fills = set(re.findall(r"fill[:=]\"?\s*(#[0-9a-fA-F]{6})", open(path).read()))
        c.check(len(fills) > min_colours, "%s: %d distinct fill colours, more than %d (no palette)" % (what, len(fills), min_colours))


def point_segment_distance(p, a, b):
    ax, az = b[0] - a[0], b[1] - a[1]
    t = max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * az) / max(ax * ax + az * az, 1e-300)))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * az)


with TempDir("nm_formats_") as tmp:
    sweep = os.path.join(tmp, "ratio.h5")
    rc, out, err = run([EXE, "sweep", "-sweep_solve", "analytic", "-sweep_space", "ratio", "-phase_mode", "prescribed", "-sweep_points", "31", "-sweep_points2", "31", "-sweep_output", sweep, "-sweep_quiet"], cwd=tmp)
    if c.check(rc == 0, "the analytic ratio sweep exits 0 (rc %d): %s" % (rc, err[-300:])):
        for ext in ("pdf", "svg", "png"):
            pic = os.path.join(tmp, "phase." + ext)
            rc, out, err = run([PY, PHASE, sweep, "-o", pic], cwd=tmp)
            c.check(rc == 0, "plot_phase.py -o phase.%s exits 0 (rc %d): %s" % (ext, rc, err[-300:]))
        check_pdf(os.path.join(tmp, "phase.pdf"), "plot_phase.py -o phase.pdf")
        check_svg(os.path.join(tmp, "phase.svg"), "plot_phase.py -o phase.svg", 256)
        png = os.path.join(tmp, "phase.png")
        c.check(os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", "plot_phase.py -o phase.png: a PNG")
        rc, out, err = run([PY, PHASE, sweep, "-o", os.path.join(tmp, "phase.jpg")], cwd=tmp)
        lines = [l for l in err.splitlines() if l.strip()]
        c.check(rc == 2 and len(lines) == 1 and "phase.jpg" in lines[0] and not os.path.exists(os.path.join(tmp, "phase.jpg")), "plot_phase.py -o phase.jpg: one error line, exit 2, no file (rc %d): %r" % (rc, lines))

    flat = os.path.join(tmp, "flat.h5")
    cone = os.path.join(tmp, "cone.h5")
    rc1, o1, e1 = run([EXE, "solve", "-n", "40", "-k1", "0.65", "-k2", "0.1", "-k3", "0.25", "-starts", "flat", "-start_phases", "1.5", "-output", flat], cwd=tmp)
    rc2, o2, e2 = run([EXE, "solve"] + SMALL_SOLVE + ["-output", cone], cwd=tmp)
    if c.check(rc1 == 0 and rc2 == 0, "both solves exit 0 (%d, %d): %s %s" % (rc1, rc2, e1[-300:], e2[-300:])):
        for ext in ("pdf", "svg"):
            pic = os.path.join(tmp, "surface." + ext)
            rc, out, err = run([PY, SURFACE, cone, "--profile", "--size", "800x600", "-o", pic], cwd=tmp)
            c.check(rc == 0, "plot_surface.py --profile -o surface.%s exits 0 (rc %d): %s" % (ext, rc, err[-300:]))
        check_pdf(os.path.join(tmp, "surface.pdf"), "plot_surface.py -o surface.pdf")
        check_svg(os.path.join(tmp, "surface.svg"), "plot_surface.py -o surface.svg")

        sys.path.insert(0, SCRIPTS)
        import matplotlib
        matplotlib.use("Agg")
        import plot_surface

        s = plot_surface.load_state(flat)
        h = s["attrs"]["apex_height"]
        line1, _ = plot_surface.title_lines(s)
        c.check(abs(h) < 1e-12, "the flat state's stored height is rounding noise (%g)" % h)
        c.check("ζ(0) = 0)" in line1, "the flat state's title shows zeta(0) = 0: %r" % line1)
        s = plot_surface.load_state(cone)
        h = s["attrs"]["apex_height"]
        line1, _ = plot_surface.title_lines(s)
        c.check(abs(h) > 0.1 and ("ζ(0) = %.4g)" % h) in line1, "the cone's title shows its height %.4g: %r" % (h, line1))

        fig, _, _ = plot_surface.build_figure(s, size=(800, 600), dpi=100, profile=True)
        prof = [ax for ax in fig.axes if ax.get_title().startswith("profile")]
        if c.check(len(prof) == 1, "one profile panel (%d)" % len(prof)):
            ax = prof[0]
            reds = [l for l in ax.get_lines() if matplotlib.colors.to_hex(l.get_color()) == "#ff0000"]
            dashes = [l for l in ax.get_lines() if matplotlib.colors.to_hex(l.get_color()) == "#000000" and len(l.get_xdata()) == 2]
            if c.check(len(reds) == 1 and len(dashes) >= 10, "a red line and the dashes (%d red, %d dashes)" % (len(reds), len(dashes))):
                xs, zs = reds[0].get_xdata(), reds[0].get_ydata()
                curve = list(zip(xs, zs))
                size = max(max(xs) - min(xs), max(zs) - min(zs))
                worst = 0.0
                worst_angle = 0.0
                for d in dashes:
                    (x0, x1), (z0, z1) = d.get_xdata(), d.get_ydata()
                    mid = (0.5 * (x0 + x1), 0.5 * (z0 + z1))
                    k = min(range(len(curve) - 1), key=lambda i: point_segment_distance(mid, curve[i], curve[i + 1]))
                    worst = max(worst, point_segment_distance(mid, curve[k], curve[k + 1]))
                    a, b = curve[k], curve[k + 1]
                    cross = abs((x1 - x0) * (b[1] - a[1]) - (z1 - z0) * (b[0] - a[0])) / max(math.hypot(x1 - x0, z1 - z0) * math.hypot(b[0] - a[0], b[1] - a[1]), 1e-300)
                    worst_angle = max(worst_angle, cross)
                c.check(worst < 1e-9 * size, "every dash's midpoint is on the red line (worst distance %.3g, panel size %.3g)" % (worst, size))
                c.check(worst_angle < 0.05, "every dash lies along the line (worst |sin angle| %.3g)" % worst_angle)
c.finish()
