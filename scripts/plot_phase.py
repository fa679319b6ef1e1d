#!/usr/bin/python3
"""Draw a phase diagram from a `nemamorph sweep` file (layout: docs/sweep.md).

    plot_phase.py SWEEP.h5 -o PANEL.png [--quantity Q] [--size WxH] [--dpi D] [--no-lines]
                  [--vmin V] [--vmax V]

Two-parameter spaces (ratio, simplex, triangle): left panel, the colour is the
quantity Q of each point's answer (default apex_height, the paper's "height at the
centre"; psi_edge for Fig. 2b, psi_center for Fig. 3b) on the triangulated grid, with
a colour bar; right panel, the state label of every point as a marker colour. A line
sweep draws Q against the parameter, the markers coloured by state label.

Analytic lines where they apply (docs/analytic.md, the SI-consistent forms of
include/nemamorph/analytic.h):
- simplex (k1 + k2 + k3 = S, kB and sigma fixed): Eq. 5, k1 = kB/2 + sigma
  (1 - Delta^2)/(2 ln(1/Delta)), magenta; Eq. 6, k1 = kB [(k3/kB + B/4)^2/(1 + B) + 1/4]
  with B = (2 sigma/kB)(1 - Delta^2)/ln(1/Delta), red.
- triangle (k + kB + sigma = S, k1 = k2 = k3 = k/3): Eq. 5 with k1 = k/3, magenta.
- ratio over the prescribed phase (Fig. 1c): the zero line of SI eq:m2SI, green.
Points whose answer is not converged are drawn with a grey cross.

Headless: the Agg backend is always used. Errors (missing file, not a sweep, bad
option) print one line on stderr and exit with status 2.
"""
import argparse
import math
import os
import sys

import numpy as np

LABEL_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
                "#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#e6550d", "#31a354", "#756bb1", "#636363"]
QUANTITIES = ["apex_height", "psi_edge", "psi_center", "energy", "lambda_min", "lambda_min_shape", "nminima"]
AXIS_TEX = {"k1": r"$k_1$", "k2": r"$k_2$", "k3": r"$k_3$", "kB": r"$k_B$", "sigma": r"$\sigma$", "phase": r"$\psi$",
            "phase_edge": r"$\psi_R$", "core_radius": r"$\Delta$", "slope": r"$\zeta'(R)$", "k": r"$k$",
            "k1/(k1+k3)": r"$k_1/(k_1+k_3)$"}
QUANTITY_TEX = {"apex_height": r"apex height $\zeta(0)$", "psi_edge": r"edge phase $\psi(R)$", "psi_center": r"centre phase $\psi(0)$",
                "energy": r"energy $F$", "lambda_min": r"$\lambda_{min}$ of the answer", "lambda_min_shape": r"flat state's $\lambda_{min}$ (shape)",
                "nminima": "distinct minima"}


class InputError(Exception):
    """A problem with the input, reported in one line with exit status 2."""


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


# ---- the analytic lines (SI-consistent; include/nemamorph/analytic.h) ----

def eq5_k1(kB, sigma, delta):
    """Main-text Eq. 5, SI-consistent: the flat/cone threshold of the aster."""
    return kB / 2.0 + sigma * (1.0 - delta ** 2) / (2.0 * math.log(1.0 / delta))


def si_B(sigma, kB, delta):
    """The SI's B = (2 sigma/kB)(1 - Delta^2)/ln(1/Delta) (half the B printed under Eq. 3)."""
    return 2.0 * sigma / kB * (1.0 - delta ** 2) / math.log(1.0 / delta)


def eq6_k1(kB, k3, B):
    """Main-text Eq. 6: the conical-aster/flat-vortex crossing, k1 as a function of k3."""
    return kB * ((k3 / kB + B / 4.0) ** 2 / (1.0 + B) + 0.25)


def m2si(k1, k2, k3, kB, sigma, delta, psi):
    """SI eq:m2SI, the squared slope of the minimizing cone (negative: no cone)."""
    L = 2.0 * np.pi * np.log(1.0 / delta)
    M = np.pi * (1.0 - delta ** 2)
    c2, s2 = np.cos(psi) ** 2, np.sin(psi) ** 2
    a = k1 * c2 + k3 * s2
    b = k2 * s2 * c2 + k3 * s2 ** 2 + kB / 4.0
    return (L * (a - 2.0 * b) - M * sigma) / (L * b + M * sigma)


# ---- reading ----

def load(path):
    try:
        import h5py
    except ImportError as e:
        raise InputError("h5py is needed (%s); use /usr/bin/python3" % e)
    if not os.path.exists(path):
        raise InputError("%s: no such file" % path)
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise InputError("%s: not an HDF5 file (%s)" % (path, e))
    with f:
        if text(f.attrs.get("format", "")) != "nemamorph-sweep-1" or "sweep" not in f:
            raise InputError("%s: not a nemamorph sweep file (format %r)" % (path, text(f.attrs.get("format", "none"))))
        s = f["sweep"]
        d = {k: s[k][()] for k in s.keys()}
        d["state"] = np.array([text(x) for x in d["state"]])
        attrs = {k: (text(v) if isinstance(v, (bytes, str)) else v) for k, v in f.attrs.items()}
        params = {k: (text(v) if isinstance(v, (bytes, str)) else v) for k, v in f["parameters"].attrs.items()}
    return d, attrs, params


# ---- drawing ----

def label_colors(labels):
    order = []
    for lab in labels:
        if lab not in order:
            order.append(lab)
    return {lab: LABEL_COLORS[k % len(LABEL_COLORS)] for k, lab in enumerate(order)}, order


def analytic_lines(ax, d, attrs, params):
    """Draw the lines that apply to this space; return their legend handles."""
    space = attrs["space"]
    delta = float(d["core_radius"][0])
    handles = []
    if space == "simplex":
        kB, sigma, S = float(d["kB"][0]), float(d["sigma"][0]), float(attrs["sum"])
        k1c = eq5_k1(kB, sigma, delta)
        if 0 <= k1c <= S:
            handles += ax.plot([k1c, k1c], [0, S - k1c], color="magenta", lw=1.8, label="Eq. 5 (SI-consistent)")
        B = si_B(sigma, kB, delta)
        k3 = np.linspace(0, S, 400)
        k1 = eq6_k1(kB, k3, B)
        ok = (k3 >= k1c) & (k1 + k3 <= S) & (k1 >= 0)
        if ok.any():
            handles += ax.plot(k1[ok], k3[ok], color="red", lw=1.8, label="Eq. 6")
    elif space == "triangle":
        S = float(attrs["sum"])
        c = (1.0 - delta ** 2) / (2.0 * math.log(1.0 / delta))
        # (S - kB - sigma)/3 = kB/2 + c sigma  ->  sigma(kB)
        kB = np.linspace(0, S, 400)
        sig = (S / 3.0 - kB * (1.0 / 3.0 + 0.5)) / (1.0 / 3.0 + c)
        ok = (sig >= 0) & (kB + sig <= S)
        if ok.any():
            handles += ax.plot(kB[ok], sig[ok], color="magenta", lw=1.8, label="Eq. 5 (SI-consistent), k1 = k/3")
    elif space == "ratio" and attrs.get("param2") == "phase":
        S = float(attrs["sum"])
        k2, kB, sigma = float(d["k2"][0]), float(d["kB"][0]), float(d["sigma"][0])
        rho, psi = np.meshgrid(np.linspace(float(attrs["range_lo"]), float(attrs["range_hi"]), 301),
                               np.linspace(float(attrs["range2_lo"]), float(attrs["range2_hi"]), 301))
        m2 = m2si(rho * S, k2, (1 - rho) * S, kB, sigma, delta, psi)
        if np.nanmin(m2) < 0 < np.nanmax(m2):
            cs = ax.contour(rho, psi, m2, levels=[0.0], colors="green", linewidths=1.8)
            from matplotlib.lines import Line2D
            handles.append(Line2D([], [], color="green", lw=1.8, label="SI eq:m2SI = 0"))
    return handles


def color_limits(values, vlim):
    """The colour range: --vmin/--vmax when given; else the data range, with the top
    clipped at the 98th percentile when a few points (e.g. a kB = 0 corner, where the
    cone is gauge-limited) exceed it more than tenfold."""
    vmin, vmax = vlim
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


def draw(d, attrs, params, quantity, out, size, dpi, lines, vlim=(None, None)):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri

    if quantity not in d:
        raise InputError("--quantity %s: not in the file (%s)" % (quantity, ", ".join(q for q in QUANTITIES if q in d)))
    q = np.asarray(d[quantity], dtype=float)
    x, y = np.asarray(d["axis0"], float), np.asarray(d["axis1"], float)
    labels = d["state"]
    conv = np.asarray(d["converged"]).astype(bool)
    colors, order = label_colors(labels)
    ax0, ax1 = attrs["axis0"], attrs["axis1"]
    w, h = size
    fig = plt.figure(figsize=(w / dpi, h / dpi), dpi=dpi)
    title = "%s  (n %s, %s)" % (attrs.get("description", ""), params.get("n", "?"), attrs.get("space", ""))
    if attrs["space"] == "line":
        ax = fig.add_subplot(1, 1, 1)
        ax.plot(x, q, color="0.6", lw=1, zorder=1)
        for lab in order:
            m = labels == lab
            ax.scatter(x[m], q[m], color=colors[lab], s=30, zorder=2, label=lab)
        if (~conv).any():
            ax.scatter(x[~conv], q[~conv], marker="x", color="0.3", s=40, zorder=3, label="not converged")
        ax.set_xlabel(AXIS_TEX.get(ax0, ax0))
        ax.set_ylabel(QUANTITY_TEX.get(quantity, quantity))
        ax.legend(fontsize=8, loc="best")
        ax.grid(alpha=0.3)
        ax.set_title(title, fontsize=9)
    else:
        axq = fig.add_subplot(1, 2, 1)
        axs = fig.add_subplot(1, 2, 2, sharex=axq, sharey=axq)
        good = np.isfinite(q)
        vmin, vmax = color_limits(q[good], vlim)
        clabel = QUANTITY_TEX.get(quantity, quantity) + (" (clipped)" if good.any() and vmax < np.max(q[good]) else "")
        if good.sum() >= 3:
            tri = mtri.Triangulation(x[good], y[good])
            pc = axq.tripcolor(tri, np.clip(q[good], vmin, vmax), shading="gouraud", cmap="viridis", vmin=vmin, vmax=vmax)
        else:
            pc = axq.scatter(x, y, c=q, cmap="viridis", s=25, vmin=vmin, vmax=vmax)
        fig.colorbar(pc, ax=axq, label=clabel, shrink=0.85)
        if (~conv).any():
            axq.scatter(x[~conv], y[~conv], marker="x", color="0.5", s=30, label="not converged")
        for lab in order:
            m = labels == lab
            axs.scatter(x[m], y[m], color=colors[lab], s=min(120, max(4, 9000 / max(len(x), 1))), marker="s", label=lab)
        handles = []
        if lines:
            handles = analytic_lines(axq, d, attrs, params)
            analytic_lines(axs, d, attrs, params)
        if handles:
            axq.legend(handles=handles, fontsize=7, loc="upper right")
        axs.legend(fontsize=7, loc="upper right", markerscale=1.5, title="state", title_fontsize=7)
        for a in (axq, axs):
            a.set_xlabel(AXIS_TEX.get(ax0, ax0))
            a.set_ylabel(AXIS_TEX.get(ax1, ax1))
        if attrs["space"] in ("simplex", "triangle"):
            S = float(attrs["sum"])
            for a in (axq, axs):
                a.plot([0, S, 0, 0], [0, 0, S, 0], color="k", lw=0.8)
                a.set_aspect("equal")
            other = "k2" if attrs["space"] == "simplex" else "k"
            axq.set_title("%s  (%s = %g - %s - %s)" % (QUANTITY_TEX.get(quantity, quantity), AXIS_TEX[other], S, AXIS_TEX.get(ax0, ax0), AXIS_TEX.get(ax1, ax1)), fontsize=9)
        else:
            axq.set_title(QUANTITY_TEX.get(quantity, quantity), fontsize=9)
        axs.set_title("state of the answer", fontsize=9)
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=dpi)
    plt.close(fig)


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
    p = argparse.ArgumentParser(description="Phase diagram of a nemamorph sweep file (docs/sweep.md).")
    p.add_argument("sweep", help="HDF5 file written by nemamorph sweep -sweep_output")
    p.add_argument("-o", "--output", required=True, help="PNG to write")
    p.add_argument("--quantity", default="apex_height", help="colour: " + ", ".join(QUANTITIES) + " (default apex_height)")
    p.add_argument("--size", default="1400x600", help="pixels WxH (default 1400x600)")
    p.add_argument("--dpi", type=float, default=100.0, help="dots per inch (default 100)")
    p.add_argument("--no-lines", action="store_true", help="leave out the analytic lines")
    p.add_argument("--vmin", type=float, default=None, help="lower end of the colour scale")
    p.add_argument("--vmax", type=float, default=None, help="upper end of the colour scale (default: the data's, clipped at the 98th percentile for outliers)")
    try:
        args = p.parse_args(argv)
        if not (args.dpi > 0):
            raise InputError("--dpi must be > 0")
        size = parse_size(args.size)
        d, attrs, params = load(args.sweep)
        draw(d, attrs, params, args.quantity, args.output, size, args.dpi, not args.no_lines, (args.vmin, args.vmax))
    except InputError as e:
        print("plot_phase.py: error: %s" % e, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
