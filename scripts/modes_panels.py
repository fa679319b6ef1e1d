#!/usr/bin/env python3
"""The paper's panels against the angular modes m = 0..8 (issue 13, item 5).

Default: for every single-scene options file (Fig. 1d, 1e, 2c, 2d, 3c, 3d, 3e, 4b, 4c,
4d, 4e, 4f; not the diagrams fig1b/fig1c/fig2ab/fig3ab/fig4a), solve it (the file's
options, n = 200) and run `nemamorph stability -stability_state solved -stability_modes
0:8` with `-core_model projected` and `intrinsic`. Prints a markdown table: panel, the
answer's state label, gauge_limited, per m the lowest eigenvalue of the mode's blocks
with its verdict (s stable, U unstable, n/c not converged), and the first
unstable m. Modes are refused on gauge-limited answers: then "gauge-limited, not
assessed".

With --fig2a: the flat states of Fig. 2a (kB = sigma = 0.1, k1 + k2 + k3 = 1, free slope
and edge phase, phase a field) on the simplex with step 0.1: for the flat aster
(psi = 0) and the flat vortex (psi = pi/2), per point and core model, the unstable m of
the shape blocks (m = 0..8) and of the director blocks, from `nemamorph stability
-stability_modes 0:8` (flat state). Prints, per flat state and core model, the points
where an m >= 1 shape mode is unstable while m = 0 is stable, and counts, and a map
over the simplex (rows k3, columns k1; k2 = 1 - k1 - k3): 0 the axisymmetric shape mode
unstable, 1..8 the lowest unstable shape m where m = 0 is stable, d only a director
block unstable, . stable at every m = 0..8, ? none unstable but some block not
converged or marginal; and, for the flat aster near its m = 0
threshold, the critical k1 of every m from `threshold -stability_modes 0:8`.

With --fig1bc: phase 1's lines of Fig. 1b and 1c (scripts/modes_flat_scan.py) with
m = 0..8 and both core models: per line the first value where each m's lowest shape
eigenvalue is negative among the converged blocks ("n/c at X": not converged at X).

Usage: /usr/bin/python3 scripts/modes_panels.py [BUILD_DIR] [--fig2a | --fig1bc]
"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
EXE = os.path.join(ARGS[0] if ARGS else "build", "nemamorph")
N = 200
MODES = "0:8"
M = 8
PANELS = ["1d", "1e", "2c", "2d", "3c", "3d", "3e", "4b", "4c", "4d", "4e", "4f"]
CORES = ("projected", "intrinsic")


def opts(panel):
    return ["-options_file", os.path.join(ROOT, "options", "fig%s.opts" % panel), "-n", str(N)]


def per_mode(js):
    """{m: (lowest eigenvalue over the mode's blocks or None, verdict over them)}"""
    out = {}
    for m in range(M + 1):
        blocks = [b for b in js["modes"] if b["m"] == m]
        values = [b["eigenvalues"][0] for b in blocks if b["converged"] and b["eigenvalues"]]
        verdicts = {b["verdict"] for b in blocks}
        if "unstable" in verdicts:
            verdict = "U"
        elif verdicts == {"stable"}:
            verdict = "s"
        elif not all(b["converged"] for b in blocks):
            verdict = "n/c"
        else:
            verdict = "/".join(sorted(verdicts))
        out[m] = (min(values) if values else None, verdict)
    return out


def panels():
    print("| panel | state | core | " + " | ".join("m = %d" % m for m in range(M + 1)) + " | first unstable m |")
    print("|---|---|---|" + "---|" * (M + 1) + "---|")
    for panel in PANELS:
        solved = nemamorph.run("solve", exe=EXE, args=opts(panel))
        label = solved["state"]
        if solved.get("gauge_limited"):
            print("| Fig. %s | %s | both | gauge-limited, not assessed |%s |" % (panel, label, " |" * (M + 1)))
            continue
        for core in CORES:
            t0 = time.time()
            js = nemamorph.run("stability", exe=EXE, args=opts(panel) + ["-stability_state", "solved", "-stability_modes", MODES, "-core_model", core])
            modes = per_mode(js)
            cells = ["n/c" if lam is None else "%.3g %s" % (lam, v) for lam, v in (modes[m] for m in range(M + 1))]
            unstable = [m for m in range(M + 1) if modes[m][1] == "U"]
            print("| Fig. %s | %s | %s | %s | %s |" % (panel, js["state"], core, " | ".join(cells), unstable[0] if unstable else "none"))
            sys.stderr.write("Fig. %s %s: %.1f s\n" % (panel, core, time.time() - t0))


def simplex(step=0.1):
    count = int(round(1 / step))
    for j in range(count + 1):
        for i in range(count + 1 - j):
            k1, k3 = round(i * step, 10), round(j * step, 10)
            yield k1, max(round(1 - k1 - k3, 10), 0.0), k3


def flat_unstable(k, psi, core):
    args = ["-kB", "0.1", "-sigma", "0.1", "-k1", repr(k[0]), "-k2", repr(k[1]), "-k3", repr(k[2]), "-core_radius", "0.01", "-n", str(N),
            "-phase", psi, "-stability_modes", MODES, "-core_model", core]
    js = nemamorph.run("stability", exe=EXE, args=args)
    shape = sorted(b["m"] for b in js["modes"] if b["block"] == "shape" and b["verdict"] == "unstable")
    director = sorted(b["m"] for b in js["modes"] if b["block"] == "director" and b["verdict"] == "unstable")
    unsettled = [b["m"] for b in js["modes"] if b["verdict"] not in ("stable", "unstable")]
    return shape, director, unsettled


def cell(shape, director, unsettled):
    """0: the axisymmetric shape mode unstable; 1..8: the lowest unstable shape m while
    m = 0 is stable; d: only a director block unstable; .: stable at every m; ?: no
    block unstable, some not converged or marginal"""
    if shape:
        return str(shape[0])
    if director:
        return "d"
    return "?" if unsettled else "."


def aster_thresholds():
    """The flat aster's critical k1 per m near the flat/deformed boundary of Fig. 2a: for
    each k3 row, k2 held at its simplex value at k1 = 0.08 (next to m = 0's crossing;
    `threshold` varies one modulus at a time), `threshold -stability_modes 0:8`."""
    print("\nFlat aster, critical k1 per m (`threshold -threshold_param k1 -threshold_range 0,0.6 -stability_modes 0:8`, k2 = 0.92 - k3; - no crossing)\n")
    print("| k3 | k2 | core | " + " | ".join("m = %d" % m for m in range(M + 1)) + " | first |")
    print("|---:|---:|---|" + "---:|" * (M + 1) + "---:|")
    for j in range(0, 10, 2):
        k3 = round(0.1 * j, 10)
        k2 = round(0.92 - k3, 10)
        for core in CORES:
            js = nemamorph.run("threshold", exe=EXE, args=["-kB", "0.1", "-sigma", "0.1", "-k2", repr(k2), "-k3", repr(k3), "-core_radius", "0.01", "-n", str(N), "-threshold_param", "k1",
                                                         "-threshold_range", "0,0.6", "-stability_modes", MODES, "-core_model", core])
            crit = {c["m"]: c["critical_value"] for c in js["critical_by_mode"]}
            print("| %g | %g | %s | %s | %s |" % (k3, k2, core, " | ".join("-" if crit.get(m) is None else "%.4f" % crit[m] for m in range(M + 1)), js["first_mode"]))


def fig2a():
    aster_thresholds()
    points = list(simplex())
    for psi, name in (("0", "flat aster"), ("1.5707963267948966", "flat vortex")):
        for core in CORES:
            cells = {}
            per_m = {}
            for k in points:
                shape, director, unsettled = flat_unstable(k, psi, core)
                cells[(k[0], k[2])] = cell(shape, director, unsettled)
                for m in shape:
                    per_m[m] = per_m.get(m, 0) + 1
            first = [c for c in cells.values() if c not in "0.d?"]
            print("\n%s, %s core, %d points (step 0.1): m = 0 shape unstable at %d, an m >= 1 shape mode first (m = 0 stable) at %d, "
                  "only a director block unstable at %d, stable at every m at %d, unsettled (?) at %d; points where shape m is unstable: %s\n" %
                  (name, core, len(points), sum(c == "0" for c in cells.values()), len(first), sum(c == "d" for c in cells.values()),
                   sum(c == "." for c in cells.values()), sum(c == "?" for c in cells.values()), ", ".join("m = %d: %d" % (m, c) for m, c in sorted(per_m.items())) or "none"))
            print("| k3 \\ k1 | " + " | ".join("%.1f" % (0.1 * i) for i in range(11)) + " |")
            print("|---:|" + "---|" * 11)
            for j in range(10, -1, -1):
                k3 = round(0.1 * j, 10)
                row = [cells.get((round(0.1 * i, 10), k3), " ") for i in range(11)]
                print("| %.1f | " % k3 + " | ".join(row) + " |")


def flat_lowest_shape(args, core):
    js = nemamorph.run("stability", exe=EXE, args=["-n", str(N), "-stability_modes", MODES, "-core_model", core] + args)
    return {b["m"]: (b["eigenvalues"][0] if b["converged"] and b["eigenvalues"] else None) for b in js["modes"] if b["block"] == "shape"}


def fig1bc():
    """Phase 1's lines of Fig. 1b and 1c (scripts/modes_flat_scan.py), extended to
    m = 0..8 and both core models: per line and core the first value where the lowest
    shape eigenvalue of m is negative."""
    ks = [0.3, 0.4, 0.5, 0.55, 0.6, 0.65, 0.7, 0.8]
    ratios = [0.0, 0.25, 0.5, 0.75, 1.0]
    lines = []
    for sigma in (0.0, 0.1):
        lines.append(("Fig. 1b aster, sigma = %g (k)" % sigma, ks,
                      lambda k, s=sigma: ["-kB", repr(1 - k - s), "-sigma", repr(s), "-k1", repr(k / 3), "-k2", repr(k / 3), "-k3", repr(k / 3)]))
    for psi, label in ((0.0, "aster"), (0.3927, "spiral pi/8"), (1.5707963267948966, "vortex")):
        lines.append(("Fig. 1c %s (k1/(k1+k3))" % label, ratios,
                      lambda x, p=psi: ["-kB", "0.1", "-sigma", "0.1", "-k1", repr(x), "-k2", "0", "-k3", repr(1 - x), "-phase_mode", "prescribed", "-phase", repr(p)]))
    print("| line | core | " + " | ".join("m = %d" % m for m in range(M + 1)) + " |")
    print("|---|---|" + "---:|" * (M + 1))
    for title, values, make_args in lines:
        for core in CORES:
            rows = [(v, flat_lowest_shape(make_args(v), core)) for v in values]
            first = []
            for m in range(M + 1):
                neg = [v for v, lam in rows if lam[m] is not None and lam[m] < 0]
                missing = [v for v, lam in rows if lam[m] is None]
                first.append(("%g" % neg[0] if neg else "none") + ("".join(" (n/c at %g)" % v for v in missing)))
            print("| %s | %s | %s |" % (title, core, " | ".join(first)))


if __name__ == "__main__":
    if "--fig2a" in sys.argv:
        fig2a()
    elif "--fig1bc" in sys.argv:
        fig1bc()
    else:
        panels()
