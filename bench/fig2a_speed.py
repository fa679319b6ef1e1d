#!/usr/bin/python3
"""Benchmark (not a test): Fig. 2a speed at a given energy error (issue 12, item 5).

The Fig. 2a-b sweep of scripts/figures.sh, `mpiexec -n 2 nemamorph sweep -options_file
options/fig2ab.opts -sweep_step 0.02 -n N -fe_order K` (1326 points), for the
configurations K:N given (default P1 n = 200, today's default, against P2 n = 48 and
P3 n = 36).

1. Accuracy: the same sweep on a coarse simplex (-sweep_step 0.1, 66 points: every
   state of the panel, conical and flat asters, the vortex side) for each configuration
   and for a reference P4 n = 384; per configuration the largest and the median relative
   energy difference to the reference over the points, and the points whose state label
   or stability differs.
2. Time: the full sweep (step 0.02), R interleaved repetitions (default 3); the JSON
   wall_time (grid set-up to file written) and the wall time of the whole mpiexec
   command; medians; the load average before and after each run.
3. Same states: the full sweep of each configuration against the first one, point by
   point: the state label and the stable flag of the answer.

Usage: bench/fig2a_speed.py [-r R] [CONFIG ...]   (CONFIG = K:N, e.g. 1:200 2:48 3:36)
Output: bench/results/fig2a_speed.md. NEMAMORPH overrides the executable, MPIEXEC the launcher.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import nemamorph  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.environ.get("NEMAMORPH", os.path.join(ROOT, "build", "nemamorph"))
MPIEXEC = os.environ.get("MPIEXEC", "mpiexec")
REFCFG = (4, 384)


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def sweep(k, n, step, h5, ranks=2):
    cmd = [MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-n", str(ranks), EXE, "sweep", "-options_file",
           os.path.join(ROOT, "options", "fig2ab.opts"), "-sweep_step", str(step), "-fe_order", str(k), "-n", str(n),
           "-sweep_output", h5, "-sweep_overwrite", "-sweep_quiet", "-summary_format", "json"]
    l0, t0 = loadavg(), time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    t1 = time.time()
    if p.returncode != 0:
        sys.exit("sweep K = %d, n = %d failed: %s" % (k, n, p.stderr[:500]))
    d = json.loads(p.stdout)
    return {"wall_time": d["wall_time"], "command_time": t1 - t0, "load_before": l0, "load_after": loadavg(),
            "points": d["points"], "stable": d["stable"], "converged": d["converged"]}


def read(h5):
    s = nemamorph.read_sweep(h5).points
    keys = [tuple(round(float(x), 9) for x in v) for v in zip(s["k1"], s["k2"], s["k3"])]
    return {kk: (float(e), str(st), bool(sb)) for kk, e, st, sb in zip(keys, s["energy"], s["state"], s["stable"])}


def compare(ref, cand):
    errs, diff = [], []
    for kk, (e, st, sb) in cand.items():
        er, str_, sbr = ref[kk]
        errs.append(abs(e - er) / abs(er))
        if st != str_ or sb != sbr:
            diff.append("k = %s: %s%s vs %s%s" % (kk, st, "" if sb else " (unstable)", str_, "" if sbr else " (unstable)"))
    return max(errs), float(np.median(errs)), diff


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-r", type=int, default=3)
    ap.add_argument("configs", nargs="*", default=["1:200", "2:48", "3:36"])
    a = ap.parse_args()
    cfgs = [tuple(int(x) for x in c.split(":")) for c in a.configs]
    out = ["# Fig. 2a speed (bench/fig2a_speed.py)\n",
           "- command: `bench/fig2a_speed.py -r %d %s`; date %s; executable %s (%s); nproc %d" %
           (a.r, " ".join(a.configs), time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), os.path.relpath(EXE, ROOT),
            subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"], capture_output=True,
                           text=True).stdout.strip(), os.cpu_count())]
    with tempfile.TemporaryDirectory() as tmp:
        print("accuracy phase, load %s" % loadavg(), file=sys.stderr)
        sweep(*REFCFG, 0.1, os.path.join(tmp, "ref.h5"))
        ref = read(os.path.join(tmp, "ref.h5"))
        out.append("\n## Accuracy: -sweep_step 0.1 (%d points) against P%d n = %d\n" % (len(ref), *REFCFG))
        out.append("| config | max rel. energy error | median | points with another state or stability |")
        out.append("|---|---:|---:|---|")
        for k, n in cfgs:
            h5 = os.path.join(tmp, "acc_%d_%d.h5" % (k, n))
            sweep(k, n, 0.1, h5)
            mx, md, diff = compare(ref, read(h5))
            out.append("| P%d, n = %d | %.2e | %.2e | %s |" % (k, n, mx, md, "; ".join(diff) if diff else "none"))
        runs = {c: [] for c in cfgs}
        print("timing phase, load %s" % loadavg(), file=sys.stderr)
        for rep in range(a.r):
            for c in cfgs:
                runs[c].append(sweep(c[0], c[1], 0.02, os.path.join(tmp, "full_%d_%d.h5" % c)))
                print("  rep %d P%d n = %d: %.2f s, load %s" % (rep + 1, c[0], c[1], runs[c][-1]["wall_time"],
                                                              runs[c][-1]["load_after"]), file=sys.stderr)
        out.append("\n## Time: -sweep_step 0.02, 2 ranks, R = %d interleaved\n" % a.r)
        out.append("| config | points | stable | median wall_time (s) | min-max (s) | median command time (s) | "
                   "ratio to the first | load before/after each run |")
        out.append("|---|---:|---:|---:|---:|---:|---:|---|")
        base = statistics.median(r["wall_time"] for r in runs[cfgs[0]])
        for c in cfgs:
            w = [r["wall_time"] for r in runs[c]]
            out.append("| P%d, n = %d | %d | %d | %.2f | %.2f-%.2f | %.2f | %.2f | %s |" %
                       (c[0], c[1], runs[c][0]["points"], runs[c][0]["stable"], statistics.median(w), min(w), max(w),
                        statistics.median(r["command_time"] for r in runs[c]), statistics.median(w) / base,
                        ", ".join("%s / %s" % (r["load_before"].split()[0], r["load_after"].split()[0])
                                  for r in runs[c])))
        full0 = read(os.path.join(tmp, "full_%d_%d.h5" % cfgs[0]))
        out.append("\n## Same states as P%d n = %d (full sweep, point by point)\n" % cfgs[0])
        for c in cfgs[1:]:
            mx, md, diff = compare(full0, read(os.path.join(tmp, "full_%d_%d.h5" % c)))
            out.append("- P%d n = %d: %d of %d points with another state label or stability%s; energy difference "
                       "to P%d n = %d: max %.1e, median %.1e" %
                       (c[0], c[1], len(diff), len(full0), (": " + "; ".join(diff[:10])) if diff else "",
                        cfgs[0][0], cfgs[0][1], mx, md))
    text = "\n".join(out) + "\n"
    os.makedirs(os.path.join(ROOT, "bench", "results"), exist_ok=True)
    with open(os.path.join(ROOT, "bench", "results", "fig2a_speed.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
