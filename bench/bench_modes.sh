#!/usr/bin/env bash
# Benchmark (not a test): the angular modes of a flat state at n = N (default 200;
# issue 13's speed acceptance: m = 0..8 in at most 10x the time of m = 0 alone).
# Scene: kB 0.1, sigma 0.1, k1 0.5, k2 0.1, k3 0.4 (free phase: a shape and a director
# block per m). Three variants, interleaved, R repetitions (default 5): no
# -stability_modes, -stability_modes 0, -stability_modes 0:8. Per variant the medians
# of the JSON modes_time (assembly and solves of every mode) and of the wall time of the
# whole process (start to exit, measured around it), the load average before and after.
# Usage: bench/bench_modes.sh [-r R] [-n N]; NEMAMORPH overrides the executable.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=5
n=200
while getopts "r:n:" opt; do
  case "$opt" in
    r) repeats="$OPTARG" ;;
    n) n="$OPTARG" ;;
    *) echo "usage: $0 [-r R] [-n N]" >&2; exit 2 ;;
  esac
done
exe="${NEMAMORPH:-build/nemamorph}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
scene=(stability -kB 0.1 -sigma 0.1 -k1 0.5 -k2 0.1 -k3 0.4 -n "$n" -summary_format json)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for ((k = 1; k <= repeats; k++)); do
  for variant in none m0 m0to8; do
    case "$variant" in
      none) extra=() ;;
      m0) extra=(-stability_modes 0) ;;
      m0to8) extra=(-stability_modes 0:8) ;;
    esac
    /usr/bin/python3 - "$variant" "$exe" "${scene[@]}" "${extra[@]}" >> "$out/runs.jsonl" <<'PY'
import json, subprocess, sys, time
t0 = time.perf_counter()
run = subprocess.run(sys.argv[2:], check=True, capture_output=True, text=True)
wall = time.perf_counter() - t0
d = json.loads(run.stdout)
print(json.dumps({"variant": sys.argv[1], "wall": wall, "modes_time": d.get("modes_time"), "verdict": d.get("modes_verdict", d.get("verdict")), "nblocks": len(d.get("modes", []))}))
PY
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
{
  echo "# bench_modes: angular modes of a flat state, n = $n"
  echo
  echo "- command: \`bench/bench_modes.sh -r $repeats -n $n\`; date: $(date -u '+%Y-%m-%d %H:%M UTC'); nproc: $(nproc); executable: $exe ($(git describe --always --dirty 2>/dev/null || echo unknown))"
  echo "- load average (1, 5, 15 min) before: $load_before; after: $load_after"
  echo
  /usr/bin/python3 - "$out/runs.jsonl" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
label = {"none": "no -stability_modes", "m0": "-stability_modes 0", "m0to8": "-stability_modes 0:8"}
med = {}
print("| variant | runs | blocks | median modes_time (ms) | min-max (ms) | median wall time (ms) | min-max (ms) | modes verdict |")
print("|---|---:|---:|---:|---:|---:|---:|---|")
for v in ("none", "m0", "m0to8"):
    r = [x for x in runs if x["variant"] == v]
    w = [1e3 * x["wall"] for x in r]
    if r[0]["modes_time"] is None:
        mt, span = "-", "-"
    else:
        t = [1e3 * x["modes_time"] for x in r]
        med[v] = statistics.median(t)
        mt, span = f"{med[v]:.2f}", f"{min(t):.2f}-{max(t):.2f}"
    med["wall_" + v] = statistics.median(w)
    print(f"| {label[v]} | {len(r)} | {r[0]['nblocks']} | {mt} | {span} | {med['wall_' + v]:.1f} | {min(w):.1f}-{max(w):.1f} | {r[0]['verdict']} |")
print()
print(f"- ratio of the medians, modes_time (0:8) / modes_time (0): {med['m0to8'] / med['m0']:.2f} (acceptance: at most 10)")
print(f"- ratio of the medians, wall time (0:8) / wall time (0): {med['wall_m0to8'] / med['wall_m0']:.2f}; wall time (0) / wall time (no option): {med['wall_m0'] / med['wall_none']:.2f}")
PY
} | tee bench/results/bench_modes.md
