#!/usr/bin/env bash
# valgrind memcheck of a small solve (with -output), a stability run of a solved state
# (with -output), a threshold search and a small sweep: reports every error and every
# "definitely lost" block, and fails when one of them has a frame of nemamorph's code
# (scripts/memcheck_report.py says how that is decided; OpenMPI's initialization keeps
# a few hundred blocks to exit, reached only through main()). Also runs the same solve
# with PETSc's -malloc_debug -malloc_dump, which lists every PETSc allocation not freed.
#
#   scripts/memcheck.sh            (30 s to 2 minutes; NM_EXE overrides build/nemamorph)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${NM_EXE:-$root/build/nemamorph}
[ -x "$exe" ] || { echo "memcheck.sh: $exe not found: build first" >&2; exit 2; }
command -v valgrind > /dev/null || { echo "memcheck.sh: valgrind not installed (scripts/install-deps.sh)" >&2; exit 2; }
work=$(mktemp -d /tmp/nm_memcheck.XXXXXX)
trap 'rm -rf "$work"' EXIT
uptime
start=$(date +%s)
small=(-n 30 -starts cone,flat -start_phases 0,1.5 -tao_type bnls)
run() { # name, arguments...
  local name=$1
  shift
  echo "memcheck: $name: nemamorph $*"
  valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite \
    --num-callers=40 --xml=yes --xml-file="$work/$name.xml" "$exe" "$@" > "$work/$name.out" 2> "$work/$name.err" ||
    { echo "memcheck: $name exited non-zero:"; tail -5 "$work/$name.err"; exit 1; }
}
cd "$work"
run solve solve "${small[@]}" -output solve.h5
run stability stability -stability_state solved "${small[@]}" -output stability.h5
run threshold threshold -n 30 -kB 0.1 -sigma 0 -k2 0 -k3 0
run sweep sweep "${small[@]}" -sweep_param k1 -sweep_range 0.1,0.5 -sweep_points 3 -sweep_output sweep.h5 -sweep_quiet
status=0
/usr/bin/python3 "$root/scripts/memcheck_report.py" "$exe" solve.xml stability.xml threshold.xml sweep.xml || status=1
# PETSc 3.18 prints the -malloc_dump list ("[ 0] 16 bytes PetscStrallocpy() at ...") on
# stdout at PetscFinalize: with a JSON summary every other stdout line is such an entry
for cmd in solve stability; do
  echo "memcheck: PETSc -malloc_debug -malloc_dump on the $cmd"
  args=("${small[@]}")
  [ $cmd = stability ] && args+=(-stability_state solved)
  "$exe" $cmd "${args[@]}" -summary_format json -output dump.h5 -malloc_debug -malloc_dump > dump.out 2> dump.err || { tail -5 dump.err; status=1; }
  if [ "$(grep -c '^\[ *[0-9]*\]' dump.out)" != 0 ]; then
    echo "memcheck: -malloc_dump reports unfreed PETSc memory:"; grep '^\[' dump.out | head -20; status=1
  else echo "memcheck: -malloc_dump: nothing left allocated"; fi
done
echo "memcheck.sh: $([ $status = 0 ] && echo clean || echo FAILED) in $(( $(date +%s) - start )) s"
uptime
exit $status
