#!/usr/bin/env bash
# Benchmark (not a test): one start of Fig. 2c at n = N (default 200) with bnls in the
# Monge and the arclength gauge (issue 16's speed acceptance: the arclength gauge within
# 2x of the Monge gauge, per start). The start: cone, psi = 0 (the conical aster), without
# the polish and the saddle check (-solve_polish false -solve_stability false), so that the
# time is TAO's solve alone; -tao_gatol 1e-10. Both gauges interleaved, R repetitions
# (default 9); per gauge the medians of the JSON solve_time and of the process wall time,
# the iterations and the energy, the load average before and after.
# -k K: elements of order K (-fe_order; N must be a multiple of K), the energy's error
# against model.md's 14-digit value of Fig. 2c printed per gauge.
# Usage: bench/bench_gauge.sh [-r R] [-n N] [-t TAO_TYPE] [-k K]; NEMAMORPH overrides the executable.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=9
n=200
tao=bnls
order=1
while getopts "r:n:t:k:" opt; do
  case "$opt" in
    r) repeats="$OPTARG" ;;
    n) n="$OPTARG" ;;
    t) tao="$OPTARG" ;;
    k) order="$OPTARG" ;;
    *) echo "usage: $0 [-r R] [-n N] [-t TAO_TYPE] [-k K]" >&2; exit 2 ;;
  esac
done
exe="${NEMAMORPH:-build/nemamorph}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
scene=(solve -options_file options/fig2c.opts -n "$n" -fe_order "$order" -tao_type "$tao" -starts cone -start_phases 0 -solve_polish false -solve_stability false -tao_gatol 1e-10 -summary_format json -quiet)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for ((k = 1; k <= repeats; k++)); do
  for gauge in monge arclength; do
    /usr/bin/python3 - "$gauge" "$exe" "${scene[@]}" -gauge "$gauge" >> "$out/runs.jsonl" <<'PY'
import json, subprocess, sys, time
t0 = time.perf_counter()
run = subprocess.run(sys.argv[2:], check=True, capture_output=True, text=True)
wall = time.perf_counter() - t0
d = json.loads(run.stdout)
print(json.dumps({"gauge": sys.argv[1], "wall": wall, "solve_time": d["solve_time"], "iterations": d["iterations"], "energy": d["energy"], "converged": d["converged"]}))
PY
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
{
  echo "# bench_gauge: one start of Fig. 2c in both gauges, n = $n, $tao, fe_order $order"
  echo
  echo "- command: \`bench/bench_gauge.sh -r $repeats -n $n -t $tao -k $order\`; date: $(date -u '+%Y-%m-%d %H:%M UTC'); nproc: $(nproc); executable: $exe ($(git describe --always --dirty 2>/dev/null || echo unknown))"
  echo "- load average (1, 5, 15 min) before: $load_before; after: $load_after"
  echo
  /usr/bin/python3 - "$out/runs.jsonl" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
med = {}
REF = 7.7809987103021  # docs/model.md, Fig. 2c
print("| gauge | runs | iterations | energy | relative error | converged | median solve_time (ms) | min-max (ms) | median wall time (ms) | min-max (ms) |")
print("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|")
for g in ("monge", "arclength"):
    r = [x for x in runs if x["gauge"] == g]
    t = [1e3 * x["solve_time"] for x in r]
    w = [1e3 * x["wall"] for x in r]
    med[g], med["wall_" + g] = statistics.median(t), statistics.median(w)
    print(f"| {g} | {len(r)} | {r[0]['iterations']} | {r[0]['energy']:.12f} | {abs(r[0]['energy'] - REF) / REF:.1e} | {all(x['converged'] for x in r)} | {med[g]:.2f} | {min(t):.2f}-{max(t):.2f} | {med['wall_' + g]:.1f} | {min(w):.1f}-{max(w):.1f} |")
print()
print(f"- ratio of the medians, solve_time arclength / monge: {med['arclength'] / med['monge']:.2f} (acceptance: at most 2); wall time: {med['wall_arclength'] / med['wall_monge']:.2f}")
PY
} | tee bench/results/bench_gauge.md
