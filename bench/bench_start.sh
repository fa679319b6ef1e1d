#!/usr/bin/env bash
# Benchmark (not a test): the TAO solve time of ONE start of the Fig. 2c scene
# (options/fig2c.opts, start "cone" with psi = 0) on log grids of n = 100, 200, 400, 800
# cells, for
#   blmvm           -tao_type blmvm -tao_gatol 1e-10 (stalls, then the Newton polish)
#   bnls            -tao_type bnls  -tao_gatol 1e-10
#   blmvm, no polish  -tao_type blmvm -tao_gatol 1e-10 -solve_polish false (raw BLMVM)
# Every configuration runs R times (default 7), interleaved: each round runs every
# configuration once, so slow drifts of the machine spread over all of them.
#
# The time is the JSON minima[0].solve_time (or failed_starts[0].solve_time): TAO solve
# time only (the polish included when it ran), no start-up, set-up or output. The errors
# are against the continuum reference row of docs/model.md (Fig. 2c: F = 7.78099871,
# zeta(0) = 2.9061272), so they include the discretization error of each n.
#
# Usage: bench/bench_start.sh [-r R]
# Output: the markdown table on stdout, also written with the command line, date, nproc
# and CPU model to bench/results/bench_start.md.
# Environment: NEMAMORPH overrides the executable (default build/nemamorph).
set -euo pipefail

usage() {
  echo "usage: $0 [-r R]   (R repetitions of every configuration, default 7)" >&2
  exit 2
}

cmdline="$(printf '%q ' "$0" "$@")"
cmdline="${cmdline% }"
repeats=7
while getopts "r:h" opt; do
  case "$opt" in
    r) repeats="$OPTARG" ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[[ $# -eq 0 ]] || usage
[[ "$repeats" =~ ^[1-9][0-9]*$ ]] || { echo "$0: -r needs a positive integer (got '$repeats')" >&2; exit 2; }


root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${NEMAMORPH:-$root/build/nemamorph}"
opts="$root/options/fig2c.opts"
py=/usr/bin/python3
[[ -x "$exe" ]] || { echo "$0: no executable $exe (build first, or set NEMAMORPH)" >&2; exit 1; }
[[ -r "$opts" ]] || { echo "$0: cannot read $opts" >&2; exit 1; }
[[ -x "$py" ]] || { echo "$0: $py is needed to read the JSON summaries" >&2; exit 1; }

sizes=(100 200 400 800)
methods=("blmvm" "bnls" "blmvm, no polish")
method_args=("-tao_type blmvm -tao_gatol 1e-10"
             "-tao_type bnls -tao_gatol 1e-10"
             "-tao_type blmvm -tao_gatol 1e-10 -solve_polish false")

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
runs="$work/runs.tsv"
: > "$runs"

for ((rep = 1; rep <= repeats; rep++)); do
  echo "round $rep/$repeats" >&2
  for n in "${sizes[@]}"; do
    for m in "${!methods[@]}"; do
      # shellcheck disable=SC2086 # method_args holds several words on purpose
      "$exe" solve -options_file "$opts" -starts cone -start_phases 0 -summary_format json -n "$n" ${method_args[$m]} > "$work/out.json"
      "$py" - "$work/out.json" "$n" "$m" >> "$runs" <<'EOF'
import json, sys
with open(sys.argv[1]) as f:
    d = json.load(f)
found = d["minima"] + d["failed_starts"]
if len(found) != 1:
    sys.exit("expected one start, got %d minima and %d failed starts" % (len(d["minima"]), len(d["failed_starts"])))
m = found[0]
print("\t".join(str(v) for v in (sys.argv[2], sys.argv[3], repr(m["solve_time"]), m["iterations"],
      "yes" if m["converged"] else "no", repr(m["gradient_norm"]), repr(m["energy"]),
      repr(m["apex_height"]), m["tao_reason"])))
EOF
    done
  done
done

table="$work/table.md"
"$py" - "$runs" "${methods[@]}" > "$table" <<'EOF'
import statistics, sys
F_REF, ZETA0_REF = 7.78099871, 2.9061272
methods = sys.argv[2:]
rows = {}
for line in open(sys.argv[1]):
    n, m, t, its, conv, g, F, z0, reason = line.rstrip("\n").split("\t")
    rows.setdefault((int(n), int(m)), []).append((float(t), int(its), conv, float(g), float(F), float(z0), reason))

def one(values, fmt):
    """The value when every repetition gave it, else the range."""
    u = sorted(set(values))
    return fmt(u[0]) if len(u) == 1 else fmt(u[0]) + " to " + fmt(u[-1])

print("| n | method | median solve time (ms) | min to max (ms) | iterations | converged | gradient norm | rel. error F | abs. error zeta(0) | TAO reason |")
print("|---:|---|---:|---:|---:|---|---:|---:|---:|---|")
for (n, m) in sorted(rows):
    r = rows[(n, m)]
    t = [x[0] * 1e3 for x in r]
    print("| %d | %s | %.2f | %.2f to %.2f | %s | %s | %s | %s | %s | %s |" % (
        n, methods[m], statistics.median(t), min(t), max(t),
        one([x[1] for x in r], str), one([x[2] for x in r], str),
        one([x[3] for x in r], lambda v: "%.2e" % v),
        one([abs(x[4] - F_REF) / F_REF for x in r], lambda v: "%.2e" % v),
        one([abs(x[5] - ZETA0_REF) for x in r], lambda v: "%.2e" % v),
        one([x[6] for x in r], str)))
EOF

cpu="$(grep -m1 '^model name' /proc/cpuinfo | sed 's/^model name[[:space:]]*:[[:space:]]*//' || true)"
results="$root/bench/results/bench_start.md"
mkdir -p "$(dirname "$results")"
{
  echo "# bench_start: one start of the Fig. 2c scene"
  echo
  echo "- command: \`$cmdline\`"
  echo "- date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "- nproc: $(nproc)"
  echo "- CPU: ${cpu:-unknown}"
  echo "- executable: \`$exe\` ($(git -C "$root" describe --always --dirty 2>/dev/null || echo 'no git'))"
  echo "- each run: \`nemamorph solve -options_file options/fig2c.opts -starts cone -start_phases 0 -summary_format json -n N\` plus the method's options:"
  for m in "${!methods[@]}"; do echo "  - ${methods[$m]}: \`${method_args[$m]}\`"; done
  echo "- $repeats repetitions of every configuration, interleaved; time = TAO solve time of the start"
  echo "  (JSON \`solve_time\`, the polish included when it ran); iterations, gradient norm and errors are"
  echo "  of the final state; errors against the continuum reference of docs/model.md"
  echo "  (F = 7.78099871, zeta(0) = 2.9061272), so they include the discretization error of n."
  echo
  cat "$table"
} > "$results"

cat "$table"
echo "written: $results" >&2
