#!/usr/bin/python3
"""Benchmark (not a test): work-precision of the element orders and of Richardson (issue 12, item 6).

One start of each of two scenes, log grid, the default quadrature (Gauss) unless named:
  fig2c   -options_file options/fig2c.opts -starts cone -start_phases 0   (conical aster)
  fig3c   -options_file options/fig3c.opts -starts flat -start_phases 0   (pointy aster)
for -fe_order 1 (gauss and midpoint), 2, 3, 4 and n = 12, 24, 48, ... (multiples of 12;
up to 3072 for k = 1, 768 for k >= 2), with two solvers, both -solve_stability false:
  blmvm   the product default (-tao_type blmvm, -solve_lmvm_h0 hessian, the Newton polish)
  bnls    -tao_type bnls
Richardson: E_R = E_2n + (E_2n - E_n) / (2^p - 1), p = 2k, from this study's own runs at n
and 2n; its time is the sum of the two median solve times.
Error: |F - REF| / REF, REF = the spectral reference of scripts/fe_order_study.py.
Time: JSON minima[0].solve_time (TAO solve, polish included; no start-up or output),
median of R interleaved repetitions (each round runs every configuration once, serially).
In round 1 the sizes of each (scene, method, order) run in increasing n; after the first
n whose error is below FLOOR (default 3e-14, the rounding floor) the larger n are skipped.

Usage: bench/work_precision_orders.py [-r R] [--floor FLOOR] [--nmax1 3072] [--nmax 768] [--half-steps]
         [--scenes fig2c,fig3c] [--methods blmvm,bnls] [--orders "P1 midpoint,P1 gauss,P2,P3,P4"] [--tag T]
       (--scenes fig3c-pointy: Fig. 3c from -starts pointy instead of flat)
       bench/work_precision_orders.py --analyse RUNS.json
Output: bench/results/work_precision_orders.md (tables, best per level, acceptance),
work_precision_orders_<scene>.png and the raw runs work_precision_orders_runs.json.
Environment: NEMAMORPH overrides the executable (default build/nemamorph).
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from fe_order_study import REF  # noqa: E402  (the spectral reference, 14 digits)

SCENES = {"fig2c": ["-starts", "cone", "-start_phases", "0"],
          "fig3c": ["-starts", "flat", "-start_phases", "0"],
          "fig3c-pointy": ["-starts", "pointy", "-start_phases", "0"]}
EXPECTED_STATE = {"fig2c": "conical aster", "fig3c": "pointy aster", "fig3c-pointy": "pointy aster"}
REF["fig3c-pointy"] = REF["fig3c"]


def opts_of(scene):
    return scene.split("-")[0] + ".opts"
METHODS = {"blmvm": [], "bnls": ["-tao_type", "bnls"]}
ORDERS = [("P1 midpoint", 1, ["-quadrature", "midpoint"]), ("P1 gauss", 1, []),
          ("P2", 2, []), ("P3", 3, []), ("P4", 4, [])]
LEVELS = [1e-4, 1e-6, 1e-8, 1e-10, 1e-12]
RESULTS = os.path.join(ROOT, "bench", "results")


def sizes_for(k, nmax1, nmax, half_steps=False):
    """n = 12 2^j up to the order's top; with half_steps also 18 2^j rounded to the
    multiples of 12 in between (36, 72, 144, ...: every n stays a multiple of 1..4)."""
    top = nmax1 if k == 1 else nmax
    out, n = [], 12
    while n <= top:
        out.append(n)
        if half_steps and 3 * n // 2 % 12 == 0 and 3 * n // 2 <= top:
            out.append(3 * n // 2)
        n *= 2
    return out


def load():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def run_one(exe, scene, method, order, n, tmp):
    _, k, extra = next(o for o in ORDERS if o[0] == order)
    cmd = [exe, "solve", "-options_file", os.path.join(ROOT, "options", opts_of(scene))] + SCENES[scene] + \
          ["-fe_order", str(k), "-n", str(n), "-grid", "log", "-solve_stability", "false"] + extra + METHODS[method] + \
          ["-summary_format", "json"]
    t0 = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "wall": time.time() - t0}
    r = {"wall": time.time() - t0}
    if p.returncode != 0:
        r["status"] = "rc%d" % p.returncode
        r["stderr"] = p.stderr[:300]
        return r
    d = json.loads(p.stdout)
    found = d["minima"] + d["failed_starts"]
    if len(found) != 1:
        r["status"] = "starts%d" % len(found)
        return r
    m = found[0]
    r.update(status="ok", solve_time=m["solve_time"], energy=m["energy"], state=m["state"],
             converged=bool(m["converged"]), iterations=m["iterations"], polished=bool(m.get("polished")))
    return r


def measure(a):
    exe = os.environ.get("NEMAMORPH", os.path.join(ROOT, "build", "nemamorph"))
    if not os.access(exe, os.X_OK):
        sys.exit("%s: no executable %s (build first, or set NEMAMORPH)" % (sys.argv[0], exe))
    configs = [(s, m, o) for s in a.scenes for m in a.methods for o, _, _ in ORDERS if o in a.orders]
    stop = {}  # config -> largest n to run (set when the floor is reached in round 1)
    runs = []
    meta = {"command": " ".join([os.path.relpath(sys.argv[0], ROOT)] + sys.argv[1:]),
            "date": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()), "load_start": load(),
            "nproc": os.cpu_count(), "repeats": a.r, "floor": a.floor,
            "executable": exe, "git": subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"],
                                                      capture_output=True, text=True).stdout.strip()}
    print("start %s, load %s" % (meta["date"], meta["load_start"]), file=sys.stderr)
    t_start = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(1, a.r + 1):
            print("round %d/%d, load %s" % (rep, a.r, load()), file=sys.stderr)
            for c in configs:
                k = next(o[1] for o in ORDERS if o[0] == c[2])
                for n in sizes_for(k, a.nmax1, a.nmax, a.half_steps):
                    if n > stop.get(c, 1 << 30):
                        break
                    r = run_one(exe, c[0], c[1], c[2], n, tmp)
                    r.update(scene=c[0], method=c[1], order=c[2], k=k, n=n, rep=rep)
                    runs.append(r)
                    if r["status"] != "ok":
                        print("  %s %s %s n=%d: %s %s" % (c + (n, r["status"], r.get("stderr", ""))), file=sys.stderr)
                    elif rep == 1 and abs(r["energy"] - REF[c[0]]) / REF[c[0]] < a.floor:
                        stop[c] = n
    meta["load_end"] = load()
    meta["elapsed"] = time.time() - t_start
    print("end, load %s, %.0f s" % (meta["load_end"], meta["elapsed"]), file=sys.stderr)
    os.makedirs(RESULTS, exist_ok=True)
    meta["tag"] = a.tag
    path = os.path.join(RESULTS, "work_precision_orders%s_runs.json" % a.tag)
    with open(path, "w") as f:
        json.dump({"meta": meta, "runs": runs}, f, indent=0)
    return path


def fmt_ms(t):
    ms = t * 1e3
    return "%.0f" % ms if ms >= 100 else ("%.1f" % ms if ms >= 10 else "%.2f" % ms)


def analyse(path):
    with open(path) as f:
        data = json.load(f)
    meta, runs = data["meta"], data["runs"]
    # series[(scene, method, label)] = sorted [(n, time, error, note)]
    series, notes = {}, []
    cells = {}
    for r in runs:
        cells.setdefault((r["scene"], r["method"], r["order"], r["n"]), []).append(r)
    point = {}
    for key, rs in cells.items():
        ok = [r for r in rs if r["status"] == "ok"]
        bad = [r["status"] for r in rs if r["status"] != "ok"]
        if bad:
            notes.append("%s %s %s n = %d: %d of %d runs failed (%s)" % (key + (len(bad), len(rs), ", ".join(bad))))
        if not ok:
            continue
        states = sorted(set(r["state"] for r in ok))
        conv = all(r["converged"] for r in ok)
        if states != [EXPECTED_STATE[key[0]]] or not conv:
            notes.append("%s %s %s n = %d: state %s, converged %s (left out)" % (key + ("/".join(states), conv)))
            continue
        Es = [r["energy"] for r in ok]
        if max(Es) - min(Es) > 1e-13 * abs(Es[0]):
            notes.append("%s %s %s n = %d: energies of the repetitions differ by %.1e" % (key + (max(Es) - min(Es),)))
        E = statistics.median(Es)
        t = statistics.median(r["solve_time"] for r in ok)
        point[key] = (t, E, len(ok))
    for (sc, m, o, n), (t, E, reps) in point.items():
        series.setdefault((sc, m, o), []).append((n, t, abs(E - REF[sc]) / REF[sc], E))
    for s in series.values():
        s.sort()
    # Richardson from the pairs (n, 2n)
    for (sc, m, o), s in list(series.items()):
        k = next(x[1] for x in ORDERS if x[0] == o)
        p = 2 * k
        byn = {n: (t, E) for n, t, _, E in s}
        rs = []
        for n in sorted(byn):
            if 2 * n in byn:
                (t1, E1), (t2, E2) = byn[n], byn[2 * n]
                ER = E2 + (E2 - E1) / (2.0 ** p - 1.0)
                rs.append((n, t1 + t2, abs(ER - REF[sc]) / REF[sc], ER))
        if rs:
            series[(sc, m, o + " + Richardson")] = rs

    def reach(s, level):
        """Fastest point of a series whose error, and the error of every larger n of the
        series, is at most level (no luck of a sign change)."""
        best = None
        for i, (n, t, e, _) in enumerate(s):
            if all(x[2] <= level for x in s[i:]) and (best is None or t < best[1]):
                best = (n, t, e)
        return best

    scenes = [sc for sc in SCENES if any(k[0] == sc for k in series)]
    tag = meta.get("tag", "")
    out = []
    out.append("# Work-precision of the element orders and Richardson (bench/work_precision_orders.py)\n")
    out.append("- command: `%s`; date %s; executable %s (%s); nproc %s; R = %d (medians); load average "
               "(1, 5, 15 min) %s at the start and %s at the end; elapsed %.0f s" %
               (meta["command"], meta["date"], os.path.relpath(meta["executable"], ROOT), meta["git"], meta["nproc"],
                meta["repeats"], meta["load_start"], meta["load_end"], meta["elapsed"]))
    out.append("- error: |F - REF| / REF, REF = %s (spectral reference); time: median JSON solve_time, ms; "
               "Richardson: pairs (n, 2n), p = 2k, time = both solves" % REF)
    summary = {}
    for sc in scenes:
        out.append("\n## %s (%s)\n" % (sc, EXPECTED_STATE[sc]))
        out.append("| method | order | n: time ms (error) |")
        out.append("|---|---|---|")
        for (s2, m, o), s in series.items():
            if s2 != sc:
                continue
            out.append("| %s | %s | %s |" % (m, o, ", ".join("%d: %s (%.1e)" % (n, fmt_ms(t), e) for n, t, e, _ in s)))
        out.append("\nBest per accuracy level (fastest configuration whose error at that n and every larger n "
                   "measured is at most the level):\n")
        out.append("| error <= | fastest | time (ms) | next two |")
        out.append("|---|---|---:|---|")
        for lv in LEVELS:
            cand = []
            for (s2, m, o), s in series.items():
                if s2 == sc:
                    b = reach(s, lv)
                    if b:
                        cand.append((b[1], m, o, b[0], b[2]))
            cand.sort()
            if not cand:
                out.append("| %.0e | not reached | - | - |" % lv)
                continue
            t, m, o, n, e = cand[0]
            summary[(sc, lv)] = cand[0]
            nxt = "; ".join("%s %s n = %d: %s" % (c[1], c[2], c[3], fmt_ms(c[0])) for c in cand[1:3])
            out.append("| %.0e | %s, %s, n = %d (error %.1e) | %s | %s |" % (lv, m, o, n, e, fmt_ms(t), nxt))
    out.append("\n## Acceptance (issue 12): fastest solve time to 1e-10 (target <= 2 ms) and 1e-12 (target <= 5 ms)\n")
    out.append("| scene | 1e-10 | 1e-12 |")
    out.append("|---|---|---|")
    for sc in scenes:
        row = []
        for lv, target in ((1e-10, 2e-3), (1e-12, 5e-3)):
            c = summary.get((sc, lv))
            row.append("not reached (MISSED)" if c is None else "%s ms (%s, %s, n = %d) %s" %
                       (fmt_ms(c[0]), c[1], c[2], c[3], "met" if c[0] <= target else "MISSED"))
        out.append("| %s | %s | %s |" % (sc, row[0], row[1]))
    if notes:
        out.append("\nNotes:\n")
        out.extend("- " + x for x in notes)
    text = "\n".join(out) + "\n"
    with open(os.path.join(RESULTS, "work_precision_orders%s.md" % tag), "w") as f:
        f.write(text)
    print(text)
    plot(series, scenes, tag)


def plot(series, scenes, tag):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colors = {"P1 midpoint": "tab:gray", "P1 gauss": "tab:blue", "P2": "tab:green", "P3": "tab:orange", "P4": "tab:red"}
    for sc in scenes:
        fig, ax = plt.subplots(figsize=(8, 6))
        for (s2, m, o), s in series.items():
            if s2 != sc:
                continue
            base = o.replace(" + Richardson", "")
            rich = o != base
            ls = "-" if m == "blmvm" else "--"
            ax.loglog([x[1] * 1e3 for x in s], [max(x[2], 1e-16) for x in s], ls, color=colors[base],
                      marker="s" if rich else "o", markersize=4, alpha=0.6 if rich else 1.0,
                      label="%s, %s" % (m, o))
        for lv in (1e-10, 1e-12):
            ax.axhline(lv, color="k", lw=0.5, ls=":")
        ax.axvline(2, color="k", lw=0.5, ls=":")
        ax.axvline(5, color="k", lw=0.5, ls=":")
        ax.set_xlabel("solve time (ms, median)")
        ax.set_ylabel("relative error in F (floored at 1e-16)")
        ax.set_title("%s: one start, log grid (solid blmvm, dashed bnls; squares Richardson)" % sc, fontsize=9)
        ax.legend(fontsize=6, ncol=2)
        ax.grid(True, which="major", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(RESULTS, "work_precision_orders%s_%s.png" % (tag, sc)), dpi=110)
        plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-r", type=int, default=5)
    ap.add_argument("--floor", type=float, default=3e-14)
    ap.add_argument("--nmax1", type=int, default=3072)
    ap.add_argument("--nmax", type=int, default=768)
    ap.add_argument("--half-steps", action="store_true", help="also n = 36, 72, 144, ... (1.5 times each power-of-two size)")
    ap.add_argument("--analyse")
    ap.add_argument("--scenes", default="fig2c,fig3c", help="comma list of %s" % ",".join(SCENES))
    ap.add_argument("--methods", default="blmvm,bnls")
    ap.add_argument("--orders", default=",".join(o[0] for o in ORDERS))
    ap.add_argument("--tag", default="", help="suffix of the output files")
    a = ap.parse_args()
    if a.r < 1:
        ap.error("-r needs a positive integer")
    a.scenes, a.methods, a.orders = a.scenes.split(","), a.methods.split(","), a.orders.split(",")
    for x, allowed in ((a.scenes, SCENES), (a.methods, METHODS), (a.orders, [o[0] for o in ORDERS])):
        for v in x:
            if v not in allowed:
                ap.error("unknown %r (choose from %s)" % (v, ", ".join(allowed)))
    analyse(a.analyse if a.analyse else measure(a))


if __name__ == "__main__":
    main()
