#!/usr/bin/env bash
# Benchmark (not a test): the Fig. 2a-b sweep of options/fig2ab.opts (simplex step 0.02,
# 1326 points) at n = 200 on 1 and 2 MPI ranks, R repetitions interleaved (default 3).
# Times: the sweep's JSON wall_time (grid set-up to file written), the wall time of the
# whole mpiexec command (start-up included) and its CPU time (user + system of all
# ranks, GNU time); medians, and the speed-up 1 -> 2 ranks. CPU / command time is the
# number of cores the run obtained: below the number of ranks when other processes
# compete for the 2 cores.
# The load average (uptime) is recorded before and after every run: the machine is
# shared, and a loaded run is slower.
# Usage: bench/bench_sweep.sh [-r R] [-- extra nemamorph options]; NEMAMORPH overrides
# the executable, MPIEXEC the launcher.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=3
while getopts "r:" opt; do
  case "$opt" in
    r) repeats="$OPTARG" ;;
    *) echo "usage: $0 [-r R] [-- options]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
exe="${NEMAMORPH:-build/nemamorph}"
mpiexec="${MPIEXEC:-mpiexec}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
load() { cut -d' ' -f1 /proc/loadavg; }
for ((k = 1; k <= repeats; k++)); do
  for p in 1 2; do
    before=$(load)
    t0=$(date +%s.%N)
    /usr/bin/time -f "%U %S" -o "$out/cpu" "$mpiexec" --allow-run-as-root --oversubscribe -n "$p" "$exe" sweep -options_file options/fig2ab.opts -n 200 "$@" \
      -sweep_output "$out/fig2a.h5" -sweep_overwrite -sweep_quiet -summary_format json > "$out/run.json"
    t1=$(date +%s.%N)
    /usr/bin/python3 - "$out/run.json" "$p" "$before" "$(load)" "$t0" "$t1" "$out/cpu" >> "$out/runs.jsonl" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cpu = sum(float(x) for x in open(sys.argv[7]).read().split()[-2:])
print(json.dumps({"ranks": int(sys.argv[2]), "wall_time": d["wall_time"], "command_time": float(sys.argv[6]) - float(sys.argv[5]), "cpu_time": cpu,
                  "load_before": float(sys.argv[3]), "load_after": float(sys.argv[4]), "points": d["points"], "stable": d["stable"],
                  "failed": d["failed"], "errors": d["errors"], "starts": d["starts"], "states": d["states"]}))
PY
  done
done
{
  echo "# bench_sweep: Fig. 2a-b, options/fig2ab.opts, n = 200"
  echo
  echo "- command: \`bench/bench_sweep.sh -r $repeats${*:+ -- $*}\`; date: $(date -u '+%Y-%m-%d %H:%M UTC'); nproc: $(nproc); executable: $exe ($(git describe --always --dirty 2>/dev/null || echo unknown))"
  echo
  /usr/bin/python3 - "$out/runs.jsonl" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
print("| ranks | runs | median wall_time (s) | min-max (s) | median command time (s) | median CPU time, all ranks (s) | cores obtained (CPU / command time) | load average before/after each run | points | stable minima | not converged | errors |")
print("|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|")
med = {}
for p in (1, 2):
    r = [x for x in runs if x["ranks"] == p]
    w = [x["wall_time"] for x in r]
    med[p] = statistics.median(w)
    loads = ", ".join("%.2f/%.2f" % (x["load_before"], x["load_after"]) for x in r)
    print("| %d | %d | %.1f | %.1f-%.1f | %.1f | %.1f | %.2f | %s | %d | %d | %d | %d |" % (p, len(r), med[p], min(w), max(w), statistics.median(x["command_time"] for x in r),
                                                                                statistics.median(x["cpu_time"] for x in r), statistics.median(x["cpu_time"] / x["command_time"] for x in r), loads,
                                                                         r[0]["points"], r[0]["stable"], r[0]["failed"], r[0]["errors"]))
print()
print("Speed-up 1 -> 2 ranks (ratio of the median wall_time): %.2f. starts mode: %s. Answers of the last run: %s."
      % (med[1] / med[2], runs[-1]["starts"], ", ".join("%d %s" % (v, k) for k, v in sorted(runs[-1]["states"].items(), key=lambda kv: -kv[1]))))
PY
} | tee bench/results/bench_sweep.md
