"""plots_phase_cells: plot_phase.py --cells on a synthetic 4 x 3 ratio sweep whose answers
are laid out by hand, so every line and marker has a known place (issue 16 item 5).

Usage: plot_phase_cells.py

The grid: k1/(k1+k3) = 0, 1/3, 2/3, 1 (columns 0-3) and psi_R = 0, pi/4, pi/2 (rows
0-2), cell edges midway between the points. Labels (row 2 at the top):

    row 2:  flat vortex  flat vortex  pointy aster  flat aster (NOT converged)
    row 1:  flat aster   flat aster   pointy aster (saddle)  pointy aster (near bound)
    row 0:  flat aster   flat aster   pointy aster (overhang)  pointy aster (gauge-limited)

Expected, worked out from this layout (not from the script's output):
- the shape word changes between columns 1 and 2 in every row: 3 black segments on
  x = 1/2, one per row, y from cell edge to cell edge (-pi/8, pi/8, 3pi/8, 5pi/8);
- only the director word changes between rows 1 and 2 in columns 0-1: 2 white segments
  on y = 3pi/8, x in [-1/6, 1/6] and [1/6, 1/2];
- the not-converged point (1, pi/2) has a different label than its neighbours but gets
  no line (it is left blank) and a red cross;
- markers: gauge-limited at (1, 0), near the bound at (1, pi/4) (max |phi| = pi/2 - 0.02,
  within 5 degrees of the Monge bound pi/2), saddle at (2/3, pi/4), no overhang;
- the cell colours are the points' apex heights, each in its own cell, although the
  points of row 1 are stored in reverse order (as -sweep_reverse writes them);
- the same file with -gauge arclength in its /parameters options: no point is near the
  bound (pi/2 - 0.02 is far from pi), the other markers stay, and (2/3, 0), whose
  max |phi| is 1.8 there, overhangs (by max |phi| > pi/2: the stored groups' overhang
  attribute is 0, as `sweep -sweep_store_fields` writes it);
- the command line: exit 0, a PNG, stdout counts "1 gauge-limited, 1 near the bound,
  0 overhanging"; --cells on a line sweep is refused in one line (exit 2).
"""
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from plots_common import SCRIPTS, Checker, TempDir, png_size, run

import numpy as np

sys.path.insert(0, SCRIPTS)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import plot_phase  # noqa: E402

PHASE = os.path.join(SCRIPTS, "plot_phase.py")
c = Checker("plots_phase_cells")
COLS = [0.0, 1 / 3, 2 / 3, 1.0]
ROWS = [0.0, math.pi / 4, math.pi / 2]
LABELS = [["flat aster", "flat aster", "pointy aster", "pointy aster"],
          ["flat aster", "flat aster", "pointy aster", "pointy aster"],
          ["flat vortex", "flat vortex", "pointy aster", "flat aster"]]
NOT_CONVERGED, SADDLE = (2, 3), (1, 2)
# (row, col): (gauge_limited, max_abs_phi) of the stored state; (0, 2) overhangs in the
# arclength file (max |phi| 1.8 > pi/2; its overhang attribute is 0, as the sweep writes it)
FLAGS = {(0, 3): (1, math.pi / 2 - 1e-3), (1, 3): (0, math.pi / 2 - 0.02)}


def write_sweep(path, gauge, line=False):
    import h5py
    order = []
    for j in range(len(ROWS)):
        cols = list(range(len(COLS)))
        order += [(j, i) for i in (cols[::-1] if j == 1 else cols)]  # row 1 stored reversed
    if line:
        order = [(0, i) for i in range(len(COLS))]
    S = 2 / 3
    with h5py.File(path, "w") as f:
        f.attrs.update({"format": "nemamorph-sweep-2", "space": "line" if line else "ratio", "axis0": "k2" if line else "k1/(k1+k3)",
                        "axis1": "phase_edge", "param": "k2", "param2": "phase_edge", "sum": S, "nrows": 1 if line else len(ROWS),
                        "npoints": len(order), "solve": "numeric", "description": "synthetic", "range_lo": 0.0, "range_hi": 1.0})
        f.create_group("parameters").attrs.update({"n": 2, "options": "-n 2 -gauge %s -kB 0.2" % gauge})
        g = f.create_group("sweep")
        a0 = np.array([COLS[i] for j, i in order])
        a1 = np.array([ROWS[j] for j, i in order])
        g["axis0"], g["axis1"] = a0, a1
        g["k1"], g["k3"] = S * a0, S * (1 - a0)
        for key, v in (("k2", 1 / 3), ("kB", 0.2), ("sigma", 0.1), ("core_radius", 0.01), ("phase", 0.0), ("slope", 0.0), ("analytic_phase", 0.0)):
            g[key] = np.full(len(order), v)
        g["phase_edge"] = a1
        g["apex_height"] = np.array([10 * j + i + 0.5 for j, i in order])  # a distinct height per cell
        g["cone_slope2"] = np.zeros(len(order))
        g["converged"] = np.array([0 if (j, i) == NOT_CONVERGED else 1 for j, i in order], dtype=np.int32)
        g["stable"] = np.array([0 if (j, i) in (NOT_CONVERGED, SADDLE) else 1 for j, i in order], dtype=np.int32)
        g["state"] = np.array([LABELS[j][i].encode() for j, i in order])
        for k, (j, i) in enumerate(order):
            st = f.create_group("fields/%d" % k)
            for d in ("r", "zeta", "phi", "psi"):
                st[d] = np.zeros(3)
            lim, phi = FLAGS.get((j, i), (0, 1.8 if (j, i) == (0, 2) and gauge == "arclength" else 0.5))
            st.attrs.update({"gauge_limited": lim, "max_abs_phi": phi, "overhang": 0, "state": LABELS[j][i]})


class Opts:
    vlim, lines, stars = (None, None), True, True


def draw(path):
    """draw_cells on a fresh figure: {gid: artist} of what it put on the axes, and the info."""
    fig = plt.figure(figsize=(9, 8))
    ax = fig.add_subplot(1, 1, 1)
    info = []
    plot_phase.draw_cells(fig, ax, plot_phase.Sweep(path), "apex_height", None, Opts(), info)
    artists = {a.get_gid(): a for a in ax.collections if a.get_gid()}
    mesh = [a for a in ax.collections if type(a).__name__ == "QuadMesh"]
    plt.close(fig)
    return artists, mesh, info[0]


def seg_set(segs):
    return sorted(tuple(round(float(v), 6) for pt in s for v in pt) for s in segs)


def points(artists, gid):
    if gid not in artists:
        return []
    return sorted((round(float(x), 6), round(float(y), 6)) for x, y in artists[gid].get_offsets())


P8 = math.pi / 8
SHAPE = seg_set([((0.5, -P8), (0.5, P8)), ((0.5, P8), (0.5, 3 * P8)), ((0.5, 3 * P8), (0.5, 5 * P8))])
LABEL = seg_set([((-1 / 6, 3 * P8), (1 / 6, 3 * P8)), ((1 / 6, 3 * P8), (0.5, 3 * P8))])

with TempDir("nm_cells_") as tmp:
    monge, arc, line = (os.path.join(tmp, n) for n in ("monge.h5", "arclength.h5", "line.h5"))
    write_sweep(monge, "monge")
    write_sweep(arc, "arclength")
    write_sweep(line, "monge", line=True)

    art, mesh, info = draw(monge)
    got = seg_set(art["shape_boundary"].get_segments()) if "shape_boundary" in art else []
    c.check(got == SHAPE, "shape-word boundary: the 3 segments on x = 1/2 (got %s)" % got)
    got = seg_set(art["label_boundary"].get_segments()) if "label_boundary" in art else []
    c.check(got == LABEL, "director-word boundary: the 2 segments on y = 3pi/8 (got %s)" % got)
    for gid, want in (("gauge_limited", [(1.0, 0.0)]), ("near_gauge_bound", [(1.0, round(2 * P8, 6))]), ("overhang", []),
                      ("not_converged", [(1.0, round(4 * P8, 6))]), ("saddle", [(round(2 / 3, 6), round(2 * P8, 6))])):
        c.check(points(art, gid) == want, "marker %s at %s (got %s)" % (gid, want, points(art, gid)))
    if c.check(len(mesh) == 1, "one cell mesh (got %d)" % len(mesh)):
        z = mesh[0].get_array()
        z = np.ma.asarray(z).reshape(len(ROWS), len(COLS))
        want = np.array([[10 * j + i + 0.5 for i in range(len(COLS))] for j in range(len(ROWS))])
        masked = np.ma.getmaskarray(z)
        c.check(masked[NOT_CONVERGED] and masked.sum() == 1, "only the not-converged cell is blank (mask %s)" % masked.astype(int).tolist())
        c.check(np.allclose(np.ma.filled(z, 0)[~masked], want[~masked]), "each cell has its own point's apex height (got %s)" % np.ma.filled(z, -1).tolist())
        c.check(info["gauge"] == "monge", "the gauge read from /parameters options: monge (got %s)" % info["gauge"])

    art, mesh, info = draw(arc)
    c.check(info["gauge"] == "arclength", "the gauge read from /parameters options: arclength (got %s)" % info["gauge"])
    c.check(points(art, "near_gauge_bound") == [], "arclength gauge: pi/2 - 0.02 is not near its bound pi (got %s)" % points(art, "near_gauge_bound"))
    c.check(points(art, "gauge_limited") == [(1.0, 0.0)], "arclength gauge: the gauge-limited marker stays (got %s)" % points(art, "gauge_limited"))
    c.check(points(art, "overhang") == [(round(2 / 3, 6), 0.0)], "arclength gauge: overhang (max |phi| 1.8 > pi/2) at (2/3, 0) (got %s)" % points(art, "overhang"))

    png = os.path.join(tmp, "cells.png")
    rc, out, err = run([sys.executable, PHASE, monge, "--cells", "-o", png])
    c.check(rc == 0 and png_size(png) is not None, "the command line writes a PNG (rc %d): %s" % (rc, err[-300:]))
    c.check("1 gauge-limited, 1 near the bound, 0 overhanging" in out, "stdout counts the gauge flags: %s" % out[-400:])
    rc, out, err = run([sys.executable, PHASE, line, "--cells", "-o", png])
    lines = err.strip().splitlines()
    c.check(rc == 2 and len(lines) == 1 and "--cells" in err, "--cells on a line sweep: exit 2, one line naming --cells (rc %d): %s" % (rc, err))
c.finish()
