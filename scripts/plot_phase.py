#!/usr/bin/python3
"""Draw the paper's phase-diagram panels from `nemamorph sweep` files (docs/figures.md).

    plot_phase.py PANEL [PANEL ...] -o OUT.png|.pdf|.svg [--quantity Q] [--analytic LINES.h5]
                  [--boundaries] [--states] [--cells] [--size WxH] [--dpi D] [--vmin V] [--vmax V]
                  [--no-lines] [--no-stars] [--title T]

PANEL is one sweep file (layout: docs/sweep.md), or a comma-separated list of files
drawn together in one panel: line sweeps as one curve each (Fig. 4a), or with
--boundaries analytic sweeps at several core radii as one boundary line each (Fig. S3).
Several PANELs are drawn side by side as sub-panels (a), (b), (c) (the SI figures).

Layouts, as in the paper:
- simplex (k1 + k2 + k3 = S) and triangle (k + kB + sigma = S): ternary axes, corners
  k1, k2, k3 (Fig. 2a-b) or k, kB, sigma (Fig. 1b);
- ratio: rectangular axes, k1/(k1+k3) across, the second parameter up (Fig. 1c, 3a-b);
- line: the quantity against the parameter, one curve per file (Fig. 4a).
The colour is the quantity (default apex_height for a numeric sweep, cone_height for an
analytic one), with a colour bar naming it and its unit (lengths in units of R).

Lines (leave them out with --no-lines). Every analytic line is a zero contour of a
closed form that nemamorph evaluated per point (src/sweep/analytic.c over
src/analytic): no formula is evaluated here. They come from --analytic LINES.h5, an
analytic sweep (-sweep_solve analytic) of the same space and scene on a finer grid,
or else from the panel's own file, which carries the same datasets at its own points.
- Eq. 5 (SI-consistent, magenta): eq5_margin = 0, on aster spaces (triangle: k1 = k/3;
  simplex);
- Eq. 6 (red): eq6_margin = 0 where eq5_margin >= 0 (simplex);
- SI eq:m2SI = 0 (green): cone_slope2 = 0 on the ratio space over a prescribed phase;
- SI eq:43 = 0 (orange, dotted): stability_margin = 0, on stability maps
  (--quantity lambda_min_shape);
- numeric sweeps of the triangle and the simplex (Fig. 1b, 2a-b) also get the
  numerical flat/deformed boundary (black: the contour between points whose answer has
  |apex height| <= 1e-3 R, the label rule's flat threshold, and points above it) and
  the finite-core linear threshold of the stability module (cyan, dashed: the zero
  contour of the flat state's lowest shape eigenvalue /sweep/lambda_min_shape).
With --boundaries (Fig. S3), each analytic file gives the buckled/flat boundary at
its core radius: cone_slope2 = 0 (triangle, ratio), or the edge of the buckled aster
region eq5_margin > 0 and eq6_margin < 0 (simplex), coloured by log10(Delta); an
analytic_delta0 file gives the Delta -> 0 limit (black, dashed).

Stars of the single-scene panels, when the file's scene is the paper's: Fig. 1c
(white k1 = k3, psi = 0; red k3 = 1, psi = pi/8), Fig. 2a-b (green k1 = 1/2, k2 = 1/10,
k3 = 4/10; blue k1 = 13/20, k2 = 1/10, k3 = 1/4), Fig. 3a (black k1 = 1/2, k3 = 1/6,
psi_R = 0; turquoise k1 = 2/3, k3 = 0, psi_R = 0; pink k1 = 0, k3 = 2/3, psi_R = pi/2).
Fig. 4a's curves are coloured black, cyan, magenta when the scenes are its three modes.

Convergence: a numeric point whose answer did not converge is left out of the colour
field (its triangles are blank) and marked with a cross; an answer that is a saddle
(no stable minimum found) with a plus. The counts are written on the panel and on
stdout, with the coordinates of every such point.

--cells (ratio sweeps: Fig. 3a-b) draws every point as its own cell (pcolormesh on cell
edges midway between the points: no interpolation across points, so none across a change
of state), and on the cell edges between neighbouring converged points whose answers
differ a black line where the shape word of the state label changes (flat, pointy,
domed, ...: among them every flat/deformed boundary) and a thin white line where only the
director words do. Markers: red squares on gauge-limited answers, orange triangles on
answers near the gauge's bound (max |phi| within 5 degrees of pi/2 in the Monge gauge, of
pi in the arclength gauge, not limited: the rule of near_gauge_bound, docs/output.md),
white circles on overhanging answers (|phi| > pi/2), red crosses on points not converged
(left blank, grey), white pluses on saddles. The gauge flags come from the answers'
stored states (`sweep -sweep_store_fields`, /fields/K: gauge_limited and max_abs_phi,
overhang being max |phi| > pi/2; the gauge from /parameters options); a file without them says so on the panel
and on stdout. Line panels (Fig. 4a) get the gauge-limited and near-bound markers too
when the files hold the states.

--states adds, next to a 2-D panel, the state label of every point's answer.
Headless: the Agg backend is always used. Errors (missing file, not a sweep, a file of
the wrong kind, bad option) print one line on stderr and exit with status 2.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

LABEL_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
                "#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#e6550d", "#31a354", "#756bb1", "#636363"]
NUMERIC_QUANTITIES = ["apex_height", "psi_edge", "psi_center", "energy", "lambda_min", "lambda_min_shape", "nminima", "modes_lambda_min", "modes_m_min"]
ANALYTIC_QUANTITIES = ["cone_height", "cone_slope2", "eq5_margin", "eq6_margin", "stability_margin"]
AXIS_TEX = {"k1": r"$k_1$", "k2": r"$k_2$", "k3": r"$k_3$", "kB": r"$k_B$", "sigma": r"$\sigma$", "phase": r"prescribed phase $\psi$",
            "phase_edge": r"edge phase $\psi_R$", "core_radius": r"$\Delta/R$", "slope": r"$\zeta'(R)$", "k": r"$k$",
            "k1/(k1+k3)": r"$k_1/(k_1+k_3)$"}
QUANTITY_TEX = {"apex_height": r"apex height $\zeta(0)/R$", "psi_edge": r"edge phase $\psi(R)$ [rad]",
                "psi_center": r"centre phase $\psi(0)$ [rad]", "energy": r"energy $F$ [units of $k_i$]",
                "lambda_min": r"answer's lowest Hessian eigenvalue", "lambda_min_shape": r"flat state's lowest shape eigenvalue",
                "nminima": "distinct minima found", "modes_lambda_min": r"answer's lowest eigenvalue over the requested $m$",
                "modes_m_min": r"its angular mode $m$ (-stability_modes)", "cone_height": r"cone height $m\,R$ (SI eq:m2SI; 0 where $m^2<0$)",
                "cone_slope2": r"$m^2$ (SI eq:m2SI)", "eq5_margin": r"$k_1 - k_1^{\rm Eq.5}$", "eq6_margin": r"$k_1 - k_1^{\rm Eq.6}$",
                "stability_margin": "SI eq:43, LHS - RHS"}
ANGLE_QUANTITIES = {"psi_edge", "psi_center"}
FLAT_HEIGHT = 1e-3  # |apex height| / R at or below which a numeric answer counts as flat (label rule: max |phi| < 1e-3)
SQRT3_2 = math.sqrt(3.0) / 2.0

# (name, colour, where, caption) of the stars; `where` is the point in the file's values
STAR_SETS = {
    "fig1c": [("white", "white", {"k1": 0.5, "k3": 0.5, "phase": 0.0}, r"white: $k_1=k_3$, $\psi=0$ (Fig. 1d)"),
              ("red", "red", {"k1": 0.0, "k3": 1.0, "phase": math.pi / 8}, r"red: $k_3=1$, $\psi=\pi/8$ (Fig. 1e)")],
    "fig2": [("green", "limegreen", {"k1": 0.5, "k2": 0.1, "k3": 0.4}, r"green: $k_1=\frac{1}{2}$, $k_2=\frac{1}{10}$, $k_3=\frac{4}{10}$ (Fig. 2c)"),
             ("blue", "blue", {"k1": 0.65, "k2": 0.1, "k3": 0.25}, r"blue: $k_1=\frac{13}{20}$, $k_2=\frac{1}{10}$, $k_3=\frac{1}{4}$ (Fig. 2d)")],
    "fig3": [("black", "black", {"k1": 0.5, "k3": 1 / 6, "phase_edge": 0.0}, r"black: $k_1=\frac{1}{2}$, $k_3=\frac{1}{6}$, $\psi_R=0$ (Fig. 3c)"),
             ("turquoise", "turquoise", {"k1": 2 / 3, "k3": 0.0, "phase_edge": 0.0}, r"turquoise: $k_1=\frac{2}{3}$, $k_3=0$, $\psi_R=0$ (Fig. 3d)"),
             ("pink", "hotpink", {"k1": 0.0, "k3": 2 / 3, "phase_edge": math.pi / 2}, r"pink: $k_1=0$, $k_3=\frac{2}{3}$, $\psi_R=\frac{\pi}{2}$ (Fig. 3e)")],
}
# Fig. 4a: the three modes of Fig. 3c-e by (k1, k3, psi_R)
FIG4A_MODES = [((0.5, 1 / 6, 0.0), "black", "black: pointy aster (Fig. 3c)"),
               ((2 / 3, 0.0, 0.0), "cyan", "cyan: domed aster-to-vortex (Fig. 3d)"),
               ((0.0, 2 / 3, math.pi / 2), "magenta", "magenta: pointy vortex-to-aster (Fig. 3e)")]


class InputError(Exception):
    """A problem with the input, reported in one line with exit status 2."""


def close(a, b, tol=1e-9):
    return abs(float(a) - float(b)) <= tol * max(1.0, abs(float(a)), abs(float(b)))


# ---- reading ----

class Sweep:
    """One sweep file: the /sweep datasets (d), the root attributes, the scene."""

    def __init__(self, path):
        try:
            import h5py  # noqa: F401 (the module's readers need it)
        except ImportError as e:
            raise InputError("h5py is needed (%s); use /usr/bin/python3" % e)
        try:
            f = nemamorph.read_sweep(path)
        except nemamorph.FormatError as e:
            raise InputError(str(e))
        self.d = dict(f.points)
        self.fields = f.fields  # {point: State} with -sweep_store_fields, else {}
        self.attrs = f.attrs
        self.params = f.parameters
        self.path = path
        self.name = os.path.basename(path)
        self.space = self.attrs["space"]
        self.kind = f.kind
        if self.kind == "numeric" and "converged" not in self.d:
            raise InputError("%s: a numeric sweep file without /sweep/converged" % path)
        if "cone_slope2" not in self.d:
            raise InputError("%s: no closed forms per point (/sweep/cone_slope2): written by an older nemamorph; run the sweep again" % path)

    @property
    def analytic(self):
        return self.kind != "numeric"

    @property
    def two_d(self):
        return self.space != "line"

    def values(self, key):
        return np.asarray(self.d[key], dtype=float)

    def constant(self, key):
        """The value of a dataset that is the same at every point, else None."""
        v = self.values(key)
        return float(v[0]) if v.size and np.all(v == v[0]) else None

    def delta(self):
        return self.constant("core_radius")

    def fixed_scene(self):
        """The scene values that do not vary over the sweep."""
        out = {}
        for k in ("kB", "sigma", "k1", "k2", "k3", "core_radius", "phase", "phase_edge", "slope", "analytic_phase"):
            c = self.constant(k)
            if c is not None:
                out[k] = c
        return out

    def converged(self):
        return np.asarray(self.d["converged"]).astype(bool) if "converged" in self.d else np.ones(len(self.d["axis0"]), bool)

    def stable(self):
        return np.asarray(self.d["stable"]).astype(bool) if "stable" in self.d else np.ones(len(self.d["axis0"]), bool)


def same_space(a, b):
    """a and b cover the same parameter space (possibly on different grids)."""
    if a.space != b.space:
        return False
    for key in ("sum", "param", "param2", "range_lo", "range_hi", "range2_lo", "range2_hi"):
        if (key in a.attrs) != (key in b.attrs):
            return False
        if key in a.attrs and not (close(a.attrs[key], b.attrs[key]) if not isinstance(a.attrs[key], str) else a.attrs[key] == b.attrs[key]):
            return False
    return True


def check_lines_file(panel, lines, ignore=()):
    """--analytic / --boundaries: `lines` must be an analytic sweep of panel's space and scene."""
    if not lines.analytic:
        raise InputError("%s: not an analytic sweep (made with -sweep_solve analytic): it cannot give the analytic lines" % lines.path)
    if not lines.two_d:
        raise InputError("%s: a line sweep cannot give contour lines" % lines.path)
    if not same_space(panel, lines):
        raise InputError("%s: another parameter space than %s (%s vs %s)" % (lines.path, panel.path, lines.attrs.get("description"), panel.attrs.get("description")))
    a, b = panel.fixed_scene(), lines.fixed_scene()
    for k, v in a.items():
        if k in ignore:
            continue
        if k not in b or not close(v, b[k], 1e-12):
            raise InputError("%s: another scene than %s (%s = %s vs %s)" % (lines.path, panel.path, k, b.get(k, "varies"), v))


# ---- geometry ----

def plane(space, a0, a1, S):
    """Plot coordinates: ternary for simplex and triangle (axis0 = k1 or kB, axis1 = k3 or
    sigma; the remaining modulus at the bottom-left corner), the axes themselves otherwise."""
    a0, a1 = np.asarray(a0, float), np.asarray(a1, float)
    if space in ("simplex", "triangle"):
        return (a0 + 0.5 * a1) / S, SQRT3_2 * a1 / S
    return a0, a1


def corner_names(space):
    """(bottom-left, bottom-right, top) corners of the ternary axes."""
    return {"simplex": ("k2", "k1", "k3"), "triangle": ("k", "kB", "sigma")}[space]


def triangulation(sw, keep=None):
    """The Delaunay triangulation of the file's points in plot coordinates, with the
    triangles that touch a point outside `keep` masked."""
    import matplotlib.tri as mtri
    S = float(sw.attrs.get("sum", 1.0))
    x, y = plane(sw.space, sw.values("axis0"), sw.values("axis1"), S)
    tri = mtri.Triangulation(x, y)
    if keep is not None:
        tri.set_mask(~np.all(keep[tri.triangles], axis=1))
    return tri


def zero_paths(sw, field, keep=None, level=0.0):
    """The contour `field` = level over the file's points, as a list of (N, 2) arrays in
    plot coordinates; points where field is not finite (or outside keep) are left out."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    f = np.asarray(field, float)
    ok = np.isfinite(f) if keep is None else (np.isfinite(f) & keep)
    if ok.sum() < 3:
        return []
    tri = triangulation(sw, ok)
    if tri.mask is not None and np.all(tri.mask):
        return []
    ff = np.where(ok, f, 0.0)
    fmin, fmax = np.min(ff[ok]), np.max(ff[ok])
    if not (fmin < level < fmax):
        return []
    fig = plt.figure()
    ax = fig.add_subplot(1, 1, 1)
    cs = ax.tricontour(tri, ff, levels=[level])
    paths = []
    for seg in cs.allsegs[0]:
        if len(seg) >= 2:
            paths.append(np.asarray(seg))
    plt.close(fig)
    return paths


def to_values(sw, path):
    """Plot coordinates back to (axis0, axis1)."""
    S = float(sw.attrs.get("sum", 1.0))
    x, y = path[:, 0], path[:, 1]
    if sw.space in ("simplex", "triangle"):
        a1 = y * S / SQRT3_2
        return np.column_stack([x * S - 0.5 * a1, a1])
    return np.column_stack([x, y])


# ---- the lines ----

def analytic_lines(panel, lines, quantity):
    """The analytic lines of a 2-D panel: [(key, legend, style, paths)], paths in plot
    coordinates of `lines` (same space as panel)."""
    out = []
    limit = lines.kind == "analytic_delta0"
    sfx = r", $\Delta\to 0$" if limit else ""
    sp = panel.space
    if sp in ("triangle", "simplex") and panel.constant("analytic_phase") == 0.0:
        e5 = lines.values("eq5_margin")
        lab = (r"Eq. 5 (SI-consistent), $k_1=k/3$" if sp == "triangle" else "Eq. 5 (SI-consistent)") + sfx
        out.append(("eq5", lab, dict(color="magenta", lw=1.8), zero_paths(lines, e5)))
        if sp == "simplex":
            out.append(("eq6", "Eq. 6 (SI B)" + sfx, dict(color="red", lw=1.8), zero_paths(lines, lines.values("eq6_margin"), keep=e5 >= 0)))
    if sp == "ratio" and panel.attrs.get("param2") == "phase":
        out.append(("m2si", "SI eq:m2SI = 0" + sfx, dict(color="green", lw=1.8), zero_paths(lines, lines.values("cone_slope2"))))
    if quantity == "lambda_min_shape":
        out.append(("eq43", r"SI eq:43 = 0 ($\Delta\to 0$, $\sigma=0$)", dict(color="orange", lw=1.8, ls=":"), zero_paths(lines, lines.values("stability_margin"))))
    return out


def numeric_lines(panel):
    """On numeric triangle and simplex panels (Fig. 1b, 2a-b): the numerical flat/deformed
    boundary and the finite-core linear threshold."""
    if panel.analytic or panel.space not in ("triangle", "simplex"):
        return []
    conv = panel.converged()
    h = np.abs(panel.values("apex_height"))
    deformed = np.where(h > FLAT_HEIGHT, 1.0, 0.0)
    out = [("flat_deformed", r"numerical flat/deformed boundary ($|\zeta(0)| = 10^{-3}R$)", dict(color="black", lw=1.5),
            zero_paths(panel, deformed, keep=conv & np.isfinite(h), level=0.5))]
    if "lambda_min_shape" in panel.d:
        lam = panel.values("lambda_min_shape")
        out.append(("linear_threshold", r"finite-core linear threshold ($\lambda_{min}^{flat}=0$)", dict(color="cyan", lw=1.5, ls="--"),
                    zero_paths(panel, lam)))
    return out


def boundary_paths(sw):
    """Fig. S3: the buckled/flat boundary of one analytic file."""
    if sw.space == "simplex":
        e5, e6 = sw.values("eq5_margin"), sw.values("eq6_margin")
        return zero_paths(sw, np.minimum(e5, -e6))
    return zero_paths(sw, sw.values("cone_slope2"))


def star_set(panel, quantity):
    """The stars of the paper's panel that this file draws, or []."""
    if panel.analytic:
        return []
    sc, S = panel.fixed_scene(), float(panel.attrs.get("sum", 1.0))
    kbs = close(sc.get("kB", -1), 0.1) and close(sc.get("sigma", -1), 0.1)
    if panel.space == "ratio" and panel.attrs.get("param2") == "phase" and kbs and close(sc.get("k2", -1), 0.0) and close(S, 1.0):
        return STAR_SETS["fig1c"]
    if panel.space == "simplex" and kbs and close(S, 1.0):
        return STAR_SETS["fig2"]
    if (panel.space == "ratio" and panel.attrs.get("param2") == "phase_edge" and kbs and close(sc.get("k2", -1), 1 / 3)
            and close(S, 2 / 3) and quantity == "apex_height"):
        return STAR_SETS["fig3"]
    return []


def star_xy(panel, where):
    S = float(panel.attrs.get("sum", 1.0))
    if panel.space == "simplex":
        return plane("simplex", where["k1"], where["k3"], S)
    k1, k3 = where["k1"], where["k3"]
    second = where.get(panel.attrs.get("param2"), 0.0)
    return k1 / (k1 + k3), second


# ---- drawing ----

def ternary_frame(ax, space, S, room=0.12):
    """The triangle, grid lines every 0.2 S of each coordinate, corner names; `room`
    below the triangle (for a legend there)."""
    ax.plot([0, 1, 0.5, 0], [0, 0, SQRT3_2, 0], color="k", lw=1.0, zorder=4)
    bl, br, top = corner_names(space)
    for t in np.arange(0.2, 1.0, 0.2):
        # constant top coordinate (horizontal), constant bottom-right, constant bottom-left
        for p, q in ((plane(space, [0, (1 - t) * S], [t * S, t * S], S)),
                     (plane(space, [t * S, t * S], [0, (1 - t) * S], S)),
                     (plane(space, [0, (1 - t) * S], [(1 - t) * S, 0], S))):
            ax.plot(p, q, color="0.5", lw=0.4, alpha=0.6, zorder=3)
        x, y = plane(space, (1 - t) * S, 0.0, S)
        ax.text(x, y - 0.03, "%.1f" % (t * S), ha="center", va="top", fontsize=7, color="0.3")  # bottom-left coordinate along the bottom edge
        x, y = plane(space, 0.0, t * S, S)
        ax.text(x - 0.02, y, "%.1f" % (t * S), ha="right", va="center", fontsize=7, color="0.3")  # top coordinate along the left edge
        x, y = plane(space, t * S, (1 - t) * S, S)
        ax.text(x + 0.02, y, "%.1f" % (t * S), ha="left", va="center", fontsize=7, color="0.3")  # bottom-right coordinate along the right edge
    ax.text(-0.03, -0.03, AXIS_TEX[bl] + " = %g" % S, ha="right", va="top", fontsize=10)
    ax.text(1.03, -0.03, AXIS_TEX[br] + " = %g" % S, ha="left", va="top", fontsize=10)
    ax.text(0.5, SQRT3_2 + 0.04, AXIS_TEX[top] + " = %g" % S, ha="center", va="bottom", fontsize=10)
    # the coordinate each edge's ticks count
    ax.text(0.5, -0.09, AXIS_TEX[bl], ha="center", va="top", fontsize=9, color="0.3")
    ax.text(0.25 - 0.09, SQRT3_2 / 2 + 0.05, AXIS_TEX[top], ha="center", va="center", fontsize=9, color="0.3", rotation=60)
    ax.text(0.75 + 0.09, SQRT3_2 / 2 + 0.05, AXIS_TEX[br], ha="center", va="center", fontsize=9, color="0.3", rotation=-60)
    ax.set_xlim(-0.12, 1.12)
    ax.set_ylim(-room, SQRT3_2 + 0.1)
    ax.set_aspect("equal")
    ax.axis("off")


PI_TICKS = ([0, math.pi / 8, math.pi / 4, 3 * math.pi / 8, math.pi / 2], ["0", r"$\pi/8$", r"$\pi/4$", r"$3\pi/8$", r"$\pi/2$"])


def rect_frame(ax, sw):
    """Rectangular axes of a ratio sweep: k1/(k1+k3) across, the second parameter up
    (ticks at multiples of pi/8 for a phase), limited to the grid."""
    x, y = sw.values("axis0"), sw.values("axis1")
    ax.set_xlabel(AXIS_TEX.get(sw.attrs["axis0"], sw.attrs["axis0"]))
    ax.set_ylabel(AXIS_TEX.get(sw.attrs["axis1"], sw.attrs["axis1"]))
    if sw.attrs["axis1"] in ("phase", "phase_edge"):
        ax.set_yticks(PI_TICKS[0])
        ax.set_yticklabels(PI_TICKS[1])
    ax.set_xlim(float(np.min(x)), float(np.max(x)))
    ax.set_ylim(float(np.min(y)), float(np.max(y)))


def color_limits(values, vlim, quantity):
    """--vmin/--vmax when given; [0, pi/2] for phases; else the data range, the top clipped
    at the 98th percentile when a few points (a kB = 0 corner, where the cone is
    gauge-limited or the closed form diverges) exceed it more than tenfold."""
    vmin, vmax = vlim
    if quantity in ANGLE_QUANTITIES:
        return (0.0 if vmin is None else vmin), (math.pi / 2 if vmax is None else vmax)
    if values.size == 0:
        return (0.0 if vmin is None else vmin), (1.0 if vmax is None else vmax)
    lo, hi = float(np.min(values)), float(np.max(values))
    p98 = float(np.percentile(values, 98))
    if vmax is None:
        vmax = p98 if hi - lo > 10 * (p98 - lo) > 0 else hi
    if vmin is None:
        vmin = lo
    if vmax <= vmin:
        vmax = vmin + 1e-12
    return vmin, vmax


def quantity_label(sw, quantity, clipped):
    lab = QUANTITY_TEX.get(quantity, quantity)
    if quantity == "cone_height" and sw.kind == "analytic_delta0":
        lab = r"cone height $m\,R$, $\Delta\to 0$ (SI eq:32)"
    return lab + (" (clipped)" if clipped else "")


def point_report(sw, mask, what):
    """Lines of stdout naming the points of mask."""
    idx = np.nonzero(mask)[0]
    out = []
    for i in idx[:50]:
        vals = ", ".join("%s = %.6g" % (k, sw.d[k][i]) for k in ("k1", "k2", "k3", "kB", "sigma", "phase", "phase_edge") if k in sw.d)
        out.append("  %s %s: point %d (%s), state %s" % (sw.name, what, i, vals, sw.d["state"][i] if "state" in sw.d else "-"))
    if len(idx) > 50:
        out.append("  ... and %d more" % (len(idx) - 50))
    return out


def gauge_report(sw):
    """A line of stdout: the gauge and its flags over the points with a stored state."""
    known, limited, near, over = gauge_flags(sw)
    if not known.any():
        return ["  %s: %s gauge; no stored states (-sweep_store_fields): gauge_limited, near_gauge_bound, overhang unknown" % (sw.name, sweep_gauge(sw))]
    return ["  %s: %s gauge; of %d points with a stored state: %d gauge-limited, %d near the bound, %d overhanging"
            % (sw.name, sweep_gauge(sw), known.sum(), limited.sum(), near.sum(), over.sum())]


def draw_lines_and_stars(ax, sw, lines_file, quantity, opts, pinfo, handles, numeric):
    """The analytic lines (from lines_file, else the sweep's own; with `numeric` also the
    numeric boundary lines of the sweep) and the paper's stars of a panel, into pinfo
    and the legend handles."""
    from matplotlib.lines import Line2D

    if opts.lines:
        src = lines_file or sw
        for key, lab, style, paths in analytic_lines(sw, src, quantity) + (numeric_lines(sw) if numeric else []):
            pinfo["lines"][key] = [to_values(sw, p) for p in paths]  # src has sw's space
            for p in paths:
                ax.plot(p[:, 0], p[:, 1], zorder=5, **style)
            if paths:
                handles.append(Line2D([], [], label=lab, **style))
    if opts.stars:
        for name, color, where, lab in star_set(sw, quantity):
            sx, sy = star_xy(sw, where)
            ax.scatter([sx], [sy], marker="*", s=260, color=color, edgecolors="black", linewidths=0.8, zorder=7, clip_on=False)
            handles.append(Line2D([], [], marker="*", ls="", markersize=12, color=color, markeredgecolor="black", label=lab))
            pinfo["stars"].append(name)


def draw_2d(fig, ax, sw, quantity, lines_file, opts, info):
    """A colour panel of a 2-D sweep, its lines and stars; returns the legend handles."""
    from matplotlib.lines import Line2D
    if quantity not in sw.d:
        avail = [q for q in NUMERIC_QUANTITIES + ANALYTIC_QUANTITIES if q in sw.d]
        raise InputError("--quantity %s: not in %s (%s sweep; it has %s)" % (quantity, sw.path, sw.kind, ", ".join(avail)))
    S = float(sw.attrs.get("sum", 1.0))
    q = sw.values(quantity)
    conv, stable = sw.converged(), sw.stable()
    good = np.isfinite(q) & conv
    vmin, vmax = color_limits(q[good], opts.vlim, quantity)
    clipped = bool(good.any() and vmax < np.max(q[good]))
    x, y = plane(sw.space, sw.values("axis0"), sw.values("axis1"), S)
    tern = sw.space in ("simplex", "triangle")
    handles = []
    if good.sum() >= 3:
        tri = triangulation(sw, good)
        pc = ax.tripcolor(tri, np.where(good, np.clip(q, vmin, vmax), vmin), shading="gouraud", cmap="viridis", vmin=vmin, vmax=vmax, zorder=1)
    else:
        pc = ax.scatter(x[good], y[good], c=q[good], cmap="viridis", s=25, vmin=vmin, vmax=vmax, zorder=1)
    cb = fig.colorbar(pc, ax=ax, shrink=0.8, pad=0.02)
    cb.set_label(quantity_label(sw, quantity, clipped), fontsize=9)
    if quantity in ANGLE_QUANTITIES:
        cb.set_ticks(PI_TICKS[0])
        cb.set_ticklabels(PI_TICKS[1])
    if not tern:
        rect_frame(ax, sw)
    pinfo = {"file": sw.path, "layout": "ternary" if tern else "rect", "lines": {}, "stars": [], "points": int(len(q)),
             "not_converged": int((~conv).sum()), "saddles": int((conv & ~stable).sum())}
    draw_lines_and_stars(ax, sw, lines_file, quantity, opts, pinfo, handles, numeric=True)
    if (~conv).any():
        ax.scatter(x[~conv], y[~conv], marker="x", color="red", s=30, zorder=6, linewidths=1.2)
        handles.append(Line2D([], [], marker="x", ls="", color="red", label="not converged (left blank)"))
    if (conv & ~stable).any():
        ax.scatter(x[conv & ~stable], y[conv & ~stable], marker="+", color="white", s=30, zorder=6)
        handles.append(Line2D([], [], marker="+", ls="", color="0.4", label="saddle: no stable minimum found"))
    if not sw.analytic:
        note = ("all %d points converged" % len(q)) if conv.all() else ("%d of %d points not converged" % ((~conv).sum(), len(q)))
        if (conv & ~stable).any():
            note += ", %d saddles" % (conv & ~stable).sum()
        pinfo["note"] = note
    if tern:
        below = len(handles) > 2
        ternary_frame(ax, sw.space, S, room=0.45 if below else 0.12)
        if handles:
            ax.legend(handles=handles, fontsize=6.5, loc="lower center" if below else "upper right", ncol=2 if below else 1, framealpha=0.85)
    elif handles:
        ax.legend(handles=handles, fontsize=6.5, loc="upper right", framealpha=0.85)
    info.append(pinfo)
    return handles


# ---- cells (--cells: ratio sweeps, one cell per point) ----

PHI_BOUND = {"monge": math.pi / 2, "arclength": math.pi}  # |phi| bound of each gauge, without its margin
NEAR_GAUGE_DEG = 5.0  # near_gauge_bound: max |phi| within this of the bound, not gauge-limited (src/solve/multistart.c)


def sweep_gauge(sw):
    """The gauge of a sweep: the value after -gauge in /parameters options (monge when absent)."""
    words = str(sw.params.get("options", "")).split()
    for k, w in enumerate(words[:-1]):
        if w == "-gauge":
            return words[k + 1]
    return "monge"


def cell_edges(centres):
    """The edges of cells around sorted centres: midway between neighbours, the outer
    edges as far out as the first (last) midpoint is in."""
    c = np.asarray(centres, float)
    if c.size == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])


def cell_grid(sw):
    """(edges0, edges1, index) of a ratio sweep: index[j, i] is the point at the i-th
    axis0 value of the j-th axis1 value (the grid's points, each exactly once)."""
    a0, a1 = sw.values("axis0"), sw.values("axis1")
    u0, i0 = np.unique(np.round(a0, 10), return_inverse=True)
    u1, i1 = np.unique(np.round(a1, 10), return_inverse=True)
    index = np.full((u1.size, u0.size), -1, dtype=int)
    index[i1, i0] = np.arange(a0.size)
    if u0.size * u1.size != a0.size or (index < 0).any():
        raise InputError("--cells: %s: the points are not a rectangular grid (%d x %d values, %d points)" % (sw.path, u0.size, u1.size, a0.size))
    return cell_edges(u0), cell_edges(u1), index


def shape_word(label):
    """The shape word of a state label (flat, pointy, domed, ...: docs/model.md)."""
    return str(label).split(" ", 1)[0]


def label_boundaries(sw, e0, e1, index, keep):
    """The cell edges between neighbouring points of `keep` (converged) whose answers
    differ: (shape, label) lists of segments ((x0, y0), (x1, y1)); `shape` where the
    shape word changes (flat/deformed among them), `label` where only the director words do."""
    labels = np.asarray(sw.d["state"]).astype(str)
    shape, label = [], []

    def compare(p, q, seg):
        if not (keep[p] and keep[q]) or labels[p] == labels[q]:
            return
        (shape if shape_word(labels[p]) != shape_word(labels[q]) else label).append(seg)
    rows, cols = index.shape
    for j in range(rows):
        for i in range(cols):
            if i + 1 < cols:
                compare(index[j, i], index[j, i + 1], ((e0[i + 1], e1[j]), (e0[i + 1], e1[j + 1])))
            if j + 1 < rows:
                compare(index[j, i], index[j + 1, i], ((e0[i], e1[j + 1]), (e0[i + 1], e1[j + 1])))
    return shape, label


def gauge_flags(sw):
    """Per point, from the answers' state groups (-sweep_store_fields): (known,
    gauge_limited, near_gauge_bound, overhang) boolean arrays; known is False where the
    file holds no state (no -sweep_store_fields, a resumed point, an error).
    near_gauge_bound and overhang are computed from max_abs_phi by the C rules."""
    npts = len(sw.d["axis0"])
    known, limited, near, over = (np.zeros(npts, bool) for _ in range(4))
    bound = PHI_BOUND.get(sweep_gauge(sw), math.pi / 2)
    for k, st in sw.fields.items():
        if not 0 <= k < npts:
            continue
        known[k] = True
        limited[k] = bool(st.attrs.get("gauge_limited", 0))
        near[k] = (not limited[k]) and float(st.attrs.get("max_abs_phi", 0.0)) >= bound - math.radians(NEAR_GAUGE_DEG)
        # the rule of src/problem/arclength.c (the stored groups' own overhang
        # attribute is not filled in by the sweep's writer: 0 even where |phi| > pi/2)
        over[k] = float(st.attrs.get("max_abs_phi", 0.0)) > math.pi / 2
    return known, limited, near, over


# (key, legend, scatter style) of the point markers of --cells, drawn in this order
CELL_MARKERS = [("gauge_limited", "gauge-limited: |phi| reaches the gauge's bound", dict(marker="s", facecolors="none", edgecolors="red", linewidths=0.8)),
                ("near_gauge_bound", r"near the gauge's bound (within 5$^\circ$, not limited)", dict(marker="^", facecolors="none", edgecolors="orange", linewidths=0.7)),
                ("overhang", r"overhang: the meridian turns back ($|\phi| > \pi/2$)", dict(marker="o", facecolors="none", edgecolors="white", linewidths=0.6)),
                ("not_converged", "not converged (left blank)", dict(marker="x", color="red", linewidths=1.0)),
                ("saddle", "saddle: no stable minimum found", dict(marker="+", color="white", linewidths=0.8))]


def draw_cells(fig, ax, sw, quantity, lines_file, opts, info):
    """--cells: every point of a ratio sweep as its own cell (no interpolation), the edges
    between different answers as lines, markers on gauge-limited, near-bound,
    overhanging, not converged and saddle points."""
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D
    if sw.space != "ratio":
        raise InputError("--cells: draws ratio sweeps (a rectangular grid); %s is a %s sweep" % (sw.path, sw.space))
    if quantity not in sw.d:
        raise InputError("--quantity %s: not in %s" % (quantity, sw.path))
    if sw.analytic:
        raise InputError("--cells: %s is an analytic sweep, without states" % sw.path)
    e0, e1, index = cell_grid(sw)
    q = sw.values(quantity)
    conv, stable = sw.converged(), sw.stable()
    good = np.isfinite(q) & conv
    vmin, vmax = color_limits(q[good], opts.vlim, quantity)
    clipped = bool(good.any() and vmax < np.max(q[good]))
    field = np.ma.masked_array(np.clip(q, vmin, vmax)[index], mask=~good[index])
    ax.set_facecolor("0.8")
    pc = ax.pcolormesh(e0, e1, field, shading="flat", cmap="viridis", vmin=vmin, vmax=vmax, zorder=1)
    pc.set_rasterized(True)
    cb = fig.colorbar(pc, ax=ax, shrink=0.8, pad=0.02)
    cb.set_label(quantity_label(sw, quantity, clipped), fontsize=9)
    if quantity in ANGLE_QUANTITIES:
        cb.set_ticks(PI_TICKS[0])
        cb.set_ticklabels(PI_TICKS[1])
    rect_frame(ax, sw)
    ax.set_xlim(e0[0], e0[-1])
    ax.set_ylim(e1[0], e1[-1])
    handles = []
    shape, label = label_boundaries(sw, e0, e1, index, conv)
    if opts.lines:
        ax.add_collection(LineCollection(label, colors="white", linewidths=0.5, zorder=4, gid="label_boundary"))
        ax.add_collection(LineCollection(shape, colors="black", linewidths=1.5, zorder=5, gid="shape_boundary"))
        if shape:
            handles.append(Line2D([], [], color="black", lw=1.5, label="the shape word changes (flat, pointy, domed, ...)"))
        if label:
            handles.append(Line2D([], [], color="white", lw=1.0, label="only the director words change"))
    known, limited, near, over = gauge_flags(sw)
    masks = {"gauge_limited": limited, "near_gauge_bound": near, "overhang": over, "not_converged": ~conv, "saddle": conv & ~stable}
    x, y = sw.values("axis0"), sw.values("axis1")
    cell_pt = 72.0 * ax.get_position().width * fig.get_figwidth() / max(index.shape[1], 1)
    size = max(4.0, min(40.0, (0.7 * cell_pt) ** 2))
    pinfo = {"file": sw.path, "layout": "cells", "gauge": sweep_gauge(sw), "grid": index.shape, "points": int(len(q)),
             "not_converged": int((~conv).sum()), "saddles": int((conv & ~stable).sum()), "no_state": int((~known).sum()),
             "shape_segments": shape, "label_segments": label, "markers": {}, "stars": [], "lines": {},
             "labels": {lab: int((np.asarray(sw.d["state"]).astype(str) == lab).sum()) for lab in np.unique(np.asarray(sw.d["state"]).astype(str))}}
    for key, lab, style in CELL_MARKERS:
        m = masks[key]
        pinfo["markers"][key] = np.column_stack([x[m], y[m]])
        if m.any():
            ax.scatter(x[m], y[m], s=size, zorder=6, gid=key, **style)
            handles.append(Line2D([], [], ls="", label="%s: %d" % (lab, m.sum()), color=style.get("color"), marker=style["marker"],
                                  markerfacecolor="none", markeredgecolor=style.get("edgecolors", style.get("color"))))
    draw_lines_and_stars(ax, sw, lines_file, quantity, opts, pinfo, handles, numeric=False)
    note = ("all %d points converged" % len(q)) if conv.all() else ("%d of %d points not converged" % ((~conv).sum(), len(q)))
    if (conv & ~stable).any():
        note += ", %d saddles" % (conv & ~stable).sum()
    note += "; %s gauge" % pinfo["gauge"]
    if (~known).any():
        note += "; %d points without a stored state (gauge flags unknown)" % (~known).sum()
    pinfo["note"] = note
    if handles:
        ax.legend(handles=handles, fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, facecolor="0.82", framealpha=1.0)
    info.append(pinfo)
    return handles

def draw_states(ax, sw):
    """The state label of every answer (--states)."""
    S = float(sw.attrs.get("sum", 1.0))
    x, y = plane(sw.space, sw.values("axis0"), sw.values("axis1"), S)
    labels = sw.d["state"]
    order = []
    for lab in labels:
        if lab not in order:
            order.append(lab)
    for k, lab in enumerate(order):
        m = labels == lab
        ax.scatter(x[m], y[m], color=LABEL_COLORS[k % len(LABEL_COLORS)], s=min(120, max(4, 9000 / max(len(x), 1))), marker="s", label=lab, zorder=2)
    if sw.space in ("simplex", "triangle"):
        ternary_frame(ax, sw.space, S)
    else:
        rect_frame(ax, sw)
    ax.legend(fontsize=6, loc="upper right", markerscale=1.2, title="state of the answer", title_fontsize=7)


def draw_line(ax, sweeps, quantity, info):
    """Fig. 4a: one curve per line sweep."""
    from matplotlib.lines import Line2D
    param = sweeps[0].attrs.get("param")
    for sw in sweeps:
        if sw.analytic:
            raise InputError("%s: an analytic line sweep has no %s; line panels draw numeric sweeps" % (sw.path, quantity))
        if sw.attrs.get("param") != param:
            raise InputError("%s: sweeps %s, not %s like %s" % (sw.path, sw.attrs.get("param"), param, sweeps[0].path))
        if quantity not in sw.d:
            raise InputError("--quantity %s: not in %s" % (quantity, sw.path))
    pinfo = {"layout": "line", "curves": [], "points": 0, "not_converged": 0, "saddles": 0}
    for k, sw in enumerate(sweeps):
        sc = sw.fixed_scene()
        color, lab = LABEL_COLORS[k % len(LABEL_COLORS)], None
        for (k1, k3, psr), c, l in FIG4A_MODES:
            if close(sc.get("k1", -1), k1) and close(sc.get("k3", -1), k3) and close(sc.get("phase_edge", -1), psr):
                color, lab = c, l
        if lab is None:
            lab = ", ".join("%s = %.4g" % (key, sc[key]) for key in ("k1", "k2", "k3", "phase_edge") if key in sc)
        x, q = sw.values("axis0"), sw.values(quantity)
        conv, stable = sw.converged(), sw.stable()
        ok = conv & np.isfinite(q)
        ax.plot(x[ok], q[ok], "-o", color=color, ms=3.5, lw=1.5, label=lab)
        if (~conv).any():
            ax.scatter(x[~conv], np.where(np.isfinite(q[~conv]), q[~conv], 0.0), marker="x", color="red", s=40, zorder=5)
        if (conv & ~stable).any():
            ax.scatter(x[conv & ~stable], q[conv & ~stable], marker="+", color="0.3", s=50, zorder=5)
        known, limited, near, over = gauge_flags(sw)
        for key, m, style in (("gauge_limited", limited & ok, dict(marker="s", facecolors="none", edgecolors="red", linewidths=0.9)),
                              ("near_gauge_bound", near & ok, dict(marker="^", facecolors="none", edgecolors="darkorange", linewidths=0.9)),
                              ("overhang", over & ok, dict(marker="o", facecolors="none", edgecolors="0.25", linewidths=0.8))):
            pinfo.setdefault(key, 0)
            pinfo[key] += int(m.sum())
            if m.any():
                ax.scatter(x[m], q[m], s=45, zorder=6, gid="%s:%d" % (key, k), **style)
        pinfo["curves"].append(color)
        pinfo["points"] += len(x)
        pinfo["not_converged"] += int((~conv).sum())
        pinfo["saddles"] += int((conv & ~stable).sum())
    handles, _ = ax.get_legend_handles_labels()
    if pinfo["not_converged"]:
        handles.append(Line2D([], [], marker="x", ls="", color="red", label="not converged (not joined)"))
    if pinfo["saddles"]:
        handles.append(Line2D([], [], marker="+", ls="", color="0.3", label="saddle: no stable minimum found"))
    if pinfo.get("gauge_limited"):
        handles.append(Line2D([], [], marker="s", ls="", markerfacecolor="none", markeredgecolor="red", label="gauge-limited: %d" % pinfo["gauge_limited"]))
    if pinfo.get("near_gauge_bound"):
        handles.append(Line2D([], [], marker="^", ls="", markerfacecolor="none", markeredgecolor="darkorange",
                              label=r"near the gauge's bound (within 5$^\circ$): %d" % pinfo["near_gauge_bound"]))
    if pinfo.get("overhang"):
        handles.append(Line2D([], [], marker="o", ls="", markerfacecolor="none", markeredgecolor="0.25",
                              label=r"overhang ($|\phi| > \pi/2$): %d" % pinfo["overhang"]))
    ax.legend(handles=handles, fontsize=8, loc="best")
    ax.set_xlabel(AXIS_TEX.get(param, param))
    ax.set_ylabel(QUANTITY_TEX.get(quantity, quantity))
    ax.grid(alpha=0.3)
    pinfo["note"] = ("all %d points converged" % pinfo["points"]) if not pinfo["not_converged"] else ("%d of %d points not converged" % (pinfo["not_converged"], pinfo["points"]))
    if pinfo["saddles"]:
        pinfo["note"] += ", %d saddles" % pinfo["saddles"]
    gauges = sorted(set(sweep_gauge(sw) for sw in sweeps))
    if gauges != ["monge"]:
        pinfo["note"] += "; %s gauge" % "/".join(gauges)
    info.append(pinfo)


def draw_boundaries(fig, ax, sweeps, info):
    """Fig. S3: the buckled/flat boundary of every analytic file, coloured by its Delta."""
    import matplotlib.cm as cm
    import matplotlib.colors as mcolors
    from matplotlib.lines import Line2D
    ref = sweeps[0]
    for sw in sweeps:
        if not sw.analytic:
            raise InputError("%s: --boundaries draws analytic sweeps (-sweep_solve analytic), this one is numeric" % sw.path)
        check_lines_file(ref, sw, ignore=("core_radius",))
    finite = [sw for sw in sweeps if sw.kind == "analytic"]
    logs = [math.log10(sw.delta()) for sw in finite]
    norm = mcolors.Normalize(vmin=min(logs + [-8.0]), vmax=max(logs + [-1.0]))
    cmap = cm.get_cmap("plasma")
    S = float(ref.attrs.get("sum", 1.0))
    pinfo = {"layout": "boundaries", "ternary": ref.space in ("simplex", "triangle"), "boundaries": {}}
    handles = []
    for sw in sorted(sweeps, key=lambda s: -1.0 if s.kind == "analytic_delta0" else -s.delta()):
        paths = boundary_paths(sw)
        if sw.kind == "analytic_delta0":
            style, key = dict(color="black", lw=1.6, ls="--"), "delta0"
            handles.append(Line2D([], [], label=r"$\Delta\to 0$ ($\sigma$ drops out)", **style))
        else:
            style, key = dict(color=cmap(norm(math.log10(sw.delta()))), lw=1.4), "%.3g" % sw.delta()
        for p in paths:
            ax.plot(p[:, 0], p[:, 1], zorder=3, **style)
        pinfo["boundaries"][key] = [to_values(sw, p) for p in paths]
    sm = cm.ScalarMappable(norm=norm, cmap=cmap)
    sm.set_array([])
    cb = fig.colorbar(sm, ax=ax, shrink=0.8, pad=0.02)
    cb.set_label(r"core radius $\log_{10}(\Delta/R)$", fontsize=9)
    if ref.space in ("simplex", "triangle"):
        ternary_frame(ax, ref.space, S)
    else:
        rect_frame(ax, ref)
        ax.grid(alpha=0.3)
    if handles:
        ax.legend(handles=handles, fontsize=7, loc="upper right")
    info.append(pinfo)


def describe(sw):
    """A short line: the space with its fixed scene, and the resolution."""
    sc, a = sw.fixed_scene(), sw.attrs
    S = float(a.get("sum", 1.0))
    fixed = ", ".join("%s = %.3g" % (AXIS_TEX[k], sc[k]) for k in ("kB", "sigma", "k2") if k in sc and not (sw.space == "triangle"))
    n = len(sw.d["axis0"])
    if sw.space == "triangle":
        return r"$k+k_B+\sigma=%g$, $k_1=k_2=k_3=k/3$; step %g, %d points" % (S, float(a["step"]), n)
    if sw.space == "simplex":
        return r"$k_1+k_2+k_3=%g$, %s; step %g, %d points" % (S, fixed, float(a["step"]), n)
    if sw.space == "ratio":
        rows = int(a["nrows"])
        return r"$k_1+k_3=%.4g$, %s; %d x %d points" % (S, fixed, n // rows, rows)
    return r"%s in [%g, %g], %d points" % (AXIS_TEX.get(a["param"], a["param"]), float(a["range_lo"]), float(a["range_hi"]), n)


def panel_title(sweeps, quantity, boundaries):
    sw = sweeps[0]
    if boundaries:
        return "buckled/flat boundary (SI eq:FSI) at each core radius\n" + describe(sw)
    if len(sweeps) > 1:
        return "%s; %d curves, n %s" % (describe(sw), len(sweeps), sw.params.get("n", "?"))
    kind = {"numeric": "n %s" % sw.params.get("n", "?"), "analytic": r"closed forms, $\Delta=%g$" % (sw.delta() or float("nan")),
            "analytic_delta0": r"closed forms, $\Delta\to 0$"}[sw.kind]
    return "%s; %s" % (describe(sw), kind)


def render(panels, out, quantity=None, lines_path=None, boundaries=False, states=False, size=None, dpi=100.0,
           lines=True, stars=True, vlim=(None, None), title=None, cells=False):
    """Draw the figure; return (info per panel, stdout lines)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    class Opts:
        pass
    opts = Opts()
    opts.vlim, opts.lines, opts.stars = vlim, lines, stars
    loaded = [[Sweep(p) for p in group] for group in panels]
    lines_file = Sweep(lines_path) if lines_path else None
    if lines_file is not None:
        if len(loaded) != 1 or len(loaded[0]) != 1 or loaded[0][0].analytic or not loaded[0][0].two_d:
            raise InputError("--analytic: gives the lines of one numeric 2-D sweep (one PANEL of one file)")
        check_lines_file(loaded[0][0], lines_file)
    for group in loaded:
        kinds = set(sw.two_d for sw in group)
        if len(kinds) > 1:
            raise InputError("%s: line and 2-D sweeps cannot share a panel" % ",".join(sw.path for sw in group))
        if group[0].two_d and len(group) > 1 and not boundaries:
            raise InputError("%s: several 2-D sweeps in one panel need --boundaries (analytic sweeps at several core radii)" % ",".join(sw.path for sw in group))
        if boundaries and not group[0].two_d:
            raise InputError("--boundaries: %s is a line sweep" % group[0].path)
        if cells and (boundaries or not group[0].two_d):
            raise InputError("--cells: draws one ratio sweep per panel; %s is %s" % (group[0].path, "drawn with --boundaries" if boundaries else "a line sweep"))
    npan = len(loaded) * (2 if states else 1)
    w, h = size or (700 * npan if npan > 1 else 900, 600 if npan > 1 else 720)
    fig = plt.figure(figsize=(w / dpi, h / dpi), dpi=dpi)
    info, report = [], []
    col = 0
    for k, group in enumerate(loaded):
        col += 1
        ax = fig.add_subplot(1, npan, col)
        q = quantity or ("cone_height" if group[0].analytic else "apex_height")
        if boundaries:
            draw_boundaries(fig, ax, group, info)
        elif not group[0].two_d:
            draw_line(ax, group, q, info)
        elif cells:
            draw_cells(fig, ax, group[0], q, lines_file, opts, info)
        else:
            draw_2d(fig, ax, group[0], q, lines_file, opts, info)
            if states:
                if "state" not in group[0].d:
                    raise InputError("--states: %s is an analytic sweep, without states" % group[0].path)
                col += 1
                draw_states(fig.add_subplot(1, npan, col), group[0])
        t = panel_title(group, q, boundaries)
        if info[-1].get("note"):
            t += "; " + info[-1]["note"]
        if len(loaded) > 1:
            t = "(%s) %s" % ("abcdefgh"[k], t)
        ax.set_title(t, fontsize=8)
        for sw in group:
            if sw.analytic:
                report.append("%s: %d points, closed forms (%s)" % (sw.name, len(sw.d["axis0"]), sw.kind))
                continue
            conv, stable = sw.converged(), sw.stable()
            report.append("%s: %d points, %d converged (%d stable minima, %d saddles), %d not converged"
                          % (sw.name, len(conv), conv.sum(), (conv & stable).sum(), (conv & ~stable).sum(), (~conv).sum()))
            report += point_report(sw, ~conv, "not converged")
            report += point_report(sw, conv & ~stable, "saddle")
            report += gauge_report(sw)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_figure(fig, out, dpi)
    plt.close(fig)
    return info, report


PNG_LIMIT = 300_000  # bytes: docs/figures/ keeps every PNG under this


def save_png(fig, out, dpi):
    """The figure as an RGB PNG (no alpha channel), compressed; quantized to 256 colours
    only when it would still exceed PNG_LIMIT (the smooth colour fields of fine grids)."""
    import io
    from PIL import Image
    buf = io.BytesIO()
    fig.savefig(buf, dpi=dpi, format="png")
    img = Image.open(io.BytesIO(buf.getvalue())).convert("RGB")
    packed = io.BytesIO()
    img.save(packed, format="png", optimize=True)
    if packed.tell() > PNG_LIMIT:
        packed = io.BytesIO()
        img.quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(packed, format="png", optimize=True)
    with open(out, "wb") as f:
        f.write(packed.getvalue())


VECTOR_FORMATS = (".pdf", ".svg", ".eps", ".ps")


def save_figure(fig, out, dpi):
    """The figure in the format of out's extension: .png through save_png (the size
    limit of docs/figures/), .pdf, .svg, .eps, .ps by matplotlib's own writer (vector,
    every colour kept); any other extension is an error."""
    ext = os.path.splitext(out)[1].lower()
    if ext == ".png":
        save_png(fig, out, dpi)
    elif ext in VECTOR_FORMATS:
        fig.savefig(out, dpi=dpi, format=ext[1:])
    else:
        raise InputError("-o %s: the extension names no format (.png, %s)" % (out, ", ".join(VECTOR_FORMATS)))


def parse_size(s):
    try:
        w, h = s.lower().split("x")
        w, h = int(w), int(h)
        if w < 100 or h < 100:
            raise ValueError
        return w, h
    except ValueError:
        raise InputError("--size %s: want WxH in pixels, each >= 100 (e.g. 1400x600)" % s)


def main(argv=None):
    p = argparse.ArgumentParser(description="Phase-diagram panels of nemamorph sweep files (docs/figures.md).")
    p.add_argument("panels", nargs="+", metavar="PANEL", help="a sweep file, or files joined by commas drawn in one panel (line curves; --boundaries)")
    p.add_argument("-o", "--output", required=True, help="the picture to write: .png, .pdf, .svg, .eps or .ps (by its extension)")
    p.add_argument("--quantity", default=None, help="colour (or curve): " + ", ".join(NUMERIC_QUANTITIES) + " (numeric sweeps; default apex_height); "
                   + ", ".join(ANALYTIC_QUANTITIES) + " (every sweep; default of analytic sweeps cone_height)")
    p.add_argument("--analytic", default=None, metavar="LINES.h5", help="analytic sweep of the same space and scene (finer grid) for the lines of a numeric panel")
    p.add_argument("--boundaries", action="store_true", help="draw the buckled/flat boundary of each analytic file of a panel, coloured by core radius (Fig. S3)")
    p.add_argument("--states", action="store_true", help="add a panel with the state label of every answer")
    p.add_argument("--cells", action="store_true", help="ratio sweeps: every point its own cell (no interpolation), lines between different "
                   "answers, markers on gauge-limited, near-bound, overhanging, not converged and saddle points")
    p.add_argument("--size", default=None, help="pixels WxH (default 900x720 for one panel, 760N x 620 for N)")
    p.add_argument("--dpi", type=float, default=100.0, help="dots per inch (default 100)")
    p.add_argument("--no-lines", action="store_true", help="leave out the lines")
    p.add_argument("--no-stars", action="store_true", help="leave out the stars")
    p.add_argument("--vmin", type=float, default=None, help="lower end of the colour scale")
    p.add_argument("--vmax", type=float, default=None, help="upper end of the colour scale (default: the data's, clipped at the 98th percentile for outliers)")
    p.add_argument("--title", default=None, help="a title over the figure")
    try:
        args = p.parse_args(argv)
        if not (args.dpi > 0):
            raise InputError("--dpi must be > 0")
        known = NUMERIC_QUANTITIES + ANALYTIC_QUANTITIES
        if args.quantity is not None and args.quantity not in known:
            raise InputError("--quantity %s: unknown (one of %s)" % (args.quantity, ", ".join(known)))
        if os.path.splitext(args.output)[1].lower() not in (".png",) + VECTOR_FORMATS:
            raise InputError("-o %s: the extension names no format (.png, %s)" % (args.output, ", ".join(VECTOR_FORMATS)))
        size = parse_size(args.size) if args.size else None
        panels = [[f for f in s.split(",") if f] for s in args.panels]
        info, report = render(panels, args.output, args.quantity, args.analytic, args.boundaries, args.states, size, args.dpi,
                              not args.no_lines, not args.no_stars, (args.vmin, args.vmax), args.title, args.cells)
    except InputError as e:
        print("plot_phase.py: error: %s" % e, file=sys.stderr)
        return 2
    print("plot_phase.py: wrote %s" % args.output)
    for line in report:
        print("  " + line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
