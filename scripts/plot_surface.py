#!/usr/bin/python3
"""Render a nemamorph solve state as a 3-D surface coloured by Gaussian curvature.

    plot_surface.py STATE.h5 -o STATE.png [--minimum K] [--profile]
                    [--size WxH] [--dpi D] [--elev DEG] [--azim DEG]

Reads the HDF5 file written by `nemamorph solve -output` (layout: docs/output.md):
the answer `/state`, or `/minima/K` with `--minimum K`. Draws the surface of
revolution (r cos th, r sin th, zeta(r)) with the core cap closed, coloured by the
Gaussian curvature K of each cell on a diverging map centred on zero (blue negative,
red positive, symmetric limits clipped at the 98th area-weighted percentile of |K|,
since K ~ 1/r^2 near the core), and the director n = cos(psi) e_s + sin(psi) e_theta
as short black segments on the visible part of the surface. `--profile` adds the
Fig. 1a-style cross-section: zeta(r) in red, the director as black dashes of length
proportional to cos(psi) (its projection on the meridian plane).

Headless: the Agg backend is always used. Errors (missing file, group, bad option)
print one line on stderr and exit with status 2.

Importable: `curvature_colors(K, limit)` gives the RGBA colour of curvature values,
`curvature_limit(K, area)` the colour limit, `load_state(path, minimum)` the data.
"""
import argparse
import math
import os
import sys
from fractions import Fraction

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

CMAP = "coolwarm"
PERCENTILE = 98.0  # of |K|, weighted by area: the colour limit
LIMIT_FLOOR = 1e-3  # below this (1/R^2 units) a state is drawn as flat, not as noise
# The accuracy of a solved state's heights (units of R): a minimizer locates a state to
# about sqrt(machine epsilon) of its scale (the energy is flat to second order there:
# dF ~ eps F gives dx ~ sqrt(eps)), so a title shows |zeta(0)| below this as 0, not as
# rounding noise ("zeta(0) = 7.272e-11" of a flat state).
HEIGHT_ACCURACY = math.sqrt(np.finfo(float).eps)
NTHETA = 96  # angular faces of the render


class InputError(Exception):
    """A problem with the input that is reported in one line, exit status 2."""


def _plain(value):
    """An attribute as the module reads it, strings without surrounding blanks."""
    return value.strip() if isinstance(value, str) else value


def load_state(path, minimum=None, kind="minima"):
    """Read one state of a nemamorph HDF5 file into a dict of numpy arrays and scalars.

    minimum: None for /state, or the index K of /<kind>/K (int or string);
    kind: "minima" or "saddles"."""
    try:
        f = nemamorph.read_solve(path)
    except nemamorph.FormatError as e:
        raise InputError(str(e))
    option = "minimum" if kind == "minima" else "saddle"
    states = f.minima if kind == "minima" else f.saddles
    if minimum is None:
        state = f.answer
        if state is None:
            raise InputError(f"{path}: no group /state (not a file of nemamorph solve -output?)")
    else:
        try:
            k = int(str(minimum), 10)
        except ValueError:
            raise InputError(f"--{option} {minimum!r}: not an integer")
        nmin = len(states)
        if k < 0 or k >= nmin:
            have = f"the file has {nmin} {kind}" + (f" (0..{nmin - 1})" if nmin else "")
            raise InputError(f"--{option} {k}: {path} has no group /{kind}/{k}; {have}")
        state = states[k]
    group = state.group
    missing = [d for d in ("r_mid", "K", "H") if d not in state.arrays]
    if missing:
        raise InputError(f"{path}: group {group} lacks dataset(s) {', '.join(missing)}")
    s = {d: np.asarray(state.arrays[d], dtype=float) for d in ("r", "zeta", "phi", "psi", "r_mid", "K", "H")}
    s["attrs"] = {k: _plain(v) for k, v in state.attrs.items()}
    s["params"] = {k: _plain(v) for k, v in f.parameters.items()}
    s["group"] = group
    s["nminima"] = len(f.minima)
    s["path"] = path
    return s


# ---------------------------------------------------------------------------------
# Curvature colours


def curvature_limit(K, area, percentile=PERCENTILE, floor=LIMIT_FLOOR):
    """Symmetric colour limit: the area-weighted `percentile` of |K| (at least `floor`)."""
    a = np.abs(np.asarray(K, dtype=float))
    w = np.asarray(area, dtype=float)
    ok = np.isfinite(a) & np.isfinite(w) & (w > 0)
    a, w = a[ok], w[ok]
    if a.size == 0:
        return 1.0
    o = np.argsort(a)
    cw = np.cumsum(w[o])
    i = min(np.searchsorted(cw, percentile / 100.0 * cw[-1]), a.size - 1)
    return float(max(a[o][i], floor))


def curvature_norm(limit):
    import matplotlib.colors as mcolors

    return mcolors.TwoSlopeNorm(vmin=-limit, vcenter=0.0, vmax=limit)


def curvature_colors(K, limit, cmap=CMAP):
    """RGBA (shape K.shape + (4,)) of curvature values: blue < 0 < red, clipped at +-limit."""
    import matplotlib

    K = np.clip(np.asarray(K, dtype=float), -limit, limit)
    return matplotlib.colormaps[cmap](curvature_norm(limit)(K))


# ---------------------------------------------------------------------------------
# Geometry


def cell_area(s):
    """Area of each cell (per radian of theta): r_mid times the length of the meridian's
    chord over the cell (both gauges: an overhanging cell has dr < 0, where the Monge
    form r dr / cos(phi) divides two small numbers near the vertical)."""
    return s["r_mid"] * np.hypot(np.diff(s["r"]), np.diff(s["zeta"]))


def with_cap(s):
    """Node arrays with the core cap closed at r = 0 (a spherical cap tangent at Delta),
    and the cell curvature and area arrays with the cap as cell 0."""
    r, z, phi, psi = s["r"], s["zeta"], s["phi"], s["psi"]
    delta, phi0 = r[0], phi[0]
    apex = z[0] - delta * math.tan(phi0 / 2.0)
    kcap = (math.sin(phi0) / delta) ** 2 if delta > 0 else 0.0
    hcap = abs(math.sin(phi0)) / delta if delta > 0 else 0.0
    acap = delta**2 / (1.0 + math.cos(phi0))  # per radian
    return dict(
        r=np.concatenate([[0.0], r]),
        zeta=np.concatenate([[apex], z]),
        phi=np.concatenate([[0.0], phi]),
        psi=np.concatenate([[psi[0]], psi]),
        K=np.concatenate([[kcap], s["K"]]),
        H=np.concatenate([[hcap], s["H"]]),
        area=np.concatenate([[acap], cell_area(s)]),
        apex=apex,
    )


def arc_length(r, z):
    return np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(r), np.diff(z)))])


def display_nodes(r, z, count=240):
    """Indices of the nodes kept for drawing: about `count` cells evenly in arc length
    (the log grid crowds the core with cells far below a pixel)."""
    s = arc_length(r, z)
    ds = s[-1] / count if s[-1] > 0 else 1.0
    keep = [0]
    for i in range(1, len(r) - 1):
        if s[i] - s[keep[-1]] >= ds:
            keep.append(i)
    keep.append(len(r) - 1)
    return np.array(keep)


def merged_cells(values, area, keep):
    """Area-weighted mean of cell values over the cells between consecutive kept nodes."""
    out = np.empty(len(keep) - 1)
    for j in range(len(keep) - 1):
        a, b = keep[j], keep[j + 1]
        w = area[a:b]
        out[j] = np.sum(values[a:b] * w) / np.sum(w) if np.sum(w) > 0 else values[a]
    return out


def director_samples(c, spacing):
    """Points (r, zeta, phi, psi, theta) roughly `spacing` apart on the surface."""
    r, z = c["r"], c["zeta"]
    s = arc_length(r, z)
    rings = np.arange(0.5 * spacing, s[-1] - 0.25 * spacing, spacing)
    out = []
    for sk in rings:
        rk = np.interp(sk, s, r)
        if rk < c["r"][1]:  # inside the core cap: no director
            continue
        m = max(1, int(round(2 * math.pi * rk / spacing)))
        th = (np.arange(m) + 0.5 * (len(out) % 2)) * 2 * math.pi / m
        for t in th:
            out.append((rk, np.interp(sk, s, z), np.interp(sk, s, c["phi"]), np.interp(sk, s, c["psi"]), t))
    return np.array(out).reshape(-1, 5)


def depth_buffer_visible(ax, surf_xyz, pts_xyz, bins=260, tol=0.02):
    """Which of pts_xyz (N, 3) are not hidden behind the surface sampled by surf_xyz
    (M, 3), seen from the current camera of `ax`: a coarse z-buffer of the projected
    surface samples."""
    from mpl_toolkits.mplot3d import proj3d

    M = ax.get_proj()
    sx, sy, sz = proj3d.proj_transform(surf_xyz[:, 0], surf_xyz[:, 1], surf_xyz[:, 2], M)
    px, py, pz = proj3d.proj_transform(pts_xyz[:, 0], pts_xyz[:, 1], pts_xyz[:, 2], M)
    x0, x1, y0, y1 = sx.min(), sx.max(), sy.min(), sy.max()
    span = max(x1 - x0, y1 - y0, 1e-12)

    def cell(x, y):
        i = np.clip(((x - x0) / span * bins).astype(int), 0, bins - 1)
        j = np.clip(((y - y0) / span * bins).astype(int), 0, bins - 1)
        return i * bins + j

    depth = np.full(bins * bins, np.inf)  # nearest = smallest projected z (mpl >= 3.6)
    np.minimum.at(depth, cell(sx, sy), sz)
    zspan = max(sz.max() - sz.min(), 1e-12)
    return pz <= depth[cell(px, py)] + tol * zspan


# ---------------------------------------------------------------------------------
# Labels


def _nice(x, angle=False):
    """Short text for a parameter: fractions with small denominators, multiples of pi."""
    if x is None:
        return "?"
    x = float(x)
    if angle and x != 0:
        f = Fraction(x / math.pi).limit_denominator(16)
        if abs(float(f) * math.pi - x) < 1e-9:
            num = "" if f.numerator == 1 else str(f.numerator)
            return f"{num}π" + ("" if f.denominator == 1 else f"/{f.denominator}")
    f = Fraction(x).limit_denominator(30)
    if abs(float(f) - x) < 1e-9 and f.denominator != 1 and f.denominator not in (2, 4, 5, 10, 20):
        return f"{f.numerator}/{f.denominator}"
    return f"{x:.4g}"


def title_lines(s):
    p, a = s["params"], s["attrs"]
    moduli = "  ".join(f"{lab}={_nice(p.get(k))}" for k, lab in
                       (("kB", "kB"), ("sigma", "σ"), ("k1", "k1"), ("k2", "k2"), ("k3", "k3")))
    bcs = []
    if p.get("bc_slope") == "clamped":
        bcs.append(f"ζ'(1)={_nice(p.get('slope'))}")
    elif p:
        bcs.append("free slope")
    if p.get("phase_mode") == "prescribed":
        bcs.append(f"ψ≡{_nice(p.get('phase'), angle=True)}")
    elif p.get("bc_phase") == "fixed":
        bcs.append(f"ψ(1)={_nice(p.get('phase_edge'), angle=True)}")
    elif p:
        bcs.append("free edge phase")
    line2 = f"{moduli}   Δ={_nice(p.get('core_radius'))}   " + ", ".join(bcs)
    kind, _, index = s["group"].strip("/").partition("/")
    where = "answer" if s["group"] == "/state" else (f"saddle #{index}" if kind == "saddles" else f"minimum #{index} of {s['nminima']}")
    flags = []
    if a.get("converged") == 0:
        flags.append("NOT CONVERGED")
    if a.get("gauge_limited"):
        flags.append("gauge-limited")
    e, h = a.get("energy"), a.get("apex_height")
    if h is not None and abs(h) < HEIGHT_ACCURACY:
        h = 0.0  # within the solve's accuracy
    line1 = f"{a.get('state', '?')}   ({where}: F = {e:.6g}, ζ(0) = {h:.4g})" if e is not None and h is not None \
        else f"{a.get('state', '?')} ({where})"
    if flags:
        line1 += "   [" + ", ".join(flags) + "]"
    return line1, line2


# ---------------------------------------------------------------------------------
# Drawing


def shade_faces(X, Y, Z, fc, elev, azim):
    """Soft diffuse shading of the face colours fc (X.shape + (4,)), lit from above-left
    of the camera; both sides of the surface are lit alike."""
    P = np.stack([X, Y, Z], axis=-1)
    n = np.cross(P[1:, 1:] - P[:-1, :-1], P[:-1, 1:] - P[1:, :-1])
    norm = np.linalg.norm(n, axis=-1, keepdims=True)
    e, a = math.radians(min(elev + 35.0, 85.0)), math.radians(azim - 40.0)
    light = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
    with np.errstate(invalid="ignore", divide="ignore"):
        lam = np.where(norm[..., 0] > 1e-14, np.abs((n / norm) @ light), 1.0)
    out = fc.copy()
    out[:-1, :-1, :3] *= (0.62 + 0.38 * lam)[..., None]
    out[-1], out[:, -1] = out[-2], out[:, -2]
    return out


def draw_surface(ax, s, elev, azim):
    c = with_cap(s)
    limit = curvature_limit(s["K"], cell_area(s))
    keep = display_nodes(c["r"], c["zeta"])
    kface = merged_cells(c["K"], c["area"], keep)
    rr, zz = c["r"][keep], c["zeta"][keep]
    th = np.linspace(0.0, 2 * math.pi, NTHETA + 1)
    R, T = np.meshgrid(rr, th, indexing="ij")
    X, Y = R * np.cos(T), R * np.sin(T)
    Z = np.repeat(zz[:, None], th.size, axis=1)
    fc = np.zeros(X.shape + (4,))
    fc[:-1, :-1] = curvature_colors(kface, limit)[:, None, :]
    fc[-1], fc[:, -1] = fc[-2], fc[:, -2]
    fc = shade_faces(X, Y, Z, fc, elev, azim)
    # the surface is drawn first and the director on top (computed_zorder off): the
    # hidden director segments are removed by depth_buffer_visible below
    ax.computed_zorder = False
    ax.plot_surface(X, Y, Z, facecolors=fc, rstride=1, cstride=1, linewidth=0,
                    antialiased=False, shade=False, zorder=1)

    zmin, zmax = float(np.min(c["zeta"])), float(np.max(c["zeta"]))
    dz = max(zmax - zmin, 0.08)
    zmid = 0.5 * (zmin + zmax)
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_zlim(zmid - dz / 2, zmid + dz / 2)
    ax.set_box_aspect((2.0, 2.0, dz), zoom=1.3)  # equal scaling on the three axes
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()

    draw_director(ax, c, elev, azim)
    return limit


def draw_director(ax, c, elev, azim):
    """The director as short black segments along n = cos(psi) e_s + sin(psi) e_theta,
    about evenly spread over the surface; the segments hidden behind the surface from the
    camera of `ax` are left out (the axes must have their final view and limits)."""
    from mpl_toolkits.mplot3d.art3d import Line3DCollection

    full = arc_length(c["r"], c["zeta"])
    arc = full[-1]
    spacing = max(arc, 1.0) / 16.0
    pts = director_samples(c, spacing)
    if not len(pts):
        return
    pr, pz, pphi, ppsi, pth = pts.T
    es = np.stack([np.cos(pth) * np.cos(pphi), np.sin(pth) * np.cos(pphi), np.sin(pphi)], axis=-1)
    et = np.stack([-np.sin(pth), np.cos(pth), np.zeros_like(pth)], axis=-1)
    nrm = np.cross(es, et)
    d = np.cos(ppsi)[:, None] * es + np.sin(ppsi)[:, None] * et
    mid = np.stack([pr * np.cos(pth), pr * np.sin(pth), pz], axis=-1)
    # dense samples of the surface for the visibility test, evenly in arc length and
    # between the nodes too (a wall at the gauge bound is a single cell)
    sd = np.linspace(0.0, arc, 800)
    tt = np.linspace(0, 2 * math.pi, 721)[:-1]
    RR, TT = np.meshgrid(np.interp(sd, full, c["r"]), tt, indexing="ij")
    ZZ = np.repeat(np.interp(sd, full, c["zeta"])[:, None], tt.size, axis=1)
    surf = np.stack([(RR * np.cos(TT)).ravel(), (RR * np.sin(TT)).ravel(), ZZ.ravel()], axis=-1)
    vis = depth_buffer_visible(ax, surf, mid)
    # lift the segments a little off the surface, to the side of the camera
    e, a = math.radians(elev), math.radians(azim)
    view = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
    side = np.where(nrm @ view < 0, -1.0, 1.0)[:, None]
    lifted = mid + 0.05 * spacing * side * nrm
    half = 0.33 * spacing
    segs = np.stack([lifted - half * d, lifted + half * d], axis=1)[vis]
    ax.add_collection3d(Line3DCollection(segs, colors="k", linewidths=1.1, zorder=5))


def draw_profile(ax, s):
    """Fig. 1a: zeta(r) over the diameter in red, the director as black dashes drawn on
    the line, centred on it and along its tangent (length proportional to cos(psi), the
    director's projection on the meridian plane)."""
    c = with_cap(s)
    r, z, phi, psi = c["r"], c["zeta"], c["phi"], c["psi"]
    ax.plot(np.concatenate([-r[::-1], r]), np.concatenate([z[::-1], z]), color="red", lw=2, zorder=2)
    arc = arc_length(r, z)
    spacing = max(arc[-1], 1.0) / 14.0
    L = 0.6 * spacing
    for sk in np.arange(0.5 * spacing, arc[-1], spacing):
        rk, zk = np.interp(sk, arc, r), np.interp(sk, arc, z)
        fk, pk = np.interp(sk, arc, phi), np.interp(sk, arc, psi)
        h = 0.5 * L * max(abs(math.cos(pk)), 0.12)  # psi = pi/2: a dot
        for sign in (1.0, -1.0):
            tx, tz = math.cos(fk) * sign, math.sin(fk)  # meridian tangent (r, zeta)
            x0, z0 = sign * rk, zk  # centred on the red line, along it
            ax.plot([x0 - h * tx, x0 + h * tx], [z0 - h * tz, z0 + h * tz], color="k", lw=2.0,
                    solid_capstyle="round", zorder=3)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("r / R")
    ax.set_ylabel("ζ / R")
    ax.set_title("profile: ζ(r) (red), director (dashes ∝ cos ψ)", fontsize=9)
    ax.axhline(0, color="0.85", lw=0.8, zorder=1)
    ax.grid(True, color="0.92")


def build_figure(s, size=(1200, 900), dpi=150, profile=False, elev=28.0, azim=-60.0):
    """The figure of state s: returns (fig, the 3-D axes, the colour limit)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.cm as cm
    import matplotlib.pyplot as plt

    w, h = size
    fig = plt.figure(figsize=(w / dpi, h / dpi), dpi=dpi)
    if profile:
        ax3 = fig.add_axes([0.0, 0.15, 0.58, 0.73], projection="3d")
        ax2 = fig.add_axes([0.66, 0.15, 0.31, 0.66])
        cax = fig.add_axes([0.07, 0.085, 0.44, 0.022])
    else:
        ax3 = fig.add_axes([0.0, 0.15, 1.0, 0.73], projection="3d")
        cax = fig.add_axes([0.2, 0.085, 0.6, 0.022])
    limit = draw_surface(ax3, s, elev, azim)
    if profile:
        draw_profile(ax2, s)
    sm = cm.ScalarMappable(norm=curvature_norm(limit), cmap=CMAP)
    cb = fig.colorbar(sm, cax=cax, orientation="horizontal", ticks=[-limit, 0, limit])
    cb.ax.set_xticklabels([f"−{limit:.3g}", "0", f"+{limit:.3g}"])
    if limit > LIMIT_FLOOR:
        how = f"limits ±{limit:.3g} = {PERCENTILE:g}th percentile of |K| by area; larger |K| (near the core) clipped"
    else:
        how = f"limits ±{limit:.3g} (the floor: |K| is below it almost everywhere, drawn as flat)"
    cb.set_label("Gaussian curvature K R²: blue < 0 < red\n" + how, fontsize=7)
    cb.ax.tick_params(labelsize=7)
    l1, l2 = title_lines(s)
    fs = max(5.0, 10.0 * min(1.0, w / dpi / 8.0))  # the title fits narrow pictures too
    fig.suptitle(l1 + "\n" + l2, fontsize=fs, y=0.985, va="top")
    return fig, ax3, limit


def render(s, out, size=(1200, 900), dpi=150, profile=False, elev=28.0, azim=-60.0):
    """Write the picture of state s to `out` (PNG of exactly size = (W, H) pixels)."""
    import matplotlib.pyplot as plt

    fig, _, limit = build_figure(s, size, dpi, profile, elev, azim)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    return limit


def pixel_of(fig, ax3, xyz):
    """Pixel (column, row from the top) where the 3-D point xyz lands in the saved image."""
    from mpl_toolkits.mplot3d import proj3d

    fig.canvas.draw()
    x, y, _ = proj3d.proj_transform(*xyz, ax3.get_proj())
    px, py = ax3.transData.transform((x, y))
    return px, fig.bbox.height - py


# ---------------------------------------------------------------------------------


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise InputError(message)


def parse_size(text):
    try:
        w, h = text.lower().split("x")
        w, h = int(w), int(h)
    except ValueError:
        raise InputError(f"--size {text!r}: expected WxH in pixels, e.g. 1200x900")
    if not (16 <= w <= 20000 and 16 <= h <= 20000):
        raise InputError(f"--size {text!r}: width and height must be 16..20000 pixels")
    return w, h


def main(argv=None):
    ap = _Parser(prog="plot_surface.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("state", metavar="STATE.h5")
    ap.add_argument("-o", "--output", required=True, metavar="STATE.png", help="the picture: .png, .pdf, .svg, .eps or .ps (by its extension)")
    ap.add_argument("--minimum", metavar="K", help="draw /minima/K instead of the answer /state")
    ap.add_argument("--saddle", metavar="K", help="draw the saddle /saddles/K (a stationary state that is not a minimum)")
    ap.add_argument("--profile", action="store_true", help="add the Fig. 1a-style profile panel")
    ap.add_argument("--size", default="1200x900", help="image size WxH in pixels (default 1200x900)")
    ap.add_argument("--dpi", type=float, default=150.0)
    ap.add_argument("--elev", type=float, default=28.0, help="camera elevation (degrees)")
    ap.add_argument("--azim", type=float, default=-60.0, help="camera azimuth (degrees)")
    try:
        a = ap.parse_args(argv)
        size = parse_size(a.size)
        if not (a.dpi > 0):
            raise InputError(f"--dpi {a.dpi}: must be positive")
        if os.path.splitext(a.output)[1].lower() not in (".png", ".pdf", ".svg", ".eps", ".ps"):
            raise InputError(f"-o {a.output}: the extension names no format (.png, .pdf, .svg, .eps, .ps)")
        outdir = os.path.dirname(os.path.abspath(a.output))
        if not os.path.isdir(outdir):
            raise InputError(f"-o {a.output}: no directory {outdir}")
        if a.minimum is not None and a.saddle is not None:
            raise InputError("--minimum and --saddle: give one")
        s = load_state(a.state, a.saddle, "saddles") if a.saddle is not None else load_state(a.state, a.minimum)
        render(s, a.output, size=size, dpi=a.dpi, profile=a.profile, elev=a.elev, azim=a.azim)
    except InputError as e:
        print(f"plot_surface.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
