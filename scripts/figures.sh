#!/bin/bash
# Regenerate every phase-diagram panel of the paper into docs/figures/ (docs/figures.md):
# fig1b, fig1c, fig2a, fig2b, fig3a, fig3b, fig4a (numeric sweeps over 2 MPI ranks, with
# the analytic lines from fine analytic sweeps), the cell pictures of Fig. 3a-b and 4a at
# 101 x 101 (101 points a line) in the Monge gauge (fig3a-hires, fig3b-hires,
# fig4a-hires) and in the arclength gauge (fig3a-arclength, fig3b-arclength,
# fig4a-arclength), and figS1, figS2, figS3 (closed forms only, three sub-panels each).
#
# Usage: scripts/figures.sh [--fresh] [BUILD_DIR]
#   BUILD_DIR  the build directory holding nemamorph (default: build); the sweep files,
#              their journals, the summaries and the report go to BUILD_DIR/figures/
#   --fresh    solve every sweep again (-sweep_overwrite). Without it, every sweep runs
#              with -sweep_resume: one finished earlier with the same options is only
#              written again (nothing solved), an interrupted one continues.
# Environment: N (grid cells, default 100), NP (ranks, default 2), MPIEXEC (default
#   mpiexec), PYTHON (default /usr/bin/python3, which has h5py); FIGURES_QUICK=1 runs
#   every step on coarse grids (n 40, about a minute) into BUILD_DIR/figures-quick/,
#   leaving docs/figures/ alone: a check of this script, not figures.
#   FIGURES_ONLY="NAME ..." runs only the sweeps and pictures whose names match one of
#   the shell patterns (sweeps: fig3ab-arclength, fig4a-hires-cyan, lines1b, ...;
#   pictures without .png: fig3a-arclength, ...), e.g. FIGURES_ONLY="fig3ab-* fig4a-*".
# The cell pictures' sweeps keep every answer's state (-sweep_store_fields: the
# gauge_limited, max_abs_phi and overhang flags the markers need). The journal does not
# hold the states, so a finished one is not written again: its options are checked by a
# resume into a scratch file (nothing solved) and the file is kept.
# At the end it prints, per panel, the points, n, wall time and convergence (also in
# BUILD_DIR/figures/report.txt); every point that did not converge, or whose answer is
# a saddle, is listed there and marked on its panel.
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
FRESH=0
if [ "${1:-}" = "--fresh" ]; then FRESH=1; shift; fi
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
NM=$BUILD/nemamorph
PY=${PYTHON:-/usr/bin/python3}
PLOT="$PY $ROOT/scripts/plot_phase.py"
NP=${NP:-2}
MPI=(${MPIEXEC:-mpiexec})
if [ "$(id -u)" = 0 ]; then MPI+=(--allow-run-as-root --oversubscribe); fi
MPI+=(-n "$NP")
OPTS=$ROOT/options
OUT=$ROOT/docs/figures
WORK=$BUILD/figures
# resolutions (docs/figures.md): numeric panels, then the analytic lines and SI panels
# (HI: the cell pictures of Fig. 3a-b and 4a, both gauges)
STEP1B=0.025 PTS1C=41 STEP2=0.02 PTS3=21 PTS4=41 SEG4=21 FINE=0.005 FINEP=201 S3STEP=0.01 S3P=101
PTS3HI=101 PTS4HI=101 SEG4HI=51
if [ "${FIGURES_QUICK:-0}" = 1 ]; then
  N=${N:-40}
  STEP1B=0.25 PTS1C=5 STEP2=0.25 PTS3=4 PTS4=5 SEG4=3 FINE=0.05 FINEP=21 S3STEP=0.05 S3P=21
  PTS3HI=5 PTS4HI=5 SEG4HI=3
  WORK=$BUILD/figures-quick OUT=$BUILD/figures-quick/png
fi
REPORT=$WORK/report.txt
N=${N:-100}
export MPLBACKEND=Agg

[ -x "$NM" ] || { echo "figures.sh: $NM not found: build first (cmake --build $BUILD)" >&2; exit 1; }
mkdir -p "$OUT" "$WORK"
: > "$REPORT"
say() { echo "$@" | tee -a "$REPORT"; }
# wanted NAME: NAME matches a pattern of FIGURES_ONLY (every name when it is unset)
wanted() {
  [ -z "${FIGURES_ONLY:-}" ] && return 0
  local pat
  for pat in $FIGURES_ONLY; do
    # shellcheck disable=SC2053
    [[ $1 == $pat ]] && return 0
  done
  return 1
}
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

say "figures.sh: $(date -u '+%Y-%m-%d %H:%M UTC'), n $N, $NP ranks, $( [ $FRESH = 1 ] && echo fresh || echo resume)"
say "  load before: $(uptime)"
T0=$(now)

# numeric NAME OPTIONS...: a sweep over NP ranks into WORK/NAME.h5; its JSON summary in
# WORK/NAME.json; one line of the report.
numeric() {
  local name=$1; shift
  wanted "$name" || return 0
  local mode=-sweep_resume
  [ $FRESH = 1 ] && mode=-sweep_overwrite
  local t=$(now) load out=$WORK/$name.h5 extra=()
  load=$(uptime | sed 's/.*load average: //')
  if [ "${STATES:-0}" = 1 ]; then
    extra=(-sweep_store_fields)
    # a finished file with every state: check its options by a resume into a scratch
    # file (the journal's points only, no states) and keep the file
    if [ $FRESH = 0 ] && [ -f "$out" ] && "$PY" -c 'import h5py, sys; h = h5py.File(sys.argv[1], "r")["sweep/has_fields"][()]; sys.exit(0 if h.size and h.all() else 1)' "$out" 2> /dev/null; then
      extra+=(-sweep_journal "$out.journal")
      out=$WORK/$name.check.h5
    fi
  fi
  if ! "${MPI[@]}" "$NM" sweep "$@" -n "$N" -sweep_output "$out" "${extra[@]}" "$mode" -sweep_quiet -summary_format json > "$WORK/$name.json"; then
    echo "figures.sh: the sweep $name failed; if its options changed since an earlier run, rerun with --fresh" >&2
    exit 1
  fi
  [ "$out" = "$WORK/$name.h5" ] || rm -f "$out"
  "$PY" - "$WORK/$name.json" "$name" "$(since "$t")" "$load" "$ROOT/" "$*" <<'EOF' | tee -a "$REPORT"
import json, sys
js = json.load(open(sys.argv[1]))
name, wall, load, root, args = sys.argv[2], float(sys.argv[3]), sys.argv[4], sys.argv[5], sys.argv[6]
bad = js["points"] - js["converged"]
print("%-10s %5d points, n %d: %d solved (%d resumed) in %.1f s wall (sweep %.1f s; load before %s); "
      "%d converged (%d stable minima, %d saddles), %d NOT converged"
      % (name, js["points"], js["n"], js["solved_points"], js["resumed_points"], wall, js["wall_time"], load,
         js["converged"], js["stable"], js["converged"] - js["stable"], bad))
print("           mpiexec -n %d nemamorph sweep %s -n %d" % (js["ranks"], args.replace(root, ""), js["n"]))
EOF
}

# analytic NAME OPTIONS...: closed forms only (one process, milliseconds)
analytic() {
  local name=$1; shift
  wanted "$name" || return 0
  "$NM" sweep "$@" -sweep_output "$WORK/$name.h5" -summary_format json > "$WORK/$name.json"
}

# plot PNG ARGS...: one figure; its stdout (convergence per file) into the report
plot() {
  local png=$1; shift
  wanted "${png%.png}" || return 0
  $PLOT "$@" -o "$OUT/$png" | tee -a "$REPORT"
}

say ""
say "== numeric sweeps (mpiexec -n $NP) =="
numeric fig1b  -options_file "$OPTS/fig1b.opts"  -sweep_step $STEP1B
numeric fig1c  -options_file "$OPTS/fig1c.opts"  -sweep_points $PTS1C -sweep_points2 $PTS1C
numeric fig2ab -options_file "$OPTS/fig2ab.opts" -sweep_step $STEP2
numeric fig3ab -options_file "$OPTS/fig3ab.opts" -sweep_points $PTS3 -sweep_points2 $PTS3
# Fig. 4a: one row per mode; -sweep_segment 21 lets the 2 ranks share it (41 points: 21 + 20)
numeric fig4a-black   -options_file "$OPTS/fig4a.opts" -sweep_points $PTS4 -sweep_segment $SEG4
numeric fig4a-cyan    -options_file "$OPTS/fig4a.opts" -sweep_points $PTS4 -sweep_segment $SEG4 -k1 0.6666666666666666 -k3 0
numeric fig4a-magenta -options_file "$OPTS/fig4a.opts" -sweep_points $PTS4 -sweep_segment $SEG4 -k1 0 -k3 0.6666666666666666 -phase_edge 1.5707963267948966
# the cell pictures: Fig. 4a at 101 points a line (-sweep_segment 51: 51 + 50 points for
# the 2 ranks) and Fig. 3a-b at 101 x 101, in both gauges, each answer's state kept
STATES=1
for gauge in arclength monge; do
  tag=$gauge; [ $gauge = monge ] && tag=hires
  numeric fig4a-$tag-black   -options_file "$OPTS/fig4a.opts" -sweep_points $PTS4HI -sweep_segment $SEG4HI -gauge $gauge
  numeric fig4a-$tag-cyan    -options_file "$OPTS/fig4a.opts" -sweep_points $PTS4HI -sweep_segment $SEG4HI -gauge $gauge -k1 0.6666666666666666 -k3 0
  numeric fig4a-$tag-magenta -options_file "$OPTS/fig4a.opts" -sweep_points $PTS4HI -sweep_segment $SEG4HI -gauge $gauge -k1 0 -k3 0.6666666666666666 -phase_edge 1.5707963267948966
done
for gauge in arclength monge; do
  tag=$gauge; [ $gauge = monge ] && tag=hires
  numeric fig3ab-$tag -options_file "$OPTS/fig3ab.opts" -sweep_points $PTS3HI -sweep_points2 $PTS3HI -gauge $gauge
done
STATES=0

say ""
say "== analytic sweeps (-sweep_solve analytic: closed forms, no solver) =="
T1=$(now)
# the lines of the numeric panels, on fine grids of the same spaces and scenes
analytic lines1b -options_file "$OPTS/fig1b.opts"  -sweep_solve analytic -sweep_step $FINE
analytic lines1c -options_file "$OPTS/fig1c.opts"  -sweep_solve analytic -sweep_points $FINEP -sweep_points2 $FINEP
analytic lines2  -options_file "$OPTS/fig2ab.opts" -sweep_solve analytic -sweep_step $FINE
# Fig. S1 (Delta = 0.01), S2 (Delta -> 0): sub-panels (a) triangle, (b) ratio, (c) simplex
for fig in S1 S2; do
  analytic fig${fig}a -options_file "$OPTS/fig$fig.opts" -sweep_space triangle -sweep_step $FINE
  analytic fig${fig}b -options_file "$OPTS/fig$fig.opts" -sweep_space ratio -sweep_points $FINEP -sweep_points2 $FINEP
  analytic fig${fig}c -options_file "$OPTS/fig$fig.opts" -sweep_space simplex -sweep_step $FINE
done
# Fig. S3: the boundaries at 8 core radii over 7 decades, and the limit Delta -> 0
S3A="" S3B="" S3C=""
for D in 1e-1 1e-2 1e-3 1e-4 1e-5 1e-6 1e-7 1e-8; do
  analytic figS3a-$D -options_file "$OPTS/figS3.opts" -sweep_space triangle -sweep_step $S3STEP -core_radius $D
  analytic figS3b-$D -options_file "$OPTS/figS3.opts" -sweep_space ratio -sweep_points $S3P -sweep_points2 $S3P -core_radius $D
  analytic figS3c-$D -options_file "$OPTS/figS3.opts" -sweep_space simplex -sweep_step $S3STEP -core_radius $D
  S3A+="$WORK/figS3a-$D.h5," S3B+="$WORK/figS3b-$D.h5," S3C+="$WORK/figS3c-$D.h5,"
done
analytic figS3a-0 -options_file "$OPTS/figS2.opts" -sweep_space triangle -sweep_step $S3STEP
analytic figS3b-0 -options_file "$OPTS/figS2.opts" -sweep_space ratio -sweep_points $S3P -sweep_points2 $S3P
analytic figS3c-0 -options_file "$OPTS/figS2.opts" -sweep_space simplex -sweep_step $S3STEP
say "analytic: $(ls "$WORK"/lines*.json "$WORK"/figS*.json 2> /dev/null | wc -l) sweeps in $(since "$T1") s wall"

say ""
say "== panels (docs/figures/) =="
T2=$(now)
plot fig1b.png "$WORK/fig1b.h5"  --analytic "$WORK/lines1b.h5"
plot fig1c.png "$WORK/fig1c.h5"  --analytic "$WORK/lines1c.h5"
plot fig2a.png "$WORK/fig2ab.h5" --analytic "$WORK/lines2.h5"
plot fig2b.png "$WORK/fig2ab.h5" --analytic "$WORK/lines2.h5" --quantity psi_edge
plot fig3a.png "$WORK/fig3ab.h5"
plot fig3b.png "$WORK/fig3ab.h5" --quantity psi_center
plot fig4a.png "$WORK/fig4a-black.h5,$WORK/fig4a-cyan.h5,$WORK/fig4a-magenta.h5" --size 900x650
for tag in hires arclength; do
  plot fig3a-$tag.png "$WORK/fig3ab-$tag.h5" --cells --size 900x820
  plot fig3b-$tag.png "$WORK/fig3ab-$tag.h5" --cells --size 900x820 --quantity psi_center
  plot fig4a-$tag.png "$WORK/fig4a-$tag-black.h5,$WORK/fig4a-$tag-cyan.h5,$WORK/fig4a-$tag-magenta.h5" --size 900x650
done
plot figS1.png "$WORK/figS1a.h5" "$WORK/figS1b.h5" "$WORK/figS1c.h5"
plot figS2.png "$WORK/figS2a.h5" "$WORK/figS2b.h5" "$WORK/figS2c.h5"
plot figS3.png --boundaries "${S3A}$WORK/figS3a-0.h5" "${S3B}$WORK/figS3b-0.h5" "${S3C}$WORK/figS3c-0.h5"
say "plots: $(since "$T2") s wall"

say ""
say "total: $(since "$T0") s wall; load after: $(uptime | sed 's/.*load average: //')"
for png in fig1b fig1c fig2a fig2b fig3a fig3b fig4a fig3a-hires fig3b-hires fig4a-hires fig3a-arclength fig3b-arclength fig4a-arclength figS1 figS2 figS3; do
  wanted "$png" || continue
  say "  ${OUT#$ROOT/}/$png.png  $(stat -c %s "$OUT/$png.png") bytes"
done
BAD=$(grep -c "not converged: point" "$REPORT" || true)
SAD=$(grep -c " saddle: point" "$REPORT" || true)
say "points not converged: $BAD; answers that are saddles: $SAD (listed above, marked on the panels)"
