#!/usr/bin/env bash
# Benchmark (not a test): the time of the lowest 6 Hessian eigenvalues of the flat
# aster (Fig. 2c moduli) at n = 200 and n = 100000, R repetitions interleaved (default 7).
# Times are the JSON eigen_time (restriction to the free unknowns, SLEPc solves and
# Sylvester checks of both blocks) and hessian_time (assembly), medians in ms.
# Usage: bench/bench_stability.sh [-r R]; NEMAMORPH overrides the executable.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=7
while getopts "r:" opt; do
  case "$opt" in
    r) repeats="$OPTARG" ;;
    *) echo "usage: $0 [-r R]" >&2; exit 2 ;;
  esac
done
exe="${NEMAMORPH:-build/nemamorph}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for ((k = 1; k <= repeats; k++)); do
  for n in 200 100000; do
    "$exe" stability -options_file options/fig2c.opts -n "$n" -stability_nev 6 -summary_format json >> "$out/n$n.jsonl"
  done
done
{
  echo "# bench_stability: lowest 6 eigenvalues of the flat aster"
  echo
  echo "- command: \`bench/bench_stability.sh -r $repeats\`; date: $(date -u '+%Y-%m-%d %H:%M UTC'); nproc: $(nproc); executable: $exe ($(git describe --always --dirty 2>/dev/null || echo unknown))"
  echo
  echo "| n | median eigen_time (ms) | min-max (ms) | median hessian_time (ms) | lambda_min |"
  echo "|---:|---:|---:|---:|---:|"
  for n in 200 100000; do
    /usr/bin/python3 - "$out/n$n.jsonl" "$n" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
e = [1e3 * r["eigen_time"] for r in rows]
h = [1e3 * r["hessian_time"] for r in rows]
print(f"| {sys.argv[2]} | {statistics.median(e):.2f} | {min(e):.2f}-{max(e):.2f} | {statistics.median(h):.2f} | {rows[0]['lambda_min']:.9f} |")
PY
  done
} | tee bench/results/bench_stability.md
