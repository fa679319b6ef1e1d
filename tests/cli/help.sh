#!/bin/sh
# cli_help: `nemamorph -help` exits 0, lists every option of the program with a help
# string, and solves nothing (no "answer:" line, no output file even with -output).
#
# Usage: help.sh NM_EXE
# PETSc 3.18 prints an option as
#   -kB <0.1 : 0.1>: Bending rigidity k_B ()
#   -grid <now log : formerly log> Radial grid: ... (choose one of) log uniform ()
#   -solve_polish: <TRUE : TRUE> When a start's ...
# so a listed option is a line "-NAME[:] <defaults>[:] TEXT" where TEXT has a letter.
exe=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/nm_help_XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

echo "+ $exe -help"
"$exe" -help >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
[ "$rc" -eq 0 ] || bad "-help must exit 0, got $rc; stderr: $(head -c 1500 "$tmp/stderr")"
if grep -q 'PETSC ERROR' "$tmp/stdout" "$tmp/stderr"; then
  bad "PETSc error during -help: $(grep -h 'PETSC ERROR' "$tmp/stdout" "$tmp/stderr" | head -3)"
fi

for opt in kB sigma k1 k2 k3 k core_radius grid n bc_slope slope bc_phase phase_edge phase_mode phase \
           gauge_margin starts start_phases start_amplitude summary_format output solve_polish tao_type tao_gatol; do
  if ! grep -Eq "^[[:space:]]*-$opt:? <[^>]*>:? +[^ ]*[A-Za-z]" "$tmp/stdout"; then
    bad "option -$opt is not listed with a help string"
  fi
done

# without -output on the command line there is no output file: the default shown
# must be empty, not whatever bytes the buffer happened to hold
line=$(grep -E '^[[:space:]]*-output:? <' "$tmp/stdout" | head -n 1)
case "$line" in
  *"<now  : formerly >"* | *"<>"* | *"< : >"*) ;;
  *) bad "the default shown for -output must be empty: $line" ;;
esac

if grep -q '^answer:' "$tmp/stdout"; then bad "-help must not solve (found an answer: line)"; fi

# with -output and a JSON summary asked for, -help still solves and writes nothing
echo "+ $exe -help -summary_format json -output $tmp/out.h5"
"$exe" -help -summary_format json -output "$tmp/out.h5" >"$tmp/stdout2" 2>"$tmp/stderr2"
rc=$?
[ "$rc" -eq 0 ] || bad "-help -output must exit 0, got $rc; stderr: $(head -c 1500 "$tmp/stderr2")"
if grep -q '^answer:' "$tmp/stdout2"; then bad "-help must not solve (found an answer: line)"; fi
if grep -q '"command"' "$tmp/stdout2"; then bad "-help must not print a summary"; fi
left=$(ls -A "$tmp" | grep -v -x -e stdout -e stderr -e stdout2 -e stderr2)
[ -z "$left" ] || bad "-help must not write files, found: $left"

if [ "$fail" -ne 0 ]; then
  echo "cli_help: FAILED"
  exit 1
fi
echo "cli_help: passed"
exit 0
