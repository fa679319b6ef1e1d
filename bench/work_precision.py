#!/usr/bin/python3
"""Analysis of the work-precision study (bench/work_precision.sh).

Usage: /usr/bin/python3 bench/work_precision.py RUNS.tsv META.txt

Reads the raw runs (one line per run) and the run's metadata, computes the continuum
reference of each scene by Richardson extrapolation of the converged bnls runs on the
two finest log grids, the errors, the observed orders, the best method per accuracy
level and the nmanneal/blmvm time ratio at equal error in F, and writes
bench/results/work_precision.md and the log-log PNGs work_precision_<scene>.png.
"""
import math
import os
import statistics
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# docs/model.md (shared), "Reference values (continuum limit)": independent spectral solver.
MODEL_REF = {"fig2c": (7.78099871, 2.9061272)}
EXPECTED_STATE = {"fig2c": "conical aster", "fig3c": "pointy aster"}
SCENE_TITLE = {"fig2c": "Fig. 2c (conical aster, start cone, psi = 0)",
               "fig3c": "Fig. 3c (pointy aster, start pointy, psi = 0)"}
LEVELS = [1e-3, 1e-4, 1e-5, 1e-6]
RAW_NEWTON = ("bnls", "bntr")


def read_meta(path):
    meta = {"method": [], "skip": []}
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if "=" not in line:
                continue
            k, v = line.split("=", 1)
            if k in ("method", "skip"):
                meta[k].append(v)
            else:
                meta[k] = v
    return meta


def read_runs(path):
    runs = []
    with open(path) as f:
        header = f.readline().rstrip("\n").split("\t")
        for line in f:
            r = dict(zip(header, line.rstrip("\n").split("\t")))
            r["n"] = int(r["n"])
            r["wall"] = float(r["wall"])
            if r["status"] == "ok":
                for k in ("solve_time", "gradient_norm", "energy", "apex_height"):
                    r[k] = float(r[k])
                r["iterations"] = int(r["iterations"])
            runs.append(r)
    return runs


def fmt_e(v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return "%.2e" % v


def fmt_ms(t):
    """A time in seconds, printed in ms with 3 significant digits."""
    ms = t * 1e3
    if ms >= 100:
        return "%.0f" % ms
    if ms >= 10:
        return "%.1f" % ms
    return "%.2f" % ms


def one(values, fmt):
    """The value when every repetition gave it, else the range."""
    u = sorted(set(values))
    return fmt(u[0]) if len(u) == 1 else fmt(u[0]) + " to " + fmt(u[-1])


class Row:
    """One configuration (scene, grid, method, n): the medians over its repetitions."""

    def __init__(self, key, runs):
        self.scene, self.grid, self.method, self.n = key
        ok = [r for r in runs if r["status"] == "ok"]
        self.runs = ok
        self.bad = [r["status"] for r in runs if r["status"] != "ok"]
        self.reps = len(ok)
        if ok:
            self.time = statistics.median(r["solve_time"] for r in ok)
            self.tmin = min(r["solve_time"] for r in ok)
            self.tmax = max(r["solve_time"] for r in ok)
            self.wall = statistics.median(r["wall"] for r in ok)
            # the state: the repetitions of a deterministic run agree; take the median-time one
            ref = sorted(ok, key=lambda r: r["solve_time"])[(len(ok) - 1) // 2]
            self.F = ref["energy"]
            self.z0 = ref["apex_height"]
            self.its = one([r["iterations"] for r in ok], str)
            self.conv = one([r["converged"] for r in ok], str)
            self.reason = one([r["tao_reason"] for r in ok], str)
            self.state = one([r["state"] for r in ok], str)
            self.gnorm = ref["gradient_norm"]
            self.Fspread = max(r["energy"] for r in ok) - min(r["energy"] for r in ok)
        self.eF = self.ez = None
        self.disc = self.excess = None
        self.enc = None
        self.cancel = False

    @property
    def converged(self):
        return self.reps > 0 and self.conv == "yes"


def richardson(qh, q2h, p=2.0):
    return qh + (qh - q2h) / (2.0 ** p - 1.0)


def three_grid_order(q4h, q2h, qh):
    d1, d2 = q4h - q2h, q2h - qh
    if d1 == 0 or d2 == 0 or d1 * d2 < 0:
        return float("nan")
    return math.log2(d1 / d2)


def envelope(points):
    """Lower envelope (Pareto front) of (time, error) points: sorted by time, each point
    with a smaller error than every faster one."""
    front = []
    for t, e in sorted(points):
        if e is None or e <= 0:
            continue
        if not front or e < front[-1][1]:
            front.append((t, e))
    return front


def time_at_error(front, e):
    """Time the method needs to reach error e on its envelope, log-log interpolated.
    Returns (time, kind): kind '=' interpolated, '<=' when the fastest point is already
    more accurate (its time is an upper bound), None when e is never reached."""
    if not front:
        return None, None
    if e >= front[0][1]:
        return front[0][0], "<="
    for (ta, ea), (tb, eb) in zip(front, front[1:]):
        if ea >= e >= eb:
            w = (math.log(e) - math.log(ea)) / (math.log(eb) - math.log(ea))
            return math.exp(math.log(ta) + w * (math.log(tb) - math.log(ta))), "="
    return None, None


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    runs_path, meta_path = sys.argv[1:]
    meta = read_meta(meta_path)
    runs = read_runs(runs_path)
    out_dir = os.path.dirname(os.path.abspath(runs_path))
    method_order = [m.split("|", 1)[0] for m in meta["method"]]
    method_args = OrderedDict(m.split("|", 1) for m in meta["method"])
    scenes = []
    for r in runs:
        if r["scene"] not in scenes:
            scenes.append(r["scene"])

    groups = OrderedDict()
    for r in runs:
        groups.setdefault((r["scene"], r["grid"], r["method"], r["n"]), []).append(r)
    rows = {k: Row(k, v) for k, v in groups.items()}

    def sort_key(k):
        return (scenes.index(k[0]), ["log", "uniform"].index(k[1]) if k[1] in ("log", "uniform") else 9,
                method_order.index(k[2]) if k[2] in method_order else 99, k[3])

    keys = sorted(rows, key=sort_key)

    def bnls_series(scene, grid):
        s = [(k[3], rows[k]) for k in keys
             if k[0] == scene and k[1] == grid and k[2] == "bnls" and rows[k].converged]
        return sorted(s, key=lambda x: x[0])

    # ---- continuum references -------------------------------------------------------
    ref = {}
    refnotes = []
    for sc in scenes:
        ref[sc] = {}
        for g in ("log", "uniform"):
            s = bnls_series(sc, g)
            if len(s) < 2:
                continue
            (n2, r2), (n1, r1) = s[-2], s[-1]
            entry = {"n": (n2, n1), "F2": richardson(r1.F, r2.F), "z2": richardson(r1.z0, r2.z0)}
            if n1 != 2 * n2:
                refnotes.append("%s %s: the two finest converged bnls grids are n = %d and %d, not "
                                "a doubling; the extrapolation assumes h ratio 2" % (sc, g, n2, n1))
            if len(s) >= 3 and s[-3][0] * 2 == n2:
                r3 = s[-3][1]
                pF = three_grid_order(r3.F, r2.F, r1.F)
                pz = three_grid_order(r3.z0, r2.z0, r1.z0)
                entry["pF"], entry["pz"] = pF, pz
                entry["Fp"] = richardson(r1.F, r2.F, pF) if not math.isnan(pF) else float("nan")
                entry["zp"] = richardson(r1.z0, r2.z0, pz) if not math.isnan(pz) else float("nan")
            ref[sc][g] = entry
    for sc in scenes:
        if "log" not in ref[sc]:
            sys.exit("%s: fewer than two converged bnls runs on the log grid: no reference" % sc)

    # ---- errors ----------------------------------------------------------------------
    for k in keys:
        r = rows[k]
        if r.reps:
            Fi, zi = ref[r.scene]["log"]["F2"], ref[r.scene]["log"]["z2"]
            r.eF = abs(r.F - Fi) / abs(Fi)
            r.ez = abs(r.z0 - zi)
    # the error split into the discretization error of the exact discrete minimum (bnls at the
    # same grid and n) and the excess of the state above it; (c) when they cancel
    for k in keys:
        r = rows[k]
        bk = (r.scene, r.grid, "bnls", r.n)
        if r.reps and bk in rows and rows[bk].converged:
            Fi = ref[r.scene]["log"]["F2"]
            r.disc = (rows[bk].F - Fi) / abs(Fi)
            r.excess = (r.F - rows[bk].F) / abs(Fi)
            r.enc = abs(r.disc) + abs(r.excess)
            r.cancel = r.eF < 0.5 * r.enc
        elif r.reps:
            r.enc = r.eF

    L = []  # the markdown
    w = L.append
    w("# Work-precision study: error against solver time (issue 4, item 2)")
    w("")
    w("- command: `%s`" % meta.get("command", "?"))
    w("- date: %s" % meta.get("date", "?"))
    w("- nproc: %s; CPU: %s" % (meta.get("nproc", "?"), meta.get("cpu", "?")))
    w("- executable: `%s`" % meta.get("executable", "?"))
    w("- load at the start: `%s`" % meta.get("load_start", "?").strip())
    w("- load at the end: `%s`" % meta.get("load_end", "?").strip())
    el = int(meta.get("elapsed", "0"))
    w("- run time of the whole study: %d s (%.1f min)" % (el, el / 60))
    w("- R = %s repetitions of every configuration, interleaved (each round runs every configuration once, "
      "serially); the table gives medians. A run over %s s of wall time in round 1 is not repeated "
      "and the larger n of its (scene, grid, method) are skipped; a run is killed after %s s."
      % (meta.get("repeats"), meta.get("limit"), meta.get("kill")))
    w("- each run: `nemamorph solve` with the scene's arguments and the method's options:")
    for sc in scenes:
        w("  - %s: `%s`" % (sc, meta.get("scene_args_" + sc, "?")))
    for m, a in method_args.items():
        extra = " (n <= %s)" % meta.get("anneal_max_n") if m.startswith("nmanneal") else ""
        w("  - %s: `%s`%s" % (m, a, extra))
    w("- time = JSON `solve_time` of minima[0] or failed_starts[0] (the one start): TAO solve time, "
      "the polish included when it ran, no start-up, set-up or output. \"converged\" is nemamorph's "
      "(a TAO convergence reason and a projected gradient within 10 gatol), so nmanneal, which "
      "stops on its temperature rule, is never \"converged\".")
    w("- errors: F relative, |F - F_inf| / F_inf; zeta(0) absolute, |zeta(0) - zeta_inf|; "
      "against the continuum reference below, so they include the discretization error of n.")
    w("")

    # ---- reference -------------------------------------------------------------------
    w("## Continuum reference")
    w("")
    w("Richardson extrapolation, second order, of the converged bnls runs on the two finest grids: "
      "q_inf = q_h + (q_h - q_2h)/3. The log-grid value is the reference of every error below; the "
      "uniform grid's and the observed-order (three finest grids) extrapolations cross-check it.")
    w("")
    w("| scene | source | grids n | F_inf | zeta_inf | F diff. to reference (rel.) | zeta(0) diff. (abs.) |")
    w("|---|---|---|---:|---:|---:|---:|")
    for sc in scenes:
        Fi, zi = ref[sc]["log"]["F2"], ref[sc]["log"]["z2"]
        for g in ("log", "uniform"):
            if g not in ref[sc]:
                continue
            e = ref[sc][g]
            w("| %s | %s grid, p = 2 | %d, %d | %.10f | %.9f | %s | %s |" % (
                sc, g, e["n"][0], e["n"][1], e["F2"], e["z2"],
                "(reference)" if g == "log" else fmt_e(abs(e["F2"] - Fi) / Fi),
                "(reference)" if g == "log" else fmt_e(abs(e["z2"] - zi))))
            if "Fp" in e:
                w("| %s | %s grid, observed p (F %.3f, zeta %.3f) | %d, %d, %d | %.10f | %.9f | %s | %s |" % (
                    sc, g, e["pF"], e["pz"], e["n"][0] // 2, e["n"][0], e["n"][1], e["Fp"], e["zp"],
                    fmt_e(abs(e["Fp"] - Fi) / Fi), fmt_e(abs(e["zp"] - zi))))
        if sc in MODEL_REF:
            Fm, zm = MODEL_REF[sc]
            w("| %s | shared/docs/model.md (spectral solver) | - | %.8f | %.7f | %s | %s |" % (
                sc, Fm, zm, fmt_e(abs(Fm - Fi) / Fi), fmt_e(abs(zm - zi))))
    for note in refnotes:
        w("")
        w("Note: " + note + ".")
    w("")

    # ---- full table ------------------------------------------------------------------
    w("## Full table")
    w("")
    w("| scene | grid | method | n | median time (ms) | min to max (ms) | runs | iterations | converged | "
      "TAO reason | state | error F (rel.) | error zeta(0) (abs.) |")
    w("|---|---|---|---:|---:|---:|---:|---:|---|---|---|---:|---:|")
    for k in keys:
        r = rows[k]
        if not r.reps:
            w("| %s | %s | %s | %d | - | - | 0 | - | - | %s | - | - | - |" % (
                r.scene, r.grid, r.method, r.n, ", ".join(sorted(set(r.bad)))))
            continue
        w("| %s | %s | %s | %d | %s | %s to %s | %d | %s | %s | %s | %s | %s | %s |" % (
            r.scene, r.grid, r.method, r.n, fmt_ms(r.time), fmt_ms(r.tmin), fmt_ms(r.tmax), r.reps,
            r.its, r.conv, r.reason, r.state, fmt_e(r.eF), fmt_e(r.ez)))
    w("")
    if meta["skip"]:
        w("Skipped or cut short (round 1):")
        w("")
        for s in meta["skip"]:
            w("- " + s)
        w("")
    else:
        w("No configuration was skipped by the time limit.")
        w("")

    # ---- anomalies -------------------------------------------------------------------
    anomalies = []
    for k in keys:
        r = rows[k]
        if r.bad:
            anomalies.append("%s %s %s n = %d: run status %s" % (r.scene, r.grid, r.method, r.n,
                                                                 ", ".join(r.bad)))
        if not r.reps:
            continue
        if r.state != EXPECTED_STATE.get(r.scene, r.state):
            anomalies.append("%s %s %s n = %d: state \"%s\", not \"%s\"" % (
                r.scene, r.grid, r.method, r.n, r.state, EXPECTED_STATE[r.scene]))
        if r.method in RAW_NEWTON and not r.converged:
            anomalies.append("%s %s %s n = %d: not converged (%s, %s iterations, gradient %.2e, "
                             "error F %.2e)" % (r.scene, r.grid, r.method, r.n, r.reason, r.its,
                                                r.gnorm, r.eF))
        bk = (r.scene, r.grid, "bnls", r.n)
        if (r.method != "bnls" and not r.method.startswith("nmanneal") and bk in rows
                and rows[bk].converged and abs(r.F - rows[bk].F) > 1e-4 * abs(rows[bk].F)):
            anomalies.append("%s %s %s n = %d: F = %.8f, %.1e (rel.) from bnls's %.8f at the same n: "
                             "another state or far from converged" % (
                                 r.scene, r.grid, r.method, r.n, r.F, abs(r.F - rows[bk].F) / rows[bk].F,
                                 rows[bk].F))
        if r.Fspread > 1e-12 * abs(r.F):
            anomalies.append("%s %s %s n = %d: the repetitions differ in F by %.1e" % (
                r.scene, r.grid, r.method, r.n, r.Fspread))

    # ---- compact work-precision table ------------------------------------------------
    sizes = sorted({k[3] for k in keys})
    compact = []
    for sc in scenes:
        compact.append("")
        compact.append("%s: median solve time in ms, and relative error in F, per n." % SCENE_TITLE.get(sc, sc))
        compact.append("")
        compact.append("| grid | method | " + " | ".join("n = %d" % n for n in sizes) + " |")
        compact.append("|---|---|" + "---:|" * len(sizes))
        for g in ("log", "uniform"):
            for m in method_order:
                cells = []
                for n in sizes:
                    r = rows.get((sc, g, m, n))
                    if r is None or not r.reps:
                        cells.append("-")
                    else:
                        cells.append("%s (%s)%s%s" % (fmt_ms(r.time), "%.1e" % r.eF,
                                                      "" if r.converged or m.startswith("nmanneal")
                                                      or m in ("blmvm", "bqnls") else "*",
                                                      " c" if r.cancel else ""))
                if any(c != "-" for c in cells):
                    compact.append("| %s | %s | %s |" % (g, m, " | ".join(cells)))
    compact.append("")
    compact.append("`-`: not run (nmanneal only to n = %s; skips listed in bench/results/work_precision.md). "
                   "`*`: a Newton run (bnls, bntr, blmvm + polish) that did not converge. `c`: the error is less than "
                   "half of |discretization error| + excess above the discrete minimum (they cancel; see the "
                   "nmanneal table). blmvm and bqnls "
                   "without the polish never reach the gradient tolerance (they stop on the stagnation "
                   "test, DIVERGED_USER, or at 10000 iterations); their error is still the error of the "
                   "state they return." % meta.get("anneal_max_n"))
    w("## Work-precision table (compact)")
    L.extend(compact)
    w("")

    # ---- observed orders ---------------------------------------------------------------
    orders = []
    ord_sizes = [n for n in sizes if n % 4 == 0 and n // 2 in sizes and n // 4 in sizes]
    orders.append("| scene | grid | quantity | " + " | ".join("n = %d" % n for n in ord_sizes) + " |")
    orders.append("|---|---|---|" + "---:|" * len(ord_sizes))
    order_summary = {}
    for sc in scenes:
        for g in ("log", "uniform"):
            s = dict(bnls_series(sc, g))
            for qname, attr in (("F", "F"), ("zeta(0)", "z0")):
                cells = []
                ps = []
                for n in ord_sizes:
                    if n in s and n // 2 in s and n // 4 in s:
                        p = three_grid_order(getattr(s[n // 4], attr), getattr(s[n // 2], attr),
                                             getattr(s[n], attr))
                        cells.append("%.3f" % p)
                        ps.append((n, p))
                    else:
                        cells.append("-")
                orders.append("| %s | %s | %s, 3 grids | %s |" % (sc, g, qname, " | ".join(cells)))
                order_summary[(sc, g, qname)] = ps
                # against independent references
                refs = []
                if g == "uniform":
                    refs.append(("vs log-grid q_inf", ref[sc]["log"]["F2" if attr == "F" else "z2"]))
                if sc in MODEL_REF:
                    refs.append(("vs model.md", MODEL_REF[sc][0 if attr == "F" else 1]))
                for label, qi in refs:
                    cells = []
                    for n in ord_sizes:
                        if n in s and n // 2 in s:
                            e1, e2 = abs(getattr(s[n // 2], attr) - qi), abs(getattr(s[n], attr) - qi)
                            cells.append("%.3f" % math.log2(e1 / e2) if e1 > 0 and e2 > 0 else "-")
                        else:
                            cells.append("-")
                    orders.append("| %s | %s | %s, %s | %s |" % (sc, g, qname, label, " | ".join(cells)))
    w("## Observed order of convergence (converged bnls runs)")
    w("")
    w("\"3 grids\": p = log2((q_n/4 - q_n/2) / (q_n/2 - q_n)), free of any reference. \"vs X\": "
      "p = log2(e_n/2 / e_n) with e = |q - X|, from the pair (n/2, n). The log grid's own extrapolation "
      "would force p = 2 on its finest pair, so it is not used for the log grid's pairwise order.")
    w("")
    L.extend(orders)
    w("")
    if any(sc in MODEL_REF for sc in scenes):
        w("shared/docs/model.md gives zeta(0) to 7 decimals (a rounding of up to 5e-8), so the zeta(0) orders "
          "\"vs model.md\" lose their meaning once the error nears 1e-7 (n >= 800 here); its F, to 8 decimals, "
          "agrees with the Richardson value to %.0e." % min(
              abs(MODEL_REF[sc][0] - ref[sc]["log"]["F2"]) / abs(ref[sc]["log"]["F2"]) for sc in scenes if sc in MODEL_REF))
        w("")

    # ---- best method per accuracy level -------------------------------------------------
    best_lines = []
    best_summary = {}
    for sc in scenes:
        best_lines.append("")
        best_lines.append("%s: the fastest run (median solve time) whose error in F is at most the level; "
                          "per method, its fastest run reaching it (grid, n)." % SCENE_TITLE.get(sc, sc))
        best_lines.append("")
        best_lines.append("| error in F <= | fastest | within 1.25x of it | " + " | ".join(method_order) + " |")
        best_lines.append("|---|---|---|" + "---|" * len(method_order))
        for lev in LEVELS:
            cand = [rows[k] for k in keys if k[0] == sc and rows[k].reps and rows[k].eF <= lev]
            if cand:
                b = min(cand, key=lambda r: r.time)
                best_summary[(sc, lev)] = b
                fastest = "**%s**, %s, n = %d: %s ms%s" % (b.method, b.grid, b.n, fmt_ms(b.time),
                                                            " (c)" if b.cancel else "")
                close = sorted((r for r in cand if r is not b and r.time <= 1.25 * b.time), key=lambda r: r.time)
                close = ", ".join("%s (%s, %d): %s" % (r.method, r.grid, r.n, fmt_ms(r.time)) for r in close) or "-"
            else:
                fastest = "none"
                close = "-"
            cells = []
            for m in method_order:
                cm = [r for r in cand if r.method == m]
                if cm:
                    bm = min(cm, key=lambda r: r.time)
                    cells.append("%s ms (%s, %d)%s" % (fmt_ms(bm.time), bm.grid, bm.n, " (c)" if bm.cancel else ""))
                else:
                    cells.append("not reached")
            best_lines.append("| %.0e | %s | %s | %s |" % (lev, fastest, close, " | ".join(cells)))
    w("## Best method per accuracy level")
    L.extend(best_lines)
    w("")

    # ---- nmanneal / blmvm ratio -----------------------------------------------------------
    Fref = {sc: abs(ref[sc]["log"]["F2"]) for sc in scenes}
    fronts = {}
    for sc in scenes:
        for m in ("blmvm", "blmvm + polish"):
            for g in ("log", "uniform"):
                pts = [(rows[k].time, rows[k].eF) for k in keys
                       if k[0] == sc and k[2] == m and k[1] == g and rows[k].reps]
                fronts[(sc, m, g)] = envelope(pts)

    def ratio_cell(scene, m, g, e, t_nm):
        t, kind = time_at_error(fronts[(scene, m, g)], e)
        if t is None:
            return None, ["not reached", "-"]
        ratio = t_nm / t
        return (ratio, kind), ["%s%s" % ("<= " if kind == "<=" else "", fmt_ms(t)),
                               "%s%.0f" % (">= " if kind == "<=" else "", ratio)]

    def rfmt(x):
        if x is None:
            return "undefined (blmvm does not reach that error on this grid)"
        return "%s%.0f" % (">= " if x[1] == "<=" else "", x[0])

    ratio_lines = []
    ratio_lines.append("| scene | grid | steps | n | error F | discrete min. | excess | no-cancel. error "
                       "| nmanneal time (s) | blmvm, same grid (ms) | ratio | blmvm, log grid (ms) | ratio "
                       "| blmvm, log grid, at no-cancel. error (ms) | ratio | blmvm + polish, log grid (ms) | ratio |")
    ratio_lines.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    ratio_data = []
    for k in keys:
        r = rows[k]
        if not r.method.startswith("nmanneal") or not r.reps:
            continue
        disc, excess, enc, cancel = r.disc, r.excess, r.enc, r.cancel
        d = {"row": r, "steps": int(r.method.split()[1]), "disc": disc, "excess": excess, "enc": enc,
             "cancel": cancel}
        cells = []
        d["same"], c = ratio_cell(r.scene, "blmvm", r.grid, r.eF, r.time)
        cells += c
        d["log"], c = ratio_cell(r.scene, "blmvm", "log", r.eF, r.time)
        cells += c
        d["lognc"], c = ratio_cell(r.scene, "blmvm", "log", enc, r.time)
        cells += c
        d["polish"], c = ratio_cell(r.scene, "blmvm + polish", "log", r.eF, r.time)
        cells += c
        ratio_data.append(d)
        ratio_lines.append("| %s | %s | %d | %d | %.2e%s | %s | %s | %.2e | %.2f | %s |" % (
            r.scene, r.grid, d["steps"], r.n, r.eF, " (c)" if cancel else "",
            "%+.2e" % disc if disc is not None else "-", "%+.2e" % excess if excess is not None else "-",
            enc, r.time, " | ".join(cells)))
    ratio_note = ("blmvm's time at an error is read off its curve on one grid: the lower envelope of its "
                  "(time, error) points over n, log-log interpolated between the two envelope points that "
                  "bracket the error. `<=`: blmvm's fastest run on that grid (n = %d) is already more accurate, "
                  "so its time is an upper bound and the ratio a lower bound. Signed, relative to F_inf: "
                  "\"discrete min.\" = (F_bnls - F_inf) at the same grid and n (the discretization error), "
                  "\"excess\" = (F_nmanneal - F_bnls) (nmanneal's optimization error, always > 0), and "
                  "\"no-cancel. error\" = |discrete min.| + excess, the error nmanneal would have if the two did "
                  "not cancel. (c): the error is less than half of that: where the discrete minimum lies below F_inf "
                  "(a negative \"discrete min.\"), nmanneal's excess above it cancels the discretization error "
                  "by chance, and the error in F understates how far nmanneal is from converged." % sizes[0])
    w("## nmanneal against blmvm at equal error in F")
    w("")
    w(ratio_note)
    w("")
    L.extend(ratio_lines)
    w("")

    def desc(d):
        r = d["row"]
        return "%.1e (%d steps, %s grid, n = %d, %.2f s%s)" % (
            r.eF, d["steps"], r.grid, r.n, r.time, ", by cancellation (c)" if d["cancel"] else "")

    target_lines = []
    for sc in scenes:
        nm = [d for d in ratio_data if d["row"].scene == sc]
        if not nm:
            continue
        best_nm = min(nm, key=lambda d: d["row"].eF)
        best_nc = min(nm, key=lambda d: d["enc"])
        best_ex = min((d for d in nm if d["excess"] is not None), key=lambda d: d["excess"], default=None)
        tb, _ = time_at_error(fronts[(sc, "blmvm", "log")], 1e-4)
        reached = [d for d in nm if d["row"].eF <= 1e-4]
        if reached:
            fast = min(reached, key=lambda d: d["row"].time)
            txt = ("- %s: nmanneal reaches an error in F of 1e-4: fastest %s; blmvm (log grid) needs %s ms "
                   "there: ratio %s." % (sc, desc(fast), fmt_ms(tb) if tb else "?", rfmt(fast["log"])))
        else:
            txt = ("- %s: nmanneal never reaches an error in F of 1e-4, so the ratio at 1e-4 cannot be "
                   "measured (blmvm on the log grid reaches 1e-4 in %s ms, interpolated). nmanneal's smallest "
                   "error is %s; there the ratio to blmvm is %s on the log grid and %s on the same grid."
                   % (sc, fmt_ms(tb) if tb else "-", desc(best_nm), rfmt(best_nm["log"]), rfmt(best_nm["same"])))
        if best_ex is not None:
            txt += (" Its smallest excess above the discrete minimum is %.1e (%d steps, %s grid, n = %d), so "
                    "without cancellation it cannot reach 1e-4 at any n of this study; its smallest "
                    "no-cancellation error is %.1e (%d steps, %s grid, n = %d, %.2f s), where the ratio to "
                    "blmvm on the log grid is %s." % (
                        best_ex["excess"], best_ex["steps"], best_ex["row"].grid, best_ex["row"].n,
                        best_nc["enc"], best_nc["steps"], best_nc["row"].grid, best_nc["row"].n,
                        best_nc["row"].time, rfmt(best_nc["lognc"])))
        target_lines.append(txt)
    w("At the issue's target (error in F 1e-4, ratio >= 1000):")
    w("")
    L.extend(target_lines)
    w("")
    # the paper's setting
    paper_lines = []
    for d in ratio_data:
        r = d["row"]
        if not (r.grid == "uniform" and r.n == 100 and d["steps"] == 4000):
            continue
        paper_lines.append(
            "- %s, the paper's setting (100 uniform bins; nmanneal with its default 4000 steps per stage): "
            "error in F %.1e in %.2f s%s. blmvm reaches that error %s times faster on the uniform grid and %s "
            "times faster on the log grid; at the no-cancellation error %.1e, %s times faster on the log grid." % (
                r.scene, r.eF, r.time, " (c)" if d["cancel"] else "", rfmt(d["same"]), rfmt(d["log"]),
                d["enc"], rfmt(d["lognc"])))
    L.extend(paper_lines)
    w("")
    rat_all = [d["log"][0] for d in ratio_data if d["log"]]
    rat_nc = [d["lognc"][0] for d in ratio_data if d["lognc"]]
    range_lines = []
    if rat_all:
        range_lines.append("Over all nmanneal runs, the ratio to blmvm on the log grid at equal error ranges from "
                           "%.0f to %.0f (median %.0f); at the no-cancellation error from %.0f to %.0f (median "
                           "%.0f). Lower bounds where marked >= in the table." % (
                               min(rat_all), max(rat_all), statistics.median(rat_all),
                               min(rat_nc), max(rat_nc), statistics.median(rat_nc)))
    L.extend(range_lines)
    w("")

    # ---- anomalies ---------------------------------------------------------------------
    w("## Anomalies (found by the script)")
    w("")
    if anomalies:
        for a in anomalies:
            w("- " + a)
    else:
        w("- none")
    w("")

    # ---- plots -------------------------------------------------------------------------
    colors = {"blmvm": "tab:blue", "bqnls": "tab:orange", "bnls": "tab:green", "bntr": "tab:red",
              "blmvm + polish": "tab:purple"}
    nm_colors = ["#8c564b", "#c49c94", "#e377c2", "#7f7f7f", "#bcbd22"]
    nm_methods = [m for m in method_order if m.startswith("nmanneal")]
    for i, m in enumerate(nm_methods):
        colors[m] = nm_colors[i % len(nm_colors)]
    markers = ["o", "s", "^", "v", "D", "P", "X", "*", "h", "<", ">"]
    marker_of = {n: markers[i % len(markers)] for i, n in enumerate(sizes)}
    for sc in scenes:
        fig, axes = plt.subplots(1, 2, figsize=(14, 7.6))
        for ax, attr, label in ((axes[0], "eF", "relative error in F"),
                                (axes[1], "ez", "absolute error in zeta(0)")):
            for g, ls in (("log", "-"), ("uniform", "--")):
                for m in method_order:
                    pts = [(rows[k].time, getattr(rows[k], attr), k[3]) for k in keys
                           if k[0] == sc and k[1] == g and k[2] == m and rows[k].reps]
                    if not pts:
                        continue
                    pts.sort(key=lambda p: p[2])
                    ts = [p[0] for p in pts]
                    es = [max(p[1], 1e-16) for p in pts]
                    ax.plot(ts, es, ls, color=colors.get(m, "k"), lw=1.3, alpha=0.85,
                            label="%s, %s" % (m, g))
                    for t, e, n in zip(ts, es, [p[2] for p in pts]):
                        ax.plot([t], [e], marker_of[n], color=colors.get(m, "k"), ms=6,
                                mfc="none" if g == "uniform" else colors.get(m, "k"))
            if attr == "eF":
                for lev in LEVELS:
                    ax.axhline(lev, color="0.8", lw=0.7, zorder=0)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("median solve time (s)")
            ax.set_ylabel(label)
            ax.grid(True, which="major", color="0.92")
        h, lab = axes[0].get_legend_handles_labels()
        from matplotlib.lines import Line2D
        nh = [Line2D([], [], ls="none", marker=marker_of[n], color="k", label="n = %d" % n) for n in sizes]
        axes[0].legend(h, lab, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=4)
        axes[1].legend(handles=nh, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1),
                       title="marker: n (filled: log grid, open: uniform grid)", title_fontsize=7,
                       ncol=5)
        fig.suptitle("Work-precision, %s; one start, medians of %s runs each" % (
            SCENE_TITLE.get(sc, sc), meta.get("repeats")))
        fig.tight_layout()
        png = os.path.join(out_dir, "work_precision_%s.png" % sc)
        fig.savefig(png, dpi=110)
        plt.close(fig)

    # ---- the section for docs/benchmarks.md ----------------------------------------------
    S = []
    s = S.append
    s("## Work-precision: error against solver time (issue 4, item 2)")
    s("")
    s("Command: `%s` (R = %s repetitions of every configuration, interleaved, serial; medians). "
      "One start of each scene: Fig. 2c (`-options_file options/fig2c.opts -starts cone -start_phases 0`, "
      "conical aster) and Fig. 3c (`-options_file options/fig3c.opts -starts pointy -start_phases 0`, "
      "pointy aster), on `-grid log` and `-grid uniform`, n = %s (n = 6 and 12 extend the curves to "
      "nmanneal's large errors, so that blmvm's time there is interpolated, not bounded). Methods: blmvm, bqnls, bnls, bntr as "
      "raw TAO (`-solve_polish false -solve_stability false -tao_gatol 1e-10`), blmvm with the Newton "
      "polish (the product default), and the paper's simulated annealing `-tao_type nmanneal` "
      "(`-tao_max_funcs 100000000 -solve_polish false`, %s steps per stage, n <= %s). Time = TAO solve "
      "time of the start (JSON `solve_time`). Run on %s, load average %s at the start and %s at the "
      "end; the whole study took %.0f min. Full table, skips and raw runs: "
      "`bench/results/work_precision.md`, `bench/results/work_precision_runs.tsv`." % (
          meta.get("command"), meta.get("repeats"), ", ".join(str(n) for n in sizes),
          ", ".join(m.split()[1] for m in nm_methods) or "no", meta.get("anneal_max_n"),
          meta.get("date"), load_avg(meta.get("load_start", "")), load_avg(meta.get("load_end", "")),
          el / 60))
    s("")
    s("**Continuum reference.** Richardson extrapolation (second order) of the converged bnls runs on the "
      "log grids n = %d and %d:" % ref[scenes[0]]["log"]["n"])
    s("")
    for sc in scenes:
        Fi, zi = ref[sc]["log"]["F2"], ref[sc]["log"]["z2"]
        parts = ["%s: F_inf = %.9f, zeta_inf = %.8f" % (sc, Fi, zi)]
        if "uniform" in ref[sc]:
            u = ref[sc]["uniform"]
            parts.append("the uniform grid's extrapolation differs by %.1e (F, rel.) and %.1e (zeta(0))" % (
                abs(u["F2"] - Fi) / Fi, abs(u["z2"] - zi)))
        if sc in MODEL_REF:
            Fm, zm = MODEL_REF[sc]
            parts.append("shared/docs/model.md's spectral reference (F = %.8f, zeta(0) = %.7f) by %.1e "
                         "and %.1e" % (Fm, zm, abs(Fm - Fi) / Fi, abs(zm - zi)))
        s("- " + "; ".join(parts) + ".")
    s("")
    s("![Fig. 2c work-precision](../bench/results/work_precision_fig2c.png)")
    s("![Fig. 3c work-precision](../bench/results/work_precision_fig3c.png)")
    s("")
    s("**Work-precision table.**")
    S.extend(compact)
    s("")
    s("**Best method per accuracy level** (the fastest run reaching the error in F; per method its "
      "fastest run, grid and n):")
    S.extend(best_lines)
    s("")
    s("**Observed order of convergence** (converged bnls runs; see the results file for the definitions):")
    s("")
    for sc in scenes:
        for g in ("log", "uniform"):
            pf = order_summary.get((sc, g, "F"), [])
            pz = order_summary.get((sc, g, "zeta(0)"), [])
            if pf:
                s("- %s, %s grid: F %s; zeta(0) %s (three-grid orders at n = %s)." % (
                    sc, g, ", ".join("%.2f" % p for _, p in pf), ", ".join("%.2f" % p for _, p in pz),
                    ", ".join(str(n) for n, _ in pf)))
    s("")
    s("**nmanneal against blmvm at equal error in F.** " + ratio_note)
    s("")
    top_steps = max((d["steps"] for d in ratio_data), default=None)
    S.extend(ratio_lines[:2])
    S.extend(line for line, d in zip(ratio_lines[2:], ratio_data) if d["steps"] == top_steps)
    s("")
    s("(Rows of the %s steps per stage runs only; every step count is in `bench/results/work_precision.md`.)"
      % top_steps)
    s("")
    S.extend(target_lines)
    S.extend(paper_lines)
    s("")
    S.extend(range_lines)
    s("")
    # ---- what it shows (generated from the numbers) ----
    def fit_exponent(sc, g, m, nmin):
        pts = [(k[3], rows[k].time) for k in keys
               if k[0] == sc and k[1] == g and k[2] == m and k[3] >= nmin and rows[k].reps]
        if len(pts) < 2:
            return None, None
        xs = [math.log(n) for n, _ in pts]
        ys = [math.log(t) for _, t in pts]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        return b, (min(n for n, _ in pts), max(n for n, _ in pts))

    shows = []
    for sc in scenes:
        lev_txt = []
        for lev in LEVELS:
            b = best_summary.get((sc, lev))
            if b is None:
                lev_txt.append("%.0e: none" % lev)
                continue
            cand = [rows[k] for k in keys if k[0] == sc and k[2] == "blmvm" and rows[k].reps and rows[k].eF <= lev]
            tb = min(r.time for r in cand) if cand else None
            ties = [r for r in (rows[k] for k in keys if k[0] == sc)
                    if r is not b and r.reps and r.eF <= lev and r.time <= 1.25 * b.time]
            lev_txt.append("%.0e: %s (%s, n = %d) in %s ms%s%s" % (
                lev, b.method, b.grid, b.n, fmt_ms(b.time),
                " (tied within 1.25x: %s)" % ", ".join("%s (%s, n = %d)" % (r.method, r.grid, r.n)
                                                       for r in sorted(ties, key=lambda r: r.time)) if ties else "",
                ", fastest blmvm %s ms (%.1fx)" % (fmt_ms(tb), tb / b.time) if tb else ""))
        shows.append("- **Best method, %s**: %s." % (sc, "; ".join(lev_txt)))
    for sc in scenes:
        parts = []
        for m in ("bnls", "blmvm"):
            for g in ("log",):
                e, rng = fit_exponent(sc, g, m, 200)
                if e is not None:
                    parts.append("%s time ~ n^%.2f" % (m, e))
        if parts:
            its = [r["iterations"] for k in keys if k[0] == sc and k[2] == "bnls" for r in rows[k].runs]
            its_b = [r["iterations"] for k in keys if k[0] == sc and k[2] == "blmvm" and k[1] == "log"
                     for r in rows[k].runs]
            shows.append("- **Cost against n, %s** (log grid, least-squares fit over n = 200 to %d): %s. "
                         "Newton's iteration count does not grow with n (bnls: %s iterations at every n "
                         "and grid); blmvm's grows from %d to %d." % (
                             sc, max(sizes), ", ".join(parts),
                             str(min(its)) if min(its) == max(its) else "%d to %d" % (min(its), max(its)),
                             min(its_b), max(its_b)))
        for g in ("log", "uniform"):
            for m in ("bntr", "bnls"):
                ser = sorted((k[3], rows[k]) for k in keys if k[0] == sc and k[1] == g and k[2] == m
                             and rows[k].reps)
                conv = [(n, r) for n, r in ser if r.converged]
                bad = [(n, r) for n, r in ser if not r.converged]
                if len(conv) >= 2:
                    i0 = min(x["iterations"] for x in conv[0][1].runs)
                    i1 = max(x["iterations"] for x in conv[-1][1].runs)
                    if i1 > 10 * i0 or bad:
                        txt = ("- **%s on %s, %s grid**: iterations grow from %d (n = %d) to %d (n = %d, %s ms)"
                               % (m, sc, g, i0, conv[0][0], i1, conv[-1][0], fmt_ms(conv[-1][1].time)))
                        if bad:
                            txt += ("; from n = %d it does not converge (%s after %s iterations, F %.4f instead "
                                    "of %.4f: another state)" % (
                                        bad[0][0], bad[0][1].reason, bad[0][1].its, bad[0][1].F,
                                        ref[sc]["log"]["F2"]))
                        shows.append(txt + ". bnls on the same problem converges in a few iterations at every n.")
    for sc in scenes:
        s_log = dict(bnls_series(sc, "log"))
        s_uni = dict(bnls_series(sc, "uniform"))
        common = [n for n in sizes if n in s_log and n in s_uni and s_log[n].eF > 0]
        if common:
            lo, hi = common[min(2, len(common) - 1)], common[-1]
            shows.append("- **Grid, %s**: at equal n the uniform grid's error in F is %.0f times the log grid's at "
                         "n = %d and %.0f times at n = %d (bnls). The log grid is second order from the start "
                         "(three-grid orders %s); the uniform grid only approaches second order at large n "
                         "(%s)." % (
                             sc, s_uni[lo].eF / s_log[lo].eF, lo, s_uni[hi].eF / s_log[hi].eF, hi,
                             ", ".join("%.2f" % p for _, p in order_summary.get((sc, "log", "F"), [])),
                             ", ".join("%.2f at n = %d" % (p, n) for n, p in order_summary.get((sc, "uniform", "F"), []))))
    for sc in scenes:
        parts = []
        for g in ("log", "uniform"):
            nmax = max((k[3] for k in keys if k[0] == sc and k[1] == g and k[2] == "bnls" and rows[k].converged),
                       default=None)
            if nmax is None:
                continue
            bn = rows[(sc, g, "bnls", nmax)]
            for m in ("blmvm", "bqnls", "blmvm + polish"):
                r = rows.get((sc, g, m, nmax))
                if r is not None and r.reps:
                    parts.append("%s %s %.1e (%s)" % (m, g, r.ez, r.reason))
            parts.append("bnls %s %.1e" % (g, bn.ez))
        if parts:
            shows.append("- **zeta(0) at n = %d, %s**: %s. F is stationary at the minimum, so a stalled "
                         "first-order run still has an accurate F; zeta(0) is not, and raw blmvm and bqnls leave "
                         "it far less accurate than Newton at large n. The polish (blmvm + polish) recovers it."
                         % (max(sizes), sc, "; ".join(parts)))
    nm_ex = [r for r in (rows[k] for k in keys) if r.method.startswith("nmanneal") and r.excess is not None]
    for sc in scenes:
        ex = [r for r in nm_ex if r.scene == sc]
        if not ex:
            continue
        per = []
        for m in [m for m in method_order if m.startswith("nmanneal")]:
            for g in ("log", "uniform"):
                e = [r.excess for r in ex if r.method == m and r.grid == g]
                if e:
                    per.append("%s steps, %s grid: %.1e to %.1e" % (m.split()[1], g, min(e), max(e)))
        top = [m for m in method_order if m.startswith("nmanneal")][-1]
        e_t, rng = fit_exponent(sc, "log", top, 25)
        shows.append("- **nmanneal, %s**: its excess above the exact discrete minimum (relative), over n: %s. "
                     "More steps per stage lower it slowly and a finer grid does not, so its error in F stalls "
                     "at this excess, while its time grows with n (%s, log grid: time ~ n^%.2f for n = %d to %d)."
                     % (sc, "; ".join(per), top, e_t if e_t is not None else float("nan"),
                        rng[0] if rng else 0, rng[1] if rng else 0))
    s("**What it shows.**")
    s("")
    S.extend(shows)
    s("")
    if anomalies:
        s("**Anomalies** (listed by the script):")
        s("")
        for a in anomalies:
            s("- " + a)
        s("")

    w("## Section for docs/benchmarks.md (ready to paste)")
    w("")
    w("````markdown")
    L.extend(S)
    w("````")
    w("")
    md = os.path.join(out_dir, "work_precision.md")
    with open(md, "w") as f:
        f.write("\n".join(L))
    print("written: %s, %s" % (md, ", ".join(os.path.join(out_dir, "work_precision_%s.png" % sc)
                                              for sc in scenes)), file=sys.stderr)


def load_avg(uptime):
    """The 1-minute load average of an uptime line."""
    if "load average:" not in uptime:
        return "?"
    return uptime.split("load average:")[1].split(",")[0].strip()


if __name__ == "__main__":
    main()
