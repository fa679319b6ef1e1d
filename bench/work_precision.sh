#!/usr/bin/env bash
# Benchmark (not a test): the work-precision study of issue 4, item 2.
#
# Error in F and in zeta(0) against solver time, for ONE start of each of two scenes:
#   fig2c   -options_file options/fig2c.opts -starts cone   -start_phases 0  (conical aster)
#   fig3c   -options_file options/fig3c.opts -starts pointy -start_phases 0  (pointy aster)
# on -grid log and -grid uniform, n = 25, 50, ..., 3200 (and n = 6, 12: they extend the curves to
# the large errors of nmanneal, so that blmvm's time there is interpolated, not bounded), for the methods
#   blmvm, bqnls, bnls, bntr   -tao_type T -solve_polish false -solve_stability false -tao_gatol 1e-10
#                              (raw TAO: the time is the method's own)
#   blmvm + polish             -tao_type blmvm -solve_stability false -tao_gatol 1e-10 (product default)
#   nmanneal, S steps          -tao_type nmanneal -tao_max_funcs 100000000 -solve_polish false
#                              -solve_stability false -tao_nmanneal_steps S, S = 250, 1000, 4000,
#                              n <= 200 only (the paper's simulated annealing; slow)
# Every configuration runs R times (default 3), interleaved: each round runs every
# configuration once, serially, so slow drifts of the machine spread over all of them.
#
# Time limit: in round 1 the sizes of each (scene, grid, method) run in increasing n. A
# run whose wall time exceeds LIMIT seconds (default 30) is kept but not repeated, and the
# larger n of that (scene, grid, method) are skipped; a run is killed after KILL seconds
# (default 90) and listed as timed out. Skips are listed in the results.
#
# The time is the JSON minima[0].solve_time (or failed_starts[0].solve_time): TAO solve
# time only (the polish included when it ran), no start-up, set-up or output. The
# continuum reference and the errors are computed by bench/work_precision.py from the
# converged bnls runs (Richardson extrapolation of the two finest grids).
#
# Usage: bench/work_precision.sh [-r R] [-n "SIZES"] [-a "STEPS"] [-l LIMIT] [-k KILL]
#   -n  sizes (default "6 12 25 50 100 200 400 800 1600 3200"; the reference uses the two largest)
#   -a  nmanneal steps per stage (default "250 1000 4000"; "" for none)
# Output: bench/results/work_precision.md (table, orders, best methods, ratio, section text
# for docs/benchmarks.md), work_precision_fig2c.png, work_precision_fig3c.png and the raw
# runs work_precision_runs.tsv (bench/work_precision.py RUNS.tsv META.txt re-analyses them).
# Environment: NEMAMORPH overrides the executable (default build/nemamorph).
set -euo pipefail

usage() {
  echo "usage: $0 [-r R] [-n \"SIZES\"] [-a \"STEPS\"] [-l LIMIT] [-k KILL]" >&2
  exit 2
}

cmdline="$(printf '%q ' "$0" "$@")"
cmdline="${cmdline% }"
[[ -n "${NEMAMORPH:-}" ]] && cmdline="NEMAMORPH=$(printf '%q' "$NEMAMORPH") $cmdline"
repeats=3
sizes_arg="6 12 25 50 100 200 400 800 1600 3200"
steps_arg="250 1000 4000"
limit=30
kill_after=90
while getopts "r:n:a:l:k:h" opt; do
  case "$opt" in
    r) repeats="$OPTARG" ;;
    n) sizes_arg="$OPTARG" ;;
    a) steps_arg="$OPTARG" ;;
    l) limit="$OPTARG" ;;
    k) kill_after="$OPTARG" ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[[ $# -eq 0 ]] || usage
[[ "$repeats" =~ ^[1-9][0-9]*$ ]] || { echo "$0: -r needs a positive integer (got '$repeats')" >&2; exit 2; }
[[ "$limit" =~ ^[0-9]+$ && "$kill_after" =~ ^[1-9][0-9]*$ ]] || { echo "$0: -l and -k need integers (seconds)" >&2; exit 2; }
read -r -a sizes <<< "$sizes_arg"
read -r -a anneal_steps <<< "$steps_arg"
[[ ${#sizes[@]} -gt 0 ]] || { echo "$0: -n needs at least one size" >&2; exit 2; }
for n in "${sizes[@]}"; do [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "$0: bad size '$n'" >&2; exit 2; }; done
for s in "${anneal_steps[@]}"; do [[ "$s" =~ ^[1-9][0-9]*$ ]] || { echo "$0: bad step count '$s'" >&2; exit 2; }; done
mapfile -t sizes < <(printf '%s\n' "${sizes[@]}" | sort -n -u)

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${NEMAMORPH:-$root/build/nemamorph}"
py=/usr/bin/python3
[[ -x "$exe" ]] || { echo "$0: no executable $exe (build first, or set NEMAMORPH)" >&2; exit 1; }
[[ -x "$py" ]] || { echo "$0: $py (with numpy and matplotlib) is needed" >&2; exit 1; }

scenes=(fig2c fig3c)
declare -A scene_start=([fig2c]="cone" [fig3c]="pointy")
for sc in "${scenes[@]}"; do
  [[ -r "$root/options/$sc.opts" ]] || { echo "$0: cannot read $root/options/$sc.opts" >&2; exit 1; }
done
grids=(log uniform)
anneal_max_n=200

raw="-solve_polish false -solve_stability false -tao_gatol 1e-10"
methods=("blmvm" "bqnls" "bnls" "bntr" "blmvm + polish")
method_args=("-tao_type blmvm $raw"
             "-tao_type bqnls $raw"
             "-tao_type bnls $raw"
             "-tao_type bntr $raw"
             "-tao_type blmvm -solve_stability false -tao_gatol 1e-10")
method_maxn=(0 0 0 0 0)   # 0: no size limit
for s in "${anneal_steps[@]}"; do
  methods+=("nmanneal $s")
  method_args+=("-tao_type nmanneal -tao_max_funcs 100000000 -solve_polish false -solve_stability false -tao_nmanneal_steps $s")
  method_maxn+=("$anneal_max_n")
done

results_dir="$root/bench/results"
mkdir -p "$results_dir"
runs="$results_dir/work_precision_runs.tsv"
meta="$results_dir/work_precision_meta.txt"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf 'scene\tgrid\tmethod\tn\trep\tstatus\twall\tsolve_time\titerations\tconverged\ttao_reason\tpolished\tgradient_norm\tenergy\tapex_height\tstate\n' > "$runs"

declare -A capped   # "scene|grid|method" -> n at which the limit was hit
declare -A norepeat # "scene|grid|method|n" -> 1
skips="$work/skips.txt"
: > "$skips"

load_start="$(uptime)"
date_start="$(date -u '+%Y-%m-%d %H:%M:%S UTC')"
t_start=$(date +%s)
echo "start: $date_start; $load_start" >&2

for ((rep = 1; rep <= repeats; rep++)); do
  echo "round $rep/$repeats ($(uptime | sed 's/.*load average/load average/'))" >&2
  for sc in "${scenes[@]}"; do
    for g in "${grids[@]}"; do
      for n in "${sizes[@]}"; do
        for m in "${!methods[@]}"; do
          key="$sc|$g|${methods[$m]}"
          [[ ${method_maxn[$m]} -eq 0 || $n -le ${method_maxn[$m]} ]] || continue
          if [[ -n "${capped[$key]:-}" && $n -gt ${capped[$key]} ]]; then
            [[ $rep -eq 1 ]] && echo "$sc | $g | ${methods[$m]} | $n | skipped: n = ${capped[$key]} took more than $limit s" >> "$skips"
            continue
          fi
          [[ -n "${norepeat[$key|$n]:-}" ]] && continue
          t0=$(date +%s.%N)
          status=ok
          # shellcheck disable=SC2086 # method_args holds several words on purpose
          timeout "$kill_after" "$exe" solve -options_file "$root/options/$sc.opts" \
            -starts "${scene_start[$sc]}" -start_phases 0 -summary_format json \
            -grid "$g" -n "$n" ${method_args[$m]} > "$work/out.json" 2> "$work/err.txt" || status="rc$?"
          t1=$(date +%s.%N)
          [[ "$status" == "rc124" ]] && status=timeout
          wall=$("$py" -c "print('%.3f' % ($t1 - $t0))")
          "$py" - "$work/out.json" "$sc" "$g" "${methods[$m]}" "$n" "$rep" "$status" "$wall" >> "$runs" <<'EOF'
import json, sys
path, sc, g, method, n, rep, status, wall = sys.argv[1:]
fields = [sc, g, method, n, rep, status, wall]
m = None
if status == "ok":
    try:
        with open(path) as f:
            d = json.load(f)
        found = d["minima"] + d["failed_starts"]
        if len(found) != 1:
            status = "starts%d" % len(found)
        else:
            m = found[0]
    except (ValueError, KeyError):
        status = "badjson"
    fields[5] = status
if m is None:
    fields += [""] * 9
else:
    fields += [repr(m["solve_time"]), str(m["iterations"]), "yes" if m["converged"] else "no",
               m["tao_reason"], "yes" if m.get("polished") else "no", repr(m["gradient_norm"]),
               repr(m["energy"]), repr(m["apex_height"]), m["state"]]
print("\t".join(fields))
EOF
          if [[ "$status" != ok ]]; then
            echo "  $sc $g ${methods[$m]} n=$n: $status ($(head -c 300 "$work/err.txt" | tr '\n' ' '))" >&2
          fi
          if [[ $rep -eq 1 ]] && "$py" -c "import sys; sys.exit(0 if float('$wall') > $limit else 1)"; then
            capped[$key]=$n
            norepeat[$key|$n]=1
            if [[ "$status" == timeout ]]; then
              echo "$sc | $g | ${methods[$m]} | $n | timed out: killed after $kill_after s" >> "$skips"
            else
              echo "$sc | $g | ${methods[$m]} | $n | one run only: took $wall s (> $limit s)" >> "$skips"
            fi
            echo "  $sc $g ${methods[$m]} n=$n took $wall s: not repeated, larger n skipped" >&2
          fi
        done
      done
    done
  done
done

t_end=$(date +%s)
load_end="$(uptime)"
cpu="$(grep -m1 '^model name' /proc/cpuinfo | sed 's/^model name[[:space:]]*:[[:space:]]*//' || true)"
{
  echo "command=$cmdline"
  echo "date=$date_start"
  echo "nproc=$(nproc)"
  echo "cpu=${cpu:-unknown}"
  echo "executable=$exe ($(git -C "$root" describe --always --dirty 2>/dev/null || echo 'no git'), built $(date -u -r "$exe" '+%Y-%m-%d %H:%M UTC'))"
  echo "repeats=$repeats"
  echo "limit=$limit"
  echo "kill=$kill_after"
  echo "anneal_max_n=$anneal_max_n"
  echo "load_start=$load_start"
  echo "load_end=$load_end"
  echo "elapsed=$((t_end - t_start))"
  for sc in "${scenes[@]}"; do
    echo "scene_args_$sc=-options_file options/$sc.opts -starts ${scene_start[$sc]} -start_phases 0 -summary_format json -grid G -n N"
  done
  for m in "${!methods[@]}"; do echo "method=${methods[$m]}|${method_args[$m]}"; done
  while IFS= read -r line; do echo "skip=$line"; done < "$skips"
} > "$meta"

"$py" "$root/bench/work_precision.py" "$runs" "$meta"
echo "elapsed: $((t_end - t_start)) s; end: $load_end" >&2
