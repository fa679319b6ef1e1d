#!/usr/bin/python3
"""Every verdict of the panels with both quadratures (-quadrature midpoint | gauss).

    /usr/bin/python3 bench/quadrature_verdicts.py [--exe build/nemamorph] [--n 200,400]
        [--jobs 2] [--out DIR] [--sweeps] [--sweep-n 100]

Single scenes (fig1d fig1e fig2c fig2d fig3c fig3d fig3e fig4b-f): `nemamorph solve
-options_file options/P.opts -tao_type bnls -n N -quadrature Q -summary_format json`
(the default 15 or 27 starts, saddle check and escapes), the JSON kept in DIR. Printed
per panel and n: the answer (label, F, lambda_min) with each rule, the distinct minima
and saddles, the labels that are a minimum with one rule only, and the energy gap
between the two lowest distinct labels (the ordering of near-degenerate states such as
Fig. 3e's). A row is marked CHANGED when the answer's label, its stability, the set of
minimum labels or the sign of that gap differs between the rules.

With --sweeps, also the sweep panels (fig1b fig1c fig2ab fig3ab fig4a, -n SWEEP_N,
`nemamorph sweep -options_file options/P.opts -sweep_output ...`), compared point by
point: points whose answer label or stable flag differs.
"""
import argparse
import concurrent.futures as cf
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = ["fig1d", "fig1e", "fig2c", "fig2d", "fig3c", "fig3d", "fig3e", "fig4b", "fig4c", "fig4d", "fig4e", "fig4f"]
SWEEPS = ["fig1b", "fig1c", "fig2ab", "fig3ab", "fig4a"]
RULES = ["midpoint", "gauss"]


def solve(exe, out, panel, n, rule):
    path = os.path.join(out, "%s.n%d.%s.json" % (panel, n, rule))
    if not os.path.exists(path):
        argv = [exe, "solve", "-options_file", os.path.join(ROOT, "options", panel + ".opts"), "-tao_type", "bnls", "-n", str(n), "-quadrature", rule, "-summary_format", "json"]
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        if p.returncode != 0:
            raise RuntimeError("%s: %s" % (" ".join(argv), p.stderr[-500:]))
        with open(path + ".tmp", "w") as f:
            f.write(p.stdout)
        os.replace(path + ".tmp", path)
    with open(path) as f:
        return json.load(f)


def sweep(exe, out, panel, n, rule):
    path = os.path.join(out, "%s.n%d.%s.h5" % (panel, n, rule))
    if not os.path.exists(path):
        argv = [exe, "sweep", "-options_file", os.path.join(ROOT, "options", panel + ".opts"), "-n", str(n), "-quadrature", rule, "-sweep_output", path, "-sweep_quiet", "-sweep_overwrite"]
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        if p.returncode != 0:
            raise RuntimeError("%s: %s" % (" ".join(argv), p.stderr[-500:]))
    s = nemamorph.read_sweep(path).points
    keys = ("k1", "k2", "k3", "kB", "sigma", "phase", "phase_edge", "core_radius", "slope")
    vals = list(zip(*[s[k] for k in keys]))
    return {tuple(round(float(x), 12) for x in v): (str(st), bool(sb), float(e)) for v, st, sb, e in zip(vals, s["state"], s["stable"], s["energy"])}


def summary(js):
    minima = js["minima"]
    a = minima[0] if minima else None
    labels = {}
    for m in minima:  # lowest energy of each label
        labels.setdefault(m["state"], m["energy"])
    lows = sorted(labels.items(), key=lambda kv: kv[1])
    gap = (lows[1][0], lows[1][1] - lows[0][1], lows[0][0]) if len(lows) > 1 else None
    return {
        "answer": a["state"] if a else "none", "F": a["energy"] if a else float("nan"), "lambda": a["lambda_min"] if a else None,
        "stable": bool(a and a["stable"]), "gauge": bool(a and a["gauge_limited"]), "ngauge": sum(bool(m["gauge_limited"]) for m in minima), "nmin": len(minima), "nsad": len(js.get("saddles", [])), "labels": set(labels), "gap": gap,
        "saddle_labels": {s["state"].replace(" (saddle)", "") for s in js.get("saddles", [])},
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "nemamorph"))
    ap.add_argument("--n", default="200,400")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="quadrature_verdicts")
    ap.add_argument("--sweeps", action="store_true")
    ap.add_argument("--sweep-n", type=int, default=100)
    ap.add_argument("--panels", default=",".join(SCENES))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    ns = [int(x) for x in args.n.split(",")]
    panels = args.panels.split(",")
    jobs = [(p, n, q) for p in panels for n in ns for q in RULES]
    with cf.ThreadPoolExecutor(args.jobs) as ex:
        res = dict(zip(jobs, ex.map(lambda j: solve(args.exe, args.out, *j), jobs)))
    print("| panel | n | midpoint: answer, F, lambda_min | gauss: answer, F, lambda_min | minima (gauge-limited) / saddles (mid, gauss) | minimum only with midpoint | minimum only with gauss | lowest two labels, gap F2 - F1 (mid; gauss) | verdict |")
    print("|---|---|---|---|---|---|---|---|---|")
    for p in panels:
        for n in ns:
            m, g = summary(res[(p, n, "midpoint")]), summary(res[(p, n, "gauss")])

            def ans(s):
                return "%s%s, %.6f, %s" % (s["answer"], " (gauge-limited)" if s["gauge"] else "", s["F"], "%.3g" % s["lambda"] if s["lambda"] is not None else "null")

            def gap(s):
                return "%s, then %s at +%.4f" % (s["gap"][2], s["gap"][0], s["gap"][1]) if s["gap"] else "-"

            changed = (m["answer"] != g["answer"] or m["stable"] != g["stable"] or m["gauge"] != g["gauge"] or m["labels"] != g["labels"]
                       or (m["gap"] and g["gap"] and (m["gap"][2], m["gap"][0]) != (g["gap"][2], g["gap"][0])))
            print("| %s | %d | %s | %s | %d (%d) / %d, %d (%d) / %d | %s | %s | %s; %s | %s |" % (
                p, n, ans(m), ans(g), m["nmin"], m["ngauge"], m["nsad"], g["nmin"], g["ngauge"], g["nsad"], ", ".join(sorted(m["labels"] - g["labels"])) or "-",
                ", ".join(sorted(g["labels"] - m["labels"])) or "-", gap(m), gap(g), "CHANGED" if changed else "same"))
    if args.sweeps:
        print()
        print("| sweep panel | n | points | answer label differs | stable flag differs | examples ((k1,k2,k3,kB,sigma,phase,phase_edge): midpoint -> gauss) |")
        print("|---|---|---:|---:|---:|---|")
        sjobs = [(p, args.sweep_n, q) for p in SWEEPS for q in RULES]
        with cf.ThreadPoolExecutor(1) as ex:  # a sweep uses the ranks it is given; one at a time
            sres = dict(zip(sjobs, ex.map(lambda j: sweep(args.exe, args.out, *j), sjobs)))
        for p in SWEEPS:
            a, b = sres[(p, args.sweep_n, "midpoint")], sres[(p, args.sweep_n, "gauss")]
            common = sorted(set(a) & set(b))
            lab = [k for k in common if a[k][0] != b[k][0]]
            stb = [k for k in common if a[k][1] != b[k][1]]
            ex_ = "; ".join("(%s): %s -> %s" % (",".join("%g" % x for x in k[:7]), a[k][0], b[k][0]) for k in lab[:2])
            print("| %s | %d | %d | %d | %d | %s |" % (p, args.sweep_n, len(common), len(lab), len(stb), ex_ or "-"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
