#!/usr/bin/env python3
"""BLMVM with the exact Hessian as its initial matrix against PETSc's scalar scaling and
against Newton (bnls): docs/benchmarks.md, "A fast BLMVM".

Usage: NEMAMORPH=build/nemamorph bench/bench_blmvm_h0.py [-r R]

Part 1: the default solve (15 starts) of Fig. 2c and Fig. 3c with
  blmvm (-solve_lmvm_h0 hessian, the default), blmvm -solve_lmvm_h0 scalar, bnls;
  R repetitions, interleaved; medians of the JSON solve_time (all starts) and of the
  wall time; the answer's energy and whether any start needed the polish.
Part 2: one start (cone, psi = 0, Fig. 2c, no polish, no saddle check, gatol 1e-10) at
  n = 200, 800, 3200: TAO iterations and solve time of blmvm with either H0 and bnls.
Prints Markdown tables and the load average at the start and the end.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

EXE = os.environ.get("NEMAMORPH", "build/nemamorph")
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
METHODS = [("blmvm, H0 = Hessian", ["-tao_type", "blmvm"]), ("blmvm, H0 scalar", ["-tao_type", "blmvm", "-solve_lmvm_h0", "scalar"]), ("bnls", ["-tao_type", "bnls"])]


def run(argv):
    t0 = time.perf_counter()
    p = subprocess.run([EXE] + argv + ["-summary_format", "json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    wall = time.perf_counter() - t0
    if p.returncode:
        sys.exit("failed: %s\n%s" % (" ".join(argv), p.stderr.decode()))
    return json.loads(p.stdout), wall


def interleaved(opts, r):
    """Every method R times, interleaved: per method the solve times, the wall times and
    the last run's summary."""
    times = {m: [] for m, _ in METHODS}
    walls = {m: [] for m, _ in METHODS}
    last = {}
    for _ in range(r):
        for name, extra in METHODS:
            d, wall = run(opts + extra)
            times[name].append(d["solve_time"])
            walls[name].append(wall)
            last[name] = d
    return times, walls, last


def load():
    return os.getloadavg()[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-r", type=int, default=5, help="repetitions (interleaved)")
    args = ap.parse_args()
    load0 = load()
    print("Load average at the start: %.2f; %s; R = %d" % (load0, time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()), args.r))
    print()
    print("| scene | method | solve time (s), median | wall (s), median | answer energy | minima | polished starts among the minima | iterations of the minima |")
    print("|---|---|---|---|---|---|---|---|")
    for scene in ["fig2c", "fig3c"]:
        opts = ["solve", "-options_file", os.path.join(ROOT, "options", scene + ".opts")]
        times, walls, last = interleaved(opts, args.r)
        for name, _ in METHODS:
            d = last[name]
            print("| %s | %s | %.3f | %.3f | %.10f | %d | %d | %d |" % (scene, name, statistics.median(times[name]), statistics.median(walls[name]), d["energy"], len(d["minima"]), sum(m["polished"] for m in d["minima"]), sum(m["iterations"] for m in d["minima"])))
        base = statistics.median(times["bnls"])
        print("| %s | ratio blmvm (H0 = Hessian) / bnls | %.2f | | | | | |" % (scene, statistics.median(times["blmvm, H0 = Hessian"]) / base))
        print("| %s | ratio blmvm (H0 scalar) / bnls | %.2f | | | | | |" % (scene, statistics.median(times["blmvm, H0 scalar"]) / base))
    print()
    print("One start (Fig. 2c, cone, psi = 0), raw TAO: `-solve_polish false -solve_stability false -tao_gatol 1e-10`")
    print()
    print("| n | method | iterations | TAO reason | solve time (ms), median | energy |")
    print("|---|---|---|---|---|---|")
    for n in [200, 800, 3200]:
        opts = ["solve", "-options_file", os.path.join(ROOT, "options", "fig2c.opts"), "-n", str(n), "-starts", "cone", "-start_phases", "0", "-solve_polish", "false", "-solve_stability", "false", "-tao_gatol", "1e-10"]
        times, _, last = interleaved(opts, args.r)
        for name, _ in METHODS:
            d = last[name]
            m = (d["minima"] + d["failed_starts"])[0]
            reason = m.get("tao_reason", "converged" if m["converged"] else "?")
            print("| %d | %s | %d | %s | %.1f | %.10f |" % (n, name, m["iterations"], reason, 1e3 * statistics.median(times[name]), d["energy"]))
    print()
    print("Load average at the end: %.2f" % load())


if __name__ == "__main__":
    main()
