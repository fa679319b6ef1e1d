#!/usr/bin/python3
"""Benchmark (not a test): one start of Fig. 2c and Fig. 3c with two builds side by side.

Usage: /usr/bin/python3 bench/bench_two_builds.py OLD_EXE NEW_EXE [-r R] [--configs "fig2c:4:64:cone fig3c:4:72:pointy"]

For each configuration scene:k:n:start (-fe_order k -n n -starts start -start_phases 0,
-solve_stability false), R interleaved rounds (each runs every configuration with both
builds, one after the other), and per build: the median solve time of the start (JSON
minima[0].solve_time), the relative energy error against the spectral reference
(scripts/fe_order_study.py REF), and from one extra run with -log_view the time per call
of the energy-gradient and Hessian events. Prints the load average before and after.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from fe_order_study import REF  # noqa: E402


def args_of(cfg):
    scene, k, n, start = cfg.split(":")
    return scene, ["solve", "-options_file", os.path.join(ROOT, "options", scene + ".opts"), "-fe_order", k, "-n", n, "-starts", start, "-start_phases", "0", "-solve_stability", "false"]


def solve(exe, cfg):
    scene, a = args_of(cfg)
    d = json.loads(subprocess.run([exe] + a + ["-summary_format", "json"], capture_output=True, text=True, check=True).stdout)
    return d["minima"][0]["solve_time"], abs(d["energy"] - REF[scene]) / REF[scene]


def per_call(exe, cfg):
    scene, a = args_of(cfg)
    out = subprocess.run([exe] + a + ["-log_view"], capture_output=True, text=True, check=True).stdout
    t = {}
    for ev in ("NMEnergyGrad", "NMHessian", "TaoSolve"):
        m = re.search(r"^%s\s+(\d+)\s+\S+\s+(\S+)" % ev, out, re.M)
        t[ev] = float(m.group(2)) / int(m.group(1)) if m else float("nan")
    return t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("-r", type=int, default=9)
    ap.add_argument("--configs", default="fig2c:3:96:cone fig2c:4:64:cone fig2c:4:96:cone fig3c:4:72:pointy fig3c:4:96:pointy fig3c:4:192:pointy")
    a = ap.parse_args()
    cfgs = a.configs.split()
    builds = {"old": a.old, "new": a.new}
    print("load average before:", open("/proc/loadavg").read().split()[:3])
    times = {(c, b): [] for c in cfgs for b in builds}
    errors = {}
    for _ in range(a.r):
        for c in cfgs:
            for b, exe in builds.items():
                t, e = solve(exe, c)
                times[(c, b)].append(t * 1e3)
                errors[(c, b)] = e
    calls = {(c, b): per_call(exe, c) for c in cfgs for b, exe in builds.items()}
    print("load average after:", open("/proc/loadavg").read().split()[:3])
    print("| configuration | error | old: median solve | new: median solve | new/old | energy-gradient per call old / new | Hessian per call old / new |")
    print("|---|---|---|---|---|---|---|")
    for c in cfgs:
        mo, mn = statistics.median(times[(c, "old")]), statistics.median(times[(c, "new")])
        po, pn = calls[(c, "old")], calls[(c, "new")]
        print("| %s | %.1e | %.2f ms | %.2f ms | %.2f | %.3f / %.3f ms | %.3f / %.3f ms |" % (c, errors[(c, "new")], mo, mn, mn / mo, 1e3 * po["NMEnergyGrad"], 1e3 * pn["NMEnergyGrad"], 1e3 * po["NMHessian"], 1e3 * pn["NMHessian"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
