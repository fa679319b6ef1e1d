#!/usr/bin/env bash
# The full stress matrix of docs/robustness.md: solve and stability over extreme but
# legal inputs (tests/stress/stress.py, the same code as the ctest label `stress`).
# Exits non-zero when a row crashes, hangs, prints a non-finite number, or ends with an
# outcome its row does not expect. 12 to 25 minutes on 2 cores (733 s and 1420 s measured,
# shared machine); one process at a time.
#
#   scripts/stress.sh [TABLE.md]      (default: stress-table.md; NM_EXE overrides build/nemamorph)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${NM_EXE:-$root/build/nemamorph}
[ -x "$exe" ] || { echo "stress.sh: $exe not found: build first (cmake -S . -B build && cmake --build build)" >&2; exit 2; }
uptime
/usr/bin/python3 "$root/tests/stress/stress.py" "$exe" --markdown "${1:-stress-table.md}"
