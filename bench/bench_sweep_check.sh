#!/usr/bin/env bash
# Benchmark (not a test): the Fig. 2a-b sweep of options/fig2ab.opts (simplex step 0.02,
# 1326 points) at n = 200 on 2 MPI ranks with the stability check of every solved state
# by the spectrum (-sweep_check spectrum, SLEPc: the old behaviour) and by Sylvester's
# count (-sweep_check inertia, the default), R pairs of runs interleaved (default 3), the
# order inside a pair alternating. Per run: the sweep's JSON wall_time, the CPU time of
# all ranks (GNU time: user + system) and the load average before and after; per pair the
# ratio inertia / spectrum of both (a pair runs under about the same load); medians.
# The two files of every pair are compared: every dataset of /sweep and /minima identical
# but lambda_min (NaN for the stable states with inertia, docs/sweep.md) and solve_time.
# Usage: bench/bench_sweep_check.sh [-r R] [-n N] [-- extra nemamorph options];
# NEMAMORPH overrides the executable, MPIEXEC the launcher.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=3
n=200
while getopts "r:n:" opt; do
  case "$opt" in
    r) repeats="$OPTARG" ;;
    n) n="$OPTARG" ;;
    *) echo "usage: $0 [-r R] [-n N] [-- options]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
exe="${NEMAMORPH:-build/nemamorph}"
mpiexec="${MPIEXEC:-mpiexec}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
load() { cut -d' ' -f1 /proc/loadavg; }
for ((k = 1; k <= repeats; k++)); do
  if ((k % 2)); then order="spectrum inertia"; else order="inertia spectrum"; fi
  for check in $order; do
    before=$(load)
    /usr/bin/time -f "%U %S" -o "$out/cpu" "$mpiexec" --allow-run-as-root --oversubscribe -n 2 "$exe" sweep -options_file options/fig2ab.opts -n "$n" "$@" \
      -sweep_check "$check" -sweep_output "$out/$check-$k.h5" -sweep_overwrite -sweep_quiet -summary_format json > "$out/run.json"
    /usr/bin/python3 - "$out/run.json" "$check" "$k" "$before" "$(load)" "$out/cpu" >> "$out/runs.jsonl" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cpu = sum(float(x) for x in open(sys.argv[6]).read().split()[-2:])
print(json.dumps({"check": sys.argv[2], "pair": int(sys.argv[3]), "wall_time": d["wall_time"], "cpu_time": cpu, "load_before": float(sys.argv[4]),
                  "load_after": float(sys.argv[5]), "points": d["points"], "stable": d["stable"], "failed": d["failed"], "errors": d["errors"]}))
PY
  done
done
{
  echo "# bench_sweep_check: Fig. 2a-b, options/fig2ab.opts, n = $n, 2 ranks"
  echo
  echo "- command: \`bench/bench_sweep_check.sh -r $repeats -n $n${*:+ -- $*}\`; date: $(date -u '+%Y-%m-%d %H:%M UTC'); nproc: $(nproc); executable: $exe ($(git describe --always --dirty 2>/dev/null || echo unknown))"
  echo
  /usr/bin/python3 - "$out/runs.jsonl" "$out" <<'PY'
import json, os, statistics, sys
import h5py
import numpy as np
runs = [json.loads(l) for l in open(sys.argv[1])]
by = {(r["check"], r["pair"]): r for r in runs}
pairs = sorted({r["pair"] for r in runs})
print("| -sweep_check | runs | median wall_time (s) | min-max (s) | median CPU time, both ranks (s) | load average before/after each run | points | stable minima | not converged | errors |")
print("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|")
for c in ("spectrum", "inertia"):
    r = [by[(c, p)] for p in pairs]
    w = [x["wall_time"] for x in r]
    print("| %s | %d | %.2f | %.2f-%.2f | %.2f | %s | %d | %d | %d | %d |" % (c, len(r), statistics.median(w), min(w), max(w), statistics.median(x["cpu_time"] for x in r),
          ", ".join("%.2f/%.2f" % (x["load_before"], x["load_after"]) for x in r), r[0]["points"], r[0]["stable"], r[0]["failed"], r[0]["errors"]))
wr = [by[("inertia", p)]["wall_time"] / by[("spectrum", p)]["wall_time"] for p in pairs]
cr = [by[("inertia", p)]["cpu_time"] / by[("spectrum", p)]["cpu_time"] for p in pairs]
print()
print("- ratio inertia / spectrum per pair: wall_time %s (median %.3f); CPU time %s (median %.3f)" %
      (", ".join("%.3f" % x for x in wr), statistics.median(wr), ", ".join("%.3f" % x for x in cr), statistics.median(cr)))
same = True
for p in pairs:
    with h5py.File(os.path.join(sys.argv[2], "spectrum-%d.h5" % p)) as a, h5py.File(os.path.join(sys.argv[2], "inertia-%d.h5" % p)) as b:
        for g in ("sweep", "minima"):
            for k in a[g]:
                if k in ("lambda_min", "solve_time"):
                    continue
                x, y = a[g][k][()], b[g][k][()]
                ok = x.shape == y.shape and (np.array_equal(x, y, equal_nan=True) if x.dtype.kind == "f" else np.array_equal(x, y))
                if not ok:
                    same = False
                    print("- pair %d: /%s/%s differs" % (p, g, k))
print("- the two files of every pair: every dataset of /sweep and /minima but lambda_min and solve_time %s" % ("identical" if same else "DIFFERENT (above)"))
PY
}
